// The gates must be able to fail: a shock tube run without dissipation and a scene whose bounds
// are tightened below what the method achieves both fail, naming the gate.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>

#include "relsph/verification/harness.hpp"

namespace relsph::verification {
namespace {

namespace fs = std::filesystem;

std::string read(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Copies a scene into a scratch directory with text substitutions; returns the directory.
fs::path scene_variant(const std::string& scene, const std::string& tag,
                       const std::vector<std::pair<std::string, std::string>>& edits) {
  const fs::path dir = fs::temp_directory_path() / ("relsph_gates_" + tag);
  fs::remove_all(dir);
  fs::create_directories(dir / "scenes");
  std::string text = read(fs::path(RELSPH_SCENE_DIR) / (scene + ".toml"));
  for (const auto& [from, to] : edits) {
    // An edit that matches nothing would leave the variant equal to the scene and the test
    // checking something else than it says.
    EXPECT_TRUE(std::regex_search(text, std::regex(from))) << scene << ": no match for " << from;
    text = std::regex_replace(text, std::regex(from), to);
  }
  std::ofstream(dir / "scenes" / (scene + ".toml")) << text;
  return dir;
}

HarnessOptions options(const fs::path& dir) {
  HarnessOptions o;
  o.tier = "quick";
  o.scene_dir = dir / "scenes";
  o.report_dir = dir / "report";
  o.report = false;
  o.progress = false;
  o.jobs = 2;
  return o;
}

TEST(Gates, ShockTubeWithoutDissipationFails) {
  const fs::path dir = scene_variant("shocktube_mild", "nodiss",
                                     {{"scheme = \"switch\"", "scheme = \"none\""},
                                      {"reconstruction = \"van_leer\"", ""},
                                      {"quick = \\[200, 400, 800\\]", "quick = [200, 400]"},
                                      {"particles = 800", "particles = 400"}});
  const int status = run_harness(options(dir));
  EXPECT_EQ(status, 1);
  const auto m = nlohmann::json::parse(read(dir / "report" / "metrics.json"));
  EXPECT_FALSE(m["pass"].get<bool>());
  EXPECT_FALSE(m["scenes"]["shocktube_mild"]["verification_pass"].get<bool>());
  // Without dissipation the post-shock oscillations spend the thermal energy of some particles:
  // the runs stop with a diagnosis (the time step collapses) or, if they finish, miss the bounds.
  // Either way the run at the gated resolution (N = 400) must be named by a failed gate.
  bool gated_run_failed = false;
  for (const auto& g : m["scenes"]["shocktube_mild"]["gates"]) {
    const std::string name = g["name"];
    if (!g["pass"].get<bool>() && name.find("N=400") != std::string::npos) gated_run_failed = true;
  }
  EXPECT_TRUE(gated_run_failed);
}

TEST(Gates, TightenedBoundsFailAndPassingBoundsPass) {
  // The sine advection at 400 particles reaches L1(n) ~ 2.1e-5: a bound of 1e-6 must fail.
  const fs::path bad = scene_variant(
      "sine_advection", "tight",
      {{"n = 2.6e-05", "n = 1e-06"}, {"quick = \\[200, 400, 800\\]", "quick = [200, 400]"}});
  EXPECT_EQ(run_harness(options(bad)), 1);
  const auto m = nlohmann::json::parse(read(bad / "report" / "metrics.json"));
  bool found = false;
  for (const auto& g : m["scenes"]["sine_advection"]["gates"]) {
    if (g["name"] == "L1(n) at N=400") {
      found = true;
      EXPECT_FALSE(g["pass"].get<bool>());
      EXPECT_EQ(g["limit"].get<double>(), 1e-6);
    }
  }
  EXPECT_TRUE(found);
  const fs::path good = scene_variant("sine_advection", "good",
                                      {{"quick = \\[200, 400, 800\\]", "quick = [200, 400]"}});
  EXPECT_EQ(run_harness(options(good)), 0);
}

TEST(Gates, OverridesReachEveryRunAndKeepTheCacheApart) {
  // verify --set: with eta = 1.5 the lattice-sum bias of M4 stalls the sine advection at
  // L1(n) ~ 1e-3 (README, "Kernel and eta"), so the gate at 400 particles (2.6e-5) must fail; the
  // overridden runs must not be served from the plain scene's cache, nor the reverse.
  const fs::path dir = scene_variant("sine_advection", "overrides",
                                     {{"quick = \\[200, 400, 800\\]", "quick = [200, 400]"}});
  HarnessOptions o = options(dir);
  EXPECT_EQ(run_harness(o), 0);
  o.overrides = {"physics.eta=1.5"};
  EXPECT_EQ(run_harness(o), 1);
  auto m = nlohmann::json::parse(read(dir / "report" / "metrics.json"));
  const auto& scene = m["scenes"]["sine_advection"];
  EXPECT_FALSE(scene["runs"][0]["cached"].get<bool>());
  EXPECT_GT(scene["runs"][1]["L1"]["n"].get<double>(), 1e-4);
  o.overrides.clear();
  EXPECT_EQ(run_harness(o), 0);
  m = nlohmann::json::parse(read(dir / "report" / "metrics.json"));
  // The overridden runs took the plain runs' place in the report's run directory: rerun.
  EXPECT_FALSE(m["scenes"]["sine_advection"]["runs"][0]["cached"].get<bool>());
  EXPECT_LT(m["scenes"]["sine_advection"]["runs"][1]["L1"]["n"].get<double>(), 2.6e-5);
  // A key the schema does not know is refused, naming it.
  o.overrides = {"physics.no_such_key=1"};
  try {
    run_harness(o);
    ADD_FAILURE() << "an unknown override key was accepted";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("physics.no_such_key"), std::string::npos) << e.what();
  }
}

TEST(Gates, RegressionAgainstABaselineDetectsGrowth) {
  const fs::path dir = scene_variant("simple_wave", "regress",
                                     {{"quick = \\[200, 400, 800\\]", "quick = [200, 400]"}});
  HarnessOptions o = options(dir);
  o.baseline = dir / "baseline.json";
  o.bless = true;
  EXPECT_EQ(run_harness(o), 0);
  // Pretend the blessed errors were 30 % smaller: the rerun (served from the cache) regresses.
  auto base = nlohmann::json::parse(read(o.baseline));
  for (auto& [res, fields] : base["simple_wave"]["quick"].items()) {
    for (auto& [f, v] : fields.items()) v = v.get<double>() * 0.7;
  }
  std::ofstream(o.baseline) << base.dump();
  o.bless = false;
  EXPECT_EQ(run_harness(o), 1);
  const auto m = nlohmann::json::parse(read(dir / "report" / "metrics.json"));
  EXPECT_TRUE(m["scenes"]["simple_wave"]["verification_pass"].get<bool>());
  EXPECT_FALSE(m["scenes"]["simple_wave"]["regression_pass"].get<bool>());
  // The second run used the cache.
  EXPECT_TRUE(m["scenes"]["simple_wave"]["runs"][0]["cached"].get<bool>());
}

TEST(Gates, BeyondTheStabilityLimitFailsAsDeclared) {
  // The mild shock tube at CFL 3 leaves the admissible set in some Runge-Kutta stages; the
  // rejected steps are the diagnosis. Declared as expected, the scene passes; at CFL 0.6 the
  // same declaration fails, because nothing was rejected.
  const auto variant = [](const std::string& cfl, const std::string& tag) {
    return scene_variant(
        "shocktube_mild", tag,
        {{"cfl = [0-9.]+", "cfl = " + cfl},
         {"quick = \\[200, 400, 800\\]", "quick = [400]\nexpect_failure = \"rejected_steps\""},
         {"\\[verify\\.min_order\\]",
          "[verify.max_counters]\nrejected_steps = 0\n\n[verify.min_order]"}});
  };
  const fs::path beyond = variant("3.0", "cfl3");
  EXPECT_EQ(run_harness(options(beyond)), 0);
  const auto m = nlohmann::json::parse(read(beyond / "report" / "metrics.json"));
  bool diagnosed = false;
  for (const auto& g : m["scenes"]["shocktube_mild"]["gates"]) {
    if (g["name"] == "rejected_steps at N=400")
      diagnosed = !g["pass"].get<bool>() && g["value"].get<double>() > 0.0;
  }
  EXPECT_TRUE(diagnosed);
  EXPECT_EQ(run_harness(options(variant("0.6", "cfl06"))), 1);
}

}  // namespace
}  // namespace relsph::verification

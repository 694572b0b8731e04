// Sharded verification (verification/shard.hpp): two shards of a small quick tier merged into
// one metrics.json and report identical to the single-machine run but for timing fields, and
// the merges that must be refused (missing, overlapping or foreign shards, changed scene files).
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <nlohmann/json.hpp>
#include <regex>
#include <set>
#include <sstream>

#include "relsph/solver/errors.hpp"
#include "relsph/verification/harness.hpp"
#include "relsph/verification/shard.hpp"

namespace relsph::verification {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

std::string read(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Scene copies with short quick ladders: two exact references and a self-convergence scene
// (its reference run, the finest, lies in another shard than some of the runs it measures).
fs::path make_scenes(const std::string& tag) {
  const fs::path dir =
      fs::temp_directory_path() / ("relsph_shard_" + tag + "_" + std::to_string(getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir / "scenes");
  for (const auto& [name, ladder] :
       {std::pair<std::string, std::string>{"sine_advection", "[100, 200]"},
        {"shocktube_mild", "[100, 200]"},
        {"shocktube_perturbed", "[100, 200, 400]"}}) {
    const std::string text =
        std::regex_replace(read(fs::path(RELSPH_SCENE_DIR) / (name + ".toml")),
                           std::regex("quick = \\[[0-9, ]*\\]"), "quick = " + ladder);
    std::ofstream(dir / "scenes" / (name + ".toml")) << text;
  }
  return dir;
}

HarnessOptions options(const fs::path& dir, const std::string& report, int index = 0,
                       int count = 0) {
  HarnessOptions h;
  h.tier = "quick";
  h.scene_dir = dir / "scenes";
  h.report_dir = dir / report;
  h.report = false;
  h.progress = false;
  h.jobs = 2;
  h.shard_index = index;
  h.shard_count = count;
  return h;
}

MergeOptions merge_options(const fs::path& dir, const std::vector<std::string>& shards,
                           const std::string& out) {
  MergeOptions m;
  for (const auto& s : shards) m.shard_dirs.push_back(dir / s);
  m.report_dir = dir / out;
  m.report = false;
  m.progress = false;
  return m;
}

// Fields that measure time (or the machine) rather than the results.
bool timing(const std::string& key) {
  static const std::set<std::string> keys{"wall_seconds", "particle_updates_per_second", "cached",
                                          "jobs", "cores"};
  return keys.count(key) > 0;
}

// Every non-timing field of a equals b's; returns the paths that differ.
void compare(const json& a, const json& b, const std::string& path,
             std::vector<std::string>& diffs) {
  if (a.is_object() && b.is_object()) {
    for (const auto& [k, v] : a.items()) {
      if (timing(k)) continue;
      if (!b.contains(k)) {
        diffs.push_back(path + "/" + k + " missing in the merge");
        continue;
      }
      compare(v, b[k], path + "/" + k, diffs);
    }
    for (const auto& [k, v] : b.items()) {
      if (!timing(k) && !a.contains(k)) diffs.push_back(path + "/" + k + " only in the merge");
    }
  } else if (a.is_array() && b.is_array() && a.size() == b.size()) {
    for (std::size_t i = 0; i < a.size(); ++i)
      compare(a[i], b[i], path + "[" + std::to_string(i) + "]", diffs);
  } else if (a != b) {
    diffs.push_back(path + ": " + a.dump() + " vs " + b.dump());
  }
}

struct Shards {
  fs::path dir;
  json single;
};

// The single run, the two shards, and their merge into "merged".
Shards run_all(const std::string& tag) {
  Shards s{make_scenes(tag), json()};
  EXPECT_EQ(run_harness(options(s.dir, "single")), 0);
  s.single = json::parse(read(s.dir / "single" / "metrics.json"));
  EXPECT_EQ(run_harness(options(s.dir, "s1", 1, 2)), 0);
  EXPECT_EQ(run_harness(options(s.dir, "s2", 2, 2)), 0);
  return s;
}

TEST(Shard, TwoShardsMergeIntoTheSingleRun) {
  const Shards s = run_all("identity");
  // Shards are written, not evaluated: a manifest and the runs, no metrics.
  EXPECT_FALSE(fs::exists(s.dir / "s1" / "metrics.json"));
  const json m1 = json::parse(read(s.dir / "s1" / "shard.json"));
  const json m2 = json::parse(read(s.dir / "s2" / "shard.json"));
  // 7 jobs in the stable order (scenes by file name, ladders upwards): shard 1 takes 0, 2, 4, 6.
  EXPECT_EQ(m1["total_jobs"].get<int>(), 7);
  ASSERT_EQ(m1["runs"].size(), 4u);
  ASSERT_EQ(m2["runs"].size(), 3u);
  EXPECT_EQ(m1["runs"][0]["scene"], "shocktube_mild");
  EXPECT_EQ(m1["runs"][0]["particles"], 100);
  EXPECT_EQ(m2["runs"][0]["scene"], "shocktube_mild");
  EXPECT_EQ(m2["runs"][0]["particles"], 200);
  // The self-convergence reference (400) is run by shard 1, its run at 200 by shard 2.
  EXPECT_EQ(m1["runs"][2]["scene"], "shocktube_perturbed");
  EXPECT_EQ(m1["runs"][2]["particles"], 400);
  EXPECT_EQ(m2["runs"][1]["scene"], "shocktube_perturbed");
  EXPECT_EQ(m2["runs"][1]["particles"], 200);
  EXPECT_EQ(m1["binary"].get<std::string>(), binary_hash());

  // The merge, shards given in either order.
  ASSERT_EQ(merge_shards(merge_options(s.dir, {"s2", "s1"}, "merged")), 0);
  const json merged = json::parse(read(s.dir / "merged" / "metrics.json"));
  std::vector<std::string> diffs;
  compare(s.single, merged, "", diffs);
  EXPECT_TRUE(diffs.empty()) << diffs.size()
                             << " differences, first: " << (diffs.empty() ? "" : diffs.front());
  // The comparison has something to compare: every scene's L1, orders and gates.
  ASSERT_EQ(merged["scenes"].size(), 3u);
  EXPECT_EQ(merged["scenes"]["shocktube_perturbed"]["runs"].size(), 3u);
  EXPECT_TRUE(merged["scenes"]["shocktube_mild"]["order"].contains("n"));
  EXPECT_GT(merged["scenes"]["sine_advection"]["runs"][1]["L1"]["n"].get<double>(), 0.0);
  // And the profile files of the report are the same bytes.
  for (const auto& e : fs::directory_iterator(s.dir / "single" / "profiles")) {
    EXPECT_EQ(read(e.path()), read(s.dir / "merged" / "profiles" / e.path().filename()))
        << e.path();
  }
  fs::remove_all(s.dir);
}

void expect_refused(const MergeOptions& m, const std::vector<std::string>& parts) {
  try {
    merge_shards(m);
    ADD_FAILURE() << "merge not refused; expected: " << parts.front();
  } catch (const solver::InputError& e) {
    for (const auto& p : parts)
      EXPECT_NE(std::string(e.what()).find(p), std::string::npos) << e.what() << " / " << p;
  }
  EXPECT_FALSE(fs::exists(m.report_dir / "metrics.json"));
}

// A copy of shard directory `from` as `to` with its manifest edited.
void edited_copy(const fs::path& dir, const std::string& from, const std::string& to,
                 const std::function<void(json&)>& edit) {
  fs::remove_all(dir / to);
  fs::copy(dir / from, dir / to, fs::copy_options::recursive);
  json m = json::parse(read(dir / to / "shard.json"));
  edit(m);
  std::ofstream(dir / to / "shard.json") << m.dump(2);
}

TEST(Shard, MergesThatMustBeRefused) {
  const Shards s = run_all("refusals");
  const fs::path& d = s.dir;
  const std::string f1 = (d / "s1" / "shard.json").string();
  // A shard missing, a shard given twice, a directory that is no shard.
  expect_refused(merge_options(d, {"s1"}, "out"), {"shard 2/2 is missing"});
  expect_refused(merge_options(d, {"s1", "s2", "s1"}, "out"), {f1, "overlapping"});
  expect_refused(merge_options(d, {"s1", "scenes"}, "out"),
                 {(d / "scenes" / "shard.json").string(), "no such file"});
  // Shards of another split, tier, binary or scene file.
  edited_copy(d, "s2", "s2_of3", [](json& m) { m["of"] = 3; });
  expect_refused(merge_options(d, {"s1", "s2_of3"}, "out"),
                 {(d / "s2_of3" / "shard.json").string(), "'of'"});
  edited_copy(d, "s2", "s2_full", [](json& m) { m["tier"] = "full"; });
  expect_refused(merge_options(d, {"s1", "s2_full"}, "out"),
                 {(d / "s2_full" / "shard.json").string(), "different tiers"});
  edited_copy(d, "s2", "s2_binary", [](json& m) { m["binary"] = "0123456789abcdef"; });
  expect_refused(merge_options(d, {"s1", "s2_binary"}, "out"),
                 {(d / "s2_binary" / "shard.json").string(), "different relsph binaries"});
  edited_copy(d, "s1", "s1_binary", [](json& m) { m["binary"] = "0123456789abcdef"; });
  edited_copy(d, "s2", "s2_binary", [](json& m) { m["binary"] = "0123456789abcdef"; });
  expect_refused(merge_options(d, {"s1_binary", "s2_binary"}, "out"),
                 {"another relsph binary than this one"});
  edited_copy(d, "s2", "s2_scene",
              [](json& m) { m["scenes"]["sine_advection"] = "0123456789abcdef"; });
  expect_refused(merge_options(d, {"s1", "s2_scene"}, "out"),
                 {(d / "s2_scene" / "shard.json").string(), "scene files"});
  // A job run by both shards, a job run by none.
  edited_copy(d, "s2", "s2_overlap", [](json& m) { m["runs"][0]["particles"] = 100; });
  expect_refused(merge_options(d, {"s1", "s2_overlap"}, "out"),
                 {"shocktube_mild at 100", "overlapping"});
  edited_copy(d, "s2", "s2_short", [](json& m) { m["runs"].erase(m["runs"].begin()); });
  expect_refused(merge_options(d, {"s1", "s2_short"}, "out"), {"'total_jobs' = 7", "6 runs"});
  // A scene file changed since the shards ran.
  const fs::path scene = d / "scenes" / "sine_advection.toml";
  const std::string original = read(scene);
  const std::string edited = std::regex_replace(original, std::regex("cfl = [0-9.]+"), "cfl = 0.5");
  ASSERT_NE(edited, original);
  std::ofstream(scene) << edited;
  expect_refused(merge_options(d, {"s1", "s2"}, "out"),
                 {scene.string(), "differs from the scene file the shards ran"});
  std::ofstream(scene) << original;
  ASSERT_EQ(merge_shards(merge_options(d, {"s1", "s2"}, "out")), 0);
  fs::remove_all(d);
}

TEST(Shard, ShardSpecifications) {
  EXPECT_EQ(parse_shard("1/2").index, 1);
  EXPECT_EQ(parse_shard("3/3").count, 3);
  for (const char* bad : {"0/2", "3/2", "1/0", "2", "a/b", "-1/2", "1/2/3", ""}) {
    EXPECT_THROW(parse_shard(bad), solver::InputError) << bad;
  }
  // Every job in exactly one of N shards.
  for (int n = 1; n <= 4; ++n) {
    for (std::size_t k = 0; k < 11; ++k) {
      int owners = 0;
      for (int i = 1; i <= n; ++i) owners += in_shard(k, i, n) ? 1 : 0;
      EXPECT_EQ(owners, 1);
    }
  }
  // The command line: bad shards exit with status 2 before any run.
  for (const char* bad : {"0/2", "3/2"}) {
    const std::string cmd = std::string("'") + RELSPH_BINARY + "' verify --tier quick --shard " +
                            bad + " --report /nonexistent/relsph_shard_cli > /dev/null 2>&1";
    const int status = std::system(cmd.c_str());
    ASSERT_TRUE(WIFEXITED(status));
    EXPECT_EQ(WEXITSTATUS(status), 2) << bad;
  }
}

}  // namespace
}  // namespace relsph::verification

// run_scene (solver/run.hpp): outputs, provenance, no partial output on failure, dispatch.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>

#include "relsph/solver/errors.hpp"
#include "relsph/solver/output.hpp"
#include "relsph/solver/run.hpp"

namespace relsph::solver {
namespace {

namespace fs = std::filesystem;

const char* kTube = R"(
[scene]
name = "tube"
[physics]
gamma = "5/3"
eta = 1.0
[time]
t_end = 0.05
snapshots = [0.02]
[domain]
left = "frozen"
right = "frozen"
[initial]
type = "riemann"
particles = 120
left = { N = 10.0, P = 13.333333333333334 }
right = { N = 1.0, P = 1e-6 }
[verify]
reference = "riemann"
full = [100, 200, 400, 800]
)";

fs::path fresh_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("relsph_test_" + name);
  fs::remove_all(d);
  return d;
}

TEST(Run, WritesFinalStateSummaryAndSnapshots) {
  const Scene scene = parse_scene(kTube, "tube.toml");
  RunOptions o;
  o.out_dir = fresh_dir("run");
  const RunResult r = run_scene(scene, o);
  EXPECT_NEAR(r.time, 0.05, 1e-12);
  EXPECT_TRUE(fs::exists(o.out_dir / "final.h5"));
  EXPECT_TRUE(fs::exists(o.out_dir / "summary.json"));
  EXPECT_TRUE(fs::exists(o.out_dir / "snapshot_0000.h5"));
  EXPECT_FALSE(fs::exists(o.out_dir / ".run.partial"));
  SnapshotAttributes attrs;
  const ParticleTable t = read_particles_hdf5(o.out_dir / "final.h5", &attrs);
  EXPECT_EQ(t.count, 120u);
  EXPECT_EQ(t.dimension, 1);
  EXPECT_EQ(attrs.steps, r.steps);
  EXPECT_NEAR(attrs.time, 0.05, 1e-12);
  EXPECT_NE(attrs.scene.find("tube"), std::string::npos);
  EXPECT_NE(attrs.scene.find("particles = 120"), std::string::npos);
  EXPECT_EQ(t.N, r.final_state.N);
  EXPECT_FALSE(t.K.empty());
  EXPECT_EQ(attrs.metric, "minkowski");
  EXPECT_TRUE(attrs.metric_parameters.empty());
  SnapshotAttributes snap;
  read_particles_hdf5(o.out_dir / "snapshot_0000.h5", &snap);
  EXPECT_NEAR(snap.time, 0.02, 1e-12);
  std::ifstream in(o.out_dir / "summary.json");
  const auto summary = nlohmann::json::parse(in);
  for (const char* key :
       {"time", "steps", "wall_seconds", "particle_updates_per_second", "particles"}) {
    EXPECT_TRUE(summary.contains(key)) << key;
  }
  EXPECT_TRUE(summary["conservation"].contains("baryons"));
  EXPECT_TRUE(summary["conservation"].contains("momentum"));
  EXPECT_TRUE(summary["conservation"].contains("energy"));
}

// A curved-metric run names its metric and the metric's parameters in the root attributes.
TEST(Run, GrFilesCarryTheMetricAndItsParameters) {
  const Scene scene = parse_scene(R"(
[scene]
name = "gauge_wave_attributes"
[physics]
gamma = "5/3"
eta = 1.0
[dissipation]
scheme = "none"
[time]
t_end = 0.01
[domain]
left = "periodic"
right = "periodic"
[metric]
type = "gauge_wave"
amplitude = 0.25
wavelength = 0.5
[initial]
type = "sine"
particles = 40
mean = 1.0
amplitude = 0.0
P = 1.0
)",
                                  "gauge_wave_attributes.toml");
  RunOptions o;
  o.out_dir = fresh_dir("run_metric");
  run_scene(scene, o);
  SnapshotAttributes attrs;
  read_particles_hdf5(o.out_dir / "final.h5", &attrs);
  EXPECT_EQ(attrs.metric, "gauge_wave");
  ASSERT_EQ(attrs.metric_parameters.size(), 2u);
  std::map<std::string, double> params(attrs.metric_parameters.begin(),
                                       attrs.metric_parameters.end());
  EXPECT_EQ(params.at("amplitude"), 0.25);
  EXPECT_EQ(params.at("wavelength"), 0.5);
}

TEST(Run, FailedRunLeavesNoOutput) {
  // max_steps = 3 cannot reach t_end: a NumericalError, and nothing in the output directory.
  const Scene scene = parse_scene(kTube, "tube.toml", {"time.max_steps=3"});
  RunOptions o;
  o.out_dir = fresh_dir("failed");
  EXPECT_THROW(run_scene(scene, o), NumericalError);
  EXPECT_FALSE(fs::exists(o.out_dir / "final.h5"));
  EXPECT_FALSE(fs::exists(o.out_dir / "summary.json"));
  EXPECT_FALSE(fs::exists(o.out_dir / "snapshot_0000.h5"));
  EXPECT_FALSE(fs::exists(o.out_dir / ".run.partial"));
}

TEST(Run, UnsupportedCombinationListsWhatIsSupported) {
  const Scene scene =
      parse_scene(kTube, "tube.toml", {"physics.eos=taub-mathews", "physics.kernel=wendland-c4"});
  try {
    run_scene(scene, RunOptions{});
    FAIL();
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("unsupported physics combination"), std::string::npos) << msg;
    EXPECT_NE(msg.find("D=1 kernel=m4 eos=ideal dissipation=switch grad_h=on"), std::string::npos)
        << msg;
  }
  EXPECT_GE(supported_configurations().size(), 15u);
}

// Physics that is off costs nothing: the same run without dissipation or grad-h terms uses the
// reduced configurations (and is not slower).
TEST(Run, EveryDissipationAndGradHChoiceRuns) {
  for (const char* scheme : {"none", "constant", "switch"}) {
    for (const char* gradh : {"true", "false"}) {
      const Scene scene = parse_scene(
          kTube, "tube.toml",
          {std::string("dissipation.scheme=") + scheme, std::string("physics.grad_h=") + gradh,
           "time.t_end=0.01", "time.snapshots=[]"});
      RunResult r;
      try {
        r = run_scene(scene, RunOptions{});
      } catch (const std::exception& e) {
        FAIL() << scheme << " grad_h=" << gradh << ": " << e.what();
      }
      EXPECT_GT(r.steps, 0);
      EXPECT_EQ(r.final_state.K.empty(), std::string(scheme) != "switch");
    }
  }
}

}  // namespace
}  // namespace relsph::solver

namespace relsph::solver {
namespace {

// Bad 2-D input found at run time: a lattice that does not fit the box, a kernel support wider
// than half a periodic extent, a resolution beyond the machine's memory (refused before
// anything is allocated); each an InputError, and no output is left behind.
TEST(Run, MultiDimensionalSetUpsThatCannotRunAreRefused) {
  const std::filesystem::path scene_file =
      std::filesystem::path(RELSPH_SCENE_DIR) / "sine_advection_2d.toml";
  const auto error_at = [&](long particles) {
    RunOptions o;
    o.particles = particles;
    o.out_dir = std::filesystem::temp_directory_path() / "relsph_multi_d_refused";
    std::filesystem::remove_all(o.out_dir);
    try {
      run_scene(load_scene(scene_file), o);
    } catch (const InputError& e) {
      EXPECT_FALSE(std::filesystem::exists(o.out_dir / "final.h5"));
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(error_at(33).find("does not fit the box along y"), std::string::npos);
  EXPECT_NE(error_at(4).find("exceeds half the periodic extent"), std::string::npos);
  EXPECT_NE(error_at(400000).find("more than 80 %"), std::string::npos);
}

}  // namespace
}  // namespace relsph::solver

namespace relsph::solver {
namespace {

// The pair forces act along the line of centres and S is parallel to v, so the semi-discrete
// equations conserve the angular momentum J about the vortex's moving centre exactly (Noether:
// the SPH Lagrangian is invariant under rotations), and RK3 leaves a drift of third order in dt.
// With open faces (no periodic seam, which breaks the rotational symmetry) over t = 4 at
// resolution 4: the drift must fall by ~8 when C_cfl halves. With the kernel gradient (the scene
// takes the integral-approach gradients, whose pressure terms are not central:
// integral_gradients.hpp).
TEST(Run, VortexConservesAngularMomentumToThirdOrderInTheStep) {
  const std::filesystem::path scene_file =
      std::filesystem::path(RELSPH_SCENE_DIR) / "vortex_boosted_2d.toml";
  const auto drift_at = [&](const char* cfl, const char* gradient = "\"kernel\"") {
    RunOptions o;
    o.particles = 4;
    const Scene scene = load_scene(
        scene_file, {"domain.left=open", "domain.right=open", "domain.bottom=open",
                     "domain.top=open", "time.t_end=4", std::string("physics.gradient=") + gradient,
                     std::string("time.cfl=") + cfl});
    return run_scene(scene, o).drift_angular_momentum;
  };
  const double coarse = drift_at("0.6");
  const double fine = drift_at("0.3");
  EXPECT_LT(coarse, 1e-4);
  EXPECT_GT(coarse / fine, 6.0) << coarse << " " << fine;
  EXPECT_LT(coarse / fine, 10.0) << coarse << " " << fine;
  // The integral-approach gradients' drift is the semi-discrete equations' own (2.4e-4 measured,
  // the same at both steps), not the integrator's.
  const double integral_coarse = drift_at("0.6", "\"integral\"");
  const double integral_fine = drift_at("0.3", "\"integral\"");
  EXPECT_LT(integral_coarse, 5e-4);
  EXPECT_GT(integral_fine, 1e-4);
  EXPECT_NEAR(integral_coarse / integral_fine, 1.0, 0.1) << integral_coarse << " " << integral_fine;
  // Not measured where it means nothing.
  RunOptions o;
  o.particles = 100;
  EXPECT_TRUE(std::isnan(
      run_scene(parse_scene(kTube, "tube.toml", {"time.t_end=0.001", "time.snapshots=[]"}), o)
          .drift_angular_momentum));
}

}  // namespace
}  // namespace relsph::solver

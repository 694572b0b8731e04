#pragma once
// Running a scene end to end: set-up, time loop, snapshots, final state, run summary. The one
// runtime-to-compile-time switch lives here: the scene's physics options select an explicitly
// instantiated Simulation from a short list (dispatch.cpp); anything else fails at start-up,
// listing what is supported.
#include <filesystem>
#include <functional>
#include <limits>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "relsph/solver/output.hpp"
#include "relsph/solver/scene.hpp"
#include "relsph/solver/simulation.hpp"

namespace relsph::solver {

struct RunOptions {
  long particles = 0;             ///< 0: the scene's default resolution
  std::filesystem::path out_dir;  ///< empty: write nothing
  int threads = 1;
  /// Stop after this many steps, before t_end, without error (0: run to t_end). For throughput
  /// measurements only.
  long step_limit = 0;
  /// Called after every step with (time, steps, t_end); may be empty.
  std::function<void(double, long, double)> progress;
};

struct RunResult {
  std::string scene;
  long particles = 0;   ///< real particles
  long resolution = 0;  ///< 1-D: = particles; 2-D/3-D: lattice count per unit length along x
  long steps = 0;
  double time = 0.0;
  double wall_seconds = 0.0;
  double particle_updates_per_second = 0.0;
  double drift_baryons = 0.0;   ///< |Δ Σ nu| / Σ nu
  double drift_momentum = 0.0;  ///< |Δ Σ nu S| (vector norm) / Σ nu eps(0)
  double drift_energy = 0.0;    ///< |Δ Σ nu eps| / |Σ nu eps(0)|
  /// The boosted vortex (initial.type = vortex, flat space): |Δ J| / |J(0)| of the angular
  /// momentum about its moving centre (angular_momentum.hpp); NaN where not measured.
  double drift_angular_momentum = std::numeric_limits<double>::quiet_NaN();
  RunCounters counters;
  ParticleTable final_state;  ///< the real particles at the end
  nlohmann::json summary;     ///< what summary.json holds
};

/// Runs the scene; writes out_dir/final.h5, out_dir/summary.json and snapshots when out_dir is
/// set (all or nothing: a failed run leaves no output).
RunResult run_scene(const Scene& scene, const RunOptions& options);

/// The supported physics combinations, one line each.
std::vector<std::string> supported_configurations();

namespace detail {
/// The physics key of a scene: "D=1 kernel=m4 eos=ideal dissipation=switch grad_h=on", with
/// " metric=NAME" appended for a curved metric.
std::string configuration_key(int dimension, const std::string& kernel, const std::string& eos,
                              const std::string& dissipation, bool grad_h,
                              const std::string& metric = "minkowski");
}  // namespace detail

}  // namespace relsph::solver

#pragma once
// Internal to the harness (harness*.cpp): the scene entries, the jobs of a ladder and the steps
// run_harness chains: load the scenes, make and run the jobs, evaluate each scene, measure the
// cost against particle number.
#include <atomic>
#include <chrono>
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "relsph/solver/run.hpp"
#include "relsph/solver/scene.hpp"
#include "relsph/verification/harness.hpp"
#include "relsph/verification/verify_spec.hpp"

namespace relsph::verification::detail {

namespace fs = std::filesystem;
using nlohmann::json;

struct SceneEntry {
  solver::Scene scene;
  VerifySpec spec;
};

struct Job {
  std::size_t scene = 0;
  long particles = 0;
  fs::path dir;
  std::string key;
  bool cached = false;
  bool failed = false;
  std::string error;
  solver::RunResult result;
  // progress
  std::atomic<double> fraction{0.0};
  std::atomic<bool> running{false};
  std::atomic<bool> done{false};
  std::chrono::steady_clock::time_point start;
  double estimated_cost = 0.0;
};

std::string read_file(const fs::path& p);
std::string git_revision(const fs::path& dir);

/// The scenes of opt.scene_dir that opt selects, with their overrides and verify specs; refuses
/// unknown names and, before any run, scenes whose exact reference or front windows are invalid
/// (harness_scenes.cpp).
std::vector<SceneEntry> load_scene_entries(const HarnessOptions& opt);

/// One job per scene and resolution of opt.tier's ladders, in the stable job order that shards
/// split (harness_jobs.cpp).
std::vector<std::unique_ptr<Job>> make_jobs(const HarnessOptions& opt,
                                            const std::vector<SceneEntry>& scenes);

/// Runs (or loads from the cache, or from the merged shards) every job, the most expensive
/// first, on `workers` threads of one core each (harness_jobs.cpp).
void run_jobs(const HarnessOptions& opt, std::vector<std::unique_ptr<Job>>& jobs,
              const std::vector<SceneEntry>& scenes, int workers, bool terminal);

/// A scene's metrics entry from its runs (sorted by resolution): L1 errors, orders, time to
/// error, gates and the regression against `baseline`; appends each failed gate to `failures`
/// and, with opt.bless, the scene's norms to `new_baseline` (harness_evaluate.cpp).
json evaluate_scene(const HarnessOptions& opt, const SceneEntry& entry,
                    const std::vector<Job*>& runs, const json& baseline, json& new_baseline,
                    std::vector<std::string>& failures);

/// Cost against particle number of opt.scaling_scenes (harness_scaling.cpp).
json cost_against_particle_number(const HarnessOptions& opt, const std::vector<SceneEntry>& scenes,
                                  bool terminal);

}  // namespace relsph::verification::detail

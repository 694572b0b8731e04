#pragma once
// The verification harness (relsph verify): every scene at a ladder of resolutions, L1 errors
// against the exact reference, convergence orders, gates, regression against a blessed
// baseline, timing, a run cache, and the report.
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace relsph::verification {

struct MergeSources;  // shard.hpp

struct HarnessOptions {
  std::string tier = "full";        ///< quick | full
  std::vector<std::string> scenes;  ///< scene names; empty: every scene in scene_dir
  std::filesystem::path scene_dir;  ///< where the scene files are
  /// "section.key=value" applied to every scene (a sweep: base scenes plus overrides); they
  /// enter each scene's resolved text, so the run cache and the report keep them apart.
  std::vector<std::string> overrides;
  std::filesystem::path report_dir = "report";
  std::filesystem::path baseline;       ///< regression baseline (verification/baseline.json)
  std::filesystem::path python;         ///< interpreter for the report (Debian's python3)
  std::filesystem::path report_script;  ///< reports/make_report.py
  int jobs = 0;                         ///< 0: the number of cores
  bool force = false;                   ///< ignore cached runs
  bool bless = false;                   ///< write the baseline from this run
  bool report = true;                   ///< run the report script
  bool progress = true;                 ///< progress line on a terminal
  /// Time steps of these scenes from about 1e3-1e4 to 1e6 particles on one thread, after the
  /// ladders (cost against particle number; the resolutions follow each scene's dimension);
  /// empty: skipped.
  std::vector<std::string> scaling_scenes;
  /// verify --shard I/N (shard.hpp): run only the jobs k with k % N == I - 1 in the stable job
  /// order (scenes by file name, each ladder in order), write DIR/shard.json and no metrics;
  /// shard 1 also runs the cost against particle number. 0/0: not sharded.
  int shard_index = 0;
  int shard_count = 0;
  /// relsph report --merge (shard.hpp): no runs; every job's result comes from the shard that
  /// ran it, the cost against particle number from shard 1.
  std::shared_ptr<const MergeSources> merge;
};

/// Runs the harness; returns the process exit status (0: every gate passed, 1: a gate failed).
int run_harness(const HarnessOptions& options);

/// 64-bit FNV-1a hash of a byte string, as 16 hex digits (the run cache key).
std::string fnv1a_hex(const std::string& bytes);

/// fnv1a_hex of the running executable (run cache keys, shard manifests, metrics "binary").
std::string binary_hash();

}  // namespace relsph::verification

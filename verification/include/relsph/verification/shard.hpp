#pragma once
// Sharded verification: `relsph verify --shard I/N` runs every N-th job of a tier (the stable
// job order: scenes by file name, each ladder from coarse to fine) and records them in
// DIR/shard.json; `relsph report --merge DIR... --report OUT` checks that the shards belong
// together (one binary, the same scene files and tier, every shard once) and evaluates all their
// runs into one metrics.json and report, the same as a single-machine run but for timing fields.
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "relsph/verification/harness.hpp"

namespace relsph::verification {

/// The shard I/N of `--shard I/N`; throws solver::InputError unless 1 <= I <= N.
struct ShardSpec {
  int index = 0;
  int count = 0;
};
ShardSpec parse_shard(const std::string& text);

/// Whether job k of the stable job order belongs to shard index/count.
inline bool in_shard(std::size_t k, int index, int count) {
  return static_cast<int>(k % static_cast<std::size_t>(count)) == index - 1;
}

/// One run as its shard recorded it.
struct ShardRun {
  std::string scene;
  long particles = 0;
  std::filesystem::path dir;  ///< the run directory (final.h5, summary.json, key.txt)
  bool cached = false;
  std::string error;  ///< non-empty: the run failed with this message
};

/// What a merge hands the harness: where each (scene, resolution) was run, and shard 1's cost
/// against particle number.
struct MergeSources {
  std::map<std::pair<std::string, long>, ShardRun> runs;
  nlohmann::json scaling = nlohmann::json::array();
};

/// Throws solver::InputError unless the shards ran this job.
void check_merged(const MergeSources& sources, const std::string& scene, long particles);

/// Writes options.report_dir/shard.json (the shard's runs, the binary's hash, the scene files'
/// hashes, the tier, the total number of jobs); returns 1 if one of the runs failed, else 0.
int write_shard_manifest(const HarnessOptions& options,
                         const std::map<std::string, std::string>& scene_hashes,
                         std::size_t total_jobs, const std::vector<ShardRun>& runs,
                         const nlohmann::json& scaling, double wall_seconds,
                         const std::string& git_revision);

struct MergeOptions {
  std::vector<std::filesystem::path> shard_dirs;
  std::filesystem::path report_dir;
  std::filesystem::path scene_dir;  ///< empty: the directory the shards recorded
  std::filesystem::path baseline;   ///< empty: the baseline the shards recorded
  std::filesystem::path python;
  std::filesystem::path report_script;
  bool report = true;
  bool progress = true;
  bool bless = false;  ///< write the regression baseline from the merged runs
};

/// Checks the shards (each DIR/shard.json) and evaluates their runs with the harness into
/// report_dir. Refused (solver::InputError naming the shard file and key): a directory without
/// shard.json, shards of different counts, tiers, binaries or scene files, a shard given twice or
/// missing, a job run by two shards or by none, a merging binary other than the shards', and a
/// scene directory whose files differ from the ones the shards ran. Returns the harness's status.
int merge_shards(const MergeOptions& options);

}  // namespace relsph::verification

// relsph report --merge DIR [DIR ...] --report OUT [--scene-dir DIR] [--baseline FILE] [--bless]
//               [--no-report] [--no-progress]
// Combines the shards written by relsph verify --shard I/N into one metrics.json and report.
// A shard directory of `--suite all` holds the stress suite's shard in DIR/stress: when every
// shard has one, it is merged into OUT/stress as well.
#include "report_command.hpp"

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "cli_support.hpp"
#include "data_dir.hpp"
#include "relsph/solver/errors.hpp"
#include "relsph/verification/shard.hpp"

namespace relsph::app {

namespace fs = std::filesystem;

void register_report_command(CLI::App& parent, int& exit_status) {
  auto o = std::make_shared<verification::MergeOptions>();
  o->python = RELSPH_PYTHON;
  auto dirs = std::make_shared<std::vector<std::string>>();
  auto report = std::make_shared<std::string>();
  auto scene_dir = std::make_shared<std::string>();
  auto baseline = std::make_shared<std::string>();
  CLI::App* cmd = parent.add_subcommand(
      "report", "merge the shards of relsph verify --shard I/N into one metrics.json and report");
  cmd->add_option("--merge", *dirs, "the shard directories (each with shard.json), all N of them")
      ->required()
      ->expected(1, -1);
  cmd->add_option("--report", *report, "output directory of the merged metrics.json and report")
      ->required();
  cmd->add_option("--scene-dir", *scene_dir,
                  "scene files (default: the directory the shards recorded); they must be the ones "
                  "the shards ran");
  cmd->add_option("--baseline", *baseline,
                  "regression baseline (default: the one the shards recorded)");
  cmd->add_flag("--bless", o->bless, "write the regression baseline from the merged runs");
  cmd->add_flag("!--no-report", o->report, "skip the figures and report pages");
  cmd->add_flag("!--no-progress", o->progress, "no progress lines");
  cmd->callback([o, dirs, report, scene_dir, baseline, &exit_status] {
    if (o->report) o->report_script = find_data_dir() / "reports/make_report.py";
    const auto merge = [](const verification::MergeOptions& options) {
      try {
        return verification::merge_shards(options);
      } catch (const solver::InputError& e) {
        throw UsageError(e.what());
      }
    };
    verification::MergeOptions standard = *o;
    for (const auto& d : *dirs) standard.shard_dirs.emplace_back(d);
    standard.report_dir = *report;
    standard.scene_dir = *scene_dir;
    standard.baseline = *baseline;
    // The stress suite's shards (relsph verify --suite all --shard I/N): all or none.
    const auto has_stress = [](const fs::path& d) {
      return fs::exists(d / "stress" / "shard.json");
    };
    const long with_stress =
        std::count_if(standard.shard_dirs.begin(), standard.shard_dirs.end(), has_stress);
    if (with_stress != 0 && with_stress != static_cast<long>(standard.shard_dirs.size())) {
      const auto it = std::find_if(standard.shard_dirs.begin(), standard.shard_dirs.end(),
                                   [&](const fs::path& d) { return !has_stress(d); });
      throw UsageError(
          (*it / "stress" / "shard.json").string() +
          ": no such file, but other shards hold a stress suite (--suite all): give shards of one "
          "relsph verify command");
    }
    int status = merge(standard);
    if (with_stress != 0) {
      verification::MergeOptions stress = *o;
      for (const auto& d : standard.shard_dirs) stress.shard_dirs.push_back(d / "stress");
      stress.report_dir = standard.report_dir / "stress";
      stress.bless = false;  // as relsph verify --suite all --bless: the standard suite only
      status = std::max(status, merge(stress));
    }
    exit_status = status;
  });
}

}  // namespace relsph::app

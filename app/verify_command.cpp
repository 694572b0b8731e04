// relsph verify [--suite all|standard|stress] [--tier quick|full] [--scenes a,b,...] [--jobs J]
//               [--report DIR] [--force] [--bless] [--data-dir DIR]
// The standard suite is the seven benchmark scenes (verification/scenes); the stress suite the
// stability cases (verification/stress), judged at their quick resolution unless asked for
// with --suite stress --tier full. "all" runs both: the report of the stress suite goes to
// DIR/stress. Scenes, baselines and the report script come from the data directory
// (data_dir.hpp: --data-dir, the source tree of a build-tree binary, or <prefix>/share/relsph).
#include "verify_command.hpp"

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>

#include "cli_support.hpp"
#include "data_dir.hpp"
#include "relsph/solver/errors.hpp"
#include "relsph/verification/harness.hpp"
#include "relsph/verification/shard.hpp"

namespace relsph::app {

void register_verify_command(CLI::App& parent, int& exit_status) {
  auto o = std::make_shared<verification::HarnessOptions>();
  o->python = RELSPH_PYTHON;
  auto suite = std::make_shared<std::string>("all");
  auto scenes = std::make_shared<std::string>();
  auto scene_dir = std::make_shared<std::string>();
  auto baseline = std::make_shared<std::string>();
  auto data_dir = std::make_shared<std::string>();
  CLI::App* cmd =
      parent.add_subcommand("verify", "run the verification suite and write its report");
  cmd->add_option("--tier", o->tier, "quick (short ladders, CI) or full (>= 4 resolutions)")
      ->check(CLI::IsMember({"quick", "full"}))
      ->capture_default_str();
  cmd->add_option("--suite", *suite, "all (standard, then stress), standard or stress")
      ->check(CLI::IsMember({"all", "standard", "stress"}))
      ->capture_default_str();
  cmd->add_option("--scenes", *scenes, "comma-separated scene names (default: all)");
  cmd->add_option("--jobs", o->jobs, "parallel runs (default: the number of cores)");
  CLI::Option* report_option =
      cmd->add_option("--report", o->report_dir,
                      "report directory (stress suite: DIR/stress with --suite all, "
                      "report/stress with --suite stress)")
          ->capture_default_str();
  cmd->add_option("--data-dir", *data_dir,
                  "scenes, baselines and report scripts, laid out as the source tree (default: the "
                  "source tree of a build-tree binary, else <prefix>/share/relsph)");
  cmd->add_option("--scene-dir", *scene_dir,
                  "directory of scene files (default: DATA/verification/scenes)");
  cmd->add_option("--baseline", *baseline,
                  "regression baseline (default: DATA/verification/baseline.json, "
                  "DATA/verification/stress/baseline.json)");
  cmd->add_flag("--force", o->force, "rerun even where a cached run matches");
  cmd->add_flag(
      "--bless", o->bless,
      "write the regression baseline from this run (with --suite all: the standard suite's only)");
  cmd->add_flag("!--no-report", o->report, "skip the figures and report pages");
  cmd->add_flag("!--no-progress", o->progress, "no progress line");
  auto shard = std::make_shared<std::string>();
  cmd->add_option(
      "--shard", *shard,
      "I/N: run every N-th job of the tier from the I-th (1 <= I <= N) and write DIR/shard.json; "
      "relsph report --merge combines the shards");
  cmd->add_option("--set", o->overrides,
                  "override a key of every scene verified: section.key=value (repeatable; "
                  "a sweep against the baseline, so the regression gates may fail)");
  auto scaling = std::make_shared<bool>(true);
  cmd->add_flag("!--no-scaling", *scaling, "full tier: skip the cost-against-particle-number runs");
  cmd->callback([o, suite, scenes, scene_dir, baseline, data_dir, scaling, shard, report_option,
                 &exit_status] {
    if (o->jobs < 0) throw UsageError("--jobs: must be >= 1");
    if (!shard->empty()) {
      try {
        const verification::ShardSpec s = verification::parse_shard(*shard);
        o->shard_index = s.index;
        o->shard_count = s.count;
      } catch (const solver::InputError& e) {
        throw UsageError(e.what());
      }
      if (o->bless)
        throw UsageError(
            "--bless: bless from the merged report (relsph report --merge), not from a shard");
      if (!o->overrides.empty())
        throw UsageError("--set: not with --shard (the merge checks the scene files as they are)");
    }
    if (o->bless && !o->overrides.empty())
      throw UsageError("--bless: the baseline holds the scenes as they are, not with --set");
    o->scenes.clear();
    std::stringstream ss(*scenes);
    for (std::string item; std::getline(ss, item, ',');) {
      if (!item.empty()) o->scenes.push_back(item);
    }
    const bool custom = !scene_dir->empty();
    if (custom && *suite == "all") *suite = "standard";  // --scene-dir names one suite
    // Looked up only when a default is needed (--scene-dir, --baseline and --no-report need none).
    const bool need_data =
        !custom || baseline->empty() || o->report || *suite != "standard" || !data_dir->empty();
    const std::filesystem::path data =
        need_data ? find_data_dir(*data_dir) : std::filesystem::path();
    o->scene_dir = data / "verification/scenes";
    o->baseline = data / "verification/baseline.json";
    if (o->report) o->report_script = data / "reports/make_report.py";
    if (!o->scenes.empty() && *suite == "all") {
      throw UsageError(
          "--scenes: name the suite the scenes belong to (--suite standard or --suite stress)");
    }
    const auto run = [&](verification::HarnessOptions options) {
      try {
        return verification::run_harness(options);
      } catch (const solver::InputError& e) {
        throw UsageError(e.what());
      }
    };
    verification::HarnessOptions standard = *o;
    if (*scaling && o->tier == "full")
      standard.scaling_scenes = {"shocktube_mild", "sine_advection_2d", "shocktube_mild_3d"};
    verification::HarnessOptions stress = *o;
    stress.scene_dir = data / "verification/stress";
    stress.baseline = data / "verification/stress/baseline.json";
    stress.scaling_scenes.clear();
    if (*suite == "all") {
      stress.tier = "quick";
      stress.report_dir = o->report_dir / "stress";
      // Blessing the standard suite must not silently accept a change of the stress results.
      stress.bless = false;
    } else if (report_option->count() == 0) {
      stress.report_dir = "report/stress";
    }
    for (verification::HarnessOptions* h : {&standard, &stress}) {
      if (!scene_dir->empty()) h->scene_dir = *scene_dir;
      if (!baseline->empty()) h->baseline = *baseline;
    }
    int status = 0;
    int standard_status = 0;
    int stress_status = 0;
    if (*suite != "stress") status = std::max(status, standard_status = run(standard));
    if (*suite != "standard") status = std::max(status, stress_status = run(stress));
    if (*suite == "all") {
      std::cerr << "relsph verify: standard suite " << (standard_status == 0 ? "passed" : "FAILED")
                << " (" << standard.report_dir.string() << "), stress suite "
                << (stress_status == 0 ? "passed" : "FAILED") << " (" << stress.report_dir.string()
                << ")\n";
    }
    exit_status = status;
  });
}

}  // namespace relsph::app

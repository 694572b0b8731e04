#include "relsph/verification/harness.hpp"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "harness_internal.hpp"
#include "relsph/solver/errors.hpp"
#include "relsph/verification/profiles.hpp"
#include "relsph/verification/shard.hpp"

namespace relsph::verification {

namespace fs = std::filesystem;
using nlohmann::json;
using namespace detail;

std::string fnv1a_hex(const std::string& bytes) {
  std::uint64_t h = 1469598103934665603ULL;
  for (unsigned char c : bytes) {
    h ^= c;
    h *= 1099511628211ULL;
  }
  std::ostringstream s;
  s << std::hex << std::setw(16) << std::setfill('0') << h;
  return s.str();
}

namespace detail {

std::string read_file(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream buf;
  buf << in.rdbuf();
  return buf.str();
}

std::string git_revision(const fs::path& dir) {
  const std::string cmd = "git -C '" + dir.string() + "' rev-parse --short HEAD 2>/dev/null";
  std::string out;
  if (FILE* p = popen(cmd.c_str(), "r")) {
    char buf[128];
    while (fgets(buf, sizeof buf, p)) out += buf;
    pclose(p);
  }
  while (!out.empty() && (out.back() == '\n' || out.back() == '\r')) out.pop_back();
  return out.empty() ? "unknown" : out;
}

}  // namespace detail

std::string binary_hash() {
  static const std::string h = fnv1a_hex(read_file("/proc/self/exe"));
  return h;
}

int run_harness(const HarnessOptions& opt) {
  if (opt.tier != "quick" && opt.tier != "full") {
    throw solver::InputError("--tier: must be quick or full, got '" + opt.tier + "'");
  }
  const std::vector<SceneEntry> scenes = load_scene_entries(opt);
  std::vector<std::unique_ptr<Job>> jobs = make_jobs(opt, scenes);
  const std::size_t all_jobs = jobs.size();
  if (opt.shard_count > 0) {
    std::vector<std::unique_ptr<Job>> mine;
    for (std::size_t k = 0; k < jobs.size(); ++k) {
      if (in_shard(k, opt.shard_index, opt.shard_count)) mine.push_back(std::move(jobs[k]));
    }
    jobs = std::move(mine);
  }
  if (opt.merge) {
    for (const auto& j : jobs) check_merged(*opt.merge, scenes[j->scene].scene.name, j->particles);
  }
  const int workers =
      std::max(1, opt.jobs > 0 ? opt.jobs : static_cast<int>(std::thread::hardware_concurrency()));
  const bool terminal = opt.progress && isatty(STDERR_FILENO);
  const auto t_start = std::chrono::steady_clock::now();
  run_jobs(opt, jobs, scenes, workers, terminal);
  const double total_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();
  if (opt.shard_count > 0) {
    std::vector<ShardRun> done;
    for (const auto& j : jobs) {
      done.push_back({scenes[j->scene].scene.name, j->particles, j->dir, j->cached,
                      j->failed ? j->error : ""});
    }
    std::map<std::string, std::string> hashes;
    for (const SceneEntry& e : scenes) hashes[e.scene.name] = fnv1a_hex(e.scene.text);
    const json scaling =
        opt.shard_index == 1 ? cost_against_particle_number(opt, scenes, terminal) : json::array();
    return write_shard_manifest(opt, hashes, all_jobs, done, scaling, total_seconds,
                                git_revision(opt.scene_dir));
  }

  // ---- evaluation ------------------------------------------------------------------------------
  json baseline = json::object();
  if (!opt.baseline.empty() && fs::exists(opt.baseline))
    baseline = json::parse(read_file(opt.baseline));
  json metrics;
  metrics["tier"] = opt.tier;
  metrics["git_revision"] = git_revision(opt.scene_dir);
#ifdef RELSPH_BUILD_TYPE
  metrics["build_type"] = RELSPH_BUILD_TYPE;
#else
  metrics["build_type"] = "unknown";
#endif
  metrics["cores"] = std::thread::hardware_concurrency();
  metrics["jobs"] = workers;
  metrics["wall_seconds"] = total_seconds;
  metrics["binary"] = binary_hash();
  metrics["scenes"] = json::object();
  bool all_pass = true;
  std::vector<std::string> failures;
  json new_baseline = baseline;

  for (std::size_t s = 0; s < scenes.size(); ++s) {
    const solver::Scene& scene = scenes[s].scene;
    std::vector<Job*> runs;
    for (auto& j : jobs) {
      if (j->scene == s) runs.push_back(j.get());
    }
    std::sort(runs.begin(), runs.end(),
              [](const Job* a, const Job* b) { return a->particles < b->particles; });
    metrics["scenes"][scene.name] =
        evaluate_scene(opt, scenes[s], runs, baseline, new_baseline, failures);
    all_pass = all_pass && metrics["scenes"][scene.name]["pass"].get<bool>();
  }
  // Cost against particle number (from shard 1 when merging shards).
  const json all_scaling =
      opt.merge ? opt.merge->scaling : cost_against_particle_number(opt, scenes, terminal);
  if (!all_scaling.empty()) {
    metrics["scaling"] = all_scaling.front();
    metrics["scaling_all"] = all_scaling;
  }
  metrics["pass"] = all_pass;
  metrics["failures"] = failures;
  write_text_atomically(opt.report_dir / "metrics.json", metrics.dump(2) + "\n");
  if (opt.bless && !opt.baseline.empty()) {
    write_text_atomically(opt.baseline, new_baseline.dump(2) + "\n");
    std::cerr << "relsph verify: baseline written to " << opt.baseline.string() << '\n';
  }

  if (opt.report && !opt.report_script.empty()) {
    const std::string cmd = "'" + opt.python.string() + "' '" + opt.report_script.string() + "' '" +
                            opt.report_dir.string() + "'";
    if (std::system(cmd.c_str()) != 0) {
      std::cerr << "relsph verify: the report script failed: " << cmd << '\n';
      return 1;
    }
  }
  for (const auto& f : failures) std::cerr << "FAILED " << f << '\n';
  std::cerr << "relsph verify: " << scenes.size() << " scene(s), " << jobs.size() << " run(s), "
            << (all_pass ? "all gates passed" : std::to_string(failures.size()) + " gate(s) failed")
            << "; report in " << opt.report_dir.string() << '\n';
  return all_pass ? 0 : 1;
}

}  // namespace relsph::verification

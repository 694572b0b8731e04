#include "relsph/verification/harness.hpp"

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdio>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <limits>
#include <map>
#include <memory>
#include <mutex>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "relsph/solver/errors.hpp"
#include "relsph/solver/output.hpp"
#include "relsph/solver/run.hpp"
#include "relsph/solver/scene.hpp"
#include "relsph/verification/norms.hpp"
#include "relsph/verification/profiles.hpp"
#include "relsph/verification/reference.hpp"
#include "relsph/verification/shard.hpp"
#include "relsph/verification/verify_spec.hpp"

namespace relsph::verification {

namespace fs = std::filesystem;
using nlohmann::json;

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

namespace {

std::string format_number(double x) {
  std::ostringstream out;
  out << std::setprecision(4) << x;
  return out.str();
}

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

// Loads a cached run if its key matches; the summary keeps the original timing.
bool load_cached(Job& job, const solver::Scene& scene) {
  const fs::path key_file = job.dir / "key.txt";
  if (!fs::exists(key_file) || !fs::exists(job.dir / "final.h5") ||
      !fs::exists(job.dir / "summary.json")) {
    return false;
  }
  if (read_file(key_file) != job.key) return false;
  try {
    solver::SnapshotAttributes attrs;
    job.result.final_state = solver::read_particles_hdf5(job.dir / "final.h5", &attrs);
    const json summary = json::parse(read_file(job.dir / "summary.json"));
    job.result.scene = scene.name;
    job.result.particles = summary.at("particles").get<long>();
    job.result.steps = summary.at("steps").get<long>();
    job.result.time = summary.at("time").get<double>();
    job.result.wall_seconds = summary.at("wall_seconds").get<double>();
    job.result.particle_updates_per_second =
        summary.at("particle_updates_per_second").get<double>();
    job.result.drift_baryons = summary.at("conservation").at("baryons").get<double>();
    job.result.drift_momentum = summary.at("conservation").at("momentum").get<double>();
    job.result.drift_energy = summary.at("conservation").at("energy").get<double>();
    if (summary.at("conservation").contains("angular_momentum")) {
      job.result.drift_angular_momentum =
          summary.at("conservation").at("angular_momentum").get<double>();
    }
    job.result.summary = summary;
    return true;
  } catch (const std::exception&) {
    return false;
  }
}

class ProgressLine {
 public:
  ProgressLine(std::vector<std::unique_ptr<Job>>& jobs, const std::vector<SceneEntry>& scenes,
               bool terminal)
      : jobs_(jobs), scenes_(scenes), terminal_(terminal) {
    if (terminal_) thread_ = std::thread([this] { loop(); });
  }
  ~ProgressLine() { stop(); }
  void stop() {
    {
      std::lock_guard<std::mutex> lock(m_);
      if (stopped_) return;
      stopped_ = true;
    }
    cv_.notify_all();
    if (thread_.joinable()) thread_.join();
    if (terminal_) std::cerr << "\r\033[K" << std::flush;
  }
  void finished(const Job& job, double seconds) {
    std::lock_guard<std::mutex> lock(print_);
    const std::size_t done =
        std::count_if(jobs_.begin(), jobs_.end(), [](const auto& j) { return j->done.load(); });
    if (terminal_) std::cerr << "\r\033[K";
    std::cerr << "[" << done << "/" << jobs_.size() << "] " << scenes_[job.scene].scene.name
              << " N=" << job.particles << (job.cached ? " (cached)" : "")
              << (job.failed ? " FAILED" : "") << " " << std::fixed << std::setprecision(1)
              << seconds << " s" << std::defaultfloat << '\n';
  }

 private:
  void loop() {
    const auto t0 = std::chrono::steady_clock::now();
    std::unique_lock<std::mutex> lock(m_);
    while (!cv_.wait_for(lock, std::chrono::milliseconds(500), [this] { return stopped_; })) {
      std::ostringstream line;
      const double elapsed =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      std::size_t done = 0;
      for (const auto& j : jobs_) done += j->done ? 1 : 0;
      line << "verify " << done << "/" << jobs_.size() << " done, " << std::fixed
           << std::setprecision(0) << elapsed << " s";
      for (const auto& j : jobs_) {
        if (!j->running || j->done) continue;
        const double f = j->fraction.load();
        const double e =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - j->start).count();
        line << " | " << scenes_[j->scene].scene.name << " N=" << j->particles << " "
             << static_cast<int>(100 * f) << "% " << e << "s";
        if (f > 0.02) line << " eta " << e * (1.0 - f) / f << "s";
      }
      std::lock_guard<std::mutex> plock(print_);
      std::string text = line.str();
      if (text.size() > 160) text = text.substr(0, 157) + "...";
      std::cerr << "\r\033[K" << text << std::flush;
    }
  }
  std::vector<std::unique_ptr<Job>>& jobs_;
  const std::vector<SceneEntry>& scenes_;
  bool terminal_;
  std::thread thread_;
  std::mutex m_;
  std::mutex print_;
  std::condition_variable cv_;
  bool stopped_ = false;
};

json norms_json(const std::map<std::string, double>& m) {
  json j = json::object();
  for (const auto& [k, v] : m) j[k] = v;
  return j;
}

// Cost against particle number: one thread, runs alone, a fixed number of steps each, from
// about 1e3 (1-D) or 1e4 (2-D, 3-D) to 1e6 particles. The first scene's entry becomes
// metrics "scaling" (1-D), every entry is in "scaling_all".
json cost_against_particle_number(const HarnessOptions& opt, const std::vector<SceneEntry>& scenes,
                                  bool terminal) {
  json all_scaling = json::array();
  for (const std::string& name : opt.scaling_scenes) {
    const auto it = std::find_if(scenes.begin(), scenes.end(),
                                 [&](const SceneEntry& e) { return e.scene.name == name; });
    if (it == scenes.end()) continue;
    const int dim = it->scene.dimension;
    // (resolution, steps): 1-D particle numbers; 2-D/3-D lattice rows per unit length.
    const std::vector<std::pair<long, long>> ladder =
        dim == 1   ? std::vector<std::pair<long, long>>{{1000, 400},
                                                        {10000, 60},
                                                        {100000, 12},
                                                        {1000000, 4}}
        : dim == 2 ? std::vector<std::pair<long, long>>{{128, 8}, {362, 4}, {1024, 2}, {1448, 1}}
                   : std::vector<std::pair<long, long>>{{32, 6}, {128, 3}, {512, 2}, {2048, 1}};
    json points = json::array();
    std::vector<double> n_log;
    std::vector<double> t_log;
    for (const auto& [n, steps] : ladder) {
      if (terminal) std::cerr << "\rscaling: " << name << " at " << n << "..." << std::flush;
      solver::RunOptions ro;
      ro.particles = n;
      ro.threads = 1;
      ro.step_limit = steps;
      const solver::RunResult r = solver::run_scene(it->scene, ro);
      const double per_step = r.wall_seconds / static_cast<double>(r.steps);
      points.push_back({{"particles", r.particles},
                        {"resolution", n},
                        {"steps", r.steps},
                        {"wall_seconds", r.wall_seconds},
                        {"seconds_per_step", per_step},
                        {"particle_updates_per_second", r.particle_updates_per_second}});
      n_log.push_back(static_cast<double>(r.particles));
      t_log.push_back(per_step);
    }
    if (terminal) std::cerr << "\r\033[K";
    // Exponent p of seconds per step ∝ N^p (fitted_order returns minus the slope).
    const json entry{{"scene", name},
                     {"dimension", dim},
                     {"threads", 1},
                     {"points", points},
                     {"exponent", -fitted_order(n_log, t_log)}};
    all_scaling.push_back(entry);
  }
  return all_scaling;
}

}  // namespace

std::string binary_hash() {
  static const std::string h = fnv1a_hex(read_file("/proc/self/exe"));
  return h;
}

int run_harness(const HarnessOptions& opt) {
  if (opt.tier != "quick" && opt.tier != "full") {
    throw solver::InputError("--tier: must be quick or full, got '" + opt.tier + "'");
  }
  // ---- scenes --------------------------------------------------------------------------------
  std::vector<fs::path> files;
  if (!fs::is_directory(opt.scene_dir)) {
    throw solver::InputError("scene directory '" + opt.scene_dir.string() + "' does not exist");
  }
  for (const auto& e : fs::directory_iterator(opt.scene_dir)) {
    if (e.path().extension() == ".toml") files.push_back(e.path());
  }
  std::sort(files.begin(), files.end());
  std::vector<SceneEntry> scenes;
  for (const auto& f : files) {
    solver::Scene s = solver::load_scene(f);
    if (!opt.scenes.empty() &&
        std::find(opt.scenes.begin(), opt.scenes.end(), s.name) == opt.scenes.end()) {
      continue;
    }
    if (!opt.overrides.empty()) s = solver::load_scene(f, opt.overrides);
    VerifySpec spec = read_verify_spec(s);
    // Front windows are checked against the exact reference now, not after the runs.
    if (!spec.fronts.empty() && is_point_reference(spec.reference)) {
      throw solver::InputError(s.origin +
                               ": key 'verify.front': front checks need a planar reference");
    }
    if (spec.fronts.empty() && spec.reference != "self" && !is_point_reference(spec.reference)) {
      // The exact reference is built now too, so that a scene it refuses (e.g. a periodic
      // Riemann problem whose interfaces' waves meet before time.t_end) fails before the runs.
      if (is_trajectory_reference(spec.reference)) {
        (void)make_trajectory_reference(s);
      } else {
        (void)make_exact_reference(s);
      }
    }
    if (!spec.fronts.empty() && spec.reference != "self") {
      const std::unique_ptr<Reference> reference = make_exact_reference(s);
      for (const FrontCheck& c : spec.fronts) {
        try {
          check_front_window(*reference, s.t_end, c.field, c.window_min, c.window_max);
        } catch (const solver::InputError& e) {
          throw solver::InputError(s.origin + ": key 'verify.front' (" + c.name + "): " + e.what());
        }
      }
    }
    scenes.push_back({std::move(s), std::move(spec)});
  }
  for (const auto& name : opt.scenes) {
    if (std::none_of(scenes.begin(), scenes.end(),
                     [&](const SceneEntry& e) { return e.scene.name == name; })) {
      throw solver::InputError("--scenes: no scene named '" + name + "' in " +
                               opt.scene_dir.string());
    }
  }
  if (scenes.empty()) throw solver::InputError("no scenes to verify in " + opt.scene_dir.string());

  // ---- jobs ----------------------------------------------------------------------------------
  std::vector<std::unique_ptr<Job>> jobs;
  for (std::size_t s = 0; s < scenes.size(); ++s) {
    for (long n : scenes[s].spec.ladder(opt.tier)) {
      auto job = std::make_unique<Job>();
      job->scene = s;
      job->particles = n;
      job->dir = opt.report_dir / "runs" / scenes[s].scene.name / std::to_string(n);
      job->key = fnv1a_hex(scenes[s].scene.text + "\nparticles=" + std::to_string(n) +
                           "\nbinary=" + binary_hash());
      // Particles times steps: n^D particles, steps ∝ n.
      job->estimated_cost =
          std::pow(static_cast<double>(n), scenes[s].scene.dimension + 1) * scenes[s].scene.t_end;
      jobs.push_back(std::move(job));
    }
  }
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
  std::vector<Job*> queue;
  for (auto& j : jobs) queue.push_back(j.get());
  std::sort(queue.begin(), queue.end(),
            [](const Job* a, const Job* b) { return a->estimated_cost > b->estimated_cost; });

  const int workers =
      std::max(1, opt.jobs > 0 ? opt.jobs : static_cast<int>(std::thread::hardware_concurrency()));
  const bool terminal = opt.progress && isatty(STDERR_FILENO);
  const auto t_start = std::chrono::steady_clock::now();
  {
    ProgressLine progress(jobs, scenes, terminal);
    std::atomic<std::size_t> next{0};
    const auto work = [&] {
      for (std::size_t k = next++; k < queue.size(); k = next++) {
        Job& job = *queue[k];
        const solver::Scene& scene = scenes[job.scene].scene;
        job.start = std::chrono::steady_clock::now();
        job.running = true;
        if (opt.merge) {
          // The shard's result, as it recorded it (a failure keeps its message).
          const ShardRun& source = opt.merge->runs.at({scene.name, job.particles});
          job.dir = source.dir;
          job.cached = source.cached;
          job.failed = !source.error.empty() || !load_cached(job, scene);
          if (job.failed) {
            job.error = !source.error.empty()
                            ? source.error
                            : "the run in " + source.dir.string() + " cannot be read";
          }
        } else if (!opt.force && load_cached(job, scene)) {
          job.cached = true;
        } else {
          try {
            solver::RunOptions ro;
            ro.particles = job.particles;
            ro.out_dir = job.dir;
            ro.threads = 1;
            ro.progress = [&job](double t, long, double t_end) { job.fraction = t / t_end; };
            fs::remove(job.dir / "key.txt");
            job.result = solver::run_scene(scene, ro);
            write_text_atomically(job.dir / "key.txt", job.key);
          } catch (const std::exception& e) {
            job.failed = true;
            job.error = e.what();
          }
        }
        job.done = true;
        progress.finished(
            job,
            std::chrono::duration<double>(std::chrono::steady_clock::now() - job.start).count());
      }
    };
    std::vector<std::thread> pool;
    for (int w = 0; w < workers; ++w) pool.emplace_back(work);
    for (auto& t : pool) t.join();
    progress.stop();
  }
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
    const VerifySpec& spec = scenes[s].spec;
    std::vector<Job*> runs;
    for (auto& j : jobs) {
      if (j->scene == s) runs.push_back(j.get());
    }
    std::sort(runs.begin(), runs.end(),
              [](const Job* a, const Job* b) { return a->particles < b->particles; });
    json sj;
    sj["description"] = scene.description;
    sj["scene_hash"] = fnv1a_hex(scene.text);
    sj["source"] = scene.source;
    sj["tier"] = opt.tier;
    sj["fields"] = spec.fields;
    sj["notes"] = spec.notes;
    sj["domain"] = {scene.line.min, scene.line.max};
    sj["dimension"] = scene.dimension;
    if (const toml::array* z = scene.table()["verify"]["zoom"].as_array(); z && z->size() == 2) {
      sj["zoom"] = {z->at(0).value<double>().value(), z->at(1).value<double>().value()};
    }
    sj["resolutions"] = json::array();
    for (const Job* r : runs) sj["resolutions"].push_back(r->particles);
    json gates = json::array();
    // A scene beyond a stability limit declares which gates must fail (expect_failure): their
    // failure is the expected diagnosis, not a failure of the scene.
    bool expected_failure_seen = false;
    const auto gate = [&](const std::string& name, double value, double limit, bool pass) {
      json g{{"name", name}, {"value", value}, {"limit", limit}, {"pass", pass}};
      const bool expected = !spec.expect_failure.empty() && name.rfind(spec.expect_failure, 0) == 0;
      if (!pass && expected) {
        g["expected_failure"] = true;
        expected_failure_seen = true;
      } else if (!pass) {
        std::ostringstream f;
        f << scene.name << ": " << name << " = " << value << " (limit " << limit << ")";
        failures.push_back(f.str());
      }
      gates.push_back(g);
    };

    // Reference: exact, or the finest run (self-convergence).
    std::unique_ptr<Reference> reference;
    std::unique_ptr<PointReference> point;            // genuinely multi-D references (vortex, noh)
    std::unique_ptr<TrajectoryReference> trajectory;  // test particles (geodesic)
    std::vector<Job*> measured = runs;
    const bool self = spec.reference == "self";
    bool any_failed = false;
    for (const Job* r : runs) {
      if (r->failed) {
        any_failed = true;
        gates.push_back({{"name", "run N=" + std::to_string(r->particles) + " completes"},
                         {"value", r->error},
                         {"limit", "no failure"},
                         {"pass", false}});
        failures.push_back(scene.name + ": run with " + std::to_string(r->particles) +
                           " particles failed: " + r->error);
      }
    }
    if (self) {
      if (!runs.back()->failed) {
        reference = std::make_unique<SampledRunReference>(
            planar_view(runs.back()->result.final_state, scene.line));
      }
      measured.pop_back();
      sj["reference"] = "self-convergence against the finest run (" +
                        std::to_string(runs.back()->particles) + " particles)";
    } else if (is_trajectory_reference(spec.reference)) {
      trajectory = make_trajectory_reference(scene);
      sj["reference"] = trajectory->name();
      sj["trajectory_reference"] = true;
    } else if (is_point_reference(spec.reference)) {
      point = make_point_reference(scene);
      sj["reference"] = point->name();
      sj["point_reference"] = true;
    } else {
      reference = make_exact_reference(scene);
      sj["reference"] = reference->name();
    }
    NormOptions no;
    no.average = spec.average;
    no.region_min = spec.region_min;
    no.region_max = spec.region_max;
    no.dimension = scene.dimension;

    json runs_json = json::array();
    std::map<std::string, std::vector<double>> errors;
    std::vector<double> resolutions;
    std::vector<double> walls;
    fs::create_directories(opt.report_dir / "profiles");
    for (const Job* r : runs) {
      json rj{{"particles", r->particles}, {"cached", r->cached}};
      if (r->failed) {
        rj["error"] = r->error;
        runs_json.push_back(rj);
        continue;
      }
      const solver::RunResult& res = r->result;
      // Planar problems are measured along their normal (in 1-D the view is the state itself).
      std::vector<double> transverse;
      const solver::ParticleTable state = planar_view(res.final_state, scene.line, &transverse);
      rj["total_particles"] = static_cast<long>(res.final_state.count);
      rj["wall_seconds"] = res.wall_seconds;
      rj["steps"] = res.steps;
      rj["time"] = res.time;
      rj["particle_updates_per_second"] = res.particle_updates_per_second;
      rj["conservation"] = {{"baryons", res.drift_baryons},
                            {"momentum", res.drift_momentum},
                            {"energy", res.drift_energy}};
      if (std::isfinite(res.drift_angular_momentum))
        rj["conservation"]["angular_momentum"] = res.drift_angular_momentum;
      if (res.summary.contains("counters")) rj["counters"] = res.summary["counters"];
      const bool is_reference_run = self && r == runs.back();
      if ((reference || point || trajectory) && !is_reference_run) {
        const ErrorNorms e = trajectory ? trajectory_errors(res.final_state, res.time, *trajectory)
                             : point    ? l1_errors_at_points(res.final_state, res.time, *point, no)
                                        : l1_errors(state, res.time, *reference, no);
        rj["L1"] = norms_json(e.l1);
        rj["L1_relative"] = norms_json(e.l1_relative);
        rj["particles_measured"] = e.particles_measured;
        rj["particles_averaged"] = e.particles_averaged;
        if (std::find(measured.begin(), measured.end(), r) != measured.end()) {
          resolutions.push_back(static_cast<double>(r->particles));
          walls.push_back(std::max(res.wall_seconds, 1e-6));
          for (const auto& [f, v] : e.l1) errors[f].push_back(v);
        }
      }
      if (is_reference_run) rj["reference_run"] = true;
      const std::string stem = scene.name + "_" + std::to_string(r->particles);
      if (trajectory) {
        rj["dt"] = res.summary.value("dt", 0.0);  // no profile: one particle
        runs_json.push_back(rj);
        // The drift of E and L is gated at the finest step of the ladder.
        if (r != runs.back()) continue;
        for (const auto& [what, limit] : spec.max_drift) {
          const double value = what == "momentum" ? res.drift_momentum : res.drift_energy;
          gate("drift of " + std::string(what == "momentum" ? "L" : "E") + " at dt/" +
                   std::to_string(r->particles),
               value, limit, value <= limit);
        }
        continue;
      } else if (point) {
        write_point_profile(opt.report_dir / "profiles" / (stem + ".csv"), res.final_state, *point,
                            res.time);
      } else {
        write_profile(opt.report_dir / "profiles" / (stem + ".csv"), state, transverse,
                      is_reference_run ? nullptr : reference.get(), res.time);
      }
      rj["profile"] = "profiles/" + stem + ".csv";
      // Plateau gates (every run with an exact reference).
      if ((reference || point) && !self) {
        for (const PlateauCheck& c : spec.plateaus) {
          if (c.at_particles != 0 && r->particles != c.at_particles) continue;
          const double dev = point
                                 ? plateau_deviation_at_points(res.final_state, res.time, *point,
                                                               c.field, c.region_min, c.region_max)
                                 : plateau_deviation(state, res.time, *reference, c.field,
                                                     c.region_min, c.region_max);
          gate(std::string(point ? "mean |" : "mean ") + c.field + "/exact - 1" +
                   (point ? "|" : "") + " on [" + std::to_string(c.region_min).substr(0, 5) + ", " +
                   std::to_string(c.region_max).substr(0, 5) +
                   "] at N=" + std::to_string(r->particles),
               std::abs(dev), c.max_relative, std::abs(dev) <= c.max_relative);
        }
      }
      // Front positions (shock speeds): every run with an exact reference.
      if (reference && !self) {
        json fronts = json::array();
        for (const FrontCheck& c : spec.fronts) {
          if (c.at_particles != 0 && r->particles != c.at_particles) continue;
          const FrontPosition f =
              front_position(state, res.time, *reference, c.field, c.window_min, c.window_max);
          const double offset = std::isnan(f.sph) ? std::numeric_limits<double>::infinity()
                                                  : std::abs(f.sph - f.exact);
          fronts.push_back({{"name", c.name},
                            {"field", c.field},
                            {"x", std::isnan(f.sph) ? json(nullptr) : json(f.sph)},
                            {"x_exact", f.exact},
                            {"level", f.level},
                            {"crossings", f.sph_crossings}});
          gate(c.name + " position (" + c.field + " crosses " + format_number(f.level) +
                   ") at N=" + std::to_string(r->particles) + ", |x - x_exact|",
               offset, c.max_offset, offset <= c.max_offset);
        }
        if (!fronts.empty()) rj["fronts"] = fronts;
      }
      // Counters with a bound (floors touched, rejected steps, ...).
      for (const auto& [counter, limit] : spec.max_counters) {
        const long value =
            res.summary.contains("counters") && res.summary["counters"].contains(counter)
                ? res.summary["counters"][counter].get<long>()
                : 0;
        gate(counter + " at N=" + std::to_string(r->particles), static_cast<double>(value),
             static_cast<double>(limit), value <= limit);
      }
      // Conservation gates (every run).
      for (const auto& [what, limit] : spec.max_drift) {
        const double value = what == "baryons"            ? res.drift_baryons
                             : what == "momentum"         ? res.drift_momentum
                             : what == "angular_momentum" ? res.drift_angular_momentum
                                                          : res.drift_energy;
        // NaN (not measured) fails the gate.
        gate("drift of " + what + " at N=" + std::to_string(r->particles), value, limit,
             value <= limit);
      }
      runs_json.push_back(rj);
    }
    sj["runs"] = runs_json;
    if (reference && !self && !runs.empty() && !runs.back()->failed) {
      write_reference_profile(opt.report_dir / "profiles" / (scene.name + "_reference.csv"),
                              *reference, scene.line.min, scene.line.max, runs.back()->result.time);
      sj["reference_profile"] = "profiles/" + scene.name + "_reference.csv";
    }

    // Orders over the measured ladder.
    json order = json::object();
    json pairwise = json::object();
    if (resolutions.size() >= 2 && !any_failed) {
      for (const auto& [f, e] : errors) {
        order[f] = fitted_order(resolutions, e);
        pairwise[f] = pairwise_orders(resolutions, e);
      }
    }
    sj["order"] = order;
    sj["pairwise_order"] = pairwise;
    // Wall time to reach the scene's target errors (one core per run).
    sj["time_to_error"] = resolutions.size() >= 2 && !any_failed
                              ? times_to_error_json(spec.time_to_error, resolutions, walls, errors)
                              : json::object();

    // Verification gates: L1 bounds at named resolutions, minimum orders.
    for (const L1Bound& b : spec.max_l1) {
      const auto it = std::find_if(runs_json.begin(), runs_json.end(),
                                   [&](const json& rj) { return rj["particles"] == b.particles; });
      if (it == runs_json.end() || !it->contains("L1")) continue;  // resolution not in this tier
      for (const auto& [f, limit] : b.max) {
        const double value = (*it)["L1"][f].get<double>();
        gate("L1(" + f + ") at N=" + std::to_string(b.particles), value, limit, value <= limit);
      }
    }
    if (resolutions.size() >= 3 && !any_failed) {
      for (const auto& [f, limit] : spec.min_order) {
        const double value = order[f].get<double>();
        gate("order(" + f + ")", value, limit, value >= limit);
      }
    }

    // Regression against the blessed baseline.
    json regression = json::array();
    bool regression_pass = true;
    // Norms are blessed per tier: a self-convergence reference differs between ladders.
    const json* base = baseline.contains(scene.name) && baseline[scene.name].contains(opt.tier)
                           ? &baseline[scene.name][opt.tier]
                           : nullptr;
    for (const json& rj : runs_json) {
      if (!rj.contains("L1")) continue;
      const std::string n = std::to_string(rj["particles"].get<long>());
      if (opt.bless) new_baseline[scene.name][opt.tier][n] = rj["L1"];
      if (!base || !base->contains(n)) {
        regression.push_back({{"particles", rj["particles"]}, {"status", "no baseline"}});
        continue;
      }
      for (const auto& [f, old_value] : (*base)[n].items()) {
        if (!rj["L1"].contains(f)) continue;
        const double now = rj["L1"][f].get<double>();
        const double was = old_value.get<double>();
        const bool pass =
            spec.bit_stable ? now == was : now <= was * (1.0 + spec.regression_tolerance) + 1e-300;
        regression.push_back({{"particles", rj["particles"]},
                              {"field", f},
                              {"baseline", was},
                              {"value", now},
                              {"tolerance", spec.bit_stable ? 0.0 : spec.regression_tolerance},
                              {"pass", pass}});
        if (!pass && !opt.bless) {
          regression_pass = false;
          std::ostringstream msg;
          msg << scene.name << ": regression of L1(" << f << ") at N=" << n << ": " << now
              << " (baseline " << was << ", tolerance "
              << (spec.bit_stable ? 0.0 : spec.regression_tolerance) << ")";
          failures.push_back(msg.str());
        }
      }
    }
    sj["regression"] = regression;
    sj["regression_pass"] = regression_pass;
    bool verification_pass = !any_failed;
    for (const json& g : gates) {
      verification_pass =
          verification_pass && (g["pass"].get<bool>() || g.contains("expected_failure"));
    }
    if (!spec.expect_failure.empty()) {
      sj["expect_failure"] = spec.expect_failure;
      if (expected_failure_seen) {
        std::cerr << scene.name << ": fails as expected (gates '" << spec.expect_failure
                  << "...')\n";
      } else {
        verification_pass = false;
        failures.push_back(scene.name + ": expected the gate '" + spec.expect_failure +
                           "' to fail (the scene lies beyond the stability limit), but it passed");
      }
    }
    sj["gates"] = gates;
    sj["verification_pass"] = verification_pass;
    sj["pass"] = verification_pass && regression_pass;
    all_pass = all_pass && sj["pass"].get<bool>();
    metrics["scenes"][scene.name] = sj;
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

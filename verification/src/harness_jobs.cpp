// The jobs of a verify run: one per scene and resolution, the run cache, the progress line and
// the pool of workers (harness_internal.hpp).
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <iomanip>
#include <iostream>
#include <mutex>
#include <sstream>
#include <thread>

#include "harness_internal.hpp"
#include "relsph/solver/output.hpp"
#include "relsph/verification/profiles.hpp"
#include "relsph/verification/shard.hpp"

namespace relsph::verification::detail {

namespace {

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

}  // namespace

std::vector<std::unique_ptr<Job>> make_jobs(const HarnessOptions& opt,
                                            const std::vector<SceneEntry>& scenes) {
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
  return jobs;
}

void run_jobs(const HarnessOptions& opt, std::vector<std::unique_ptr<Job>>& jobs,
              const std::vector<SceneEntry>& scenes, int workers, bool terminal) {
  std::vector<Job*> queue;
  for (auto& j : jobs) queue.push_back(j.get());
  std::sort(queue.begin(), queue.end(),
            [](const Job* a, const Job* b) { return a->estimated_cost > b->estimated_cost; });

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
}

}  // namespace relsph::verification::detail

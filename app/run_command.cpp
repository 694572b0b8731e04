// relsph run SCENE.toml [--particles N] [--set section.key=value ...] [--out DIR] [--threads T]
#include "run_command.hpp"

#include <charconv>
#include <iostream>
#include <memory>
#include <string>
#include <system_error>
#include <vector>

#include "cli_support.hpp"
#include "relsph/solver/errors.hpp"
#include "relsph/solver/run.hpp"
#include "relsph/solver/scene.hpp"
#include "relsph/solver/toml_schema.hpp"
#include "relsph/verification/verify_spec.hpp"

namespace relsph::app {

namespace {
struct RunCommandOptions {
  std::string scene;
  std::string particles;  ///< as given: parsed here, so that overflow and junk are refused by name
  bool particles_given = false;
  std::vector<std::string> overrides;
  std::string out;
  int threads = 1;
  bool list = false;
};

void run(const RunCommandOptions& o) {
  if (o.list) {
    for (const auto& c : solver::supported_configurations()) std::cout << c << '\n';
    return;
  }
  if (o.scene.empty()) throw UsageError("run: a SCENE.toml is required");
  if (o.threads < 1)
    throw UsageError("--threads = " + std::to_string(o.threads) + ": must be >= 1");
  solver::Scene scene;
  try {
    scene = solver::load_scene(o.scene, o.overrides);
    // The run does not read [verify], but a key there that the harness does not know is still
    // an error of the file (the solver's schema holds the section as an opaque table).
    if (const toml::table* v = scene.table()["verify"].as_table())
      solver::schema::validate(*v, verification::verify_schema(), "verify", scene.origin);
  } catch (const solver::InputError& e) {
    throw UsageError(e.what());
  }
  // An explicit --particles replaces the scene's resolution; 0 is not "the default" (leave the
  // flag out for that). Test particles take any divisor of time.dt >= 1, SPH runs >= 2 particles.
  long particles = 0;
  if (o.particles_given) {
    const char* begin = o.particles.data();
    const char* end = begin + o.particles.size();
    const auto [ptr, ec] = std::from_chars(begin, end, particles);
    if (o.particles.empty() || ec != std::errc() || ptr != end) {
      throw UsageError(o.scene + ": --particles = " + o.particles + ": " +
                       (ec == std::errc::result_out_of_range ? "out of range" : "not an integer"));
    }
    const long least = scene.initial.type == "test_particle" ? 1 : 2;
    if (particles < least) {
      throw UsageError(
          o.scene + ": --particles = " + o.particles + ": must be >= " + std::to_string(least) +
          (least == 1 ? " (the divisor of time.dt for test particles)" : " (the particle number)"));
    }
  }
  solver::RunOptions options;
  options.particles = particles;
  options.threads = o.threads;
  options.out_dir =
      o.out.empty() ? std::filesystem::path("runs") / scene.name : std::filesystem::path(o.out);
  solver::RunResult r;
  try {
    r = solver::run_scene(scene, options);
  } catch (const solver::InputError& e) {
    throw UsageError(e.what());
  }
  std::cout << "relsph: " << scene.name << ": " << r.particles << " particles, " << r.steps
            << " steps to t = " << r.time << " in " << r.wall_seconds << " s ("
            << r.particle_updates_per_second << " particle updates/s); output in "
            << options.out_dir.string() << '\n';
}
}  // namespace

void register_run_command(CLI::App& parent) {
  auto o = std::make_shared<RunCommandOptions>();
  CLI::App* cmd = parent.add_subcommand("run", "run one scene with the SR-SPH solver");
  cmd->add_option("scene", o->scene, "scene file (TOML)");
  CLI::Option* particles =
      cmd->add_option("--particles", o->particles, "total particle number (default: the scene's)");
  cmd->add_option("--set", o->overrides, "override a scene key: section.key=value (repeatable)");
  cmd->add_option("--out", o->out, "output directory (default: runs/<scene name>)");
  cmd->add_option("--threads", o->threads, "OpenMP threads")->capture_default_str();
  cmd->add_flag("--list-configurations", o->list, "list the supported physics combinations");
  cmd->callback([o, particles] {
    o->particles_given = particles->count() > 0;
    run(*o);
  });
}

}  // namespace relsph::app

#pragma once
// The time loop of run_scene for one physics configuration (included by the instantiation
// files only).
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>
#include <type_traits>

#include "relsph/solver/angular_momentum.hpp"
#include "relsph/solver/errors.hpp"
#include "relsph/solver/initial_conditions.hpp"
#include "relsph/solver/radial_inflow.hpp"
#include "relsph/solver/run.hpp"
#include "relsph/solver/scene_params.hpp"
#include "relsph/solver/test_particles.hpp"

namespace relsph::solver::detail {

template <class Eos>
Eos make_eos(const Scene& scene) {
  if constexpr (std::is_same_v<Eos, IdealGasEos>) {
    return IdealGasEos{scene.gamma};
  } else {
    (void)scene;
    return Eos{};
  }
}

/// The real particles' output fields (the registry's `output` entries) as a table.
template <int D>
ParticleTable tabulate(const ParticleSet<D>& p) {
  ParticleTable t;
  t.dimension = D;
  t.count = p.n_real;
  const std::size_t nr = p.n_real;
  p.for_each_field([&](const FieldInfo& info, const auto& field) {
    if (!info.output || field.size() < nr) return;
    t.for_each_column([&](const char* name, auto& column, bool) {
      if (std::string(name) != info.name) return;
      using From = typename std::decay_t<decltype(field)>::value_type;
      using To = typename std::decay_t<decltype(column)>::value_type;
      if constexpr (std::is_same_v<From, Vec<D>> && std::is_same_v<To, double>) {
        column.reserve(nr * D);
        for (std::size_t i = 0; i < nr; ++i) {
          for (int d = 0; d < D; ++d) column.push_back(field[i][d]);
        }
      } else if constexpr (std::is_same_v<From, To>) {
        column.assign(field.begin(), field.begin() + static_cast<std::ptrdiff_t>(nr));
      }
    });
  });
  return t;
}

/// The root attributes of a particle file of this scene at (time, steps).
inline SnapshotAttributes snapshot_attributes(const Scene& scene, double time, long steps) {
  return {time, steps, scene.text, scene.name, scene.metric.type, metric_parameters(scene.metric)};
}

inline double relative_drift(double now, double then, double scale) {
  return scale > 0.0 ? std::abs(now - then) / scale : std::abs(now - then);
}

/// A test-particle scene (initial.type = test_particle, test_particles.hpp): one cold particle,
/// no SPH sums, a fixed step time.dt / resolution. Conservation reports the drift of E = -u_t
/// (as "energy") and of L = x u_y - y u_x (as "momentum", relative to |L|, or absolute if L = 0).
template <class Physics>
RunResult run_test_particle(const Scene& scene, const RunOptions& options) {
  constexpr int D = Physics::D;
  namespace fs = std::filesystem;
  using V = Vec<D>;
  const long count = options.particles > 0 ? options.particles : scene.initial.particles;
  V x0, v0;
  for (int d = 0; d < D; ++d) {
    x0[d] = scene.initial.position[static_cast<std::size_t>(d)];
    v0[d] = scene.initial.velocity[static_cast<std::size_t>(d)];
  }
  TestParticles<D, typename Physics::Metric> tp(make_metric<typename Physics::Metric>(scene), {x0},
                                                {v0}, scene.integrator);
  const double E0 = tp.energy(0);
  const double L0 = tp.angular_momentum(0);
  const double dt = scene.dt / static_cast<double>(count);
  if (!(scene.t_end / dt <= static_cast<double>(scene.max_steps) + 0.5)) {
    // Checked in floating point first: the step count of a huge resolution overflows a long.
    std::ostringstream msg;
    msg << scene.origin << ": resolution " << count
        << (options.particles > 0 ? " (--particles = " : " (key 'initial.particles' = ") << count
        << "): time.t_end / (time.dt / " << count << ") = " << scene.t_end / dt
        << " steps exceed time.max_steps = " << scene.max_steps;
    throw InputError(msg.str());
  }
  const long steps = std::lround(scene.t_end / dt);
  if (std::abs(static_cast<double>(steps) * dt - scene.t_end) > 1e-9 * scene.t_end) {
    std::ostringstream msg;
    msg << scene.origin << ": time.t_end = " << scene.t_end
        << " is not a whole number of steps of time.dt / " << count << " = " << dt;
    throw InputError(msg.str());
  }
  if (steps > scene.max_steps) {
    std::ostringstream msg;
    msg << scene.origin << ": " << steps << " steps exceed time.max_steps = " << scene.max_steps;
    throw InputError(msg.str());
  }
  const auto start = std::chrono::steady_clock::now();
  for (long k = 0; k < steps; ++k) {
    tp.step(dt);
    if (options.progress && k % 1000 == 0) options.progress(tp.time(), tp.steps(), scene.t_end);
  }
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  RunResult r;
  r.scene = scene.name;
  r.particles = 1;
  r.resolution = count;
  r.steps = tp.steps();
  r.time = tp.time();
  r.wall_seconds = wall;
  r.particle_updates_per_second = wall > 0.0 ? static_cast<double>(r.steps) / wall : 0.0;
  r.drift_energy = relative_drift(tp.energy(0), E0, std::abs(E0));
  r.drift_momentum = relative_drift(tp.angular_momentum(0), L0, std::abs(L0));
  ParticleTable& t = r.final_state;
  t.dimension = D;
  t.count = 1;
  for (int d = 0; d < D; ++d) {
    t.x.push_back(tp.positions()[0][d]);
    t.v.push_back(tp.velocities()[0][d]);
    t.S.push_back(tp.momenta()[0][d]);
  }
  t.eps = {tp.energies()[0]};
  t.nu = t.h = t.N = t.n = t.P = t.u = t.K = {0.0};
  t.frozen = {0};
  t.id = {0};
  r.summary = {{"scene", scene.name},
               {"time", r.time},
               {"steps", r.steps},
               {"dt", dt},
               {"wall_seconds", r.wall_seconds},
               {"particles", 1},
               {"resolution", count},
               {"dimension", D},
               {"test_particle", true},
               {"energy", tp.energy(0)},
               {"angular_momentum", tp.angular_momentum(0)},
               {"conservation",
                {{"baryons", 0.0}, {"momentum", r.drift_momentum}, {"energy", r.drift_energy}}},
               {"conservation_note",
                "test particle: energy is the relative drift of E = -u_t, momentum that of "
                "L = x u_y - y u_x (absolute if L = 0)"},
               {"physics", {{"metric", scene.metric.type}, {"integrator", scene.integrator}}}};
  if (!options.out_dir.empty()) {
    const fs::path staging = options.out_dir / ".run.partial";
    std::error_code ec;
    const bool out_existed = fs::exists(options.out_dir, ec);
    fs::remove_all(staging, ec);
    fs::create_directories(staging, ec);
    if (ec) throw InputError("cannot create output directory '" + staging.string() + "'");
    try {
      write_particles_hdf5(staging / "final.h5", t, snapshot_attributes(scene, r.time, r.steps));
      std::ofstream out(staging / "summary.json");
      out << r.summary.dump(2) << '\n';
      out.close();
      if (!out) throw InputError("cannot write " + (staging / "summary.json").string());
      for (const auto& entry : fs::directory_iterator(staging)) {
        const fs::path dest = options.out_dir / entry.path().filename();
        fs::remove(dest, ec);
        fs::rename(entry.path(), dest, ec);
        if (ec) throw InputError("cannot move output into '" + options.out_dir.string() + "'");
      }
      fs::remove_all(staging, ec);
    } catch (...) {
      fs::remove_all(staging, ec);
      if (!out_existed) fs::remove(options.out_dir, ec);  // a directory this run made, still empty
      throw;
    }
  }
  return r;
}

template <class Physics>
RunResult run_configuration(const Scene& scene, const RunOptions& options) {
  constexpr int D = Physics::D;
  if (scene.initial.type == "test_particle") return run_test_particle<Physics>(scene, options);
  {
    namespace fs = std::filesystem;
    const long count = options.particles > 0 ? options.particles : scene.initial.particles;
    const InitialProfile profile = make_profile(scene, count);
    ParticleSet<D> initial = place_particles<D>(scene, profile, count);
    const long real_particles = static_cast<long>(initial.x.size());

    const SolverParams params = solver_params(scene, options.threads, count);

    // Output goes to a hidden staging directory and is moved into place at the end.
    const bool writing = !options.out_dir.empty();
    const fs::path staging = writing ? options.out_dir / ".run.partial" : fs::path();
    std::error_code ec;
    const bool out_existed = writing && fs::exists(options.out_dir, ec);
    if (writing) {
      fs::remove_all(staging, ec);
      fs::create_directories(staging, ec);
      if (ec) throw InputError("cannot create output directory '" + staging.string() + "'");
    }
    try {
      Simulation<Physics> sim(make_eos<typename Physics::Eos>(scene), params, std::move(initial),
                              make_metric<typename Physics::Metric>(scene));
      if constexpr (D > 1) {
        if (params.domain.zones.active()) sim.drive_layers_with(michel_state<D>(scene));
      }
      const Totals<D> t0 = sim.totals();
      // The vortex's angular momentum about its centre, which moves with the boost.
      constexpr bool flat = Physics::Metric::is_flat;
      const bool spins = D > 1 && flat && scene.initial.type == "vortex";
      Vec<D> spin_centre = Vec<D>::Zero();
      Vec<D> spin_velocity = Vec<D>::Zero();
      for (int d = 0; d < D; ++d) {
        spin_centre[d] = scene.initial.centre[static_cast<std::size_t>(d)];
        spin_velocity[d] = scene.initial.boost[static_cast<std::size_t>(d)];
      }
      std::optional<AngularMomentumMeter<D>> spin;
      if (spins)
        spin.emplace(sim.particles(), params.domain, spin_centre, spin_velocity, sim.time());
      const Eigen::Vector3d j0 =
          spin ? spin->measure(sim.particles(), sim.time()) : Eigen::Vector3d::Zero();
      std::size_t next_snapshot = 0;
      const auto start = std::chrono::steady_clock::now();
      const double t_end = scene.t_end;
      double stepped = 0.0;  // particles times steps (radial flows remove particles on the way)
      while (t_end - sim.time() > 1e-12 * t_end) {
        const double target =
            next_snapshot < scene.snapshots.size() ? scene.snapshots[next_snapshot] : t_end;
        sim.step(target - sim.time());
        stepped += static_cast<double>(sim.particles().n_real);
        if (sim.steps() >= scene.max_steps) {
          std::ostringstream msg;
          msg << "scene '" << scene.name << "': reached time.max_steps = " << scene.max_steps
              << " at t = " << sim.time() << " (last dt = " << sim.last_dt() << ")";
          throw NumericalError(msg.str());
        }
        if (next_snapshot < scene.snapshots.size() && target - sim.time() <= 1e-12 * t_end) {
          if (writing) {
            sim.synchronise();
            std::ostringstream name;
            name << "snapshot_" << std::setw(4) << std::setfill('0') << next_snapshot << ".h5";
            write_particles_hdf5(staging / name.str(), tabulate(sim.particles()),
                                 snapshot_attributes(scene, sim.time(), sim.steps()));
          }
          ++next_snapshot;
        }
        if (options.progress) options.progress(sim.time(), sim.steps(), t_end);
        // (Block time steps: at the end of a cycle, where every particle is synchronised.)
        if (options.step_limit > 0 && sim.steps() >= options.step_limit && sim.synchronised())
          break;
      }
      const double wall =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      sim.synchronise();
      const Totals<D> t1 = sim.totals();

      RunResult r;
      r.scene = scene.name;
      r.particles = real_particles;
      r.resolution = count;
      r.steps = sim.steps();
      r.time = sim.time();
      r.wall_seconds = wall;
      // Block time steps: the particle steps taken (an event advances only some particles).
      const double updates = sim.counters().particle_steps > 0
                                 ? static_cast<double>(sim.counters().particle_steps)
                                 : stepped;
      r.particle_updates_per_second = wall > 0.0 ? updates / wall : 0.0;
      r.drift_baryons = relative_drift(t1.baryons, t0.baryons, t0.baryons);
      // Momentum: the norm of the change of the vector sum nu S, relative to the energy.
      r.drift_momentum = (t1.momentum - t0.momentum).norm() /
                         (std::abs(t0.energy) > 0.0 ? std::abs(t0.energy) : 1.0);
      r.drift_energy = relative_drift(t1.energy, t0.energy, std::abs(t0.energy));
      if (spin) {
        // Relative to J(0); absolute where J(0) = 0 (a vortex of zero strength).
        const double dj = (spin->measure(sim.particles(), sim.time()) - j0).norm();
        r.drift_angular_momentum = j0.norm() > 0.0 ? dj / j0.norm() : dj;
      }
      r.counters = sim.counters();
      r.final_state = tabulate(sim.particles());
      r.summary = {
          {"scene", scene.name},
          {"time", r.time},
          {"steps", r.steps},
          {"wall_seconds", r.wall_seconds},
          {"particle_updates_per_second", r.particle_updates_per_second},
          {"particles", r.particles},
          {"resolution", r.resolution},
          {"dimension", D},
          {"threads", options.threads},
          {"conservation",
           {{"baryons", r.drift_baryons},
            {"momentum", r.drift_momentum},
            {"energy", r.drift_energy}}},
          {"conservation_note",
           "relative drifts over the run; momentum relative to the total energy; "
           "frozen, wall and open ends exchange momentum and energy with the "
           "outside, so only periodic runs conserve to round-off"},
          {"counters",
           {{"density_iterations", r.counters.density_iterations},
            {"recovery_iterations", r.counters.recovery_iterations},
            {"recoveries", r.counters.recoveries},
            {"cold_floor", r.counters.cold_floor},
            {"resorts", r.counters.resorts},
            {"admissibility_limited_steps", r.counters.admissibility_limited},
            {"rejected_steps", r.counters.rejected},
            {"particle_steps", r.counters.particle_steps},
            {"integral_fallbacks", r.counters.integral_fallbacks},
            {"absorbed", r.counters.absorbed}}},
          {"physics",
           {{"configuration", configuration_key(D, scene.kernel, scene.eos, scene.dissipation,
                                                scene.grad_h, scene.metric.type)},
            {"metric", scene.metric.type},
            {"gradient", scene.gradient},
            {"integrator", scene.integrator},
            {"block_levels", scene.block_levels},
            {"cfl", scene.cfl},
            {"courant_speed", scene.courant_speed},
            {"eta", scene.eta}}}};
      if (params.domain.zones.active()) {
        r.summary["conservation_note"] =
            r.summary["conservation_note"].get<std::string>() +
            "; a radial flow loses the baryons of the particles it absorbs (counters.absorbed) "
            "and its driven layers exchange momentum and energy with the outside";
      }
      if (spins) {
        r.summary["conservation"]["angular_momentum"] = r.drift_angular_momentum;
        r.summary["conservation_note"] =
            r.summary["conservation_note"].get<std::string>() +
            "; angular_momentum: of the vortex about its moving centre, relative to its own";
      }
      if (writing) {
        write_particles_hdf5(staging / "final.h5", r.final_state,
                             snapshot_attributes(scene, r.time, r.steps));
        {
          std::ofstream out(staging / "summary.json");
          out << r.summary.dump(2) << '\n';
          if (!out) throw InputError("cannot write " + (staging / "summary.json").string());
        }
        for (const auto& entry : fs::directory_iterator(staging)) {
          const fs::path dest = options.out_dir / entry.path().filename();
          fs::remove(dest, ec);
          fs::rename(entry.path(), dest, ec);
          if (ec) throw InputError("cannot move output into '" + options.out_dir.string() + "'");
        }
        fs::remove_all(staging, ec);
      }
      return r;
    } catch (...) {
      if (writing) fs::remove_all(staging, ec);
      if (writing && !out_existed)
        fs::remove(options.out_dir, ec);  // made by this run, still empty
      throw;
    }
  }
}

}  // namespace relsph::solver::detail

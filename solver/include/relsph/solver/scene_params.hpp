#pragma once
// The solver parameters a scene asks for (one place, so that runs, benchmarks and tests
// configure the Simulation alike).
#include <type_traits>

#include "relsph/solver/initial_conditions.hpp"
#include "relsph/solver/metric.hpp"
#include "relsph/solver/scene.hpp"
#include "relsph/solver/simulation.hpp"

namespace relsph::solver {

/// `count`: the resolution of the run (0: the scene's default), which sets the box of Riemann
/// lattices with fixed transverse rows.
inline SolverParams solver_params(const Scene& scene, int threads, long count = 0) {
  SolverParams params;
  params.eta = scene.eta;
  params.cfl = scene.cfl;
  params.courant_speed = scene.courant_speed == "flow" ? CourantSpeed::Flow : CourantSpeed::Lab;
  params.integrator = scene.integrator;
  params.block_levels = scene.block_levels;
  params.block_cfl = scene.block_cfl;
  params.dissipation = scene.dissipation_params;
  params.integral_gradients = scene.gradient == "integral";
  params.domain = domain_at_resolution(scene, count > 0 ? count : scene.initial.particles);
  params.threads = threads;
  params.thermal_from_profile = scene.initial.thermal == "entropy";
  params.dt_min = 1e-10 * scene.t_end;  // a smaller step stops the run with a diagnosis
  return params;
}

/// The metric policy object with the scene's [metric] parameters (a policy derived from one of
/// these, e.g. a test's variant, takes its base's parameters).
template <class Metric>
Metric make_metric(const Scene& scene) {
  Metric m{};
  if constexpr (std::is_base_of_v<GaugeWave, Metric>) {
    m.amplitude = scene.metric.amplitude;
    m.wavelength = scene.metric.wavelength;
  } else if constexpr (std::is_base_of_v<StaticLapse, Metric>) {
    m.lapse_amplitude = scene.metric.lapse_amplitude;
    m.radial_amplitude = scene.metric.radial_amplitude;
  } else if constexpr (std::is_base_of_v<KerrSchild, Metric>) {
    m.mass = scene.metric.mass;
    m.spin = scene.metric.spin;
  } else if constexpr (std::is_base_of_v<BoostedKerrSchild, Metric>) {
    m.hole.mass = scene.metric.mass;
    m.hole.spin = scene.metric.spin;
    m.boost.velocity = scene.metric.velocity;
  } else {
    (void)scene;
  }
  return m;
}

}  // namespace relsph::solver

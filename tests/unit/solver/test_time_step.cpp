// The Courant limit (time_step.hpp). Relative to the flow, a uniform state moving at v has the
// Lagrangian signal speed c_s (1 - v^2)/(1 - |v| c_s): the sound wave running against the flow,
// from lambda- = (v - c_s)/(1 - v c_s), seen by particles that move at v. At rest it is c_s, the
// lab speed; moving, the step grows by the Doppler factor, and the lab limit still caps it.
#include <gtest/gtest.h>

#include <cmath>

#include "relsph/solver/simulation.hpp"
#include "relsph/solver/time_step.hpp"

namespace relsph::solver {
namespace {

using Line = Physics<1, CubicSpline, IdealGasEos, SwitchedDissipation, true>;

// A periodic lattice of n equal particles on [0, 1), uniform pressure, velocity v, K.
Simulation<Line> uniform_line(int n, double v, double pressure, double k, CourantSpeed courant) {
  SolverParams params;
  params.eta = 1.0;
  params.courant_speed = courant;
  params.domain.axis[0] = {0.0, 1.0, BoundaryKind::Periodic, BoundaryKind::Periodic};
  ParticleSet<1> p;
  p.resize(static_cast<std::size_t>(n), false, true);
  for (int i = 0; i < n; ++i) {
    const auto k_i = static_cast<std::size_t>(i);
    p.x[k_i][0] = (i + 0.5) / n;
    p.v[k_i][0] = v;
    p.nu[k_i] = 1.0 / n;
    p.N[k_i] = 1.0;
    p.h[k_i] = 1.0 / n;
    p.gamma[k_i] = 1.0 / std::sqrt(1.0 - v * v);
    p.P[k_i] = pressure;
    p.id[k_i] = i;
    p.K[k_i] = k;
  }
  return Simulation<Line>(IdealGasEos{4.0 / 3.0}, params, std::move(p));
}

TEST(TimeStep, FlowCourantSpeedOfAUniformFlowIsTheDopplerShiftedSoundSpeed) {
  for (double v : {0.0, 0.5, -0.9, 0.997, 1.0 - 1e-8}) {
    Simulation<Line> sim = uniform_line(64, v, 1.0, 0.0, CourantSpeed::Flow);
    const Derivatives<1>& rates = sim.evaluate_rates();
    const ParticleSet<1>& p = sim.particles();
    // lambda- - v cancels to a few units of 1e-16 absolute: relative 1e-8 at 1 - v = 1e-8.
    const double rel = std::abs(v) < 0.999 ? 1e-12 : 1e-7;
    for (std::size_t a = 0; a < p.n_real; ++a) {
      const double cs = p.cs[a];
      const double expected = cs * (1.0 - v * v) / (1.0 - std::abs(v) * cs);
      EXPECT_NEAR(rates.vsig_courant[a], expected, rel * expected) << "v = " << v;
    }
    // The lab limit is h / max |lambda|; the flow limit h / the speed above, here larger by
    // max|lambda| / speed, until v = 0 where both are c_s.
    const double cs = p.cs[0];
    const double lab_speed = (std::abs(v) + cs) / (1.0 + std::abs(v) * cs);
    const double flow_speed = cs * (1.0 - v * v) / (1.0 - std::abs(v) * cs);
    const double dt_flow = courant_dt(p, rates, 0.6, 1, CourantSpeed::Flow);
    const double dt_lab = courant_dt(p, rates, 0.6, 1, CourantSpeed::Lab);
    EXPECT_NEAR(dt_flow / dt_lab, lab_speed / flow_speed, rel * lab_speed / flow_speed);
    if (v == 0.0) {
      EXPECT_EQ(dt_flow, dt_lab);
    }
  }
}

TEST(TimeStep, FlowCourantSpeedIsTheLabSpeedWithoutTheFlag) {
  // The lab run does not sum the flow speed at all (the option costs nothing when off).
  Simulation<Line> sim = uniform_line(32, 0.5, 1.0, 0.0, CourantSpeed::Lab);
  const Derivatives<1>& rates = sim.evaluate_rates();
  for (std::size_t a = 0; a < sim.particles().n_real; ++a) EXPECT_EQ(rates.vsig_courant[a], 0.0);
}

TEST(TimeStep, ApproachingPairsCloseAtTheirRelativeSpeedButTheLabLimitCaps) {
  // Two halves colliding at +-0.8: at the interface b's wave reaches a at lambda+_b - v_a, well
  // above the lab speed (the closing speed of a collision exceeds c); courant_dt keeps the lab
  // limit there, so the colliding particles set the same step either way.
  SolverParams params;
  params.eta = 1.0;
  params.courant_speed = CourantSpeed::Flow;
  params.domain.axis[0] = {0.0, 1.0, BoundaryKind::Periodic, BoundaryKind::Periodic};
  const int n = 64;
  ParticleSet<1> p;
  p.resize(static_cast<std::size_t>(n), false, true);
  for (int i = 0; i < n; ++i) {
    const auto k = static_cast<std::size_t>(i);
    const double v = i < n / 2 ? 0.8 : -0.8;
    p.x[k][0] = (i + 0.5) / n;
    p.v[k][0] = v;
    p.nu[k] = 1.0 / n;
    p.N[k] = 1.0;
    p.h[k] = 1.0 / n;
    p.gamma[k] = 1.0 / std::sqrt(1.0 - v * v);
    p.P[k] = 1.0;
    p.id[k] = i;
    p.K[k] = 0.0;
  }
  Simulation<Line> sim(IdealGasEos{4.0 / 3.0}, params, std::move(p));
  const Derivatives<1>& rates = sim.evaluate_rates();
  const ParticleSet<1>& s = sim.particles();
  double largest = 0.0;
  for (std::size_t a = 0; a < s.n_real; ++a) largest = std::max(largest, rates.vsig_courant[a]);
  const double cs = s.cs[0];
  const double lambda_plus = (0.8 + cs) / (1.0 + 0.8 * cs);
  EXPECT_NEAR(largest, lambda_plus + 0.8, 1e-12);
  EXPECT_EQ(courant_dt(s, rates, 0.6, 1, CourantSpeed::Flow),
            courant_dt(s, rates, 0.6, 1, CourantSpeed::Lab));
}

}  // namespace
}  // namespace relsph::solver

// The Courant limit (time_step.hpp). Relative to the flow, a uniform state moving at v has the
// Lagrangian signal speed c_s (1 - v^2)/(1 - |v| c_s): the sound wave running against the flow,
// from lambda- = (v - c_s)/(1 - v c_s), seen by particles that move at v. At rest it is c_s, the
// lab speed; moving, the step grows by the Doppler factor. The lab speed bounds the flow speed
// from above (a flow step is never shorter than a lab one), receding pairs keep their own-frame
// sound speed, and K v_sig bounds it from below where the dissipation may act.
#include <gtest/gtest.h>

#include <cmath>

#include "relsph/solver/simulation.hpp"
#include "relsph/solver/time_step.hpp"

namespace relsph::solver {
namespace {

using Line = Physics<1, CubicSpline, IdealGasEos, SwitchedDissipation, true>;

// A lattice of n equal particles on [0, 1) with velocity v(x), uniform pressure and K.
template <class Velocity>
Simulation<Line> line(int n, Velocity v_of, double pressure, double k, CourantSpeed courant,
                      BoundaryKind ends = BoundaryKind::Periodic) {
  SolverParams params;
  params.eta = 1.0;
  params.courant_speed = courant;
  params.domain.axis[0] = {0.0, 1.0, ends, ends};
  ParticleSet<1> p;
  p.resize(static_cast<std::size_t>(n), false, true);
  for (int i = 0; i < n; ++i) {
    const auto j = static_cast<std::size_t>(i);
    p.x[j][0] = (i + 0.5) / n;
    const double v = v_of(p.x[j][0]);
    p.v[j][0] = v;
    p.nu[j] = 1.0 / n;
    p.N[j] = 1.0;
    p.h[j] = 1.0 / n;
    p.gamma[j] = 1.0 / std::sqrt(1.0 - v * v);
    p.P[j] = pressure;
    p.id[j] = i;
    p.K[j] = k;
  }
  return Simulation<Line>(IdealGasEos{4.0 / 3.0}, params, std::move(p));
}

Simulation<Line> uniform_line(int n, double v, double pressure, double k, CourantSpeed courant) {
  return line(
      n, [v](double) { return v; }, pressure, k, courant);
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

TEST(TimeStep, FlowCourantSpeedIsNotSummedWithoutTheFlag) {
  // The lab run does not sum the flow speed at all (the option costs nothing when off).
  Simulation<Line> sim = uniform_line(32, 0.5, 1.0, 0.0, CourantSpeed::Lab);
  const Derivatives<1>& rates = sim.evaluate_rates();
  for (std::size_t a = 0; a < sim.particles().n_real; ++a) EXPECT_EQ(rates.vsig_courant[a], 0.0);
}

// Two halves of a periodic line moving at +-speed (left half +speed: they collide at x = 1/2
// and recede at x = 0 for speed > 0, the reverse for speed < 0).
Simulation<Line> two_halves(double speed, double k) {
  return line(
      64, [speed](double x) { return x < 0.5 ? speed : -speed; }, 1.0, k, CourantSpeed::Flow);
}

TEST(TimeStep, ApproachingPairsCloseAtTheirRelativeSpeedButTheLabLimitCaps) {
  // At the collision b's wave reaches a at lambda+_b - v_a, well above the lab speed (the
  // closing speed of a collision exceeds c); courant_dt keeps the lab limit there, so the
  // colliding particles set the same step either way.
  Simulation<Line> sim = two_halves(0.8, 0.0);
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

TEST(TimeStep, RecedingPairsKeepTheirOwnFrameSoundSpeed) {
  // Cold gas expanding as v = 1.6 (x - 1/2): neighbours recede at 1.6/64 = 0.025, seven times
  // its sound speed, so every gap opens faster than any wave crosses it; the pairs still interact
  // through the kernel, and each particle keeps about its own Doppler-shifted sound speed (the
  // closing speed alone would be 0 here, and the step unbounded).
  Simulation<Line> sim = line(
      64, [](double x) { return 1.6 * (x - 0.5); }, 1e-5, 0.0, CourantSpeed::Flow,
      BoundaryKind::Open);
  const Derivatives<1>& rates = sim.evaluate_rates();
  const ParticleSet<1>& s = sim.particles();
  int checked = 0;
  for (std::size_t a = 0; a < s.n_real; ++a) {
    if (std::abs(s.x[a][0] - 0.5) > 0.4) continue;  // away from the open ends
    ++checked;
    const double cs = s.cs[a];
    ASSERT_LT(cs, 0.025 / 5.0);
    const double v = std::abs(s.v[a][0]);
    const double own = cs * (1.0 - v * v) / (1.0 - v * cs);
    EXPECT_GT(rates.vsig_courant[a], 0.9 * own) << "particle " << a;
    EXPECT_LT(rates.vsig_courant[a], 1.1 * own) << "particle " << a;
  }
  EXPECT_GT(checked, 40);
}

TEST(TimeStep, DissipationBoundsTheFlowSpeedFromBelow) {
  // Uniform flow with K = 0.5 everywhere: the diffusion speed K v_sig,ab (v_sig,ab the lab
  // speed (|v| + c_s)/(1 + |v| c_s)) exceeds the Doppler-shifted sound speed.
  const double v = 0.9;
  Simulation<Line> sim = uniform_line(64, v, 1.0, 0.5, CourantSpeed::Flow);
  const Derivatives<1>& rates = sim.evaluate_rates();
  const ParticleSet<1>& p = sim.particles();
  for (std::size_t a = 0; a < p.n_real; ++a) {
    const double cs = p.cs[a];
    const double lab = (v + cs) / (1.0 + v * cs);
    const double own = cs * (1.0 - v * v) / (1.0 - v * cs);
    ASSERT_GT(0.5 * lab, own);
    EXPECT_NEAR(rates.vsig_courant[a], 0.5 * lab, 1e-12) << "particle " << a;
  }
}

}  // namespace
}  // namespace relsph::solver

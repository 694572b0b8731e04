// The starting guess of the density/smoothing-length iteration (density.hpp): h extrapolated in
// time from each particle's last two solves, within a running Simulation and on its own.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "relsph/solver/simulation.hpp"
#include "simulation_fixtures.hpp"

namespace relsph::solver {
namespace {

using namespace relsph::solver::sim_test;

// The h iteration starts from h extrapolated along its rate (density.hpp): in a compressing flow
// where h moves by about 1e-3 per stage, two passes per particle and stage end it, where starting
// from the last h takes three (3.02 measured with the extrapolation removed); the h it returns
// still solves h = eta (nu/N)^(1/D) to the tolerance.
TEST(DensityIteration, StartsFromTheExtrapolatedH) {
  constexpr std::size_t n = 400;
  ParticleSet<1> p = lattice_1d(n, 0.0, 1.0, 1.0, 1.0, 1.0);
  for (std::size_t i = 0; i < n; ++i) {
    p.v[i][0] = 0.3 * std::sin(2.0 * std::numbers::pi * p.x[i][0]);
    p.gamma[i] = 1.0 / std::sqrt(1.0 - p.v[i][0] * p.v[i][0]);
    p.K[i] = 0.0;
  }
  Simulation<Switched1D> sim(IdealGasEos{5.0 / 3.0},
                             params_1d(BoundaryKind::Periodic, BoundaryKind::Periodic),
                             std::move(p));
  for (int k = 0; k < 5; ++k) sim.step(1.0);
  const RunCounters before = sim.counters();
  for (int k = 0; k < 20; ++k) sim.step(1.0);
  const RunCounters& after = sim.counters();
  const double passes = static_cast<double>(after.density_iterations - before.density_iterations) /
                        static_cast<double>(after.recoveries - before.recoveries);
  EXPECT_LT(passes, 2.1);
  const ParticleSet<1>& q = sim.particles();
  double largest_h_change = 0.0;
  for (std::size_t i = 0; i < q.n_real; ++i) {
    EXPECT_NEAR(q.h[i], q.nu[i] / q.N[i], 2.0 * kDensityTolerance * q.h[i]) << "particle " << i;
    largest_h_change = std::max(largest_h_change, std::abs(q.h_rate[i]) / q.h[i]);
  }
  EXPECT_GT(largest_h_change, 0.5);  // the flow compresses: h moves at every stage
}

TEST(DensityIteration, TheExtrapolatedHFallsBackToTheLastH) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(extrapolated_h(1.0, 0.5, 0.5), 1.25);
  EXPECT_EQ(extrapolated_h(1.0, 0.5, -0.5), 0.75);      // a stage before the last solve
  EXPECT_EQ(extrapolated_h(1.0, 0.5, 0.0), 1.0);        // solved again at the same time
  EXPECT_EQ(extrapolated_h(1.0, 0.5, 2.5 - nan), 1.0);  // set, not solved: no history
  EXPECT_EQ(extrapolated_h(1.0, 0.5, 2.5), 1.0);        // would more than double h
  EXPECT_EQ(extrapolated_h(1.0, -0.2, 2.5), 1.0);       // would halve h
}

}  // namespace
}  // namespace relsph::solver

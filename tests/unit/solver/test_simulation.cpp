// The SR-SPH evolution (solver/simulation.hpp): lattice density, exact conservation with
// dissipation on, walls, grad-h terms, 2-D/3-D reachability, failure diagnosis.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <ostream>
#include <random>
#include <vector>

#include "lattice_fixtures.hpp"
#include "relsph/solver/simulation.hpp"
#include "simulation_fixtures.hpp"

namespace relsph::solver {
namespace {

using namespace relsph::solver::sim_test;

TEST(Simulation, UniformPeriodicLatticeHasTheInputDensityEverywhere) {
  for (double eta : {1.0, 2.0}) {
    Simulation<Switched1D> sim(IdealGasEos{5.0 / 3.0},
                               params_1d(BoundaryKind::Periodic, BoundaryKind::Periodic, eta),
                               lattice_1d(64, 0.0, 1.0, 3.0, 1.0, eta));
    for (std::size_t i = 0; i < 64; ++i) {
      EXPECT_NEAR(sim.particles().N[i], 3.0, 3e-10) << i;
      EXPECT_NEAR(sim.particles().omega[i], 1.0, 1e-12);
    }
  }
}

// Sum nu, sum nu S and sum nu eps over a periodic box with random velocities, pressures and
// baryon numbers (h varies by a factor ~10 between neighbours), dissipation switched on and a
// large Courant number (particles cross the period mid-step): drift at round-off level only.
// This is what caught ghost regions too narrow for overshooting particles.
// Both integrators: the Runge–Kutta stages and the leapfrog's kicks each add antisymmetric pair
// terms times one dt.
struct Stepping {
  const char* integrator;
  double cfl;
};
void PrintTo(const Stepping& s, std::ostream* os) { *os << s.integrator << " at " << s.cfl; }

class PeriodicRandomBox : public ::testing::TestWithParam<Stepping> {};

TEST_P(PeriodicRandomBox, ConservesExactly) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> vel(0.5, 0.95);  // a bulk flow across the period
  std::uniform_real_distribution<double> pres(0.1, 10.0);
  std::uniform_real_distribution<double> jitter(-0.2, 0.2);
  std::uniform_real_distribution<double> mass(0.02, 1.0);
  const std::size_t n = 200;
  ParticleSet<1> p = lattice_1d(n, 0.0, 1.0, 1.0, 1.0, 1.0);
  for (std::size_t i = 0; i < n; ++i) {
    p.x[i][0] += jitter(rng) / n;
    p.v[i][0] = vel(rng);
    p.gamma[i] = 1.0 / std::sqrt(1.0 - p.v[i][0] * p.v[i][0]);
    p.P[i] = pres(rng);
    p.nu[i] *= mass(rng);
  }
  SolverParams s = params_1d(BoundaryKind::Periodic, BoundaryKind::Periodic);
  s.integrator = GetParam().integrator;
  s.cfl = GetParam().cfl;
  s.dissipation.K_max = 1.0;
  Simulation<Switched1D> sim(IdealGasEos{5.0 / 3.0}, s, std::move(p));
  const Totals<1> t0 = sim.totals();
  for (int k = 0; k < 400; ++k) sim.step(1.0);
  const Totals<1> t1 = sim.totals();
  EXPECT_NEAR(t1.baryons, t0.baryons,
              1e-14 * t0.baryons);  // summed in another order after re-sorting
  EXPECT_LT(std::abs(t1.momentum[0] - t0.momentum[0]) / t0.energy, 1e-12);
  EXPECT_LT(std::abs(t1.energy - t0.energy) / t0.energy, 1e-12);
  // The dissipation was active: the random flow has produced shocks.
  double k_max = 0.0;
  for (std::size_t i = 0; i < n; ++i) k_max = std::max(k_max, sim.particles().K[i]);
  EXPECT_GT(k_max, 0.1);
}

INSTANTIATE_TEST_SUITE_P(CourantNumbers, PeriodicRandomBox,
                         ::testing::Values(Stepping{"rk3", 0.3}, Stepping{"rk3", 0.6},
                                           Stepping{"rk3", 1.2}, Stepping{"leapfrog", 0.3},
                                           Stepping{"leapfrog", 0.6}));

// A density square wave (contrast 4, equal baryon numbers) advected across the period at a large
// Courant number: smoothing lengths jump by 4 just as particles overshoot the end mid-step.
// Before the ghost reach accounted for the overshoot this drifted by 4e-8.
TEST(Simulation, DensityJumpsCrossingThePeriodConserveExactly) {
  const std::size_t n = 200;
  ParticleSet<1> p = lattice_1d(n, 0.0, 1.0, 1.0, 1.0, 1.0);
  // 160 particles in [0.25, 0.75) (density 4 x 0.5 / 160 ... ), 40 outside: equal nu.
  const double nu = (4.0 * 0.5 + 1.0 * 0.5) / n;
  double x = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const double density = (x >= 0.25 && x < 0.75) ? 4.0 : 1.0;
    p.x[i][0] = x + 0.5 * nu / density;
    x += nu / density;
    p.nu[i] = nu;
    p.N[i] = density;
    p.h[i] = nu / density;
    p.v[i][0] = 0.9;
    p.gamma[i] = 1.0 / std::sqrt(1.0 - 0.81);
  }
  SolverParams s = params_1d(BoundaryKind::Periodic, BoundaryKind::Periodic);
  s.cfl = 1.2;
  Simulation<Switched1D> sim(IdealGasEos{4.0 / 3.0}, s, std::move(p));
  const Totals<1> t0 = sim.totals();
  for (int k = 0; k < 700; ++k) sim.step(1.0);
  const Totals<1> t1 = sim.totals();
  EXPECT_LT(std::abs(t1.momentum[0] - t0.momentum[0]) / t0.energy, 1e-12);
  EXPECT_LT(std::abs(t1.energy - t0.energy) / t0.energy, 1e-12);
  EXPECT_GT(sim.time() * 0.9, 1.0);  // crossed the period at least once
}

TEST(Simulation, GasAtRestBetweenWallsStaysAtRest) {
  Simulation<Switched1D> sim(IdealGasEos{5.0 / 3.0},
                             params_1d(BoundaryKind::Wall, BoundaryKind::Wall),
                             lattice_1d(50, 0.0, 1.0, 1.0, 1.0, 1.0));
  for (int k = 0; k < 50; ++k) sim.step(1.0);
  for (std::size_t i = 0; i < 50; ++i) {
    EXPECT_LT(std::abs(sim.particles().v[i][0]), 1e-13);
    EXPECT_NEAR(sim.particles().N[i], 1.0, 1e-10);
  }
}

// A Runge–Kutta step that leaves the admissible set is redone at half the size from the same
// state, with the switch as the first attempt's update left it: K is the half step's taken
// directly, to the last bit, and the state too but for the density iteration's tolerance (the
// retry's iteration starts from the h of the failed attempt: h within 3.5e-10, S within 2e-11
// measured). Updating the switch again on the retry, as before, decayed K once more over the
// previous step and saw no change of div v, so no compression at the shock: K then differed by
// 5.7e-3, S by 1.3e-3.
TEST(Simulation, ARedoneRungeKuttaStepEqualsTheHalfStepTakenDirectly) {
  const auto make = [] {
    ParticleSet<1> p = lattice_1d(200, 0.0, 1.0, 1.0, 1.0, 1.0);
    for (std::size_t i = 0; i < 100; ++i) p.P[i] = 100.0;
    Simulation<Switched1D> sim(IdealGasEos{5.0 / 3.0},
                               params_1d(BoundaryKind::Wall, BoundaryKind::Wall), std::move(p));
    for (int k = 0; k < 30; ++k) sim.step(1.0);
    return sim;
  };
  Simulation<Switched1D> plain = make();
  Simulation<Switched1D> redone = make();
  Simulation<Switched1D> direct = make();
  const double dt = plain.step(1.0);
  ASSERT_EQ(plain.counters().rejected, direct.counters().rejected);
  redone.fail_next_step_for_testing();
  EXPECT_EQ(redone.step(1.0), 0.5 * dt);
  EXPECT_EQ(redone.counters().rejected, direct.counters().rejected + 1);
  EXPECT_EQ(direct.step(0.5 * dt), 0.5 * dt);
  const ParticleSet<1>& a = redone.particles();
  const ParticleSet<1>& b = direct.particles();
  double largest_K = 0.0;
  for (std::size_t i = 0; i < a.n_real; ++i) {
    EXPECT_EQ(a.K[i], b.K[i]) << "particle " << i;
    EXPECT_NEAR(a.h[i], b.h[i], 1e-8 * b.h[i]) << "particle " << i;
    EXPECT_NEAR(a.x[i][0], b.x[i][0], 1e-13) << "particle " << i;
    EXPECT_NEAR(a.S[i][0], b.S[i][0], 1e-9) << "particle " << i;
    EXPECT_NEAR(a.eps[i], b.eps[i], 1e-12 * b.eps[i]) << "particle " << i;
    largest_K = std::max(largest_K, a.K[i]);
  }
  EXPECT_GT(largest_K, 0.3);  // the shock's switch is on (0.45): the comparison covers it
}

// Omega_a = 1 - (dh/dN) sum nu dW/dh: compare sum nu dW/dh with a finite difference of N(h).
TEST(Simulation, GradHFactorMatchesFiniteDifferenceOfTheDensitySum) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> jitter(-0.3, 0.3);
  ParticleSet<1> p = lattice_1d(40, 0.0, 1.0, 1.0, 1.0, 1.0);
  for (std::size_t i = 0; i < 40; ++i) p.x[i][0] += jitter(rng) / 40.0;
  Simulation<Switched1D> sim(IdealGasEos{5.0 / 3.0},
                             params_1d(BoundaryKind::Periodic, BoundaryKind::Periodic),
                             std::move(p));
  const ParticleSet<1>& q = sim.particles();
  using Ops = KernelOps<CubicSpline<1>, 1>;
  for (std::size_t a = 5; a < 35; ++a) {
    const auto density = [&](double h) {
      double s = 0.0;
      for (std::size_t b = 0; b < q.size(); ++b)
        s += q.nu[b] * Ops::value(std::abs(q.x[a][0] - q.x[b][0]), h);
      return s;
    };
    const double h = q.h[a];
    const double dndh = (density(h * (1 + 1e-6)) - density(h * (1 - 1e-6))) / (2e-6 * h);
    const double omega = 1.0 + h / q.N[a] * dndh;  // D = 1
    EXPECT_NEAR(q.omega[a], omega, 1e-6) << a;
    EXPECT_NEAR(q.N[a], density(h), 1e-12 * q.N[a]);
    EXPECT_NEAR(h, 1.0 * q.nu[a] / q.N[a], 2.0 * kDensityTolerance * h);
  }
}

template <int D>
void multi_d_step() {
  using P = Physics<D, CubicSpline, IdealGasEos, SwitchedDissipation, true>;
  ParticleSet<D> p;
  const int side = D == 2 ? 12 : 6;
  const std::size_t n = static_cast<std::size_t>(std::pow(side, D));
  p.resize(n, false, true);
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> vel(-0.3, 0.3);
  for (std::size_t i = 0; i < n; ++i) {
    p.x[i] = lattice_test::lattice_site<D>(i, side);
    for (int d = 0; d < D; ++d) p.v[i][d] = vel(rng) / D;
    p.nu[i] = 1.0 / n;
    p.h[i] = 1.3 / side;
    p.N[i] = 1.0;
    p.gamma[i] = 1.0 / std::sqrt(1.0 - p.v[i].squaredNorm());
    p.P[i] = 1.0;
    p.id[i] = static_cast<std::int64_t>(i);
    p.K[i] = 0.0;
  }
  SolverParams s;
  s.eta = 1.3;
  Simulation<P> sim(IdealGasEos{5.0 / 3.0}, s, std::move(p));
  const Totals<D> t0 = sim.totals();
  for (int k = 0; k < 5; ++k) sim.step(1.0);
  const Totals<D> t1 = sim.totals();
  EXPECT_LT((t1.momentum - t0.momentum).norm() / t0.energy, 1e-13);
  EXPECT_LT(std::abs(t1.energy - t0.energy) / t0.energy, 1e-13);
}

TEST(Simulation, TwoAndThreeDimensionsRunTheSameLoops) {
  multi_d_step<2>();
  multi_d_step<3>();
}

// Cold gas (P = 1e-10) next to a pressure of 1e10: the first Euler stages would leave the
// admissible set eps >= sqrt(1 + S^2); the admissibility limit and step halving keep every state
// physical, with no floor needed.
class ColdGasNextToExtremePressure : public ::testing::TestWithParam<const char*> {};

TEST_P(ColdGasNextToExtremePressure, StaysAdmissible) {
  ParticleSet<1> p = lattice_1d(40, 0.0, 1.0, 1.0, 1e-10, 1.0);
  for (std::size_t i = 0; i < 20; ++i) p.P[i] = 1e10;
  SolverParams s = params_1d(BoundaryKind::Wall, BoundaryKind::Wall);
  s.integrator = GetParam();
  Simulation<Switched1D> sim(IdealGasEos{5.0 / 3.0}, s, std::move(p));
  for (int k = 0; k < 40; ++k) sim.step(1.0);
  for (std::size_t i = 0; i < 40; ++i) {
    EXPECT_TRUE(std::isfinite(sim.particles().eps[i]));
    EXPECT_GE(sim.particles().P[i], 0.0);
    EXPECT_GE(sim.particles().eps[i],
              std::sqrt(1.0 + sim.particles().S[i].squaredNorm()) * (1.0 - 1e-14));
  }
  EXPECT_GT(sim.counters().admissibility_limited + sim.counters().rejected, 0);
  EXPECT_EQ(sim.counters().cold_floor, 0);
}

INSTANTIATE_TEST_SUITE_P(Integrators, ColdGasNextToExtremePressure,
                         ::testing::Values("rk3", "leapfrog"));

TEST(Simulation, UnphysicalInitialStateIsRejectedNamingTheParticle) {
  ParticleSet<1> p = lattice_1d(20, 0.0, 1.0, 1.0, 1.0, 1.0);
  p.P[7] = -1.0;
  try {
    Simulation<Switched1D> sim(IdealGasEos{5.0 / 3.0},
                               params_1d(BoundaryKind::Wall, BoundaryKind::Wall), std::move(p));
    FAIL() << "accepted a negative pressure";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("particle 7"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace relsph::solver

namespace relsph::solver {
namespace {

using namespace relsph::solver::sim_test;

// Every sum over neighbours runs in the same order whatever the thread count (a particle's
// sums are its own; reductions are min/max or integer counts), so results are bitwise equal.
TEST(Simulation, ResultsDoNotDependOnTheThreadCount) {
  const auto run = [](int threads, const char* integrator) {
    ParticleSet<1> p = random_flow_1d(300, 11, 0.8);
    SolverParams s = params_1d(BoundaryKind::Periodic, BoundaryKind::Periodic);
    s.threads = threads;
    s.integrator = integrator;
    Simulation<Switched1D> sim(IdealGasEos{5.0 / 3.0}, s, std::move(p));
    for (int k = 0; k < 100; ++k) sim.step(1.0);
    return sim.particles();
  };
  for (const char* integrator : {"rk3", "leapfrog"}) {
    const ParticleSet<1> one = run(1, integrator);
    const ParticleSet<1> two = run(2, integrator);
    ASSERT_EQ(one.n_real, two.n_real);
    for (std::size_t i = 0; i < one.n_real; ++i) {
      EXPECT_EQ(one.x[i][0], two.x[i][0]) << integrator;
      EXPECT_EQ(one.S[i][0], two.S[i][0]) << integrator;
      EXPECT_EQ(one.eps[i], two.eps[i]) << integrator;
      EXPECT_EQ(one.K[i], two.K[i]) << integrator;
    }
  }
}

}  // namespace
}  // namespace relsph::solver

namespace relsph::solver {
namespace {

using namespace relsph::solver::sim_test;

// The same in 2-D and 3-D: the tree's pair lists, the Morton re-ordering and the ghosts of
// edges and corners do not depend on the thread count either.
template <int D>
void multi_d_thread_independence() {
  const auto run = [](int threads) {
    std::mt19937_64 rng(21);
    std::uniform_real_distribution<double> jitter(-0.2, 0.2);
    std::uniform_real_distribution<double> vel(-0.6, 0.6);
    std::uniform_real_distribution<double> pres(0.5, 5.0);
    const int side = D == 2 ? 12 : 7;
    const std::size_t n = static_cast<std::size_t>(std::pow(side, D));
    ParticleSet<D> p;
    p.resize(n, false, true);
    for (std::size_t i = 0; i < n; ++i) {
      p.x[i] = lattice_test::lattice_site<D>(i, side, [&] { return jitter(rng); });
      for (int d = 0; d < D; ++d) p.v[i][d] = vel(rng) / D;
      p.nu[i] = 1.0 / static_cast<double>(n);
      p.N[i] = 1.0;
      p.h[i] = 1.2 / side;
      p.gamma[i] = 1.0 / std::sqrt(1.0 - p.v[i].squaredNorm());
      p.P[i] = pres(rng);
      p.id[i] = static_cast<std::int64_t>(i);
      p.K[i] = 0.0;
    }
    SolverParams s;
    s.eta = 1.2;
    s.threads = threads;
    for (int d = 0; d < D; ++d)
      s.domain.axis[static_cast<std::size_t>(d)] = {0.0, 1.0, BoundaryKind::Periodic,
                                                    BoundaryKind::Periodic};
    s.domain.axis[1] = {0.0, 1.0, BoundaryKind::Wall, BoundaryKind::Wall};
    Simulation<Physics<D, CubicSpline, IdealGasEos, SwitchedDissipation, true>> sim(
        IdealGasEos{5.0 / 3.0}, s, std::move(p));
    for (int k = 0; k < 10; ++k) sim.step(1.0);  // re-ordered along the Morton curve at 0 and 8
    return sim.particles();
  };
  const ParticleSet<D> one = run(1);
  const ParticleSet<D> two = run(2);
  ASSERT_EQ(one.n_real, two.n_real);
  for (std::size_t i = 0; i < one.n_real; ++i) {
    ASSERT_EQ(one.id[i], two.id[i]);
    for (int d = 0; d < D; ++d) {
      EXPECT_EQ(one.x[i][d], two.x[i][d]);
      EXPECT_EQ(one.S[i][d], two.S[i][d]);
    }
    EXPECT_EQ(one.eps[i], two.eps[i]);
    EXPECT_EQ(one.K[i], two.K[i]);
  }
}

TEST(Simulation, MultiDimensionalResultsDoNotDependOnTheThreadCount) {
  multi_d_thread_independence<2>();
  multi_d_thread_independence<3>();
}

}  // namespace
}  // namespace relsph::solver

// The kick-drift-kick leapfrog (Simulation::leapfrog_step): second order in dt, and its stored
// rates follow the particles through re-sorting. Its exact conservation and thread independence
// are tested beside rk3's in test_simulation.cpp.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <random>
#include <set>
#include <vector>

#include "relsph/solver/simulation.hpp"
#include "simulation_fixtures.hpp"

namespace relsph::solver {
namespace {

using namespace relsph::solver::sim_test;

// The leapfrog is second order in dt: a sound wave at a fixed resolution, stepped at three
// Courant numbers, against the same wave stepped at a small one by rk3: the error quarters with
// each halving of dt.
TEST(Simulation, LeapfrogIsSecondOrderInTime) {
  const std::size_t n = 100;
  const auto run = [&](const char* integrator, double cfl) {
    ParticleSet<1> p = lattice_1d(n, 0.0, 1.0, 1.0, 1.0, 1.0);
    for (std::size_t i = 0; i < n; ++i) {
      const double phase = 2.0 * M_PI * p.x[i][0];
      p.v[i][0] = 0.2 * std::sin(phase);
      p.gamma[i] = 1.0 / std::sqrt(1.0 - p.v[i][0] * p.v[i][0]);
      p.P[i] = 1.0 + 0.3 * std::cos(phase);
    }
    SolverParams s = params_1d(BoundaryKind::Periodic, BoundaryKind::Periodic);
    s.integrator = integrator;
    s.cfl = cfl;
    Simulation<Physics<1, CubicSpline, IdealGasEos, NoDissipation, true>> sim(
        IdealGasEos{5.0 / 3.0}, s, std::move(p));
    while (sim.time() < 0.3) sim.step(0.3 - sim.time());
    return sim.particles();
  };
  const ParticleSet<1> exact = run("rk3", 0.02);
  std::vector<double> error;
  for (double cfl : {0.4, 0.2, 0.1}) {
    const ParticleSet<1> p = run("leapfrog", cfl);
    double sum = 0.0;
    for (std::size_t i = 0; i < n; ++i) sum += std::abs(p.S[i][0] - exact.S[i][0]);
    error.push_back(sum / n);
  }
  ASSERT_GT(error[2], 0.0);
  EXPECT_GT(error[0] / error[1], 3.5) << error[0] << " " << error[1];
  EXPECT_GT(error[1] / error[2], 3.5) << error[1] << " " << error[2];
}

// The leapfrog's rates of the last step follow the particles when they are re-ordered: random
// velocities re-sort often, and with unequal baryon numbers a rate kicking the wrong particle
// would show in sum nu S at once.
TEST(Simulation, LeapfrogRatesFollowTheParticleOrder) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> vel(-0.9, 0.9);
  std::uniform_real_distribution<double> pres(0.1, 10.0);
  std::uniform_real_distribution<double> mass(0.2, 1.0);
  ParticleSet<1> p = lattice_1d(200, 0.0, 1.0, 1.0, 1.0, 1.0);
  for (std::size_t i = 0; i < 200; ++i) {
    p.v[i][0] = vel(rng);
    p.gamma[i] = 1.0 / std::sqrt(1.0 - p.v[i][0] * p.v[i][0]);
    p.P[i] = pres(rng);
    p.nu[i] *= mass(rng);
  }
  SolverParams s = params_1d(BoundaryKind::Periodic, BoundaryKind::Periodic);
  s.integrator = "leapfrog";
  s.cfl = 0.5;
  s.dissipation.K_max = 1.0;
  Simulation<Switched1D> sim(IdealGasEos{5.0 / 3.0}, s, std::move(p));
  const Totals<1> t0 = sim.totals();
  for (int k = 0; k < 300; ++k) sim.step(1.0);
  const Totals<1> t1 = sim.totals();
  EXPECT_GT(sim.counters().resorts, 10);
  EXPECT_LT(std::abs(t1.momentum[0] - t0.momentum[0]) / t0.energy, 1e-12);
  EXPECT_LT(std::abs(t1.energy - t0.energy) / t0.energy, 1e-12);
}

// The same, particle by particle: after a leapfrog step the stored rates and signal speeds
// (dS/dt, deps/dt, and v_sig max, min and Courant, which the next step's time step and switch
// read) are keyed by particle id; re-sorting (synchronise) must carry every one of them along.
TEST(Simulation, LeapfrogSignalSpeedsFollowTheParticleOrder) {
  ParticleSet<1> p = random_flow_1d(200, 9, 0.9);
  SolverParams s = params_1d(BoundaryKind::Periodic, BoundaryKind::Periodic);
  s.integrator = "leapfrog";
  s.cfl = 0.5;
  s.dissipation.K_max = 1.0;
  s.courant_speed = CourantSpeed::Flow;  // v_sig relative to the flow is kept per particle
  Simulation<Switched1D> sim(IdealGasEos{5.0 / 3.0}, s, std::move(p));
  struct Rates {
    double dS, deps, vmax, vmin, vcourant;
    bool operator==(const Rates&) const = default;
  };
  const auto by_id = [&] {
    std::map<std::int64_t, Rates> out;
    const ParticleSet<1>& q = sim.particles();
    const Derivatives<1>& r = sim.rates();
    for (std::size_t i = 0; i < q.n_real; ++i) {
      out[q.id[i]] = {r.dS[i][0], r.deps[i], r.vsig_max[i], r.vsig_min[i], r.vsig_courant[i]};
    }
    return out;
  };
  int checked = 0;
  for (int k = 0; k < 200 && checked < 5; ++k) {
    sim.step(1.0);
    const auto before = by_id();
    const std::int64_t resorts = sim.counters().resorts;
    sim.synchronise();
    if (sim.counters().resorts == resorts) continue;
    ++checked;
    const auto after = by_id();
    std::set<double> speeds;
    for (const auto& [id, rates] : before) {
      ASSERT_TRUE(rates == after.at(id)) << "particle id " << id << " after step " << k;
      speeds.insert(rates.vcourant);
    }
    EXPECT_GT(speeds.size(), 100u);  // the speeds differ from particle to particle
  }
  EXPECT_EQ(checked, 5);
}

}  // namespace
}  // namespace relsph::solver

// Individual (block) time steps of the leapfrog: the schedule's tick arithmetic
// (block_schedule.hpp), and the Simulation on it (block_leapfrog.hpp): on one rung it is the
// one-step leapfrog bit for bit (1-D between walls; elsewhere at round-off, see the README); on
// several it is independent of the thread count, its state follows the particles through
// re-sorting, it stays close to the one-step leapfrog where the signal speeds differ by orders
// of magnitude, it redoes a cycle whose last kick fails, and frozen particles move.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

#include "relsph/solver/block_schedule.hpp"
#include "relsph/solver/simulation.hpp"
#include "simulation_fixtures.hpp"

namespace relsph::solver {
namespace {

using namespace relsph::solver::sim_test;
using Tick = BlockSchedule::Tick;
constexpr Tick kCycle = BlockSchedule::kCycleTicks;

TEST(BlockSchedule, StepsAndTimesAreExactPowersOfTwo) {
  BlockSchedule s;
  s.start_cycle(0.3, 0.1, 4);
  EXPECT_EQ(s.time_of(kCycle), 0.3 + 0.1);
  EXPECT_EQ(s.duration(kCycle), 0.1);
  EXPECT_EQ(s.step_of_rung(3), std::ldexp(0.1, -3));
  EXPECT_EQ(s.duration(BlockSchedule::ticks_of_rung(5)), s.step_of_rung(5));
  EXPECT_EQ(s.next_event(), kCycle);
  EXPECT_THROW(s.start_cycle(0.0, 0.0, 1), std::logic_error);
}

TEST(BlockSchedule, RungForIsTheFinestStepNotAboveTheLimit) {
  BlockSchedule s;
  s.start_cycle(0.0, 1.0, 1);
  EXPECT_EQ(s.rung_for(1.0), 0);
  EXPECT_EQ(s.rung_for(5.0), 0);
  EXPECT_EQ(s.rung_for(std::numeric_limits<double>::infinity()), 0);
  EXPECT_EQ(s.rung_for(0.999), 1);
  EXPECT_EQ(s.rung_for(0.5), 1);
  EXPECT_EQ(s.rung_for(std::nextafter(0.5, 0.0)), 2);
  EXPECT_EQ(s.rung_for(std::ldexp(1.0, -17) * 1.5), 17);
  EXPECT_EQ(s.rung_for(std::ldexp(1.0, -BlockSchedule::kMaxRung)), BlockSchedule::kMaxRung);
  EXPECT_THROW(s.rung_for(std::ldexp(1.0, -BlockSchedule::kMaxRung - 1)), NumericalError);
}

TEST(BlockSchedule, StepsStartOnlyOnTheirOwnGrid) {
  EXPECT_EQ(BlockSchedule::coarsest_rung_at(0), 0);
  EXPECT_EQ(BlockSchedule::coarsest_rung_at(kCycle), 0);
  EXPECT_EQ(BlockSchedule::coarsest_rung_at(kCycle / 2), 1);
  EXPECT_EQ(BlockSchedule::coarsest_rung_at(3 * (kCycle / 8)), 3);
  EXPECT_EQ(BlockSchedule::coarsest_rung_at(1), BlockSchedule::kMaxRung);
  EXPECT_EQ(BlockSchedule::next_on_grid(kCycle / 8, 2), kCycle / 4);
  EXPECT_EQ(BlockSchedule::next_on_grid(kCycle / 4, 2), kCycle / 2);

  BlockSchedule s;
  s.start_cycle(0.0, 1.0, 2);
  s.begin_step(0, 3);  // both at tick 0: any rung fits
  s.begin_step(1, 0);
  EXPECT_EQ(s.next_event(), kCycle / 8);
  s.advance_to(kCycle / 8);
  EXPECT_THROW(s.begin_step(0, 2), std::logic_error);  // tick 1/8 is not on rung 2's grid
  s.begin_step(0, 3);
  EXPECT_EQ(s.step_end(0), kCycle / 4);
  EXPECT_EQ(s.elapsed(1, kCycle / 8), 0.125);
}

// The limiter's wake-up: a neighbour now on rung 3 cuts a rung-0 step at the next tick of rung
// 2's grid; a neighbour at most kRungGap finer leaves it alone.
TEST(BlockSchedule, WakeCutsACoarseStepAtTheNextTickOfTheGrid) {
  BlockSchedule s;
  s.start_cycle(0.0, 1.0, 1);
  s.begin_step(0, 0);
  s.advance_to(kCycle / 8);
  EXPECT_FALSE(s.wake(0, BlockSchedule::kRungGap));
  EXPECT_EQ(s.step_end(0), kCycle);
  EXPECT_TRUE(s.wake(0, 3));
  EXPECT_EQ(s.step_end(0), kCycle / 4);
  EXPECT_EQ(s.kick_dt(0), 1.0);  // the last kick corrects the longer first half kick
  EXPECT_FALSE(s.wake(0, 3));    // already ends there
}

// A blast in a box with walls: pressure 1000 against 0.01, so that the signal speeds (and the
// particles' own step limits) differ by a large factor across the shell.
ParticleSet<1> blast(std::size_t n) {
  ParticleSet<1> p = lattice_1d(n, 0.0, 1.0, 1.0, 0.01, 1.0);
  for (std::size_t i = 0; i < n / 2; ++i) p.P[i] = 1000.0;
  for (std::size_t i = 0; i < n; ++i) p.K[i] = 0.0;
  return p;
}

SolverParams blast_params(int levels, int threads = 1) {
  SolverParams s = params_1d(BoundaryKind::Wall, BoundaryKind::Wall);
  s.integrator = "leapfrog";
  s.cfl = 1.0;
  s.courant_speed = CourantSpeed::Flow;
  s.block_levels = levels;
  s.block_cfl = levels > 0 ? 0.25 : 0.0;
  s.threads = threads;
  s.dissipation.K_max = 1.2;
  s.dissipation.reconstruction = SlopeLimiter::VanLeer;
  return s;
}

ParticleSet<1> run_to(Simulation<Switched1D>& sim, double t_end) {
  while (t_end - sim.time() > 1e-14) sim.step(t_end - sim.time());
  EXPECT_TRUE(sim.synchronised());
  sim.synchronise();
  return sim.particles();
}

TEST(BlockSteps, OnOneRungTheyAreTheOneStepLeapfrogBitForBit) {
  Simulation<Switched1D> uniform(IdealGasEos{5.0 / 3.0}, blast_params(-1), blast(200));
  Simulation<Switched1D> block(IdealGasEos{5.0 / 3.0}, blast_params(0), blast(200));
  const ParticleSet<1> a = run_to(uniform, 0.1);
  const ParticleSet<1> b = run_to(block, 0.1);
  EXPECT_EQ(uniform.steps(), block.steps());
  for (std::size_t i = 0; i < a.n_real; ++i) {
    ASSERT_EQ(a.x[i][0], b.x[i][0]) << i;
    ASSERT_EQ(a.S[i][0], b.S[i][0]) << i;
    ASSERT_EQ(a.eps[i], b.eps[i]) << i;
    ASSERT_EQ(a.K[i], b.K[i]) << i;
  }
}

TEST(BlockSteps, SaveParticleStepsAndStayCloseToTheOneStepLeapfrog) {
  Simulation<Switched1D> uniform(IdealGasEos{5.0 / 3.0}, blast_params(-1), blast(400));
  Simulation<Switched1D> block(IdealGasEos{5.0 / 3.0}, blast_params(3), blast(400));
  const ParticleSet<1> a = run_to(uniform, 0.2);
  const ParticleSet<1> b = run_to(block, 0.2);
  const double one_step_updates = 400.0 * static_cast<double>(uniform.steps());
  EXPECT_GT(block.counters().particle_steps, 0);
  EXPECT_LT(static_cast<double>(block.counters().particle_steps), 0.6 * one_step_updates);
  // The densities differ by 1.1 % (mean |N_block - N_one-step| / mean N), a scheme whose block
  // state is mixed up by 20 % and more.
  double diff = 0.0;
  double total = 0.0;
  for (std::size_t i = 0; i < a.n_real; ++i) {
    diff += std::abs(a.N[i] - b.N[i]);
    total += a.N[i];
  }
  EXPECT_LT(diff / total, 2e-2);
  // Sum nu eps is no longer an exact invariant (the partners of a pair kick at different times):
  // it differs from the one-step run (which keeps it to round-off) by 1.1e-5 relative here.
  EXPECT_LT(std::abs(block.totals().energy - uniform.totals().energy) / uniform.totals().energy,
            3e-5);
  EXPECT_THROW(
      {
        Simulation<Switched1D> mid(IdealGasEos{5.0 / 3.0}, blast_params(3), blast(400));
        for (int k = 0; k < 200 && mid.synchronised(); ++k) mid.step(1.0);
        ASSERT_FALSE(mid.synchronised());
        mid.synchronise();
      },
      std::logic_error);
}

TEST(BlockSteps, DoNotDependOnTheThreadCount) {
  Simulation<Switched1D> one(IdealGasEos{5.0 / 3.0}, blast_params(3, 1), blast(300));
  Simulation<Switched1D> two(IdealGasEos{5.0 / 3.0}, blast_params(3, 2), blast(300));
  const ParticleSet<1> a = run_to(one, 0.1);
  const ParticleSet<1> b = run_to(two, 0.1);
  EXPECT_EQ(one.steps(), two.steps());
  for (std::size_t i = 0; i < a.n_real; ++i) {
    ASSERT_EQ(a.x[i][0], b.x[i][0]) << i;
    ASSERT_EQ(a.S[i][0], b.S[i][0]) << i;
    ASSERT_EQ(a.eps[i], b.eps[i]) << i;
  }
}

// Random velocities re-sort the particles often; the block state (step starts, half kicks,
// drift velocities, ticks) must follow them: without it the run fails within a few events.
// Shocks everywhere (pressures 1e-3 to 1e3, |v| up to 0.9) and rungs 4 apart make the sums drift:
// sum nu S by 1.9e-4 and sum nu eps by 4.3e-4 of the energy over the run (3e-16 on one rung).
TEST(BlockSteps, TheirStateFollowsTheParticleOrder) {
  ParticleSet<1> p = random_flow_1d(200, 5, 0.9);
  for (std::size_t i = 0; i < 200; ++i) p.P[i] *= i < 100 ? 100.0 : 0.01;
  SolverParams s = params_1d(BoundaryKind::Periodic, BoundaryKind::Periodic);
  s.integrator = "leapfrog";
  s.cfl = 0.5;
  s.block_levels = 4;
  s.block_cfl = 0.25;
  s.dissipation.K_max = 1.0;
  Simulation<Switched1D> sim(IdealGasEos{5.0 / 3.0}, s, std::move(p));
  const Totals<1> t0 = sim.totals();
  run_to(sim, 0.3);
  const Totals<1> t1 = sim.totals();
  EXPECT_GT(sim.counters().resorts, 10);
  EXPECT_LT(static_cast<double>(sim.counters().particle_steps), 0.8 * 200.0 * sim.steps());
  EXPECT_LT(std::abs(t1.momentum[0] - t0.momentum[0]) / t0.energy, 1e-3);
  EXPECT_LT(std::abs(t1.energy - t0.energy) / t0.energy, 1e-3);
}

// A cycle whose last kick leaves the admissible set is redone from its start with every
// particle's limit halved. No physical set-up tried reaches it (the admissibility limit keeps
// half of each particle's thermal excess: cold gas next to P = 1e10 or 1e14, random flows with
// |v| up to 0.99 and pressures over 12 decades, C_cfl up to 3), so the test makes one last kick
// fail: the run goes on from the restored state (with the neighbour lists of the restored
// particles and ghosts) to the same physics.
TEST(BlockSteps, ACycleWhoseLastKickFailsIsRedone) {
  Simulation<Switched1D> plain(IdealGasEos{5.0 / 3.0}, blast_params(3), blast(200));
  Simulation<Switched1D> redone(IdealGasEos{5.0 / 3.0}, blast_params(3), blast(200));
  for (int k = 0; k < 5; ++k) redone.step(1.0);
  ASSERT_FALSE(redone.synchronised());
  const long events = redone.steps();
  redone.fail_next_step_for_testing();
  EXPECT_EQ(redone.step(1.0), 0.0);
  EXPECT_TRUE(redone.synchronised());
  EXPECT_LT(redone.steps(), events);  // back at the cycle's start
  EXPECT_EQ(redone.counters().rejected, 1);
  const ParticleSet<1> a = run_to(plain, 0.05);
  const ParticleSet<1> b = run_to(redone, 0.05);
  double diff = 0.0;
  double total = 0.0;
  for (std::size_t i = 0; i < a.n_real; ++i) {
    diff += std::abs(a.N[i] - b.N[i]);
    total += a.N[i];
  }
  // 1.3 %: the redone cycle takes halved steps, and the early blast differs by as much between
  // any two valid step sequences (block against one step, above: 1.1 %).
  EXPECT_LT(diff / total, 3e-2);
  EXPECT_EQ(plain.counters().rejected, 0);
}

// Frozen particles move with their given velocity, as in the one-step schemes (a piston).
TEST(BlockSteps, FrozenParticlesMoveWithTheirVelocity) {
  ParticleSet<1> p = lattice_1d(200, 0.0, 1.0, 1.0, 1.0, 1.0);
  for (std::size_t i = 0; i < 100; ++i) p.P[i] = 100.0;
  for (std::size_t i = 0; i < 6; ++i) {
    p.frozen[i] = 1;
    p.v[i][0] = 0.5;
    p.gamma[i] = 1.0 / std::sqrt(0.75);
  }
  std::vector<double> x0(6);
  for (std::size_t i = 0; i < 6; ++i) x0[i] = p.x[i][0];
  SolverParams s = params_1d(BoundaryKind::Open, BoundaryKind::Wall);
  s.integrator = "leapfrog";
  s.block_levels = 3;
  Simulation<Switched1D> sim(IdealGasEos{5.0 / 3.0}, s, std::move(p));
  const ParticleSet<1> end = run_to(sim, 0.05);
  for (std::size_t i = 0; i < 6; ++i) EXPECT_NEAR(end.x[i][0], x0[i] + 0.5 * 0.05, 1e-14) << i;
}

}  // namespace
}  // namespace relsph::solver

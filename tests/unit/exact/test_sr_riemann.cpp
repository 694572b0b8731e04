// Tests of the exact SR Riemann solver (exact/sr_riemann.hpp) against published star states,
// the jump conditions, the rarefaction invariants, symmetry, the Newtonian limit, vacuum and
// extreme Lorentz factors and pressure ratios.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <vector>

#include "relsph/exact/error.hpp"
#include "relsph/exact/sr_riemann.hpp"
#include "riemann_checks.hpp"

namespace relsph::exact {
namespace {

using testing::mirrored;
using testing::rankine_hugoniot_residual;

std::shared_ptr<const Eos> ideal(double gamma) { return std::make_shared<IdealGas>(gamma); }

double rel(double a, double b) { return std::abs(a - b) / std::abs(b); }

// SPEC.md §5: scene 3 (P_R = 1e-6 and 2/3 1e-6), scene 4, relativistic Sod.
TEST(SrRiemann, MildShockTubeStarStateMatchesPublishedDigits) {
  const RiemannSolver rs(ideal(5.0 / 3.0), PrimitiveState{10.0, 40.0 / 3.0, 0.0},
                         PrimitiveState{1.0, 1e-6, 0.0});
  EXPECT_EQ(rs.pattern(), "RS");
  EXPECT_LT(rel(rs.star().p, 1.447945), 0.5e-6);
  EXPECT_LT(rel(rs.star().vx, 0.7140207), 0.5e-7 / 0.714);
  EXPECT_LT(rel(rs.star().rho_left, 2.639296), 0.5e-6 / 2.64);
  EXPECT_LT(rel(rs.star().rho_right, 5.070776), 0.5e-6 / 5.07);
  EXPECT_LT(rel(rs.right_wave().speed, 0.828398), 0.5e-6 / 0.83);

  const RiemannSolver rs23(ideal(5.0 / 3.0), PrimitiveState{10.0, 40.0 / 3.0, 0.0},
                           PrimitiveState{1.0, 2.0 / 3.0 * 1e-6, 0.0});
  EXPECT_LT(rel(rs23.star().rho_right, 5.070782), 0.5e-6 / 5.07);
}

TEST(SrRiemann, StrongBlastStarStateMatchesPublishedDigits) {
  const RiemannSolver rs(ideal(5.0 / 3.0), PrimitiveState{1.0, 1000.0, 0.0},
                         PrimitiveState{1.0, 0.01, 0.0});
  EXPECT_EQ(rs.pattern(), "RS");
  EXPECT_LT(rel(rs.star().p, 18.59708), 0.5e-5 / 18.6);
  EXPECT_LT(rel(rs.star().vx, 0.9604096), 0.5e-7 / 0.96);
  EXPECT_LT(rel(rs.star().rho_left, 0.09155179), 0.5e-8 / 0.0916);
  EXPECT_LT(rel(rs.star().rho_right, 10.41558), 0.5e-5 / 10.4);
  EXPECT_LT(rel(rs.right_wave().speed, 0.9868043), 0.5e-7 / 0.987);
  // The often-quoted post-shock compression 10.75 is wrong (SPEC.md §5).
  EXPECT_GT(std::abs(rs.star().rho_right - 10.75), 0.3);
}

TEST(SrRiemann, RelativisticSodPressureToOnePartInTenToTheNine) {
  const RiemannSolver rs(ideal(5.0 / 3.0), PrimitiveState{1.0, 1.0, 0.0},
                         PrimitiveState{0.125, 0.1, 0.0});
  EXPECT_LT(rel(rs.star().p, 0.3089099552), 1e-9);
}

// Pons, Marti & Mueller (2000) Table 1 (3 significant figures): the blast wave with tangential
// velocities. The table's rho_R* of the (0, 0.99) row (43.6) is inconsistent with its own p*, v*
// and shock speed (mass flux across the shock gives 23.6), so that entry is not compared.
TEST(SrRiemann, TangentialVelocityBlastMatchesPonsMartiMuellerTable) {
  struct Row {
    double vt_l, vt_r, rho_l, rho_r, p, vx, vs, head, tail;
  };
  const std::vector<Row> rows = {
      {0.00, 0.00, 9.16e-2, 1.04e+1, 1.86e+1, 0.960, 0.987, -0.816, +0.668},
      {0.00, 0.90, 1.51e-1, 1.46e+1, 4.28e+1, 0.913, 0.973, -0.816, +0.379},
      {0.00, 0.99, 2.89e-1, 0.0, 1.27e+2, 0.767, 0.927, -0.816, -0.132},
      {0.90, 0.00, 5.83e-3, 3.44e+0, 1.89e-1, 0.328, 0.452, -0.525, +0.308},
      {0.90, 0.90, 1.49e-2, 4.46e+0, 9.04e-1, 0.319, 0.445, -0.525, +0.282},
      {0.90, 0.99, 5.72e-2, 7.83e+0, 8.48e+0, 0.292, 0.484, -0.525, +0.197},
      {0.99, 0.00, 1.99e-3, 1.91e+0, 3.16e-2, 0.099, 0.208, -0.196, +0.096},
      {0.99, 0.90, 3.80e-3, 2.90e+0, 9.27e-2, 0.098, 0.153, -0.196, +0.094},
      {0.99, 0.99, 1.29e-2, 4.29e+0, 7.06e-1, 0.095, 0.140, -0.196, +0.085},
  };
  for (const Row& r : rows) {
    SCOPED_TRACE(::testing::Message() << "vt_L = " << r.vt_l << ", vt_R = " << r.vt_r);
    const RiemannSolver rs(ideal(5.0 / 3.0), PrimitiveState{1.0, 1000.0, 0.0, r.vt_l},
                           PrimitiveState{1.0, 0.01, 0.0, r.vt_r});
    ASSERT_EQ(rs.pattern(), "RS");
    const auto three_digits = [](double got, double want) {
      return std::abs(got - want) <= 0.51e-2 * std::abs(want) + 0.5e-3;
    };
    EXPECT_TRUE(three_digits(rs.star().p, r.p)) << rs.star().p;
    EXPECT_TRUE(three_digits(rs.star().vx, r.vx)) << rs.star().vx;
    EXPECT_TRUE(three_digits(rs.star().rho_left, r.rho_l)) << rs.star().rho_left;
    if (r.rho_r > 0.0) {
      EXPECT_TRUE(three_digits(rs.star().rho_right, r.rho_r)) << rs.star().rho_right;
    }
    EXPECT_TRUE(three_digits(rs.right_wave().speed, r.vs)) << rs.right_wave().speed;
    EXPECT_TRUE(three_digits(rs.left_wave().head, r.head)) << rs.left_wave().head;
    EXPECT_TRUE(three_digits(rs.left_wave().tail, r.tail)) << rs.left_wave().tail;
  }
}

struct Case {
  const char* name;
  double gamma;
  FlowState left;
  FlowState right;
};

FlowState prim(double rho, double p, double vx, double vt = 0.0) {
  return FlowState::from_primitive({rho, p, vx, vt});
}

std::vector<Case> jump_cases() {
  return {
      {"mild", 5.0 / 3.0, prim(10, 40.0 / 3.0, 0), prim(1, 1e-6, 0)},
      {"blast", 5.0 / 3.0, prim(1, 1000, 0), prim(1, 0.01, 0)},
      {"blast_vt", 5.0 / 3.0, prim(1, 1000, 0, 0.9), prim(1, 0.01, 0, 0.99)},
      {"mb1", 4.0 / 3.0, prim(1, 1, 0.9), prim(1, 10, 0)},
      {"mb2", 5.0 / 3.0, prim(1, 10, -0.6), prim(10, 20, 0.5)},
      {"colliding", 4.0 / 3.0, prim(1, 1e-3, 0.9), prim(1, 1e-3, -0.9)},
      {"colliding_vt", 5.0 / 3.0, prim(1, 1, 0.5, 0.5), prim(2, 0.3, -0.7, -0.2)},
      {"sod_gamma14", 1.4, prim(1, 1, 0), prim(0.125, 0.1, 0)},
      {"weak", 1.4, prim(1, 1, 0), prim(1, 0.999999, 0)},
      {"w1e6_into_rest", 4.0 / 3.0, FlowState::with_lorentz_factor(1, 1e-4, 1e6, +1),
       prim(1, 1e-4, 0)},
      {"w1e6_wall", 4.0 / 3.0, FlowState::with_lorentz_factor(1, 1e-8, 1e6, +1),
       FlowState::with_lorentz_factor(1, 1e-8, 1e6, -1)},
      {"pressure_ratio_1e10", 5.0 / 3.0, prim(1, 1e4, 0), prim(1, 1e-6, 0)},
      {"cold_right", 5.0 / 3.0, prim(1, 1, 0), prim(1, 0.0, 0)},
  };
}

// [F] = V [U] across every shock, to 1e-10 relative, including W = 1e6 and p ratios 1e10.
TEST(SrRiemann, ShocksSatisfyRankineHugoniot) {
  for (const Case& c : jump_cases()) {
    SCOPED_TRACE(c.name);
    const auto eos = ideal(c.gamma);
    const RiemannSolver rs(eos, c.left, c.right);
    ASSERT_TRUE(std::isfinite(rs.star().p));
    const FlowState states[2] = {c.left, c.right};
    const Wave waves[2] = {rs.left_wave(), rs.right_wave()};
    for (int k = 0; k < 2; ++k) {
      if (waves[k].kind != WaveKind::Shock) continue;
      const FlowState star = rs.wave_curve(k, rs.star().p);
      EXPECT_LT(rankine_hugoniot_residual(*eos, states[k], star, waves[k].speed), 1e-10);
    }
  }
}

TEST(SrRiemann, ShocksSatisfyRankineHugoniotForTaubMathews) {
  const auto eos = std::make_shared<TaubMathews>();
  for (const Case& c : jump_cases()) {
    SCOPED_TRACE(c.name);
    const RiemannSolver rs(eos, c.left, c.right);
    const FlowState states[2] = {c.left, c.right};
    const Wave waves[2] = {rs.left_wave(), rs.right_wave()};
    for (int k = 0; k < 2; ++k) {
      if (waves[k].kind != WaveKind::Shock) continue;
      const FlowState star = rs.wave_curve(k, rs.star().p);
      EXPECT_LT(rankine_hugoniot_residual(*eos, states[k], star, waves[k].speed), 1e-10);
    }
  }
}

// Pressure and normal velocity are continuous at the contact: the two wave curves meet at p*.
TEST(SrRiemann, ContactHasContinuousPressureAndVelocity) {
  for (const Case& c : jump_cases()) {
    SCOPED_TRACE(c.name);
    const RiemannSolver rs(ideal(c.gamma), c.left, c.right);
    const FlowState l = rs.wave_curve(0, rs.star().p);
    const FlowState r = rs.wave_curve(1, rs.star().p);
    EXPECT_LT(std::abs(l.rapidity - r.rapidity), 1e-12 * std::max(1.0, std::abs(l.rapidity)));
    const SampledState just_left = rs.sample(std::tanh(rs.star().rapidity - 1e-9));
    const SampledState just_right = rs.sample(std::tanh(rs.star().rapidity + 1e-9));
    EXPECT_LT(std::abs(just_left.p - just_right.p), 1e-12 * rs.star().p);
  }
}

// Across a fan with no tangential motion the invariant facing the fan is constant:
// J+ = phi + I across a left fan, J- = phi - I across a right fan; entropy (p / rho^Gamma) and
// h W vt are constant across every fan.
TEST(SrRiemann, RarefactionsConserveRiemannInvariantsAndEntropy) {
  const double gamma = 5.0 / 3.0;
  const auto eos = ideal(gamma);
  const RiemannSolver rs(eos, PrimitiveState{1.0, 1000.0, 0.0}, PrimitiveState{1.0, 0.01, 0.0});
  const RiemannSolver rr(eos, PrimitiveState{1.0, 1.0, -0.5}, PrimitiveState{1.0, 1.0, 0.5});
  const auto check_fan = [&](const RiemannSolver& s, int side) {
    const Wave& w = side == 0 ? s.left_wave() : s.right_wave();
    ASSERT_EQ(w.kind, WaveKind::Rarefaction);
    const FlowState& a = side == 0 ? s.left_state() : s.right_state();
    const double sign = side == 0 ? +1.0 : -1.0;
    const double j_a = a.rapidity + sign * eos->riemann_invariant_integral(a.rho, a.p);
    const double entropy_a = a.p / std::pow(a.rho, gamma);
    for (int i = 1; i < 20; ++i) {
      const double chi = w.head_rapidity + (w.tail_rapidity - w.head_rapidity) * i / 20.0;
      const SampledState q = s.sample(std::tanh(chi));
      const double j = std::atanh(q.vx) + sign * eos->riemann_invariant_integral(q.rho, q.p);
      EXPECT_LT(std::abs(j - j_a), 1e-10 * std::max(1.0, std::abs(j_a)));
      EXPECT_LT(rel(q.p / std::pow(q.rho, gamma), entropy_a), 1e-12);
    }
  };
  check_fan(rs, 0);
  check_fan(rr, 0);
  check_fan(rr, 1);
}

// With tangential velocities there is no closed form; check the sampled fan against the
// conservation laws themselves: a self-similar solution U(xi) satisfies -xi U' + F' = 0.
TEST(SrRiemann, TangentialFansSolveTheSelfSimilarEquations) {
  const auto eos = ideal(5.0 / 3.0);
  const RiemannSolver rs(eos, PrimitiveState{1.0, 1000.0, 0.0, 0.9},
                         PrimitiveState{1.0, 0.01, 0.0, 0.99});
  const Wave& w = rs.left_wave();
  ASSERT_EQ(w.kind, WaveKind::Rarefaction);
  const auto state_at = [&](double xi) {
    const SampledState q = rs.sample(xi);
    return FlowState::from_primitive({q.rho, q.p, q.vx, q.vt});
  };
  for (int i = 1; i < 10; ++i) {
    const double xi = w.head + (w.tail - w.head) * i / 10.0;
    const double d = 1e-3 * (w.tail - w.head);
    // Fourth-order central differences.
    const auto derivative = [&](auto f, int k) {
      return (-f(state_at(xi + 2 * d))[k] + 8 * f(state_at(xi + d))[k] -
              8 * f(state_at(xi - d))[k] + f(state_at(xi - 2 * d))[k]) /
             (12 * d);
    };
    const auto u = [&](const FlowState& s) { return testing::conserved(*eos, s); };
    const auto f = [&](const FlowState& s) { return testing::flux(*eos, s); };
    for (int k = 0; k < 4; ++k) {
      const double du = derivative(u, k);
      const double df = derivative(f, k);
      const double scale = std::abs(xi * du) + std::abs(df);
      EXPECT_LT(std::abs(-xi * du + df), 1e-7 * scale + 1e-12) << "law " << k << " xi " << xi;
    }
    // h W vt is invariant across the fan.
    const FlowState q = state_at(xi);
    const FlowState a = rs.left_state();
    EXPECT_LT(rel(eos->enthalpy(q.rho, q.p) * q.ut, eos->enthalpy(a.rho, a.p) * a.ut), 1e-12);
  }
}

TEST(SrRiemann, SamplingIsContinuousAtFanEdges) {
  const RiemannSolver rs(ideal(5.0 / 3.0), PrimitiveState{1.0, 1000.0, 0.0, 0.9},
                         PrimitiveState{1.0, 0.01, 0.0, 0.9});
  const Wave& w = rs.left_wave();
  const double eps = 1e-10;
  for (double edge : {w.head_rapidity, w.tail_rapidity}) {
    const SampledState a = rs.sample(std::tanh(edge - eps));
    const SampledState b = rs.sample(std::tanh(edge + eps));
    EXPECT_LT(rel(a.rho, b.rho), 1e-8);
    EXPECT_LT(rel(a.p, b.p), 1e-8);
    EXPECT_LT(std::abs(a.vx - b.vx), 1e-8);
    EXPECT_LT(std::abs(a.vt - b.vt), 1e-8);
  }
}

// Swapping and mirroring the states mirrors the solution.
TEST(SrRiemann, MirroredProblemGivesMirroredSolution) {
  for (const Case& c : jump_cases()) {
    SCOPED_TRACE(c.name);
    const auto eos = ideal(c.gamma);
    const RiemannSolver a(eos, c.left, c.right);
    const RiemannSolver b(eos, mirrored(c.right), mirrored(c.left));
    EXPECT_LT(rel(b.star().p, a.star().p), 1e-13);
    EXPECT_LT(std::abs(b.star().rapidity + a.star().rapidity), 1e-12);
    EXPECT_LT(rel(b.star().rho_left, a.star().rho_right), 1e-12);
    const std::string pattern = a.pattern();
    EXPECT_EQ(std::string(pattern.rbegin(), pattern.rend()), b.pattern());
    for (double xi : {-0.95, -0.6, -0.2, 0.1, 0.45, 0.8, 0.97}) {
      const SampledState qa = a.sample(xi);
      const SampledState qb = b.sample(-xi);
      EXPECT_LT(std::abs(qa.rho - qb.rho), 1e-11 * std::max(1.0, qa.rho)) << xi;
      EXPECT_LT(std::abs(qa.vx + qb.vx), 1e-11) << xi;
    }
  }
}

// Classical exact Riemann solver (Toro, ch. 4) written independently for the limit test.
struct NewtonianStar {
  double p, u;
};
NewtonianStar newtonian_star(double g, double rl, double pl, double ul, double rr, double pr,
                             double ur) {
  const auto branch = [g](double p, double rk, double pk, double& df) {
    const double ck = std::sqrt(g * pk / rk);
    if (p > pk) {
      const double ak = 2.0 / ((g + 1.0) * rk);
      const double bk = (g - 1.0) / (g + 1.0) * pk;
      const double q = std::sqrt(ak / (p + bk));
      df = q * (1.0 - 0.5 * (p - pk) / (p + bk));
      return (p - pk) * q;
    }
    const double e = (g - 1.0) / (2.0 * g);
    df = 1.0 / (rk * ck) * std::pow(p / pk, -(g + 1.0) / (2.0 * g));
    return 2.0 * ck / (g - 1.0) * (std::pow(p / pk, e) - 1.0);
  };
  double p = 0.5 * (pl + pr);
  for (int it = 0; it < 100; ++it) {
    double dl = 0.0;
    double dr = 0.0;
    const double f = branch(p, rl, pl, dl) + branch(p, rr, pr, dr) + (ur - ul);
    const double step = f / (dl + dr);
    p = std::max(p - step, 1e-3 * p);
    if (std::abs(step) < 1e-15 * p) break;
  }
  double dl = 0.0;
  double dr = 0.0;
  const double u = 0.5 * (ul + ur) + 0.5 * (branch(p, rr, pr, dr) - branch(p, rl, pl, dl));
  return {p, u};
}

// At p/rho ~ eps^2 and v ~ eps the relativistic solution tends to the classical one.
TEST(SrRiemann, NewtonianLimitApproachesClassicalSolution) {
  const double g = 1.4;
  const NewtonianStar classical = newtonian_star(g, 1.0, 1.0, 0.1, 0.125, 0.1, -0.2);
  double previous_error = 1.0;
  for (double eps : {1e-2, 1e-3, 1e-4}) {
    const RiemannSolver rs(ideal(g), PrimitiveState{1.0, eps * eps, 0.1 * eps},
                           PrimitiveState{0.125, 0.1 * eps * eps, -0.2 * eps});
    const double err_p = rel(rs.star().p / (eps * eps), classical.p);
    const double err_u = rel(rs.star().vx / eps, classical.u);
    const double err = std::max(err_p, err_u);
    EXPECT_LT(err, 3.0 * eps * eps) << "eps " << eps;  // relativistic corrections are O(v^2, p/rho)
    EXPECT_LT(err, previous_error);
    previous_error = err;
  }
}

TEST(SrRiemann, VacuumIsDetectedAndSampled) {
  const double gamma = 5.0 / 3.0;
  const auto eos = ideal(gamma);
  const RiemannSolver rs(eos, PrimitiveState{1.0, 0.01, -0.9}, PrimitiveState{1.0, 0.01, 0.9});
  ASSERT_TRUE(rs.vacuum());
  EXPECT_EQ(rs.pattern(), "RVR");
  // Vacuum edges: phi_a ± I(rho_a, p_a) (the rarefaction spends all its invariant).
  const double i_a = eos->riemann_invariant_integral(1.0, 0.01);
  EXPECT_LT(std::abs(std::atanh(rs.vacuum_left_edge()) - (std::atanh(-0.9) + i_a)), 1e-12);
  EXPECT_LT(std::abs(std::atanh(rs.vacuum_right_edge()) - (std::atanh(0.9) - i_a)), 1e-12);
  const SampledState mid = rs.sample(0.0);
  EXPECT_EQ(mid.rho, 0.0);
  EXPECT_EQ(mid.p, 0.0);
  // Density falls continuously to zero at the edge of the fan.
  const SampledState near = rs.sample(std::tanh(std::atanh(rs.vacuum_left_edge()) - 1e-6));
  EXPECT_GT(near.rho, 0.0);
  EXPECT_LT(near.rho, 1e-5);
  const SampledState outside = rs.sample(-0.999);
  EXPECT_DOUBLE_EQ(outside.rho, 1.0);
}

TEST(SrRiemann, VacuumWithTangentialVelocityUsesTheFullRarefactionIntegral) {
  const auto eos = ideal(5.0 / 3.0);
  const RiemannSolver rs(eos, PrimitiveState{1.0, 0.01, -0.8, 0.5},
                         PrimitiveState{1.0, 0.01, 0.8, 0.5});
  ASSERT_TRUE(rs.vacuum());
  // Tangential motion slows the normal expansion: the vacuum edge lies inside the vt = 0 one.
  const RiemannSolver plain(eos, PrimitiveState{1.0, 0.01, -0.8}, PrimitiveState{1.0, 0.01, 0.8});
  ASSERT_TRUE(plain.vacuum());
  EXPECT_LT(std::atanh(rs.vacuum_left_edge()) - std::atanh(-0.8),
            std::atanh(plain.vacuum_left_edge()) - std::atanh(-0.8));
  const SampledState mid = rs.sample(0.0);
  EXPECT_EQ(mid.rho, 0.0);
}

// W = 1e6 inflows and pressure ratios of 1e10 give finite states that satisfy the jump
// conditions (ShocksSatisfyRankineHugoniot); here: the wall collision of two cold W = 1e6 streams
// against the analytic strong-shock state, and monotone behaviour of p* with the ratio.
TEST(SrRiemann, ExtremeLorentzFactorsAndPressureRatios) {
  const double gamma = 4.0 / 3.0;
  for (double w : {1e2, 1e4, 1e6}) {
    SCOPED_TRACE(w);
    const RiemannSolver rs(ideal(gamma), FlowState::with_lorentz_factor(1.0, 0.0, w, +1),
                           FlowState::with_lorentz_factor(1.0, 0.0, w, -1));
    EXPECT_EQ(rs.pattern(), "SS");
    // Cold inflow: n2 = n1 (Gamma W + 1)/(Gamma - 1), p2 = (Gamma - 1) n2 (W - 1).
    const double n2 = (gamma * w + 1.0) / (gamma - 1.0);
    EXPECT_LT(rel(rs.star().rho_left, n2), 1e-12);
    EXPECT_LT(rel(rs.star().p, (gamma - 1.0) * n2 * (w - 1.0)), 1e-12);
    EXPECT_LT(std::abs(rs.star().vx), 1e-15);
  }
  double previous = 0.0;
  for (double ratio : {1e2, 1e4, 1e6, 1e8, 1e10}) {
    const RiemannSolver rs(ideal(5.0 / 3.0), PrimitiveState{1.0, 1.0, 0.0},
                           PrimitiveState{1.0, 1.0 / ratio, 0.0});
    EXPECT_TRUE(std::isfinite(rs.star().p));
    EXPECT_GT(rs.star().vx, previous);
    EXPECT_LT(rs.star().vx, 1.0);
    previous = rs.star().vx;
  }
}

TEST(SrRiemann, CellAveragesSplitAtDiscontinuities) {
  const RiemannSolver rs(ideal(5.0 / 3.0), PrimitiveState{10.0, 40.0 / 3.0, 0.0},
                         PrimitiveState{1.0, 1e-6, 0.0});
  const double t = 0.4;
  const double x0 = 0.5;
  const double xs = x0 + rs.right_wave().speed * t;
  // A cell across the shock: exact weighted mean of the two constant states.
  const double a = xs - 0.003;
  const double b = xs + 0.001;
  const auto avg = rs.cell_average(a, b, t, x0);
  EXPECT_LT(rel(avg.rho, (rs.star().rho_right * 0.003 + 1.0 * 0.001) / 0.004), 1e-12);
  // A cell inside the fan against a fine midpoint sum.
  const double fa = x0 + rs.left_wave().head * t + 0.01;
  const double fb = fa + 0.05;
  const auto fan = rs.cell_average(fa, fb, t, x0);
  const int n = 20000;
  double sum = 0.0;
  for (int i = 0; i < n; ++i) sum += rs.sample((fa + (i + 0.5) * (fb - fa) / n - x0) / t).rho;
  EXPECT_LT(rel(fan.rho, sum / n), 1e-8);
  // The whole fan as one cell (a strongly varying integrand) against Richardson-extrapolated
  // midpoint sums (error O(h^4)), field by field.
  const double ha = x0 + rs.left_wave().head * t;
  const double ta = x0 + rs.left_wave().tail * t;
  const auto whole = rs.cell_average(ha, ta, t, x0);
  const auto reference = [&](auto field) {
    const auto midpoint = [&](int m) {
      double acc = 0.0;
      for (int i = 0; i < m; ++i)
        acc += field(rs.sample((ha + (i + 0.5) * (ta - ha) / m - x0) / t));
      return acc / m;
    };
    return (4.0 * midpoint(40000) - midpoint(20000)) / 3.0;
  };
  EXPECT_LT(rel(whole.rho, reference([](const SampledState& q) { return q.rho; })), 1e-11);
  EXPECT_LT(rel(whole.p, reference([](const SampledState& q) { return q.p; })), 1e-11);
  EXPECT_LT(rel(whole.vx, reference([](const SampledState& q) { return q.vx; })), 1e-11);
  EXPECT_LT(rel(whole.N, reference([](const SampledState& q) { return q.N(); })), 1e-11);
}

TEST(SrRiemann, RejectsUnphysicalInput) {
  const auto eos = ideal(5.0 / 3.0);
  EXPECT_THROW(RiemannSolver(eos, PrimitiveState{1, 1, 1.0}, PrimitiveState{1, 1, 0}), Error);
  EXPECT_THROW(RiemannSolver(eos, PrimitiveState{1, 1, 0.8, 0.7}, PrimitiveState{1, 1, 0}), Error);
  EXPECT_THROW(RiemannSolver(eos, PrimitiveState{0, 1, 0}, PrimitiveState{1, 1, 0}), Error);
  EXPECT_THROW(RiemannSolver(eos, PrimitiveState{1, -1e-3, 0}, PrimitiveState{1, 1, 0}), Error);
  try {
    RiemannSolver(eos, PrimitiveState{1, 1, 0}, PrimitiveState{-2.5, 1, 0});
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("-2.5"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("right"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace relsph::exact

// Flow through a periodic lapse (exact/periodic_lapse.hpp; multid_gr_tests.md §B3): the §B3
// table and constants, the Bernoulli residual, the x-momentum equation with its metric source by
// central differences, the Tolman state, both branches, and choking.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <string>

#include "relsph/exact/error.hpp"
#include "relsph/exact/periodic_lapse.hpp"

namespace relsph::exact {
namespace {

constexpr double kGamma = 5.0 / 3.0;

PeriodicLapseFlow example() { return PeriodicLapseFlow(kGamma, 1.0, 1.0, 0.3); }

TEST(PeriodicLapse, ReproducesTheTable) {
  const PeriodicLapseFlow f = example();
  // §B3: C1 = 0.32863353, C2 = 3.68415526, subsonic everywhere.
  EXPECT_NEAR(f.mass_flux(), 0.32863353, 5e-9);
  EXPECT_NEAR(f.bernoulli_constant(), 3.68415526, 5e-9);
  EXPECT_EQ(f.branch(), LapseBranch::Subsonic);
  struct Row {
    double x, n, ux, mach;
  };
  for (const Row& row : {Row{0.0, 1.0000000000000, 0.3000000000, 0.452},
                         Row{0.25, 0.7871341502869, 0.3795512601, 0.527},
                         Row{0.5, 1.0000000000000, 0.3674234614, 0.452},
                         Row{0.75, 1.2717415750602, 0.2871246634, 0.391}}) {
    const LapseFlowState s = f.at(row.x);
    EXPECT_NEAR(s.n, row.n, 5e-14) << "x " << row.x;
    EXPECT_NEAR(s.ux, row.ux, 5e-11) << "x " << row.x;
    EXPECT_NEAR(std::sqrt(s.v2() / s.cs2), row.mach, 5e-4) << "x " << row.x;
  }
}

// Relative residual of the steady x-momentum equation
//   d_x(sqrt(-g) T^x_x) = (1/2) sqrt(-g) (T^tt d_x g_tt + T^xx d_x g_xx),
// T^x_x = n h B (u^x)^2 + P, T^tt = n h (u^t)^2 - P / alpha^2, T^xx = n h (u^x)^2 + P / B,
// by a central difference of step d, relative to the source.
double momentum_residual(const PeriodicLapseFlow& f, double x, double d) {
  auto flux = [&](double y) {
    const LapseFlowState s = f.at(y);
    return s.sqrt_minus_g() * (s.n * s.h * s.B * s.ux * s.ux + s.P);
  };
  const LapseFlowState s = f.at(x);
  const LapseMetric& m = f.metric();
  const double ttt = s.n * s.h * s.ut * s.ut - s.P / (s.alpha * s.alpha);
  const double txx = s.n * s.h * s.ux * s.ux + s.P / s.B;
  const double source =
      0.5 * s.sqrt_minus_g() * (ttt * (-2.0 * s.alpha * m.dalpha_dx(x)) + txx * m.dB_dx(x));
  return ((flux(x + d) - flux(x - d)) / (2.0 * d) - source) / std::abs(source);
}

TEST(PeriodicLapse, ResidualsOfTheConservationLaws) {
  for (double u0 : {0.3, -0.3, 0.0, 2.0}) {
    const PeriodicLapseFlow f(kGamma, 1.0, 1.0, u0);
    for (double x : {0.05, 0.2, 0.45, 0.6, 0.9, 3.3}) {
      const LapseFlowState s = f.at(x);
      EXPECT_LE(std::abs(f.bernoulli_residual(x, s.n)), 1e-13) << "u0 " << u0 << " x " << x;
      EXPECT_NEAR(-s.h * s.u_t(), f.bernoulli_constant(), 1e-13 * f.bernoulli_constant());
      EXPECT_NEAR(s.mass_flux(), f.mass_flux(), 1e-14);
      EXPECT_NEAR(-s.alpha * s.alpha * s.ut * s.ut + s.B * s.ux * s.ux, -1.0, 1e-14);  // u.u
      EXPECT_DOUBLE_EQ(s.vx(), s.ux / s.ut);
      // The x-momentum balance: second-order differences, ratio 100 per 10x smaller step.
      const double coarse = momentum_residual(f, x, 1e-3);
      const double fine = momentum_residual(f, x, 1e-4);
      EXPECT_LT(std::abs(fine), 1e-6) << "u0 " << u0 << " x " << x;
      EXPECT_NEAR(coarse / fine, 100.0, 2.0) << "u0 " << u0 << " x " << x;
    }
  }
}

TEST(PeriodicLapse, HydrostaticStateIsTolman) {
  const PeriodicLapseFlow f(kGamma, 1.0, 1.0, 0.0);
  EXPECT_EQ(f.branch(), LapseBranch::Hydrostatic);
  EXPECT_EQ(f.mass_flux(), 0.0);
  for (double x : {0.0, 0.25, 0.6, 0.75}) {
    const LapseFlowState s = f.at(x);
    EXPECT_NEAR(s.h * s.alpha, 3.5, 1e-14);  // h(1) alpha(0) = 1 + 2.5
    EXPECT_EQ(s.ux, 0.0);
    EXPECT_DOUBLE_EQ(s.ut, 1.0 / s.alpha);
    // SPH variables (§B3): N* = sqrt(B) n, S_x = 0, eps-hat = alpha (1 + u).
    EXPECT_NEAR(s.N_star(), std::sqrt(s.B) * s.n, 1e-15);
    EXPECT_EQ(s.Sx(), 0.0);
    EXPECT_NEAR(s.canonical_energy(), s.alpha * (s.h - s.P / s.n), 1e-14);
  }
}

TEST(PeriodicLapse, SupersonicBranch) {
  const PeriodicLapseFlow f(kGamma, 1.0, 1.0, 2.0);
  EXPECT_EQ(f.branch(), LapseBranch::Supersonic);
  for (int i = 0; i < 16; ++i) {
    const LapseFlowState s = f.at(i / 16.0);
    EXPECT_GT(s.v2(), s.cs2);
    EXPECT_LT(s.n, f.sonic_density(s.x));
  }
  EXPECT_NEAR(f.at(0.0).n, 1.0, 1e-14);
  EXPECT_NEAR(f.at(0.0).ux, 2.0, 1e-14);
}

TEST(PeriodicLapse, IsPeriodicAndUsesTheMetricFunctions) {
  const PeriodicLapseFlow f = example();
  for (double x : {0.1, 0.37}) {
    EXPECT_NEAR(f.at(x + 2.0).n, f.at(x).n, 1e-13);
    EXPECT_NEAR(f.at(x - 1.0).ux, f.at(x).ux, 1e-13);
  }
  const LapseMetric m;
  EXPECT_DOUBLE_EQ(m.alpha(0.25), 1.1);
  EXPECT_DOUBLE_EQ(m.B(0.5), 0.8);
  const double d = 1e-5;
  EXPECT_NEAR(m.dalpha_dx(0.1), (m.alpha(0.1 + d) - m.alpha(0.1 - d)) / (2.0 * d), 1e-9);
  EXPECT_NEAR(m.dB_dx(0.1), (m.B(0.1 + d) - m.B(0.1 - d)) / (2.0 * d), 1e-9);
}

TEST(PeriodicLapse, RejectsChokedFlowsAndBadInput) {
  // u0 with v = 0.99 c_s at x = 0: the lapse drives it sonic elsewhere (the table's Mach
  // number varies by +-17 % for the example), so no smooth stationary flow exists.
  const double h0 = 3.5;
  const double cs2 = kGamma / h0;  // Gamma P / (n h) at n = 1
  const double v2 = 0.99 * 0.99 * cs2;
  const double u0 = std::sqrt(v2 / (1.0 - v2) / 1.2);  // B(0) = 1.2
  try {
    PeriodicLapseFlow(kGamma, 1.0, 1.0, u0);
    FAIL() << "a choked flow was accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("chokes"), std::string::npos) << e.what();
  }
  EXPECT_THROW(PeriodicLapseFlow(kGamma, 1.0, 0.001, 0.0), Error);  // h alpha <= max alpha
  EXPECT_THROW(PeriodicLapseFlow(1.0, 1.0, 1.0, 0.3), Error);
  EXPECT_THROW(PeriodicLapseFlow(kGamma, -1.0, 1.0, 0.3), Error);
  EXPECT_THROW(PeriodicLapseFlow(kGamma, 1.0, 0.0, 0.3), Error);
  EXPECT_THROW(PeriodicLapseFlow(kGamma, 1.0, 1.0, 0.3, LapseMetric{1.0, 0.2, 1.0}), Error);
  EXPECT_THROW(PeriodicLapseFlow(kGamma, 1.0, 1.0, 0.3, LapseMetric{0.1, 0.2, 0.0}), Error);
  EXPECT_THROW(example().at(std::nan("")), Error);
}

}  // namespace
}  // namespace relsph::exact

// Michel accretion (exact/michel.hpp; multid_gr_tests.md §B2): the §B2 table and constants, the
// Bernoulli and mass-flux residuals, the branch on each side of r_c, the radial Euler equation by
// central differences, and the Kerr–Schild u^t through the horizon.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <numbers>
#include <string>

#include "relsph/exact/error.hpp"
#include "relsph/exact/kerr_schild.hpp"
#include "relsph/exact/michel.hpp"

namespace relsph::exact {
namespace {

struct Row {
  double gamma, r, rho, ur, ut, drdt;
};
// §B2 "Reference values" (K = 1, r_c = 8, M = 1; Schwarzschild u^t; dr/dt = u^r/u^t).
constexpr std::array<Row, 8> kTable{{
    {4.0 / 3.0, 3, 1.301969080647e-3, -0.576050546168, 2.446734167346, -0.235436507102},
    {4.0 / 3.0, 6, 5.735752896776e-4, -0.326896927700, 1.319256837395, -0.247788693174},
    {4.0 / 3.0, 10, 3.380039783145e-4, -0.199701791490, 1.145562638458, -0.174326383198},
    {4.0 / 3.0, 20, 1.895866456385e-4, -0.089009433883, 1.058721963828, -0.084072529827},
    {5.0 / 3.0, 3, 3.920484080981e-2, -0.540403176946, 2.372408131599, -0.227786766429},
    {5.0 / 3.0, 6, 1.671971583452e-2, -0.316787987532, 1.313696279720, -0.241142486602},
    {5.0 / 3.0, 10, 9.232856182717e-3, -0.206520908540, 1.147450220642, -0.179982455731},
    {5.0 / 3.0, 20, 4.401909420561e-3, -0.108292655817, 1.060937914489, -0.102072566489},
}};

// rho is printed to 13 significant digits, u^r, u^t and dr/dt to 12 decimals.
double printed(double v) { return 5e-13 * std::pow(10.0, std::floor(std::log10(std::abs(v)))); }

TEST(Michel, ReproducesTheTable) {
  for (const Row& row : kTable) {
    const MichelState s = MichelAccretion(row.gamma).at(row.r);
    EXPECT_NEAR(s.n, row.rho, printed(row.rho)) << "Gamma " << row.gamma << " r " << row.r;
    EXPECT_NEAR(s.ur, row.ur, 5e-13) << "Gamma " << row.gamma << " r " << row.r;
    EXPECT_NEAR(s.ut, row.ut, 5e-13) << "Gamma " << row.gamma << " r " << row.r;
    EXPECT_NEAR(s.schwarzschild_velocity(), row.drdt, 5e-13)
        << "Gamma " << row.gamma << " r " << row.r;
  }
}

TEST(Michel, CriticalPointConstants) {
  // §B2: Gamma = 4/3: T_c = 0.075, rho_c = 4.21875e-4, C2 = 1.373125; Gamma = 5/3:
  // T_c = 0.0521739130, rho_c = 0.0119173615, C2 = 1.0382797732.
  const MichelAccretion m43(4.0 / 3.0);
  EXPECT_NEAR(m43.critical_temperature(), 0.075, 1e-16);
  EXPECT_NEAR(m43.critical_density(), 4.21875e-4, 1e-14 * 4.21875e-4);
  EXPECT_NEAR(m43.bernoulli_constant(), 1.373125, 1e-15);
  const MichelAccretion m53(5.0 / 3.0);
  EXPECT_NEAR(m53.critical_temperature(), 0.0521739130, 5e-11);
  EXPECT_NEAR(m53.critical_density(), 0.0119173615, 5e-11);
  EXPECT_NEAR(m53.bernoulli_constant(), 1.0382797732, 5e-11);
  for (const MichelAccretion* m : {&m43, &m53}) {
    // c_s^2 = 1/13 at r_c = 8M for any Gamma (SpECTRE: M / (2 r_c - 3M)).
    EXPECT_NEAR(m->critical_sound_speed_squared(), 1.0 / 13.0, 1e-16);
    const MichelState c = m->at(8.0);
    EXPECT_NEAR(c.cs2, 1.0 / 13.0, 1e-15);
    EXPECT_NEAR(c.v2, 1.0 / 13.0, 1e-15);  // sonic
    EXPECT_NEAR(c.ur, -0.25, 1e-15);       // u_c^2 = M / (2 r_c)
    // SpECTRE's Mdot_c = sqrt(8) pi sqrt(M) r_c^(3/2) rho_c.
    EXPECT_NEAR(m->accretion_rate(),
                std::sqrt(8.0) * std::numbers::pi * std::pow(8.0, 1.5) * m->critical_density(),
                1e-14 * m->accretion_rate());
  }
}

TEST(Michel, ResidualsBranchAndMassFlux) {
  for (double gamma : {4.0 / 3.0, 5.0 / 3.0, 1.1, 1.6}) {
    const double rc = gamma < 1.5 ? 8.0 : 6.0;
    const MichelAccretion m(gamma, rc);
    for (double r : {0.2, 1.0, 1.9, 2.0, 2.1, 3.0, 5.0, 7.999, rc, 8.001, 12.0, 50.0, 1e3, 1e5}) {
      const MichelState s = m.at(r);
      EXPECT_LE(std::abs(m.bernoulli_residual(r, s.T)), 1e-13) << "Gamma " << gamma << " r " << r;
      // From r = 1 on, the terms of F are within a factor 5 of C2: |F| <= 1e-13 C2 as well.
      if (r >= 1.0) {
        EXPECT_LE(std::abs(s.h * s.h * s.u_t * s.u_t - m.bernoulli_constant()),
                  1e-13 * m.bernoulli_constant())
            << "Gamma " << gamma << " r " << r;
      }
      // The flux 4 pi r^2 n |u^r| = Mdot.
      EXPECT_NEAR(-4.0 * std::numbers::pi * r * r * s.n * s.ur, m.accretion_rate(),
                  1e-13 * m.accretion_rate());
      EXPECT_NEAR(s.P, std::pow(s.n, gamma), 1e-14 * s.P);
      EXPECT_LT(s.ur, 0.0);
      if (r != rc) {
        EXPECT_EQ(s.supersonic, r < rc) << "Gamma " << gamma << " r " << r;
      }
    }
    // Continuous through the critical point.
    const double tc = m.critical_temperature();
    EXPECT_NEAR(m.at(rc * (1.0 - 1e-7)).T, tc, 1e-6 * tc);
    EXPECT_NEAR(m.at(rc * (1.0 + 1e-7)).T, tc, 1e-6 * tc);
  }
}

TEST(Michel, AvoidsTheWrongRootOfIharm3d) {
  // §B2: with Gamma = 5/3, r = 20 the transonic T is 0.026859; the lower (supersonic) root
  // 0.015333 is what iharm3d's bracket picks.
  const MichelAccretion m(5.0 / 3.0);
  EXPECT_NEAR(m.at(20.0).T, 0.026859, 5e-7);
  EXPECT_LT(
      m.bernoulli_residual(20.0, 0.015333 - 5e-7) * m.bernoulli_residual(20.0, 0.015333 + 5e-7),
      0.0);
}

TEST(Michel, SatisfiesTheRadialEulerEquation) {
  // Steady radial flow in Schwarzschild: u du/dr + M/r^2 + (1 - 2M/r + u^2) (dP/dr) / (n h) = 0,
  // by central differences of the tabulated solution; the residual falls as d^2.
  for (double gamma : {4.0 / 3.0, 5.0 / 3.0}) {
    const MichelAccretion m(gamma);
    for (double r : {3.0, 6.0, 10.0, 20.0}) {
      auto residual = [&](double d) {
        const MichelState s = m.at(r);
        const MichelState p = m.at(r + d);
        const MichelState q = m.at(r - d);
        const double du = (p.ur - q.ur) / (2.0 * d);
        const double dP = (p.P - q.P) / (2.0 * d);
        return (s.ur * du + 1.0 / (r * r) + (1.0 - 2.0 / r + s.ur * s.ur) * dP / (s.n * s.h)) *
               (r * r);  // relative to the gravity term M/r^2
      };
      const double coarse = residual(1e-2 * r);
      const double fine = residual(1e-3 * r);
      EXPECT_LT(std::abs(fine), 1e-5) << "Gamma " << gamma << " r " << r;
      EXPECT_NEAR(coarse / fine, 100.0, 5.0) << "Gamma " << gamma << " r " << r;
    }
  }
}

TEST(Michel, KerrSchildFourVelocityIsRegularAtTheHorizon) {
  const KerrSchild ks;
  const MichelAccretion m(4.0 / 3.0);
  for (double r : {1.0, 1.5, 2.0, 2.5, 10.0}) {
    const MichelState s = m.at(r);
    const Vec3 x{0.0, 0.0, r};
    const Vec4 u{s.ut_ks, 0.0, 0.0, s.ur};
    EXPECT_NEAR(ks.norm(x, u), -1.0, 1e-13) << "r " << r;
    EXPECT_NEAR(ks.lower(x, u)[0], s.u_t, 1e-13) << "r " << r;
    EXPECT_TRUE(std::isfinite(s.kerr_schild_velocity()));
    if (r > 2.0) {  // u^t_KS = u^t_S + (2M/r) u^r / (1 - 2M/r) (iharm3d: (2r/Delta) u^r)
      EXPECT_NEAR(s.ut_ks, s.ut + 2.0 / r * s.ur / (1.0 - 2.0 / r), 1e-13 * s.ut);
    }
  }
}

TEST(Michel, RejectsBadInput) {
  EXPECT_THROW(MichelAccretion(1.0), Error);
  EXPECT_THROW(MichelAccretion(2.5), Error);
  EXPECT_THROW(MichelAccretion(4.0 / 3.0, 3.0), Error);  // needs r_c > (N + 3)/2 = 3
  EXPECT_NO_THROW(MichelAccretion(4.0 / 3.0, 3.01));
  EXPECT_THROW(MichelAccretion(5.0 / 3.0, 8.0, 0.0), Error);
  // Gamma = 2, r_c = 8: C2 = 0.9535 < 1, no inflow from rest at infinity.
  try {
    MichelAccretion(2.0, 8.0);
    FAIL() << "Gamma = 2 was accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("does not reach infinity"), std::string::npos) << e.what();
  }
  EXPECT_THROW(MichelAccretion(5.0 / 3.0).at(0.0), Error);
  EXPECT_THROW(MichelAccretion(5.0 / 3.0).at(-3.0), Error);
}

}  // namespace
}  // namespace relsph::exact

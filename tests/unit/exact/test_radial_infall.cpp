// Radial infall from rest in Schwarzschild (exact/radial_infall.hpp; multid_gr_tests.md §B1):
// the quadratures against the closed forms of Misner, Thorne & Wheeler (eqs. 31.3 and 31.10),
// the Kerr–Schild clock through the horizon, and the four-velocity in the Kerr–Schild metric.
#include <gtest/gtest.h>

#include <cmath>

#include "relsph/exact/error.hpp"
#include "relsph/exact/kerr_schild.hpp"
#include "relsph/exact/radial_infall.hpp"

namespace relsph::exact {
namespace {

// MTW eqs. 31.3 and 31.10 with the cycloid parameter e: r = (r0/2)(1 + cos e),
// tau = sqrt(r0^3/8M)(e + sin e), t = 2M ln|(q + tan(e/2))/(q - tan(e/2))|
//                                     + 2M q [e + (r0/4M)(e + sin e)],  q = sqrt(r0/2M - 1).
struct ClosedForm {
  double tau, t;
};
ClosedForm mtw(double r0, double M, double r) {
  const double e = std::acos(2.0 * r / r0 - 1.0);
  const double q = std::sqrt(r0 / (2.0 * M) - 1.0);
  const double tn = std::tan(0.5 * e);
  return {std::sqrt(r0 * r0 * r0 / (8.0 * M)) * (e + std::sin(e)),
          2.0 * M * std::log(std::abs((q + tn) / (q - tn))) +
              2.0 * M * q * (e + r0 / (4.0 * M) * (e + std::sin(e)))};
}

TEST(RadialInfall, MatchesTheClosedForms) {
  for (double M : {1.0, 2.5}) {
    for (double r0 : {10.0 * M, 4.0 * M}) {
      const RadialInfall f(r0, M);
      EXPECT_DOUBLE_EQ(f.energy(), std::sqrt(1.0 - 2.0 * M / r0));
      for (double frac : {0.99, 0.7, 0.5, 2.1 * M / r0, 2.0 * M / r0 * 1.0001}) {
        const double r = frac * r0;
        if (!(r > 2.0 * M)) continue;
        const ClosedForm c = mtw(r0, M, r);
        EXPECT_NEAR(f.proper_time(r), c.tau, 1e-13 * c.tau) << "r0 " << r0 << " r " << r;
        EXPECT_NEAR(f.schwarzschild_time(r), c.t, 1e-12 * c.t) << "r0 " << r0 << " r " << r;
        // t_KS = t_S + 2M ln[(r - 2M)/(r0 - 2M)] outside the horizon.
        EXPECT_NEAR(f.kerr_schild_time(r), c.t + 2.0 * M * std::log((r - 2.0 * M) / (r0 - 2.0 * M)),
                    1e-12 * c.t)
            << "r0 " << r0 << " r " << r;
      }
    }
  }
}

TEST(RadialInfall, KerrSchildClockIsSmoothThroughTheHorizon) {
  const RadialInfall f(10.0);
  // dt_KS/dr = u^t_KS / (dr/dtau), by central differences across r = 2M and inside.
  for (double r : {3.0, 2.0, 1.5, 0.7}) {
    const double d = 1e-4;
    const double fd = (f.kerr_schild_time(r + d) - f.kerr_schild_time(r - d)) / (2.0 * d);
    const double exact = f.kerr_schild_ut(r) / f.radial_four_velocity(r);
    EXPECT_NEAR(fd, exact, 1e-7 * std::abs(exact)) << "r " << r;
  }
  // u^mu = (u^t_KS, dr/dtau n) is a unit timelike vector of the Kerr–Schild metric, E = -u_t.
  const KerrSchild ks;
  for (double r : {9.0, 2.0, 1.0, 0.3}) {
    const Vec3 x{0.6 * r, 0.0, 0.8 * r};
    const double ur = f.radial_four_velocity(r);
    const Vec4 u{f.kerr_schild_ut(r), 0.6 * ur, 0.0, 0.8 * ur};
    EXPECT_NEAR(ks.norm(x, u), -1.0, 1e-13) << "r " << r;
    EXPECT_NEAR(-ks.lower(x, u)[0], f.energy(), 1e-13) << "r " << r;
    EXPECT_DOUBLE_EQ(f.kerr_schild_velocity(r), ur / f.kerr_schild_ut(r));
  }
  // Outside: u^t_KS = u^t_S + (2M/r) u^r / (1 - 2M/r), u^t_S = E / (1 - 2M/r).
  for (double r : {9.0, 4.0, 2.5}) {
    const double fr = 1.0 - 2.0 / r;
    EXPECT_NEAR(f.kerr_schild_ut(r), f.energy() / fr + 2.0 / r * f.radial_four_velocity(r) / fr,
                1e-13 * f.kerr_schild_ut(r));
    EXPECT_NEAR(f.schwarzschild_velocity(r), f.radial_four_velocity(r) * fr / f.energy(), 1e-16);
  }
}

TEST(RadialInfall, InvertsTheClocks) {
  const RadialInfall f(10.0);
  for (double r : {9.5, 5.0, 2.0, 1.0, 0.1}) {
    EXPECT_NEAR(f.radius_at_kerr_schild_time(f.kerr_schild_time(r)), r, 1e-13 * 10.0) << r;
  }
  for (double r : {9.5, 5.0, 2.01}) {
    EXPECT_NEAR(f.radius_at_schwarzschild_time(f.schwarzschild_time(r)), r, 1e-12 * 10.0) << r;
  }
  EXPECT_EQ(f.radius_at_kerr_schild_time(0.0), 10.0);
  // The Schwarzschild clock never sees the horizon crossing.
  // At t_S = 80 the particle is within ~1e-7 of r = 2M.
  const double r80 = f.radius_at_schwarzschild_time(80.0);
  EXPECT_GT(r80, 2.0);
  EXPECT_LT(r80, 2.0 + 1e-5);
  // t_S = -2M ln(r - 2M) + smooth: one ulp of r moves t_S by 2M ulp(r) / (r - 2M).
  EXPECT_NEAR(f.schwarzschild_time(r80), 80.0, 8.0 * 2.0 * 4.5e-16 / (r80 - 2.0));
}

TEST(RadialInfall, RejectsBadInput) {
  EXPECT_THROW(RadialInfall(2.0), Error);
  EXPECT_THROW(RadialInfall(10.0, -1.0), Error);
  const RadialInfall f(10.0);
  EXPECT_THROW(f.schwarzschild_time(2.0), Error);
  EXPECT_THROW(f.kerr_schild_time(11.0), Error);
  EXPECT_THROW(f.kerr_schild_time(0.0), Error);
  EXPECT_THROW(f.radius_at_kerr_schild_time(-1.0), Error);
  EXPECT_THROW(f.radius_at_kerr_schild_time(1e6), Error);
}

}  // namespace
}  // namespace relsph::exact

// Bound equatorial orbits by quadrature (exact/bound_orbit.hpp; multid_gr_tests.md §B1): the
// §B1 table of Phantom's precession orbit, the Schwarzschild elliptic-integral closed forms
// (Darwin 1959; Cutler, Kennefick & Poisson 1994), and the periodic time parametrisation.
#include <gsl/gsl_sf_ellint.h>
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "relsph/exact/bound_orbit.hpp"
#include "relsph/exact/error.hpp"
#include "relsph/exact/kerr_schild.hpp"

namespace relsph::exact {
namespace {

constexpr double kPi = std::numbers::pi;

TEST(BoundOrbit, ReproducesThePrecessionTable) {
  // §B1: x0 = 90 M, coordinate v_y = 0.0521157, a turning point.
  const BoundOrbit o =
      BoundOrbit::from_start(KerrSchild(), {90.0, 0.0, 0.0}, {0.0, 0.0521157, 0.0});
  EXPECT_NEAR(o.energy(), 0.9902027012403, 5e-14);
  EXPECT_NEAR(o.angular_momentum(), 4.750015523045, 5e-13);
  EXPECT_NEAR(o.apastron(), 90.0, 1e-11);
  EXPECT_NEAR(o.periastron(), 9.99998190, 5e-9);
  EXPECT_NEAR(o.azimuth_per_radial_period(), 7.7212057466, 5e-11);
  EXPECT_NEAR(o.periastron_advance() * 180.0 / kPi, 82.39250, 5e-6);
  EXPECT_NEAR(o.radial_period(), 2389.99828, 5e-6);
  EXPECT_NEAR(o.radial_function(o.periastron()), 0.0, 1e-15);
  EXPECT_NEAR(o.radial_function(o.apastron()), 0.0, 1e-15);
  EXPECT_GT(o.radial_function(50.0), 0.0);
}

// Schwarzschild orbit of semi-latus rectum p and eccentricity e (M = 1):
//   r_p = p/(1 + e), r_a = p/(1 - e), E^2 = (p - 2 - 2e)(p - 2 + 2e) / (p (p - 3 - e^2)),
//   L^2 = p^2 / (p - 3 - e^2), Delta phi = 4 sqrt(p / (p - 6 + 2e)) K(k), k^2 = 4e/(p - 6 + 2e).
TEST(BoundOrbit, MatchesTheSchwarzschildEllipticIntegral) {
  for (double p : {8.0, 12.0, 30.0, 200.0}) {
    for (double e : {0.05, 0.3, 0.6, 0.9}) {
      if (!(p > 6.0 + 2.0 * e)) continue;  // stable bound orbits only
      const double E =
          std::sqrt((p - 2.0 - 2.0 * e) * (p - 2.0 + 2.0 * e) / (p * (p - 3.0 - e * e)));
      const double L = p / std::sqrt(p - 3.0 - e * e);
      const BoundOrbit o(E, L);
      EXPECT_NEAR(o.periastron(), p / (1.0 + e), 1e-11 * p) << "p " << p << " e " << e;
      EXPECT_NEAR(o.apastron(), p / (1.0 - e), 1e-11 * p) << "p " << p << " e " << e;
      const double k = std::sqrt(4.0 * e / (p - 6.0 + 2.0 * e));
      const double dphi =
          4.0 * std::sqrt(p / (p - 6.0 + 2.0 * e)) * gsl_sf_ellint_Kcomp(k, GSL_PREC_DOUBLE);
      EXPECT_NEAR(o.azimuth_per_radial_period(), dphi, 1e-12 * dphi) << "p " << p << " e " << e;
    }
  }
}

TEST(BoundOrbit, NewtonianLimit) {
  // Far out, T_r -> 2 pi a^(3/2) (Kepler) and the advance -> 6 pi M / p.
  const double p = 1e5;
  const double e = 0.5;
  const double E = std::sqrt((p - 2.0 - 2.0 * e) * (p - 2.0 + 2.0 * e) / (p * (p - 3.0 - e * e)));
  const BoundOrbit o(E, p / std::sqrt(p - 3.0 - e * e));
  const double a_semi = p / (1.0 - e * e);
  EXPECT_NEAR(o.radial_period() / (2.0 * kPi * std::pow(a_semi, 1.5)), 1.0, 1e-4);
  EXPECT_NEAR(o.periastron_advance() / (6.0 * kPi / p), 1.0, 1e-4);
}

TEST(BoundOrbit, TimeParametrisationIsPeriodic) {
  for (double a : {0.0, 0.6}) {
    const KerrSchild ks(1.0, a);
    const Vec3 x0 = ks.cartesian(25.0, 0.5 * kPi, 0.0);
    const double w = 0.8 / std::pow(25.0, 1.5);
    const BoundOrbit o = BoundOrbit::from_start(ks, x0, {-w * x0[1], w * x0[0], 0.0});
    const double Tr = o.radial_period();
    EXPECT_NEAR(o.at_anomaly(kPi).r, o.apastron(), 1e-12 * o.apastron());
    EXPECT_NEAR(o.at_anomaly(kPi).t, 0.5 * Tr, 1e-12 * Tr);
    EXPECT_EQ(o.at_time(0.0).r, o.periastron());
    for (double t : {0.1 * Tr, 0.37 * Tr, 0.8 * Tr}) {
      const BoundOrbit::Point p = o.at_time(t);
      const BoundOrbit::Point q = o.at_time(t + 3.0 * Tr);
      const BoundOrbit::Point m = o.at_time(-t);
      EXPECT_NEAR(q.r, p.r, 1e-11 * p.r);
      EXPECT_NEAR(q.phi, p.phi + 3.0 * o.azimuth_per_radial_period(), 1e-11 * q.phi);
      EXPECT_NEAR(m.r, p.r, 1e-11 * p.r);  // time-symmetric about the periastron
      EXPECT_NEAR(m.phi, -p.phi, 1e-11 * std::abs(p.phi) + 1e-14);
      EXPECT_NEAR(m.dr_dt, -p.dr_dt, 1e-10 * std::abs(p.dr_dt));
      EXPECT_EQ(p.dr_dt > 0.0, t < 0.5 * Tr);
      // dr/dt = (dr/dtau) / (dt/dtau) with (dr/dtau)^2 = R / r^4, by a central difference.
      const double d = 1e-4 * Tr;
      EXPECT_NEAR((o.at_time(t + d).r - o.at_time(t - d).r) / (2.0 * d), p.dr_dt,
                  1e-6 * std::abs(p.dr_dt));
    }
    // Proper time: Kepler's d tau/d chi integrates to less than the coordinate time.
    EXPECT_LT(o.proper_radial_period(), Tr);
  }
}

TEST(BoundOrbit, RejectsUnboundAndPlungingOrbits) {
  EXPECT_THROW(BoundOrbit(1.0, 4.0), Error);   // marginally unbound
  EXPECT_THROW(BoundOrbit(0.95, 1.0), Error);  // no centrifugal barrier: plunges
  EXPECT_THROW(BoundOrbit(0.99, std::nan("")), Error);
  const BoundOrbit o(0.97, 4.0);
  EXPECT_THROW(o.at_anomaly(4.0), Error);
  EXPECT_THROW(BoundOrbit::from_start(KerrSchild(), {90.0, 0.0, 1.0}, {0.0, 0.05, 0.0}), Error);
}

}  // namespace
}  // namespace relsph::exact

// Circular equatorial orbits in Kerr (exact/circular_orbit.hpp; Bardeen, Press & Teukolsky
// 1972; multid_gr_tests.md §B1): the closed forms against the Kerr–Schild metric (u.u = -1,
// E = -u_t, L = u_phi), the Schwarzschild limits, the ISCO, and the radial epicyclic frequency
// against the radial period of slightly eccentric orbits by quadrature.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "relsph/exact/bound_orbit.hpp"
#include "relsph/exact/circular_orbit.hpp"
#include "relsph/exact/error.hpp"
#include "relsph/exact/kerr_schild.hpp"

namespace relsph::exact {
namespace {

constexpr double kPi = std::numbers::pi;

TEST(CircularOrbit, ClosedFormsAgreeWithTheMetric) {
  for (double a : {0.0, 0.3, 0.9, 1.0, -0.5, -1.0}) {
    const KerrSchild ks(1.0, a);
    for (double r : {4.5, 7.0, 10.0, 40.0}) {
      const CircularOrbit c(r, ks, 0.4);
      for (double t : {0.0, 17.0}) {
        const Vec3 x = c.position(t);
        EXPECT_NEAR(ks.radius(x), r, 1e-14 * r);
        EXPECT_EQ(x[2], 0.0);
        const Vec4 u = c.four_velocity(t);
        EXPECT_NEAR(ks.norm(x, u), -1.0, 1e-14) << "a " << a << " r " << r;
        const Vec4 ul = ks.lower(x, u);
        EXPECT_NEAR(-ul[0], c.energy(), 1e-14) << "a " << a << " r " << r;
        EXPECT_NEAR(KerrSchild::angular_momentum(x, ul), c.angular_momentum(),
                    1e-14 * c.angular_momentum())
            << "a " << a << " r " << r;
        // Omega is the Kerr–Schild azimuthal rate.
        EXPECT_NEAR(std::remainder(ks.azimuth(x) - 0.4 - c.angular_velocity() * t, 2.0 * kPi), 0.0,
                    1e-13);
      }
    }
  }
}

TEST(CircularOrbit, SchwarzschildLimits) {
  for (double r : {4.0, 6.0, 10.0}) {
    const CircularOrbit c(r);
    EXPECT_NEAR(c.angular_velocity(), std::sqrt(1.0 / (r * r * r)), 1e-16);
    EXPECT_NEAR(c.energy(), (1.0 - 2.0 / r) / std::sqrt(1.0 - 3.0 / r), 1e-15);
    EXPECT_NEAR(c.angular_momentum(), std::sqrt(r) / std::sqrt(1.0 - 3.0 / r), 1e-14);
    EXPECT_NEAR(c.ut(), 1.0 / std::sqrt(1.0 - 3.0 / r), 1e-15);
    // kappa^2 = Omega^2 (1 - 6M/r), Omega_z = Omega.
    EXPECT_NEAR(c.radial_epicyclic_squared(), (1.0 - 6.0 / r) / (r * r * r), 1e-17);
    EXPECT_NEAR(c.vertical_epicyclic_squared(), 1.0 / (r * r * r), 1e-17);
  }
  // §B1 (b): r = 10, phi = t 10^(-3/2); Phantom's Omega = 1/(r^(3/2) + a).
  EXPECT_DOUBLE_EQ(CircularOrbit(10.0).angular_velocity(), std::pow(10.0, -1.5));
  EXPECT_NEAR(CircularOrbit(10.0, KerrSchild(1.0, 1.0)).angular_velocity(),
              1.0 / (std::pow(10.0, 1.5) + 1.0), 1e-16);
  // Phantom's start x0 = sqrt(r^2 + a^2).
  EXPECT_NEAR(std::hypot(CircularOrbit(10.0, KerrSchild(1.0, 1.0)).position(0.0)[0],
                         CircularOrbit(10.0, KerrSchild(1.0, 1.0)).position(0.0)[1]),
              std::sqrt(101.0), 1e-14);
}

TEST(CircularOrbit, IscoIsWhereKappaVanishes) {
  EXPECT_NEAR(CircularOrbit(10.0).isco(), 6.0, 1e-14);
  EXPECT_NEAR(CircularOrbit(10.0, KerrSchild(1.0, 1.0)).isco(), 1.0, 1e-14);
  EXPECT_NEAR(CircularOrbit(10.0, KerrSchild(1.0, -1.0)).isco(), 9.0, 1e-14);
  for (double a : {0.5, 0.9, -0.7}) {
    const KerrSchild ks(1.0, a);
    const double r_ms = CircularOrbit(20.0, ks).isco();
    EXPECT_NEAR(CircularOrbit(r_ms, ks).radial_epicyclic_squared(), 0.0, 1e-15) << "a " << a;
    EXPECT_TRUE(CircularOrbit(r_ms * 1.01, ks).stable());
    EXPECT_FALSE(CircularOrbit(r_ms * 0.99, ks).stable());
  }
}

// The radial period of an orbit kicked by (1 + k) in its angular velocity tends to 2 pi / kappa
// as k -> 0, linearly in k (§B1 "Epicycle bias"); Richardson over k, 2k and 4k removes the
// linear and quadratic terms. Two independent routes: the closed-form kappa and the bound-orbit
// quadrature.
TEST(CircularOrbit, RadialEpicyclicFrequencyMatchesTheQuadrature) {
  for (double a : {0.0, 0.8, -0.5}) {
    const KerrSchild ks(1.0, a);
    for (double r : {10.0, 14.0}) {
      const CircularOrbit c(r, ks);
      auto period = [&](double k) {
        const Vec3 x = c.position(0.0);
        const double w = c.angular_velocity() * (1.0 + k);
        const Vec4 ul = ks.lower(x, ks.four_velocity(x, {-w * x[1], w * x[0], 0.0}));
        return BoundOrbit(-ul[0], KerrSchild::angular_momentum(x, ul), ks).radial_period();
      };
      const double k = 1e-4;
      const double extrapolated = (8.0 * period(k) - 6.0 * period(2.0 * k) + period(4.0 * k)) / 3.0;
      const double expected = 2.0 * kPi / std::sqrt(c.radial_epicyclic_squared());
      // Measured: 3e-10, and 3.4e-8 for a = -0.5 at r = 10 (2.5 M outside its ISCO).
      EXPECT_NEAR(extrapolated / expected, 1.0, 1e-7) << "a " << a << " r " << r;
      // §B1: Phantom's kick 1.00001 at r = 10 (a = 0) lengthens T_r by +3.0e-5 relative.
      if (a == 0.0 && r == 10.0) {
        EXPECT_NEAR(period(1e-5) / expected - 1.0, 3.0e-5, 0.05e-5);
      }
    }
  }
}

TEST(CircularOrbit, RejectsBadInput) {
  EXPECT_THROW(CircularOrbit(2.5), Error);                         // inside the photon orbit r = 3
  EXPECT_THROW(CircularOrbit(1.5), Error);                         // inside the horizon
  EXPECT_THROW(CircularOrbit(3.5, KerrSchild(1.0, -1.0)), Error);  // retrograde photon orbit r = 4
  EXPECT_NO_THROW(CircularOrbit(1.5, KerrSchild(1.0, 1.0)));
}

}  // namespace
}  // namespace relsph::exact

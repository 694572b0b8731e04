// Test-particle geodesics integrated in Cartesian Kerr–Schild coordinates (exact/geodesic.hpp;
// multid_gr_tests.md §B1): the ODE against the independent references of the other headers
// (circular orbits in closed form, the bound orbit by quadrature, radial infall by quadrature),
// the §B1 table of the precessing orbit, and the integrals E, L and u.u = -1 along the solution.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "relsph/exact/bound_orbit.hpp"
#include "relsph/exact/circular_orbit.hpp"
#include "relsph/exact/error.hpp"
#include "relsph/exact/geodesic.hpp"
#include "relsph/exact/radial_infall.hpp"

namespace relsph::exact {
namespace {

constexpr double kPi = std::numbers::pi;

// §B1: Phantom's precession orbit, x0 = 90, coordinate v_y0 = 0.0521157 (a turning point).
Geodesic phantom_orbit() { return Geodesic(KerrSchild(), {90.0, 0.0, 0.0}, {0.0, 0.0521157, 0.0}); }

// Largest relative drift of E and L and largest |u.u + 1| along a trajectory.
struct Drift {
  double energy = 0.0;
  double angular_momentum = 0.0;
  double norm = 0.0;
};
Drift drift(const Geodesic& g, const std::vector<GeodesicPoint>& pts) {
  Drift d;
  for (const GeodesicPoint& p : pts) {
    d.energy = std::max(d.energy, std::abs(p.energy() / g.energy() - 1.0));
    if (g.angular_momentum() != 0.0) {
      d.angular_momentum =
          std::max(d.angular_momentum, std::abs(p.angular_momentum() / g.angular_momentum() - 1.0));
    }
    d.norm = std::max(d.norm, std::abs(g.metric().norm(p.x, p.u_upper) + 1.0));
  }
  return d;
}

std::vector<double> grid(double t_end, int n) {
  std::vector<double> t;
  for (int i = 1; i <= n; ++i) t.push_back(t_end * i / n);
  return t;
}

TEST(Geodesic, PhantomOrbitConstantsFromTheStart) {
  const Geodesic g = phantom_orbit();
  // §B1 "Exact values": E = 0.9902027012403, L = 4.750015523045.
  EXPECT_NEAR(g.energy(), 0.9902027012403, 5e-14);
  EXPECT_NEAR(g.angular_momentum(), 4.750015523045, 5e-13);
  // At a turning point on the x axis g_yy = 1 and v_y = r dphi/dt: E = (1 - 2/r) u^t,
  // L = r v_y u^t with u^t = (1 - 2/r - v_y^2)^(-1/2).
  const double ut = 1.0 / std::sqrt(1.0 - 2.0 / 90.0 - 0.0521157 * 0.0521157);
  EXPECT_NEAR(g.energy(), (1.0 - 2.0 / 90.0) * ut, 1e-15);
  EXPECT_NEAR(g.angular_momentum(), 90.0 * 0.0521157 * ut, 1e-14);
}

TEST(Geodesic, PhantomOrbitMatchesTheTableAndTheQuadrature) {
  const Geodesic g = phantom_orbit();
  const BoundOrbit orbit(g.energy(), g.angular_momentum());
  ASSERT_NEAR(orbit.apastron(), 90.0, 1e-11);
  // The start is the apastron: Schwarzschild time since periastron T_r / 2, azimuth
  // Delta phi / 2. Kerr–Schild time t_KS = t_S + 2M ln[(r - 2M)/(r0 - 2M)] (a = 0: the same
  // Cartesian positions).
  const KerrSchild ks;
  auto quadrature = [&](double t_s) {
    const BoundOrbit::Point p = orbit.at_time(t_s + 0.5 * orbit.radial_period());
    const double phi = p.phi - 0.5 * orbit.azimuth_per_radial_period();
    struct {
      double t_ks, x, y, r;
    } q{t_s + ks.time_offset(p.r, 90.0), p.r * std::cos(phi), p.r * std::sin(phi), p.r};
    return q;
  };
  // §B1 "Exact positions" in Schwarzschild time, printed to 6 decimals.
  struct Row {
    double t, x, y;
  };
  for (const Row& row :
       {Row{9560.0, 77.602562, -45.583357}, Row{9560.239, 77.608867, -45.572615}}) {
    const auto q = quadrature(row.t);
    EXPECT_NEAR(q.x, row.x, 5e-7) << "t " << row.t;
    EXPECT_NEAR(q.y, row.y, 5e-7) << "t " << row.t;
    const GeodesicPoint p = g.at(q.t_ks);
    EXPECT_NEAR(p.x[0], row.x, 5e-7) << "t " << row.t;
    EXPECT_NEAR(p.x[1], row.y, 5e-7) << "t " << row.t;
  }
  // Phantom's frozen target (77.606726748045929, -45.576259888019351) lies on the exact orbit
  // about 0.08 M of time later (§B1): at t_S = 9560.158 both coordinates agree to 1e-5.
  const auto late = quadrature(9560.158);
  EXPECT_NEAR(late.x, 77.606726748045929, 1e-5);
  EXPECT_NEAR(late.y, -45.576259888019351, 1e-5);

  // The ODE and the quadrature over four radial periods, at 40 times.
  std::vector<double> t_s = grid(4.0 * orbit.radial_period(), 40);
  std::vector<double> t_ks;
  std::vector<decltype(quadrature(0.0))> qs;
  for (double t : t_s) {
    qs.push_back(quadrature(t));
    t_ks.push_back(qs.back().t_ks);
  }
  const std::vector<GeodesicPoint> pts = g.trajectory(t_ks);
  double worst = 0.0;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    worst = std::max(worst, std::hypot(pts[i].x[0] - qs[i].x, pts[i].x[1] - qs[i].y));
    EXPECT_NEAR(pts[i].r, qs[i].r, 1e-8) << "t_S " << t_s[i];
  }
  EXPECT_LT(worst, 1e-8);
  const Drift d = drift(g, pts);
  EXPECT_LT(d.energy, 1e-12);
  EXPECT_LT(d.angular_momentum, 1e-12);
  EXPECT_LT(d.norm, 1e-12);
}

TEST(Geodesic, KerrBoundOrbitMatchesTheQuadrature) {
  // An eccentric equatorial orbit about a = 0.9 (prograde), from a turning point at r0 = 30:
  // the ODE in Kerr–Schild coordinates against the Boyer–Lindquist quadrature, mapped with
  // t = t_BL + T(r), phi = phi_BL + Phi(r).
  for (double a : {0.9, -0.7}) {
    const KerrSchild ks(1.0, a);
    const double r0 = 30.0;
    const Vec3 x0 = ks.cartesian(r0, 0.5 * kPi, 0.0);
    // dphi/dt = 0.75 of the Newtonian circular value: r_p ~ 12, well outside the ISCO.
    const double omega = 0.75 / (r0 * std::sqrt(r0));
    const Vec3 v0{-omega * x0[1], omega * x0[0], 0.0};
    const Geodesic g(ks, x0, v0);
    const BoundOrbit orbit(g.energy(), g.angular_momentum(), ks);
    ASSERT_NEAR(orbit.apastron(), r0, 1e-10) << "a " << a;
    std::vector<double> t_ks;
    std::vector<Vec3> expected;
    for (double t_bl : grid(3.0 * orbit.radial_period(), 30)) {
      const BoundOrbit::Point p = orbit.at_time(t_bl + 0.5 * orbit.radial_period());
      const double phi =
          p.phi - 0.5 * orbit.azimuth_per_radial_period() + ks.azimuth_offset(p.r, r0);
      t_ks.push_back(t_bl + ks.time_offset(p.r, r0));
      expected.push_back(ks.cartesian(p.r, 0.5 * kPi, phi));
    }
    const std::vector<GeodesicPoint> pts = g.trajectory(t_ks);
    for (std::size_t i = 0; i < pts.size(); ++i) {
      EXPECT_NEAR(pts[i].x[0], expected[i][0], 1e-8 * r0) << "a " << a << " i " << i;
      EXPECT_NEAR(pts[i].x[1], expected[i][1], 1e-8 * r0) << "a " << a << " i " << i;
      EXPECT_EQ(pts[i].x[2], 0.0);
    }
    const Drift d = drift(g, pts);
    EXPECT_LT(d.energy, 1e-12);
    EXPECT_LT(d.angular_momentum, 1e-12);
    EXPECT_LT(d.norm, 1e-12);
  }
}

TEST(Geodesic, CircularOrbitsStayCircular) {
  for (double a : {0.0, 0.5, 0.9, -0.9, 1.0}) {
    const KerrSchild ks(1.0, a);
    // Just outside the ISCO, and far out (inside the ISCO round-off grows like exp(|kappa| t)).
    const double isco = CircularOrbit(20.0, ks).isco();
    for (double r : {isco + 0.5, 12.0}) {
      const CircularOrbit c(r, ks, 0.3);
      const Geodesic g(ks, c.position(0.0), c.velocity(0.0));
      // The closed-form E and L against the metric's lowering of u^mu.
      EXPECT_NEAR(g.energy(), c.energy(), 1e-14) << "a " << a << " r " << r;
      EXPECT_NEAR(g.angular_momentum(), c.angular_momentum(), 1e-13) << "a " << a << " r " << r;
      const std::vector<double> times = grid(5.0 * c.period(), 25);
      const std::vector<GeodesicPoint> pts = g.trajectory(times);
      double worst = 0.0;
      for (std::size_t i = 0; i < pts.size(); ++i) {
        const Vec3 x = c.position(times[i]);
        worst = std::max(worst, std::hypot(pts[i].x[0] - x[0], pts[i].x[1] - x[1]));
        EXPECT_NEAR(pts[i].r, r, 1e-11 * r);
      }
      EXPECT_LT(worst, 1e-10 * r) << "a " << a << " r " << r;
      const Drift d = drift(g, pts);
      EXPECT_LT(d.energy, 1e-12);
      EXPECT_LT(d.angular_momentum, 1e-12);
      EXPECT_LT(d.norm, 1e-12);
    }
  }
}

TEST(Geodesic, VerticalEpicycleOscillatesAtOmegaZ) {
  // Displaced by z0 = 1e-5 from the equatorial circular orbit at r = 10: z(t) = z0 cos(Omega_z t)
  // to O(z0^2).
  for (double a : {0.0, 0.7}) {
    const KerrSchild ks(1.0, a);
    const CircularOrbit c(10.0, ks);
    Vec3 x0 = c.position(0.0);
    const double z0 = 1e-5;
    x0[2] = z0;
    const Geodesic g(ks, x0, c.velocity(0.0));
    const double wz = std::sqrt(c.vertical_epicyclic_squared());
    for (const GeodesicPoint& p : g.trajectory(grid(3.0 * 2.0 * kPi / wz, 12))) {
      EXPECT_NEAR(p.x[2] / z0, std::cos(wz * p.t), 1e-8) << "a " << a << " t " << p.t;
    }
  }
}

TEST(Geodesic, RadialInfallCrossesTheHorizonSmoothly) {
  const RadialInfall fall(10.0);
  const Geodesic g(KerrSchild(), {10.0, 0.0, 0.0}, {0.0, 0.0, 0.0});
  EXPECT_NEAR(g.energy(), fall.energy(), 1e-15);
  std::vector<double> radii{9.0, 6.0, 3.0, 2.0000001, 2.0, 1.9999999, 1.0, 0.5};
  std::vector<double> t;
  for (double r : radii) t.push_back(fall.kerr_schild_time(r));
  const std::vector<GeodesicPoint> pts = g.trajectory(t);
  for (std::size_t i = 0; i < pts.size(); ++i) {
    EXPECT_NEAR(pts[i].r, radii[i], 1e-11 * 10.0) << "r " << radii[i];
    EXPECT_EQ(pts[i].x[1], 0.0);
    EXPECT_NEAR(pts[i].v[0], fall.kerr_schild_velocity(radii[i]), 1e-11) << "r " << radii[i];
    EXPECT_NEAR(pts[i].u_upper[0], fall.kerr_schild_ut(radii[i]), 1e-11) << "r " << radii[i];
  }
  const Drift d = drift(g, pts);
  EXPECT_LT(d.energy, 1e-12);
  EXPECT_LT(d.norm, 1e-12);
}

TEST(Geodesic, TrajectoryAgreesWithAtAndRunsBackwards) {
  const Geodesic g = phantom_orbit();
  const std::vector<double> times{300.0, 700.0, -250.0, 100.0};  // two restarts
  const std::vector<GeodesicPoint> pts = g.trajectory(times);
  for (std::size_t i = 0; i < times.size(); ++i) {
    const GeodesicPoint p = g.at(times[i]);
    EXPECT_EQ(pts[i].t, times[i]);
    EXPECT_NEAR(pts[i].x[0], p.x[0], 1e-11 * 90.0);
    EXPECT_NEAR(pts[i].x[1], p.x[1], 1e-11 * 90.0);
  }
  // Time reversal: from the state at t = 700 back to t = 0.
  const GeodesicPoint p = g.at(700.0);
  const Geodesic back =
      Geodesic::from_covariant(g.metric(), p.x, {p.u_lower[1], p.u_lower[2], p.u_lower[3]}, 700.0);
  const GeodesicPoint q = back.at(0.0);
  EXPECT_NEAR(q.x[0], 90.0, 1e-10 * 90.0);
  EXPECT_NEAR(q.x[1], 0.0, 1e-10 * 90.0);
  EXPECT_NEAR(q.v[1], 0.0521157, 1e-12);
  // In Schwarzschild time the orbit is mirror-symmetric about the x axis under t_S -> -t_S. The
  // Kerr–Schild time is not (t_KS = t_S + T(r), T(90) = 0): the mirror image of the point at
  // t_KS = 700 is at t_KS = -700 + 2 T(r).
  const GeodesicPoint minus = g.at(-700.0 + 2.0 * g.metric().time_offset(p.r, 90.0));
  EXPECT_NEAR(minus.x[0], p.x[0], 1e-10 * 90.0);
  EXPECT_NEAR(minus.x[1], -p.x[1], 1e-10 * 90.0);
  EXPECT_GT(std::abs(g.at(-700.0).x[0] - p.x[0]), 1e-3);  // the plain t -> -t mirror fails
}

TEST(Geodesic, RejectsBadInput) {
  const KerrSchild ks;
  EXPECT_THROW(Geodesic(ks, {10.0, 0.0, 0.0}, {0.0, 1.0, 0.0}), Error);  // not timelike
  EXPECT_THROW(Geodesic(ks, {10.0, 0.0, 0.0}, {0.0, 0.1, 0.0}, 0.0, 1e-20), Error);
  EXPECT_THROW(Geodesic(ks, {0.0, 0.0, 0.0}, {0.0, 0.0, 0.0}), Error);
  // Radial infall reaches r = 0: the integration must fail loudly, not return garbage.
  const Geodesic fall(ks, {10.0, 0.0, 0.0}, {0.0, 0.0, 0.0});
  try {
    fall.at(1000.0);
    FAIL() << "integrating into the singularity succeeded";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("geodesic"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace relsph::exact

// The Kerr metric in Cartesian Kerr–Schild coordinates (exact/kerr_schild.hpp): the metric
// against the Boyer–Lindquist form pulled back through the coordinate map (which fixes every
// sign convention), the inverse, the analytic derivatives against finite differences, the
// radius and offsets, and the normalisation used by the geodesic recovery.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <numbers>

#include "relsph/exact/error.hpp"
#include "relsph/exact/kerr_schild.hpp"

namespace relsph::exact {
namespace {

constexpr double kPi = std::numbers::pi;

// Standard Boyer–Lindquist Kerr metric in (t, r, theta, phi) (MTW eq. 33.2).
Mat4 boyer_lindquist(double M, double a, double r, double theta) {
  const double s2 = std::sin(theta) * std::sin(theta);
  const double sigma = r * r + a * a * std::cos(theta) * std::cos(theta);
  const double delta = r * r - 2.0 * M * r + a * a;
  Mat4 g{};
  g[0][0] = -(1.0 - 2.0 * M * r / sigma);
  g[0][3] = g[3][0] = -2.0 * M * a * r * s2 / sigma;
  g[1][1] = sigma / delta;
  g[2][2] = sigma;
  g[3][3] = (r * r + a * a + 2.0 * M * a * a * r * s2 / sigma) * s2;
  return g;
}

// d(t_KS, x, y, z) / d(t_BL, r, theta, phi_BL) for the map of kerr_schild.hpp:
// t = t_BL + T(r), phi = phi_BL + Phi(r), x + i y = (r + i a) e^{i phi} sin theta, z = r cos theta,
// with T' = 2 M r / Delta, Phi' = a / Delta.
Mat4 jacobian(double M, double a, double r, double theta, double phi) {
  const double delta = r * r - 2.0 * M * r + a * a;
  const double st = std::sin(theta);
  const double ct = std::cos(theta);
  const double x = (r * std::cos(phi) - a * std::sin(phi)) * st;
  const double y = (r * std::sin(phi) + a * std::cos(phi)) * st;
  const double dphi_dr = a / delta;
  Mat4 J{};  // J[alpha][mu] = d x_KS^alpha / d x_BL^mu
  J[0][0] = 1.0;
  J[0][1] = 2.0 * M * r / delta;
  J[1][1] = std::cos(phi) * st - y * dphi_dr;
  J[1][2] = (r * std::cos(phi) - a * std::sin(phi)) * ct;
  J[1][3] = -y;
  J[2][1] = std::sin(phi) * st + x * dphi_dr;
  J[2][2] = (r * std::sin(phi) + a * std::cos(phi)) * ct;
  J[2][3] = x;
  J[3][1] = ct;
  J[3][2] = -r * st;
  return J;
}

struct Sample {
  double a, r, theta, phi;
};
constexpr std::array<Sample, 6> kSamples{{{0.0, 7.0, 1.1, 0.3},
                                          {0.9, 5.0, 0.7, 2.0},
                                          {-0.6, 3.3, 2.2, -1.0},
                                          {1.0, 4.0, 0.5 * kPi, 0.9},
                                          {0.5, 1.5, 0.4, 4.0},  // inside the horizon
                                          {0.99, 12.0, 2.9, 5.5}}};

TEST(KerrSchild, PullsBackToBoyerLindquist) {
  for (const Sample& s : kSamples) {
    const KerrSchild ks(1.0, s.a);
    const Vec3 x = ks.cartesian(s.r, s.theta, s.phi);
    EXPECT_NEAR(ks.radius(x), s.r, 1e-14 * s.r);
    const Mat4 gks = ks.metric(x);
    const Mat4 J = jacobian(1.0, s.a, s.r, s.theta, s.phi);
    const Mat4 gbl = boyer_lindquist(1.0, s.a, s.r, s.theta);
    for (int m = 0; m < 4; ++m) {
      for (int n = 0; n < 4; ++n) {
        double sum = 0.0;
        for (int al = 0; al < 4; ++al) {
          for (int be = 0; be < 4; ++be) sum += J[al][m] * J[be][n] * gks[al][be];
        }
        EXPECT_NEAR(sum, gbl[m][n], 1e-12 * (1.0 + std::abs(gbl[m][n])))
            << "a " << s.a << " r " << s.r << " component " << m << n;
      }
    }
  }
}

TEST(KerrSchild, InverseAndDerivatives) {
  for (const Sample& s : kSamples) {
    const KerrSchild ks(1.0, s.a);
    const Vec3 x = ks.cartesian(s.r, s.theta, s.phi);
    const Mat4 g = ks.metric(x);
    const Mat4 gi = ks.inverse_metric(x);
    for (int m = 0; m < 4; ++m) {
      for (int n = 0; n < 4; ++n) {
        double sum = 0.0;
        for (int k = 0; k < 4; ++k) sum += g[m][k] * gi[k][n];
        EXPECT_NEAR(sum, m == n ? 1.0 : 0.0, 1e-14);
      }
    }
    // Fourth-order central differences of the metric, step 1e-3 r.
    const double d = 1e-3 * s.r;
    for (int k = 0; k < 3; ++k) {
      const Mat4 dg = ks.metric_derivative(x, k);
      auto shifted = [&](double c) {
        Vec3 y = x;
        y[k] += c * d;
        return ks.metric(y);
      };
      const Mat4 p1 = shifted(1), m1 = shifted(-1), p2 = shifted(2), m2 = shifted(-2);
      for (int m = 0; m < 4; ++m) {
        for (int n = 0; n < 4; ++n) {
          const double fd = (8.0 * (p1[m][n] - m1[m][n]) - (p2[m][n] - m2[m][n])) / (12.0 * d);
          EXPECT_NEAR(dg[m][n], fd, 1e-9) << "a " << s.a << " k " << k << " " << m << n;
        }
      }
    }
  }
}

TEST(KerrSchild, SchwarzschildLimit) {
  const KerrSchild ks;
  const Vec3 x{3.0, -4.0, 12.0};  // R = 13
  EXPECT_DOUBLE_EQ(ks.radius(x), 13.0);
  const Mat4 g = ks.metric(x);
  EXPECT_NEAR(g[0][0], -(1.0 - 2.0 / 13.0), 1e-15);
  EXPECT_NEAR(g[0][1], 2.0 / 13.0 * 3.0 / 13.0, 1e-15);  // 2 (M/r) x_i / r
  EXPECT_NEAR(g[2][3], 2.0 / 13.0 * (-4.0 / 13.0) * (12.0 / 13.0), 1e-15);
  EXPECT_DOUBLE_EQ(ks.outer_horizon(), 2.0);
  EXPECT_DOUBLE_EQ(ks.inner_horizon(), 0.0);
  // t_KS - t_S = 2M ln|r/2M - 1|.
  EXPECT_NEAR(ks.time_offset(5.0, 10.0), 2.0 * std::log(3.0 / 8.0), 1e-15);
  EXPECT_NEAR(ks.time_offset(1.0, 10.0), 2.0 * std::log(1.0 / 8.0), 1e-15);
  EXPECT_EQ(ks.azimuth_offset(5.0, 10.0), 0.0);
}

TEST(KerrSchild, OffsetsIntegrateTheirDerivatives) {
  for (double a : {0.0, 0.3, -0.8, 1.0}) {
    const KerrSchild ks(1.0, a);
    for (double r : {1.2, 2.5, 4.0, 30.0}) {
      if (std::abs(r - ks.outer_horizon()) < 0.05 || std::abs(r - ks.inner_horizon()) < 0.05) {
        continue;
      }
      const double delta = r * r - 2.0 * r + a * a;
      const double gap =
          std::min(std::abs(r - ks.outer_horizon()), std::abs(r - ks.inner_horizon()));
      const double d = 1e-4 * std::min(r, gap);
      const double dt = (ks.time_offset(r + d, 7.0) - ks.time_offset(r - d, 7.0)) / (2.0 * d);
      const double dp = (ks.azimuth_offset(r + d, 7.0) - ks.azimuth_offset(r - d, 7.0)) / (2.0 * d);
      EXPECT_NEAR(dt, 2.0 * r / delta, 1e-7 * std::abs(2.0 * r / delta)) << "a " << a << " r " << r;
      EXPECT_NEAR(dp, a / delta, 1e-7 * std::abs(a / delta) + 1e-15) << "a " << a << " r " << r;
      EXPECT_EQ(ks.time_offset(7.0, 7.0), 0.0);
    }
  }
}

TEST(KerrSchild, AzimuthInvertsCartesian) {
  for (const Sample& s : kSamples) {
    const KerrSchild ks(1.0, s.a);
    const Vec3 x = ks.cartesian(s.r, s.theta, s.phi);
    const double phi = ks.azimuth(x);
    EXPECT_NEAR(std::remainder(phi - s.phi, 2.0 * kPi), 0.0, 1e-14);
  }
  EXPECT_EQ(KerrSchild(1.0, 0.7).cartesian(3.0, 0.5 * kPi, 1.0)[2], 0.0);
}

TEST(KerrSchild, NormalisationAndEnergy) {
  int checked = 0;
  for (const Sample& s : kSamples) {
    const KerrSchild ks(1.0, s.a);
    const Vec3 x = ks.cartesian(s.r, s.theta, s.phi);
    // A slow coordinate velocity is timelike everywhere here (also inside the horizon, where
    // the Kerr–Schild t is still a time coordinate for ingoing motion).
    const Vec3 v{-0.05, 0.02, -0.1};
    Vec4 u;
    try {
      u = ks.four_velocity(x, v);
    } catch (const Error&) {
      continue;  // not timelike at this point (inside the ergoregion or horizon)
    }
    EXPECT_NEAR(ks.norm(x, u), -1.0, 1e-14);
    const Vec4 ul = ks.lower(x, u);
    EXPECT_NEAR(ks.energy_from_spatial(x, {ul[1], ul[2], ul[3]}), -ul[0], 1e-14);
    const Vec4 back = ks.raise(x, ul);
    for (int m = 0; m < 4; ++m) EXPECT_NEAR(back[m], u[m], 1e-14 * (1.0 + std::abs(u[m])));
    ++checked;
  }
  EXPECT_GE(checked, 4);
  // Inside the horizon an infalling particle: v = -0.9 x / |x|.
  const KerrSchild ks;
  const Vec3 x{0.6, 0.8, 0.0};  // r = 1
  const Vec4 u = ks.four_velocity(x, {-0.54, -0.72, 0.0});
  EXPECT_NEAR(ks.norm(x, u), -1.0, 1e-14);
  const Vec4 ul = ks.lower(x, u);
  EXPECT_NEAR(ks.energy_from_spatial(x, {ul[1], ul[2], ul[3]}), -ul[0], 1e-14);
}

TEST(KerrSchild, RejectsBadInput) {
  EXPECT_THROW(KerrSchild(0.0, 0.0), Error);
  EXPECT_THROW(KerrSchild(1.0, 1.01), Error);
  const KerrSchild ks(1.0, 0.5);
  EXPECT_THROW(ks.metric_derivative({3.0, 0.0, 0.0}, 3), Error);
  EXPECT_THROW(ks.time_offset(ks.outer_horizon(), 5.0), Error);
  try {
    ks.four_velocity({10.0, 0.0, 0.0}, {0.0, 1.5, 0.0});
    FAIL() << "a superluminal velocity was accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("not timelike"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace relsph::exact

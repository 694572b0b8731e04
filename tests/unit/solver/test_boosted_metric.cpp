// The Lorentz boost (lorentz_boost.hpp) and the boosted Kerr–Schild metric (metric.hpp): the
// boost against the textbook matrix, and the metric against properties that hold without
// reference to how it is computed (unit determinant, a pattern that moves with the hole, the
// hole at rest when V = 0, the Kerr–Schild form eta + f l l with l null).
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <Eigen/LU>
#include <cmath>
#include <random>

#include "relsph/solver/lorentz_boost.hpp"
#include "relsph/solver/metric.hpp"
#include "relsph/solver/vector.hpp"

namespace relsph::solver {
namespace {

// L(V): rest frame to computing frame, written from the textbook form.
Eigen::Matrix4d lorentz_matrix(const Eigen::Vector3d& V) {
  const double v2 = V.squaredNorm();
  const double gamma = 1.0 / std::sqrt(1.0 - v2);
  Eigen::Matrix4d L = Eigen::Matrix4d::Identity();
  L(0, 0) = gamma;
  L.block<1, 3>(0, 1) = gamma * V.transpose();
  L.block<3, 1>(1, 0) = gamma * V;
  L.block<3, 3>(1, 1) += (gamma - 1.0) / v2 * V * V.transpose();
  return L;
}

Eigen::Matrix4d eta() { return Eigen::Vector4d(-1.0, 1.0, 1.0, 1.0).asDiagonal(); }

Eigen::Matrix4d plain(const MetricComponents<Dual<4>>& c) {
  Eigen::Matrix4d g;
  for (int i = 0; i < 4; ++i) {
    for (int j = 0; j < 4; ++j)
      g(i, j) = c[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)].v;
  }
  return g;
}

template <class M>
MetricComponents<Dual<4>> seeded(const M& m, const Eigen::Vector4d& e) {
  MetricComponents<Dual<4>> c;
  m.components(Dual<4>(e[0], 0), Dual<4>(e[1], 1), Dual<4>(e[2], 2), Dual<4>(e[3], 3), c);
  return c;
}

TEST(LorentzBoost, IsTheTextbookMatrixBothWays) {
  const LorentzBoost boost{{0.3, -0.5, 0.4}};
  const Eigen::Vector3d V(0.3, -0.5, 0.4);
  const Eigen::Matrix4d L = lorentz_matrix(V);
  const Eigen::Matrix4d back = lorentz_matrix(-V);
  EXPECT_NEAR((L * back - Eigen::Matrix4d::Identity()).norm(), 0.0, 1e-15);
  // The boost keeps eta: L^T eta L = eta.
  EXPECT_NEAR((L.transpose() * eta() * L - eta()).norm(), 0.0, 1e-14);
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> c(-10.0, 10.0);
  for (int k = 0; k < 20; ++k) {
    const Eigen::Vector4d e(c(rng), c(rng), c(rng), c(rng));
    const auto rest = boost.to_rest<double>({e[0], e[1], e[2], e[3]});
    const auto there = boost.to_computing<double>({e[0], e[1], e[2], e[3]});
    const Eigen::Vector4d rest_m = back * e;
    const Eigen::Vector4d there_m = L * e;
    for (int i = 0; i < 4; ++i) {
      EXPECT_NEAR(rest[static_cast<std::size_t>(i)], rest_m[i], 1e-13);
      EXPECT_NEAR(there[static_cast<std::size_t>(i)], there_m[i], 1e-13);
    }
    const auto J = boost.jacobian_to_rest();
    for (int i = 0; i < 4; ++i) {
      for (int j = 0; j < 4; ++j)
        EXPECT_NEAR(J[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)], back(i, j), 1e-15);
    }
  }
  // The body sits at the rest frame's origin: at x = V t in the computing frame.
  const double t = 7.0;
  EXPECT_NEAR(boost.rest_distance(t, {0.3 * t, -0.5 * t, 0.4 * t}), 0.0, 1e-14);
  // At rest the boost is the identity, to the bit.
  const LorentzBoost none{};
  EXPECT_TRUE(none.identity());
  const auto same = none.to_rest<double>({1.25, -3.5, 0.125, 2.0});
  EXPECT_EQ(same[0], 1.25);
  EXPECT_EQ(same[1], -3.5);
  EXPECT_EQ(same[2], 0.125);
  EXPECT_EQ(same[3], 2.0);
}

TEST(BoostedKerrSchild, AtRestIsKerrSchild) {
  for (const double spin : {0.0, 0.9}) {
    const KerrSchild hole{1.0, spin};
    const BoostedKerrSchild moving{hole, LorentzBoost{}};
    const Eigen::Vector4d e(3.0, 4.0, -3.0, 1.5);
    const auto a = seeded(hole, e);
    const auto b = seeded(moving, e);
    for (std::size_t i = 0; i < 4; ++i) {
      for (std::size_t j = 0; j < 4; ++j) {
        EXPECT_DOUBLE_EQ(b[i][j].v, a[i][j].v) << i << j;
        for (std::size_t l = 0; l < 4; ++l) EXPECT_NEAR(b[i][j].d[l], a[i][j].d[l], 1e-15);
      }
    }
  }
}

// The metric of a hole moving with V: (1) g = L^-T g'(L^-1 x) L^-1 with the textbook matrix,
// (2) det g = -1 (sqrt(-g) = 1, as for the hole at rest), (3) stationary in the hole's frame:
// d_t g + V^i d_i g = 0, (4) the Kerr–Schild form: g - eta = f l l with l null for eta.
TEST(BoostedKerrSchild, IsTheRestMetricCarriedByTheBoost) {
  const Eigen::Vector3d V(0.5, 0.2, -0.1);
  const Eigen::Matrix4d back = lorentz_matrix(-V);
  for (const double spin : {0.0, 0.9}) {
    const KerrSchild hole{1.0, spin};
    const BoostedKerrSchild moving{hole, LorentzBoost{{V[0], V[1], V[2]}}};
    std::mt19937_64 rng(11);
    std::uniform_real_distribution<double> c(-12.0, 12.0);
    int checked = 0;
    while (checked < 50) {
      const Eigen::Vector4d e(c(rng), c(rng), c(rng), c(rng));
      const Eigen::Vector4d rest = back * e;
      if (rest.tail<3>().norm() < 2.5) continue;
      const auto g = seeded(moving, e);
      const Eigen::Matrix4d G = plain(g);
      const Eigen::Matrix4d expected = back.transpose() * plain(seeded(hole, rest)) * back;
      EXPECT_NEAR((G - expected).norm(), 0.0, 1e-13 * expected.norm());
      EXPECT_NEAR(G.determinant(), -1.0, 1e-12);
      for (std::size_t i = 0; i < 4; ++i) {
        for (std::size_t j = 0; j < 4; ++j) {
          const auto& d = g[i][j].d;
          EXPECT_NEAR(d[0] + V[0] * d[1] + V[1] * d[2] + V[2] * d[3], 0.0, 1e-13) << i << j;
        }
      }
      // g - eta = f l l: rank one, and l (an eigenvector) null for eta.
      const Eigen::Matrix4d H = G - eta();
      Eigen::Vector4d l = H.col(0) / std::sqrt(std::abs(H(0, 0)));
      EXPECT_NEAR((H - std::copysign(1.0, H(0, 0)) * l * l.transpose()).norm(), 0.0,
                  1e-12 * H.norm());
      EXPECT_NEAR(l.dot(eta() * l), 0.0, 1e-12 * l.squaredNorm());
      ++checked;
    }
    // The derivatives that metric_at passes on are the duals' (a moving pattern has d_t g != 0).
    const LocalMetric<3> m = metric_at<BoostedKerrSchild, 3>(moving, 1.0, Vec<3>(6.0, -2.0, 3.0));
    EXPECT_NEAR(m.sqrt_minus_g(), 1.0, 1e-13);
    EXPECT_GT(m.dg[0].norm(), 1e-3);
  }
  EXPECT_FALSE(BoostedKerrSchild::is_static);
  EXPECT_TRUE(BoostedKerrSchild::dimension_allowed(3));
  EXPECT_FALSE(BoostedKerrSchild::dimension_allowed(1));
}

}  // namespace
}  // namespace relsph::solver

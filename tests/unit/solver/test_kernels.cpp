// Kernels (solver/kernels.hpp): normalisation in 1-D, 2-D and 3-D, derivatives, the h-derivative,
// and the lattice sums behind the choice eta = 1 for M4 in 1-D.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "relsph/solver/kernels.hpp"

namespace relsph::solver {
namespace {

// ∫ W dV over the support by Simpson's rule in r with the D-sphere surface factor.
template <class K, int D>
double normalisation() {
  using Ops = KernelOps<K, D>;
  const double h = 0.7;
  const int n = 20000;
  const double rmax = K::support * h;
  const double dr = rmax / n;
  const double surface = D == 1 ? 2.0 : D == 2 ? 2.0 * std::numbers::pi : 4.0 * std::numbers::pi;
  double sum = 0.0;
  for (int i = 0; i <= n; ++i) {
    const double r = i * dr;
    const double weight = (i == 0 || i == n) ? 1.0 : (i % 2 ? 4.0 : 2.0);
    sum += weight * Ops::value(r, h) * std::pow(r, D - 1);
  }
  return surface * sum * dr / 3.0;
}

template <class K, int D>
void check_derivatives() {
  using Ops = KernelOps<K, D>;
  for (double h : {0.3, 1.0, 2.5}) {
    for (double q : {0.1, 0.5, 0.99, 1.01, 1.5, 1.9}) {
      const double r = q * h;
      const double d = 1e-6 * h;
      const double dr = (Ops::value(r + d, h) - Ops::value(r - d, h)) / (2 * d);
      EXPECT_NEAR(Ops::radial_derivative(r, h), dr, 1e-7 * std::abs(Ops::value(0.0, h)) / h)
          << K::name << " q " << q;
      const double dh = (Ops::value(r, h + d) - Ops::value(r, h - d)) / (2 * d);
      EXPECT_NEAR(Ops::h_derivative(r, h), dh, 1e-7 * std::abs(Ops::value(0.0, h)) / h)
          << K::name << " q " << q;
    }
    EXPECT_EQ(Ops::value(K::support * h, h), 0.0);
    EXPECT_EQ(Ops::radial_derivative(K::support * h * 1.0001, h), 0.0);
  }
}

TEST(Kernels, AreNormalisedInEveryDimension) {
  EXPECT_NEAR((normalisation<CubicSpline<1>, 1>()), 1.0, 1e-10);
  EXPECT_NEAR((normalisation<CubicSpline<2>, 2>()), 1.0, 1e-10);
  EXPECT_NEAR((normalisation<CubicSpline<3>, 3>()), 1.0, 1e-10);
  EXPECT_NEAR((normalisation<WendlandC2<1>, 1>()), 1.0, 1e-10);
  EXPECT_NEAR((normalisation<WendlandC2<2>, 2>()), 1.0, 1e-10);
  EXPECT_NEAR((normalisation<WendlandC2<3>, 3>()), 1.0, 1e-10);
  EXPECT_NEAR((normalisation<WendlandC4<1>, 1>()), 1.0, 1e-10);
  EXPECT_NEAR((normalisation<WendlandC4<2>, 2>()), 1.0, 1e-10);
  EXPECT_NEAR((normalisation<WendlandC4<3>, 3>()), 1.0, 1e-10);
}

TEST(Kernels, DerivativesMatchFiniteDifferences) {
  check_derivatives<CubicSpline<1>, 1>();
  check_derivatives<CubicSpline<3>, 3>();
  check_derivatives<WendlandC2<1>, 1>();
  check_derivatives<WendlandC2<2>, 2>();
  check_derivatives<WendlandC4<1>, 1>();
  check_derivatives<WendlandC4<3>, 3>();
}

// The lattice sum dx sum_k W(k dx, eta dx) is what SPH returns for the density of a uniform
// lattice. For M4 it is exactly 1 at integer eta and about 1 + 2e-3 at eta = 1.2: a density
// bias that no resolution removes, which is why the scenes use eta = 1 with M4.
TEST(Kernels, CubicSplineLatticeSumIsExactAtIntegerEta) {
  using Ops = KernelOps<CubicSpline<1>, 1>;
  const auto lattice_sum = [](double eta) {
    double s = 0.0;
    for (int k = -10; k <= 10; ++k) s += Ops::value(std::abs(k), eta);
    return s;
  };
  EXPECT_NEAR(lattice_sum(1.0), 1.0, 1e-15);
  EXPECT_NEAR(lattice_sum(2.0), 1.0, 1e-15);
  EXPECT_NEAR(lattice_sum(1.2), 1.0 + 1.8e-3, 1e-4);
}

}  // namespace
}  // namespace relsph::solver

// The integral-approach gradients of the pressure terms (integral_gradients.hpp): their pair
// terms conserve and act, the pressure force is -grad P / N to second order, and moments of
// neighbours near a line are not used (the kernel gradient stands in). Their traversal, C at
// ghosts and mirrors, is checked against the brute-force sum in test_pair_sums.cpp.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

#include "lattice_fixtures.hpp"
#include "pair_sum_fixtures.hpp"
#include "relsph/solver/integral_gradients.hpp"
#include "relsph/solver/simulation.hpp"

namespace relsph::solver {
namespace {

using namespace pair_sum_test;

// The integral-approach gradients keep the pair terms antisymmetric: in a periodic box the rates
// sum to zero (sum nu dS/dt, sum nu deps/dt to round-off), and they are not the kernel
// gradients' (the option acts). A pair term that took C_a for both partners fails the first.
template <int D>
void integral_gradients_conserve_and_act(int side, unsigned seed) {
  SolverParams params;
  const auto kernel = rates_summing_to_zero<D>(params, side, seed);
  params.integral_gradients = true;
  const auto integral = rates_summing_to_zero<D>(params, side, seed);
  EXPECT_GT(largest_change<D>(kernel, integral), 1e-2);
}

// Neighbours on a line do not span the plane, and nearly on a line they make the inverse moment,
// and the pressure force, huge: such a moment is not used (integral_moment_usable).
TEST(PairSums, IntegralMomentsNearALineAreNotUsed) {
  ParticleSet<2> p;
  p.resize(5, false, true);
  for (std::size_t i = 0; i < 5; ++i) {
    p.x[i] = Vec<2>(0.1 * static_cast<double>(i), 0.5);
    p.nu[i] = 1.0;
    p.N[i] = 1.0;
    p.h[i] = 0.1;
  }
  const auto moment_at_2 = [&] {
    IntegralMatrix<2> m = IntegralMatrix<2>::Zero();
    for (std::size_t b = 0; b < 5; ++b) integral_moment_pair<CubicSpline<2>, 2>(p, 2, 10.0, b, m);
    return m;
  };
  EXPECT_GT(moment_at_2().trace(), 0.0);
  EXPECT_FALSE(integral_moment_usable<2>(moment_at_2()));
  p.x[3][1] = 0.5 + 1e-4;  // 1e-3 h off the line
  EXPECT_FALSE(integral_moment_usable<2>(moment_at_2()));
  p.x[3][1] = 0.55;  // half a smoothing length off: a usable moment
  EXPECT_TRUE(integral_moment_usable<2>(moment_at_2()));
  IntegralMatrix<2> nan = moment_at_2();
  nan(0, 1) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(integral_moment_usable<2>(nan));
}

// A zigzag row in a periodic plane (offsets of 1e-6 across it): every particle's neighbours lie
// nearly on a line, so each takes the kernel gradient in both of its pairs' terms. The rates sum
// to zero and stay within a factor 3 of the kernel gradient's: they differ by the grad-h factor,
// which the integral gradients leave out (largest |dS/dt| 0.74 against 1.49 measured). With the
// inverse moments used, the same row at uniform P gave |dS/dt| = 7.7e4 against 3e-4.
TEST(PairSums, IntegralGradientsFallBackToTheKernelOnAZigzagRow) {
  const auto zigzag = [] {
    const std::size_t n = 40;
    ParticleSet<2> row;
    row.resize(n, false, true);
    for (std::size_t i = 0; i < n; ++i) {
      row.x[i] = Vec<2>((static_cast<double>(i) + 0.5) / n, 0.5 + (i % 2 ? 1e-6 : -1e-6));
      row.v[i] = Vec<2>(0.2 * std::sin(0.3 * static_cast<double>(i)), 0.0);
      row.gamma[i] = 1.0 / std::sqrt(1.0 - row.v[i].squaredNorm());
      row.nu[i] = 1.0 / n;
      row.N[i] = 1.0;
      row.h[i] = 1.0 / n;
      row.P[i] = 1.0 + 0.5 * std::cos(0.7 * static_cast<double>(i));
      row.id[i] = static_cast<std::int64_t>(i);
      row.K[i] = 0.0;
    }
    return row;
  };
  const auto rates = [&](bool integral, long* fallbacks) {
    SolverParams params;
    params.eta = 1.2;
    params.domain = periodic_box(2);
    params.integral_gradients = integral;
    Simulation<Switched<2>> sim(IdealGasEos{5.0 / 3.0}, params, zigzag());
    const Derivatives<2> d = sim.evaluate_rates();
    if (fallbacks) *fallbacks = sim.counters().integral_fallbacks;
    Vec<2> sum = Vec<2>::Zero();
    Vec<2> abs = Vec<2>::Zero();
    double largest = 0.0;
    for (std::size_t i = 0; i < sim.particles().n_real; ++i) {
      sum += sim.particles().nu[i] * d.dS[i];
      abs += (sim.particles().nu[i] * d.dS[i]).cwiseAbs();
      largest = std::max(largest, d.dS[i].norm());
    }
    EXPECT_LT(std::abs(sum[0]), 1e-13 * abs[0]);
    return largest;
  };
  long fallbacks = 0;
  const double kernel = rates(false, nullptr);
  const double integral = rates(true, &fallbacks);
  EXPECT_GE(fallbacks, 40);
  EXPECT_GT(kernel, 0.0);
  EXPECT_LT(integral, 3.0 * kernel) << integral << " " << kernel;
  EXPECT_GT(integral, kernel / 3.0) << integral << " " << kernel;
}

// The integral gradients' pressure force is -grad P / N to second order in the spacing (a
// periodic lattice at rest, uniform N, P = 1 + 0.1 sin 2 pi x): its mean error relative to the
// mean |grad P / N| falls by 4 per halving of the spacing. A sign error, or the kernel's
// normalisation in G but not in C, fails it (neither breaks the pair antisymmetry).
template <int D>
double integral_pressure_force_error(int side) {
  const std::size_t n = static_cast<std::size_t>(std::pow(side, D));
  ParticleSet<D> p;
  p.resize(n, false, true);
  for (std::size_t i = 0; i < n; ++i) {
    p.x[i] = lattice_test::lattice_site<D>(i, side);
    p.v[i] = Vec<D>::Zero();
    p.gamma[i] = 1.0;
    p.nu[i] = 1.0 / static_cast<double>(n);
    p.N[i] = 1.0;
    p.h[i] = 1.0 / side;
    p.P[i] = 1.0 + 0.1 * std::sin(2.0 * std::numbers::pi * p.x[i][0]);
    p.id[i] = static_cast<std::int64_t>(i);
    p.K[i] = 0.0;
  }
  SolverParams params;
  params.eta = D == 1 ? 1.0 : 1.3032016953283547;
  params.domain = periodic_box(D);
  params.integral_gradients = true;
  Simulation<Switched<D>> sim(IdealGasEos{5.0 / 3.0}, params, std::move(p));
  const Derivatives<D> d = sim.evaluate_rates();
  const ParticleSet<D>& q = sim.particles();
  double error = 0.0;
  double scale = 0.0;
  for (std::size_t i = 0; i < q.n_real; ++i) {
    const double exact =
        -0.2 * std::numbers::pi * std::cos(2.0 * std::numbers::pi * q.x[i][0]) / q.N[i];
    error += std::abs(d.dS[i][0] - exact);
    scale += std::abs(exact);
  }
  return error / scale;
}

TEST(PairSums, IntegralGradientsGiveThePressureForceToSecondOrder) {
  const double coarse_1d = integral_pressure_force_error<1>(100);
  const double fine_1d = integral_pressure_force_error<1>(200);
  EXPECT_LT(fine_1d, 1e-3);
  EXPECT_GT(coarse_1d / fine_1d, 3.5) << coarse_1d << " " << fine_1d;
  const double coarse_2d = integral_pressure_force_error<2>(32);
  const double fine_2d = integral_pressure_force_error<2>(64);
  EXPECT_LT(fine_2d, 5e-3);
  EXPECT_GT(coarse_2d / fine_2d, 3.5) << coarse_2d << " " << fine_2d;
}

TEST(PairSums, IntegralGradientsConserveAndAct) {
  integral_gradients_conserve_and_act<1>(40, 25);
  integral_gradients_conserve_and_act<2>(14, 26);
  integral_gradients_conserve_and_act<3>(7, 27);
}

}  // namespace
}  // namespace relsph::solver

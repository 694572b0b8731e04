// The reconstruction limiter of the dissipation (reconstruction.hpp): van Leer's function, the
// pair factor f_ab, and the linearly exact slopes of S on irregular particle sets.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "lattice_fixtures.hpp"
#include "relsph/solver/kernels.hpp"
#include "relsph/solver/neighbours.hpp"
#include "relsph/solver/reconstruction.hpp"

namespace relsph::solver {
namespace {

TEST(Reconstruction, LimitersAreSymmetricAndBounded) {
  for (SlopeLimiter kind : {SlopeLimiter::VanLeer, SlopeLimiter::Minmod}) {
    EXPECT_EQ(slope_limiter(kind, 2.0, 2.0), 1.0);
    EXPECT_EQ(slope_limiter(kind, -3.0, -3.0), 1.0);
    EXPECT_EQ(slope_limiter(kind, 1.0, -1.0), 0.0);
    EXPECT_EQ(slope_limiter(kind, 0.0, 1.0), 0.0);
    EXPECT_EQ(slope_limiter(kind, 1.0, 0.0), 0.0);
    for (double ratio : {1e-8, 0.1, 0.5, 0.9, 1.1, 7.0, 1e8}) {
      const double phi = slope_limiter(kind, ratio, 1.0);
      EXPECT_GT(phi, 0.0);
      EXPECT_LE(phi, 1.0);
      EXPECT_DOUBLE_EQ(phi, slope_limiter(kind, 1.0, ratio));
    }
  }
  EXPECT_EQ(slope_limiter(SlopeLimiter::None, 1.0, 1.0), 0.0);
  // Phi (g_a + g_b)/2 at g = 3, 1: van Leer's harmonic mean 2 g_a g_b/(g_a + g_b) = 1.5, minmod's
  // smaller slope 1.
  EXPECT_DOUBLE_EQ(slope_limiter(SlopeLimiter::VanLeer, 3.0, 1.0) * 2.0, 1.5);
  EXPECT_DOUBLE_EQ(slope_limiter(SlopeLimiter::Minmod, 3.0, 1.0) * 2.0, 1.0);
  EXPECT_DOUBLE_EQ(slope_limiter(SlopeLimiter::Minmod, -1.0, -3.0) * -2.0, -1.0);
}

TEST(Reconstruction, FactorVanishesOnALinearProfileAndIsOneAtAJump) {
  // S linear with slope g: the midpoint values agree, so nothing is left to dissipate.
  const double g = -0.7;
  const double r = 0.013;
  EXPECT_NEAR(reconstruction_factor(SlopeLimiter::VanLeer, g * r, g, g, r), 0.0, 1e-15);
  // A step between flat states: the full jump.
  EXPECT_EQ(reconstruction_factor(SlopeLimiter::VanLeer, 0.4, 0.0, 0.0, r), 1.0);
  // Slopes of opposite sign (an extremum between a and b): no reconstruction.
  EXPECT_EQ(reconstruction_factor(SlopeLimiter::VanLeer, 0.4, 1.0, -1.0, r), 1.0);
  // Equal slopes that explain half the jump leave half of it.
  EXPECT_NEAR(reconstruction_factor(SlopeLimiter::VanLeer, 2.0 * g * r, g, g, r), 0.5, 1e-15);
  // Slopes that over-explain the jump (or point against it) clamp to [0, 1].
  EXPECT_EQ(reconstruction_factor(SlopeLimiter::VanLeer, 0.5 * g * r, g, g, r), 0.0);
  EXPECT_EQ(reconstruction_factor(SlopeLimiter::VanLeer, -g * r, g, g, r), 1.0);
  // No jump: no limiting.
  EXPECT_EQ(reconstruction_factor(SlopeLimiter::VanLeer, 0.0, g, g, r), 1.0);
}

TEST(Reconstruction, CompressionFloorFollowsThePairMachNumber) {
  const double mach = 0.5;
  // Receding or at rest relative to each other: no floor (e runs from b to a, so a pair
  // approaches when v_b.e > v_a.e).
  EXPECT_EQ(compression_floor(0.3, 0.1, 0.2, 0.2, mach), 0.0);
  EXPECT_EQ(compression_floor(0.3, 0.3, 0.2, 0.2, mach), 0.0);
  // Slow approach: w/(M c_s), with the relativistic velocity difference.
  const double w = (0.15 - 0.1) / (1.0 - 0.1 * 0.15);
  EXPECT_DOUBLE_EQ(compression_floor(0.1, 0.15, 0.3, 0.1, mach), w / (mach * 0.2));
  // Symmetric: (a, b) -> (b, a) reverses e, so both line-of-sight velocities change sign.
  EXPECT_DOUBLE_EQ(compression_floor(-0.15, -0.1, 0.1, 0.3, mach),
                   compression_floor(0.1, 0.15, 0.3, 0.1, mach));
  // Neighbours in a flow at gamma = 22 that differ by 1e-3 in v approach at 0.33 in their own
  // frames, not 1e-3: the floor sees the relativistic difference.
  const double w_rel = 0.001 / (1.0 - 0.998 * 0.999);
  EXPECT_NEAR(w_rel, 0.3336, 1e-4);
  EXPECT_NEAR(compression_floor(0.998, 0.999, 0.9, 0.9, mach), w_rel / 0.45, 1e-12);
  // A shock in cold gas (c_s -> 0): the full K.
  EXPECT_EQ(compression_floor(-0.5, 0.0, 0.0, 0.0, mach), 1.0);
  EXPECT_EQ(compression_floor(-0.5, 0.0, 0.3, 0.2, mach), 1.0);
}

// On a jittered lattice with random baryon numbers and h, S = S0 + G0 x is differentiated
// exactly (to round-off) by the linearly exact estimate.
template <int D>
void slopes_exact_for_linear_momentum(unsigned seed) {
  using Kernel = CubicSpline<D>;
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> jitter(-0.3, 0.3);
  std::uniform_real_distribution<double> unit(0.5, 2.0);
  std::uniform_real_distribution<double> coeff(-1.0, 1.0);
  // Supports of 2.4 to 4 spacings: every particle, corners included, sees neighbours spanning
  // all D directions (else the moment matrix is singular and no estimate is linearly exact).
  std::uniform_real_distribution<double> smoothing(1.2, 2.0);
  const int side = D == 1 ? 40 : D == 2 ? 14 : 7;
  const std::size_t n = static_cast<std::size_t>(std::pow(side, D));
  SlopeMatrix<D> g0;
  for (int i = 0; i < D; ++i)
    for (int j = 0; j < D; ++j) g0(i, j) = coeff(rng);
  ParticleSet<D> p;
  p.resize(n, false, false);
  for (std::size_t i = 0; i < n; ++i) {
    p.x[i] = lattice_test::lattice_site<D>(i, side, [&] { return jitter(rng); });
    p.nu[i] = unit(rng);
    p.h[i] = smoothing(rng) / side;
    p.S[i] = Vec<D>::Constant(0.2) + g0 * p.x[i];
    p.source[i] = i;
  }
  p.n_real = n;
  Neighbours<D> nb;
  nb.build(p.x, n, 1);
  std::vector<double> radius(n);
  for (std::size_t i = 0; i < n; ++i) radius[i] = Kernel::support * p.h[i];
  nb.build_symmetric(radius, n, 1);
  std::vector<SlopeMatrix<D>> slopes;
  compute_momentum_slopes<Kernel, D>(p, nb, false, slopes, 1);
  for (std::size_t i = 0; i < n; ++i)
    EXPECT_LT((slopes[i] - g0).cwiseAbs().maxCoeff(), 1e-11)
        << "particle " << i << " (D = " << D << ")";
}

TEST(Reconstruction, SlopesAreExactForLinearMomentumIn1D) {
  slopes_exact_for_linear_momentum<1>(1);
}
TEST(Reconstruction, SlopesAreExactForLinearMomentumIn2D) {
  slopes_exact_for_linear_momentum<2>(2);
}
TEST(Reconstruction, SlopesAreExactForLinearMomentumIn3D) {
  slopes_exact_for_linear_momentum<3>(3);
}

}  // namespace
}  // namespace relsph::solver

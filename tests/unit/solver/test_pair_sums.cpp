// Every particle's density, grad-h sum and rates (dS/dt, deps/dt, with switched dissipation)
// from the solver's traversal (ghosts, neighbour backend) against an O(N^2) brute-force sum of
// the same pair functions over all particles and all their periodic or mirror images, in 1-, 2-
// and 3-D, to 1e-12 relative to the sum of the absolute pair terms (SWIFT's test27cells idea:
// forces in uniform regions cancel to round-off, so a relative error of the total would say
// nothing).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <random>

#include "relsph/solver/forces.hpp"
#include "relsph/solver/pair_interactions.hpp"
#include "relsph/solver/simulation.hpp"

namespace relsph::solver {
namespace {

template <int D>
using Switched = Physics<D, CubicSpline, IdealGasEos, SwitchedDissipation, true>;

// A jittered lattice of side^D particles in the unit box with random baryon numbers,
// velocities, pressures and K (h varies by a factor ~2 between neighbours).
template <int D>
ParticleSet<D> random_state(int side, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> jitter(-0.3, 0.3);
  std::uniform_real_distribution<double> mass(0.5, 2.0);
  std::uniform_real_distribution<double> vel(-0.5, 0.5);
  std::uniform_real_distribution<double> pres(0.5, 5.0);
  std::uniform_real_distribution<double> k(0.0, 1.0);
  const std::size_t n = static_cast<std::size_t>(std::pow(side, D));
  ParticleSet<D> p;
  p.resize(n, false, true);
  for (std::size_t i = 0; i < n; ++i) {
    std::size_t rest = i;
    for (int d = 0; d < D; ++d) {
      p.x[i][d] =
          (static_cast<double>(rest % static_cast<std::size_t>(side)) + 0.5 + jitter(rng)) / side;
      rest /= static_cast<std::size_t>(side);
      p.v[i][d] = vel(rng) / D;
    }
    p.nu[i] = mass(rng) / static_cast<double>(n);
    p.N[i] = 1.0;
    p.h[i] = 1.0 / side;
    p.gamma[i] = 1.0 / std::sqrt(1.0 - p.v[i].squaredNorm());
    p.P[i] = pres(rng);
    p.id[i] = static_cast<std::int64_t>(i);
    p.K[i] = k(rng);
  }
  return p;
}

// All images of the real particles that can reach the box: shifts by the period along periodic
// axes, reflections across walls (velocity and momentum components reversed), in every
// combination (edges and corners included).
template <int D>
ParticleSet<D> all_images(const ParticleSet<D>& real, const Domain& dom) {
  ParticleSet<D> out = real;
  out.n_real = real.n_real;
  for (int d = 0; d < D; ++d) {
    const Axis& ax = dom.axis[static_cast<std::size_t>(d)];
    const std::size_t present = out.size();
    for (int side = 0; side < 2; ++side) {
      if (!(side == 0 ? ax.lower_has_ghosts() : ax.upper_has_ghosts())) continue;
      for (std::size_t i = 0; i < present; ++i) {
        const std::size_t g = out.size();
        out.resize(g + 1, true, true);
        out.for_each_field([&](const FieldInfo&, auto& field) {
          if (field.size() > g) field[g] = field[i];
        });
        if (ax.periodic()) {
          out.x[g][d] += side == 0 ? -ax.length() : ax.length();
        } else {
          out.x[g][d] = 2.0 * (side == 0 ? ax.min : ax.max) - out.x[g][d];
          out.v[g][d] = -out.v[g][d];
          out.S[g][d] = -out.S[g][d];
        }
      }
    }
  }
  return out;
}

// dS/dx of every image by its own brute-force sum over all images (reconstruction.hpp), so that
// the solver's copy of the sources' slopes to their ghosts (with mirror reversals) is checked too.
template <class Kernel, int D>
std::vector<SlopeMatrix<D>> brute_force_slopes(const ParticleSet<D>& images) {
  std::vector<SlopeMatrix<D>> slopes(images.size());
  for (std::size_t a = 0; a < images.size(); ++a) {
    MomentumSlopeSums<D> sums;
    for (std::size_t b = 0; b < images.size(); ++b)
      momentum_slope_pair<Kernel, D>(images, a, images.h[a], b, sums);
    slopes[a] = sums.grad_S * sums.moment.inverse();
  }
  return slopes;
}

// C_a of the integral-approach gradients of every image by its own brute-force sum over all
// images (integral_gradients.hpp), which checks the ghosts' copies with mirror reversals too.
template <class Kernel, int D>
void brute_force_integral_matrices(const ParticleSet<D>& images, ForceFactors<D>& factors) {
  factors.integral.resize(images.size());
  factors.integral_usable.resize(images.size());
  for (std::size_t a = 0; a < images.size(); ++a) {
    IntegralMatrix<D> moment = IntegralMatrix<D>::Zero();
    for (std::size_t b = 0; b < images.size(); ++b)
      integral_moment_pair<Kernel, D>(images, a, 1.0 / images.h[a], b, moment);
    factors.integral_usable[a] = integral_moment_usable<D>(moment) ? 1 : 0;
    factors.integral[a] = moment.inverse();
  }
}

template <int D>
void compare_with_brute_force(const Domain& dom, int side, unsigned seed,
                              SlopeLimiter reconstruction = SlopeLimiter::None,
                              CourantSpeed courant = CourantSpeed::Lab,
                              double reconstruction_mach = 0.0, bool integral = false) {
  using Phys = Switched<D>;
  using Kernel = typename Phys::Kernel;
  using Ops = KernelOps<Kernel, D>;
  SolverParams params;
  params.eta = 1.2;
  params.domain = dom;
  params.dissipation.energy_all_pairs = false;
  params.dissipation.reconstruction = reconstruction;
  params.dissipation.reconstruction_mach = reconstruction_mach;
  params.courant_speed = courant;
  params.integral_gradients = integral;
  Simulation<Phys> sim(IdealGasEos{5.0 / 3.0}, params, random_state<D>(side, seed));
  const Derivatives<D> rates = sim.evaluate_rates();
  const ParticleSet<D>& p = sim.particles();
  const std::size_t nr = p.n_real;
  ParticleSet<D> real = p;
  real.resize(nr, true, true);
  const ParticleSet<D> images = all_images(real, dom);
  ForceFactors<D> factors;
  factors.flow_courant = courant == CourantSpeed::Flow;
  factors.integral_gradients = integral;
  compute_force_factors<Phys>(images, factors, 1);
  if (reconstruction != SlopeLimiter::None) factors.slopes = brute_force_slopes<Kernel, D>(images);
  if (integral) brute_force_integral_matrices<Kernel, D>(images, factors);
  DissipationParams diss = params.dissipation;

  std::size_t checked_pairs = 0;
  for (std::size_t a = 0; a < nr; ++a) {
    // Density and the grad-h sum at the solver's h.
    const double hinv = 1.0 / p.h[a];
    double s0 = 0.0;
    double s1 = 0.0;
    double s1_abs = 0.0;
    for (std::size_t b = 0; b < images.size(); ++b) {
      double t0 = 0.0;
      double t1 = 0.0;
      density_pair<Kernel, D>(pair_distance<D>(p.x[a], images.x[b]), hinv, images.nu[b], t0, t1);
      s0 += t0;
      s1 += t1;
      s1_abs += std::abs(t1);
    }
    const double norm = Ops::norm(hinv);
    EXPECT_NEAR(p.N[a], norm * s0, 1e-12 * norm * s0)
        << "N of particle " << a << " (D = " << D << ")";
    const double omega = 1.0 - p.h[a] / (D * p.N[a]) * norm * hinv * s1;
    EXPECT_NEAR(p.omega[a], omega, 1e-12 * p.h[a] / (D * p.N[a]) * norm * hinv * s1_abs + 1e-15)
        << "Omega of particle " << a;
    // Rates: the same pair function over every image, and the sum of the absolute terms.
    const ForceSelf<D> self = make_force_self(p, factors, a);
    ForceSums<D> sum;
    Vec<D> ds_abs = Vec<D>::Zero();
    double deps_abs = 0.0;
    for (std::size_t b = 0; b < images.size(); ++b) {
      ForceSums<D> term;
      force_pair<Phys>(images, factors, diss, self, b, term);
      force_pair<Phys>(images, factors, diss, self, b, sum);
      ds_abs += term.dS.cwiseAbs();
      deps_abs += std::abs(term.deps);
      if (term.vsig_max > 0.0) ++checked_pairs;
    }
    for (int d = 0; d < D; ++d) {
      EXPECT_NEAR(rates.dS[a][d], sum.dS[d], 1e-12 * ds_abs[d] + 1e-300)
          << "dS[" << d << "] of particle " << a;
    }
    EXPECT_NEAR(rates.deps[a], sum.deps, 1e-12 * deps_abs + 1e-300) << "deps of particle " << a;
    EXPECT_EQ(rates.vsig_max[a], sum.vsig_max) << "signal speed of particle " << a;
    if (courant == CourantSpeed::Flow) {
      EXPECT_EQ(rates.vsig_courant[a], sum.vsig_courant) << "Courant speed of particle " << a;
      EXPECT_GT(sum.vsig_courant, 0.0);
    }
  }
  // Every particle had neighbours (the comparison is not vacuous).
  EXPECT_GT(checked_pairs, nr * (D == 1 ? 2 : D == 2 ? 8 : 20));
}

Domain periodic_box(int dimension) {
  Domain dom;
  for (int d = 0; d < dimension; ++d) {
    dom.axis[static_cast<std::size_t>(d)] = {0.0, 1.0, BoundaryKind::Periodic,
                                             BoundaryKind::Periodic};
  }
  return dom;
}

TEST(PairSums, EqualBruteForceInAPeriodicLine) {
  compare_with_brute_force<1>(periodic_box(1), 40, 1);
}
TEST(PairSums, EqualBruteForceInAPeriodicSquare) {
  compare_with_brute_force<2>(periodic_box(2), 14, 2);
}
TEST(PairSums, EqualBruteForceInAPeriodicCube) {
  compare_with_brute_force<3>(periodic_box(3), 7, 3);
}

// Mirrors and periodic images together: corners are images of images.
TEST(PairSums, EqualBruteForceWithWallsAndPeriodicAxes) {
  Domain two = periodic_box(2);
  two.axis[1] = {0.0, 1.0, BoundaryKind::Wall, BoundaryKind::Wall};
  compare_with_brute_force<2>(two, 14, 4);
  Domain three = periodic_box(3);
  three.axis[0] = {0.0, 1.0, BoundaryKind::Wall, BoundaryKind::Open};
  three.axis[2] = {0.0, 1.0, BoundaryKind::Wall, BoundaryKind::Wall};
  compare_with_brute_force<3>(three, 7, 5);
  Domain line;
  line.axis[0] = {0.0, 1.0, BoundaryKind::Wall, BoundaryKind::Wall};
  compare_with_brute_force<1>(line, 40, 6);
}

// The reconstruction-limited dissipation (slopes of S, their ghost copies, f_ab in each pair).
TEST(PairSums, EqualBruteForceWithReconstructionLimitedDissipation) {
  compare_with_brute_force<1>(periodic_box(1), 40, 7, SlopeLimiter::VanLeer);
  compare_with_brute_force<2>(periodic_box(2), 14, 8, SlopeLimiter::Minmod);
  Domain two = periodic_box(2);
  two.axis[1] = {0.0, 1.0, BoundaryKind::Wall, BoundaryKind::Wall};
  compare_with_brute_force<2>(two, 14, 9, SlopeLimiter::VanLeer);
  Domain three = periodic_box(3);
  three.axis[0] = {0.0, 1.0, BoundaryKind::Wall, BoundaryKind::Open};
  three.axis[2] = {0.0, 1.0, BoundaryKind::Wall, BoundaryKind::Wall};
  compare_with_brute_force<3>(three, 7, 10, SlopeLimiter::VanLeer);
  Domain line;
  line.axis[0] = {0.0, 1.0, BoundaryKind::Wall, BoundaryKind::Wall};
  compare_with_brute_force<1>(line, 40, 11, SlopeLimiter::Minmod);
}

// The integral-approach gradients of the pressure terms (C at every particle, its ghost copies
// with mirror reversals, the pair terms), with the reconstruction-limited dissipation beside them.
TEST(PairSums, EqualBruteForceWithIntegralGradients) {
  compare_with_brute_force<1>(periodic_box(1), 40, 20, SlopeLimiter::None, CourantSpeed::Lab, 0.0,
                              true);
  compare_with_brute_force<2>(periodic_box(2), 14, 21, SlopeLimiter::None, CourantSpeed::Flow, 0.0,
                              true);
  Domain two = periodic_box(2);
  two.axis[1] = {0.0, 1.0, BoundaryKind::Wall, BoundaryKind::Wall};
  compare_with_brute_force<2>(two, 14, 22, SlopeLimiter::VanLeer, CourantSpeed::Lab, 0.0, true);
  Domain three = periodic_box(3);
  three.axis[0] = {0.0, 1.0, BoundaryKind::Wall, BoundaryKind::Open};
  three.axis[2] = {0.0, 1.0, BoundaryKind::Wall, BoundaryKind::Wall};
  compare_with_brute_force<3>(three, 7, 23, SlopeLimiter::None, CourantSpeed::Lab, 0.0, true);
  Domain line;
  line.axis[0] = {0.0, 1.0, BoundaryKind::Wall, BoundaryKind::Wall};
  compare_with_brute_force<1>(line, 40, 24, SlopeLimiter::None, CourantSpeed::Lab, 0.0, true);
}

// The limiter's compression floor (dissipation.reconstruction_mach): f_ab from both particles'
// line-of-sight velocities and sound speeds, mirror images' velocities reversed.
TEST(PairSums, EqualBruteForceWithTheCompressionFloor) {
  compare_with_brute_force<1>(periodic_box(1), 40, 16, SlopeLimiter::VanLeer, CourantSpeed::Lab,
                              0.3);
  Domain two = periodic_box(2);
  two.axis[1] = {0.0, 1.0, BoundaryKind::Wall, BoundaryKind::Wall};
  compare_with_brute_force<2>(two, 14, 17, SlopeLimiter::VanLeer, CourantSpeed::Flow, 0.3);
  Domain three = periodic_box(3);
  three.axis[0] = {0.0, 1.0, BoundaryKind::Wall, BoundaryKind::Open};
  compare_with_brute_force<3>(three, 7, 18, SlopeLimiter::Minmod, CourantSpeed::Lab, 0.3);
  Domain line;
  line.axis[0] = {0.0, 1.0, BoundaryKind::Wall, BoundaryKind::Wall};
  compare_with_brute_force<1>(line, 40, 19, SlopeLimiter::VanLeer, CourantSpeed::Lab, 0.3);
}

// The rates of random_state in a periodic box with `params` (its domain set here); checks that
// they sum to zero (sum nu dS/dt = 0 and sum nu deps/dt = 0 to round-off, relative to the sum of
// the absolute terms) and returns dS/dt of the real particles.
template <int D>
std::vector<Vec<D>> rates_summing_to_zero(SolverParams params, int side, unsigned seed) {
  params.eta = 1.2;
  params.domain = periodic_box(D);
  Simulation<Switched<D>> sim(IdealGasEos{5.0 / 3.0}, params, random_state<D>(side, seed));
  const Derivatives<D> d = sim.evaluate_rates();
  const ParticleSet<D>& p = sim.particles();
  Vec<D> sum_s = Vec<D>::Zero();
  Vec<D> abs_s = Vec<D>::Zero();
  double sum_e = 0.0;
  double abs_e = 0.0;
  for (std::size_t i = 0; i < p.n_real; ++i) {
    sum_s += p.nu[i] * d.dS[i];
    abs_s += (p.nu[i] * d.dS[i]).cwiseAbs();
    sum_e += p.nu[i] * d.deps[i];
    abs_e += std::abs(p.nu[i] * d.deps[i]);
  }
  for (int k = 0; k < D; ++k) EXPECT_LT(std::abs(sum_s[k]), 1e-13 * abs_s[k]);
  EXPECT_LT(std::abs(sum_e), 1e-13 * abs_e);
  return std::vector<Vec<D>>(d.dS.begin(), d.dS.begin() + static_cast<long>(p.n_real));
}

// The largest change of dS/dt between two sets of rates, relative to the largest of the first.
template <int D>
double largest_change(const std::vector<Vec<D>>& before, const std::vector<Vec<D>>& after) {
  double changed = 0.0;
  double scale = 0.0;
  for (std::size_t i = 0; i < before.size(); ++i) {
    changed = std::max(changed, (after[i] - before[i]).norm());
    scale = std::max(scale, before[i].norm());
  }
  return changed / scale;
}

// With the floor on, the rates in a periodic box still sum to zero (sum nu dS/dt = 0 and
// sum nu deps/dt = 0 to round-off: the factor is symmetric in the pair), and they differ from the
// limiter's alone (the floor acts). A floor computed from one particle's sound speed twice, or
// with the velocities swapped, fails one of the two.
template <int D>
void compression_floor_conserves_and_acts(int side, unsigned seed) {
  SolverParams params;
  params.dissipation.reconstruction = SlopeLimiter::VanLeer;
  const auto limiter_only = rates_summing_to_zero<D>(params, side, seed);
  params.dissipation.reconstruction_mach = 0.3;
  const auto with_floor = rates_summing_to_zero<D>(params, side, seed);
  EXPECT_GT(largest_change<D>(limiter_only, with_floor), 1e-3);
}

TEST(PairSums, CompressionFloorConservesAndActs) {
  compression_floor_conserves_and_acts<1>(40, 20);
  compression_floor_conserves_and_acts<2>(14, 21);
}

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
    std::size_t rest = i;
    for (int d = 0; d < D; ++d) {
      p.x[i][d] = (static_cast<double>(rest % static_cast<std::size_t>(side)) + 0.5) / side;
      rest /= static_cast<std::size_t>(side);
    }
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

// The Courant speed relative to the flow (time.courant_speed = "flow"): the pair's closing signal
// speed and K_ab v_sig,ab, summed like the signal speed (with mirror images' reversed velocity).
TEST(PairSums, EqualBruteForceWithTheFlowCourantSpeed) {
  compare_with_brute_force<1>(periodic_box(1), 40, 12, SlopeLimiter::None, CourantSpeed::Flow);
  Domain two = periodic_box(2);
  two.axis[1] = {0.0, 1.0, BoundaryKind::Wall, BoundaryKind::Wall};
  compare_with_brute_force<2>(two, 14, 13, SlopeLimiter::VanLeer, CourantSpeed::Flow);
  compare_with_brute_force<3>(periodic_box(3), 7, 14, SlopeLimiter::None, CourantSpeed::Flow);
  Domain line;
  line.axis[0] = {0.0, 1.0, BoundaryKind::Wall, BoundaryKind::Wall};
  compare_with_brute_force<1>(line, 40, 15, SlopeLimiter::VanLeer, CourantSpeed::Flow);
}

}  // namespace
}  // namespace relsph::solver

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

#include "pair_sum_fixtures.hpp"
#include "relsph/solver/forces.hpp"
#include "relsph/solver/pair_interactions.hpp"
#include "relsph/solver/simulation.hpp"

namespace relsph::solver {
namespace {

using namespace pair_sum_test;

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

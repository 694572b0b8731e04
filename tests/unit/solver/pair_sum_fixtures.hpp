#pragma once
// Shared set-ups of the pair-sum tests (test_pair_sums.cpp, test_integral_gradients.cpp): lattices
// in the unit box, a random state on one, the periodic box, and the rates of a state checked to
// sum to zero.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include "lattice_fixtures.hpp"
#include "relsph/solver/simulation.hpp"

namespace relsph::solver::pair_sum_test {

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
    p.x[i] = lattice_test::lattice_site<D>(i, side, [&] { return jitter(rng); });
    for (int d = 0; d < D; ++d) p.v[i][d] = vel(rng) / D;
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

inline Domain periodic_box(int dimension) {
  Domain dom;
  for (int d = 0; d < dimension; ++d) {
    dom.axis[static_cast<std::size_t>(d)] = {0.0, 1.0, BoundaryKind::Periodic,
                                             BoundaryKind::Periodic};
  }
  return dom;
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

}  // namespace relsph::solver::pair_sum_test

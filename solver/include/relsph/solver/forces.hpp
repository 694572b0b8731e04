#pragma once
// The right-hand side of the SR-SPH equations (SPEC.md §2; Rosswog 2010, R10, eqs. 2.27-2.28
// and the dissipative terms 2.33-2.35): one loop over each real particle's neighbours that adds
// force_pair (pair_interactions.hpp) for every pair. Options that are off compile to nothing
// (if constexpr in the pair function). Pair antisymmetry makes sum nu S and sum nu eps exact
// invariants. Also returns, per particle, the largest and smallest pair signal speed (time step
// and decay time of the switch).
#include <cmath>
#include <cstddef>
#include <vector>

#include "relsph/solver/dissipation.hpp"
#include "relsph/solver/kernels.hpp"
#include "relsph/solver/pair_interactions.hpp"
#include "relsph/solver/particles.hpp"

namespace relsph::solver {

template <int D>
struct Derivatives {
  std::vector<Vec<D>> dS;
  std::vector<double> deps;
  std::vector<double> vsig_max;  ///< max over pairs of v_sig,ab
  std::vector<double> vsig_min;  ///< min over pairs of v_sig,ab
  /// ForceFactors::flow_courant: max over pairs of the signal speed relative to the flow
  std::vector<double> vsig_courant;
  void resize(std::size_t n) {
    dS.resize(n);
    deps.resize(n);
    vsig_max.resize(n);
    vsig_min.resize(n);
    vsig_courant.resize(n);
  }
};

/// Per-particle factors of the pair terms, once per stage rather than once per pair: 1/h,
/// sigma/h^(D+1), P/(N^2 Omega) and, in 1-D, the extreme signal speed (even in v_par, since the
/// line of sight is ±x). With `due`, only the selected real particles (and every ghost).
template <class Physics>
void compute_force_factors(const ParticleSet<Physics::D>& p, ForceFactors<Physics::D>& f,
                           int threads, const ParticleMask* due = nullptr) {
  constexpr int D = Physics::D;
  using Ops = KernelOps<typename Physics::Kernel, D>;
  const std::size_t total = p.size();
  f.hinv.resize(total);
  f.grad_norm.resize(total);
  f.pressure_term.resize(total);
  if constexpr (D == 1) {
    f.alpha.resize(total);
    if (f.flow_courant) {
      f.lambda_plus.resize(total);
      f.lambda_minus.resize(total);
    }
  }
#pragma omp parallel for schedule(static) num_threads(threads)
  for (std::size_t i = 0; i < total; ++i) {
    if (i < p.n_real && !selected(due, i)) continue;
    const double hinv = 1.0 / p.h[i];
    f.hinv[i] = hinv;
    f.grad_norm[i] = Ops::norm(hinv) * hinv;
    double omega = 1.0;
    if constexpr (Physics::grad_h) {
      if (!f.integral_gradients) omega = p.omega[i];
    }
    f.pressure_term[i] = p.P[i] / (p.N[i] * p.N[i] * omega);
    if constexpr (Physics::Metric::is_flat) {
      if constexpr (D == 1) {
        f.alpha[i] = extreme_signal_speed(p.v[i][0], 0.0, p.gamma[i], p.cs[i]);
        if (f.flow_courant)
          signal_speeds(p.v[i][0], 0.0, p.gamma[i], p.cs[i], f.lambda_plus[i], f.lambda_minus[i]);
      }
    } else {
      // SPEC.md §3: sqrt(-g_a) P_a / N*_a^2 (and Omega_a), with N* the summed density.
      const LocalMetric<D>& m = (*f.metric)[i];
      f.pressure_term[i] *= m.sqrt_minus_g();
      if constexpr (D == 1) {
        f.alpha[i] =
            extreme_coordinate_signal_speed<D>(m, p.v[i], p.gamma[i], p.cs[i], Vec<D>::Ones());
        if (f.flow_courant) {
          coordinate_signal_speeds<D>(m, p.v[i], p.gamma[i], p.cs[i], Vec<D>::Ones(),
                                      f.lambda_plus[i], f.lambda_minus[i]);
        }
      }
    }
  }
}

/// The metric source terms of particle a (metric_terms.hpp): + (sqrt(-g)/(2N*)) T d_i g in
/// dS_i/dt and - (sqrt(-g)/(2N*)) T d_t g in deps^/dt (SPEC.md §3).
template <class Physics>
void add_metric_source(const ParticleSet<Physics::D>& p, const LocalMetric<Physics::D>& m,
                       std::size_t a, ForceSums<Physics::D>& sum) {
  constexpr int D = Physics::D;
  const double theta = p.gamma[a] / m.alpha;
  const double w = 1.0 + p.y[a];
  const auto src = metric_source<D>(m, p.v[a], theta, w, m.sqrt_minus_g() * p.P[a] / p.N[a]);
  sum.dS += src.template tail<D>();
  if constexpr (!Physics::Metric::is_static && keeps_time_source<typename Physics::Metric>()) {
    sum.deps -= src[0];
  }
}

/// The rates of every real particle; with masks (block time steps), of the `active` ones only,
/// from the factors and slopes of the `due` ones (a superset holding the active particles'
/// neighbours); the other entries of `out` are left as they were.
template <class Physics, class Nb>
void compute_derivatives(const ParticleSet<Physics::D>& p, const Nb& nb,
                         const DissipationParams& diss, ForceFactors<Physics::D>& factors,
                         Derivatives<Physics::D>& out, int threads,
                         const ParticleMask* due = nullptr, const ParticleMask* active = nullptr) {
  constexpr int D = Physics::D;
  const std::size_t nr = p.n_real;
  out.resize(nr);
  compute_force_factors<Physics>(p, factors, threads, due);
  if (factors.integral_gradients) {
    factors.integral_fallbacks += compute_integral_matrices<typename Physics::Kernel, D>(
        p, nb, factors.integral, factors.integral_usable, threads, due);
  }
  if constexpr (Physics::Dissipation::enabled) {
    if (diss.reconstruction != SlopeLimiter::None)
      compute_momentum_slopes<typename Physics::Kernel, D>(p, nb, Physics::Dissipation::evolves,
                                                           factors.slopes, threads, due);
  }
#pragma omp parallel for schedule(static) num_threads(threads)
  for (std::size_t a = 0; a < nr; ++a) {
    if (!selected(active, a)) continue;
    if (p.frozen[a]) {
      // Frozen and driven particles do not evolve (their state is given), and no limit of the
      // step or of the switch reads their signal speeds.
      out.dS[a] = Vec<D>::Zero();
      out.deps[a] = 0.0;
      out.vsig_max[a] = out.vsig_min[a] = out.vsig_courant[a] = 0.0;
      continue;
    }
    const ForceSelf<D> self = make_force_self(p, factors, a);
    ForceSums<D> sum;
    nb.for_each_symmetric(
        a, [&](std::size_t b) { force_pair<Physics>(p, factors, diss, self, b, sum); });
    if constexpr (!Physics::Metric::is_flat)
      add_metric_source<Physics>(p, (*factors.metric)[a], a, sum);
    out.dS[a] = sum.dS;
    out.deps[a] = sum.deps;
    out.vsig_max[a] = sum.vsig_max;
    out.vsig_min[a] = std::isfinite(sum.vsig_min) ? sum.vsig_min : 0.0;
    out.vsig_courant[a] = sum.vsig_courant;
  }
}

}  // namespace relsph::solver

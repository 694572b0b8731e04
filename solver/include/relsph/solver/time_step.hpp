#pragma once
// The limits of the step size, one function each.
//   courant_dt:      dt = C_cfl min_a h_a / v_sig,a. CourantSpeed::Lab: v_sig,a the largest
//                    pair signal speed of a (R10; not below its sound speed), about c in a
//                    relativistic flow. CourantSpeed::Flow: the largest speed at which a signal
//                    closes the gap between a and a neighbour relative to their own motion, or
//                    K_ab v_sig,ab where the dissipation may act (pair_interactions.hpp), but
//                    not above the Lab speed (so a flow step is never shorter than a lab one)
//                    nor below c_s/gamma^2; in a uniform flow c_s (1 - v^2)/(1 - |v| c_s),
//                    since Lagrangian particles see the waves Doppler-shifted. (Approaching
//                    pairs can close at up to 2c; the Lab limit has been stable there.)
//   admissible_dt:   the largest dt for which a forward-Euler step keeps at least half of each
//                    particle's thermal excess eps - sqrt(1 + S^2). Every SSP stage is a convex
//                    combination of Euler steps and, in flat space, the admissible set
//                    eps >= sqrt(1 + S^2) is convex and the same at every position, so the
//                    stages stay admissible if each Euler step does (a later stage that still
//                    leaves the set has the step redone at half size, simulation.hpp).
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>

#include "relsph/solver/forces.hpp"
#include "relsph/solver/metric_terms.hpp"
#include "relsph/solver/particles.hpp"

namespace relsph::solver {

enum class CourantSpeed { Lab, Flow };

/// Particle i's Courant limit C_cfl h_i / v_sig,i (i not frozen).
template <int D>
inline double particle_courant_dt(const ParticleSet<D>& p, const Derivatives<D>& deriv,
                                  std::size_t i, double cfl, CourantSpeed kind) {
  const double lab = std::max({deriv.vsig_max[i], p.cs[i], 1e-12});
  // Flow: not below c_s / gamma^2, under the particle's own Doppler-shifted sound speed
  // c_s (1 - v^2)/(1 - |v| c_s) (a particle without neighbours moves as a uniform flow would).
  const double own = p.cs[i] / (p.gamma[i] * p.gamma[i]);
  const double speed = kind == CourantSpeed::Flow
                           ? std::max({std::min(deriv.vsig_courant[i], lab), own, 1e-12})
                           : lab;
  return cfl * p.h[i] / speed;
}

template <int D>
double courant_dt(const ParticleSet<D>& p, const Derivatives<D>& deriv, double cfl, int threads,
                  CourantSpeed kind = CourantSpeed::Lab) {
  double dt = std::numeric_limits<double>::infinity();
#pragma omp parallel for schedule(static) num_threads(threads) reduction(min : dt)
  for (std::size_t i = 0; i < p.n_real; ++i) {
    if (p.frozen[i]) continue;
    dt = std::min(dt, particle_courant_dt(p, deriv, i, cfl, kind));
  }
  return dt;
}

// Largest tau with eps + tau deps - sqrt(1 + |S + tau dS|^2) >= kappa (eps - sqrt(1 + S^2)),
// kappa = 1/2: squaring gives a tau^2 + b tau + c = 0 with c > 0, whose smallest positive root
// is 2c / (-b + sqrt(b^2 - 4ac)); beyond eps + tau deps = kappa-level, the energy is spent.
// In a curved metric (metric != nullptr) the same on the Eulerian variables at the particle's
// present position, (eps + beta.S)/alpha and |S|^2 = gamma^ij S_i S_j (metric_terms.hpp): the set
// is convex there, but it moves with the particle, so the stages are also checked where they
// land (simulation.hpp).
/// Particle i's admissibility limit (infinite where nothing limits it; i not frozen).
template <int D>
inline double particle_admissible_dt(const ParticleSet<D>& p, const Derivatives<D>& deriv,
                                     std::size_t i,
                                     const std::vector<LocalMetric<D>>* metric = nullptr) {
  constexpr double kappa = 0.5;
  double eps = p.eps[i];
  double deps = deriv.deps[i];
  double s2 = 0.0;
  double sds = 0.0;
  double ds2 = 0.0;
  if (metric != nullptr) {
    const LocalMetric<D>& m = (*metric)[i];
    eps = eulerian_energy<D>(m, p.S[i], eps);
    deps = eulerian_energy<D>(m, deriv.dS[i], deps);
    s2 = spatial_norm2_upper<D>(m, p.S[i]);
    sds = spatial_dot_upper<D>(m, p.S[i], deriv.dS[i]);
    ds2 = spatial_norm2_upper<D>(m, deriv.dS[i]);
  } else {
    s2 = p.S[i].squaredNorm();
    sds = p.S[i].dot(deriv.dS[i]);
    ds2 = deriv.dS[i].squaredNorm();
  }
  const double inf = std::numeric_limits<double>::infinity();
  const double cold = std::sqrt(1.0 + s2);
  const double excess = eps - cold;
  if (!(excess > 0.0)) return inf;  // at the cold limit already: nothing to protect
  const double a0 = eps - kappa * excess;
  const double qa = deps * deps - ds2;
  const double qb = 2.0 * (a0 * deps - sds);
  const double qc = (1.0 - kappa) * excess * (a0 + cold);
  const double disc = qb * qb - 4.0 * qa * qc;
  double tau = inf;
  if (qa < 0.0 || (qb < 0.0 && disc >= 0.0))
    tau = 2.0 * qc / (-qb + std::sqrt(std::max(disc, 0.0)));
  if (deps < 0.0) tau = std::min(tau, a0 / -deps);
  return tau > 0.0 ? tau : inf;
}

template <int D>
double admissible_dt(const ParticleSet<D>& p, const Derivatives<D>& deriv, int threads,
                     const std::vector<LocalMetric<D>>* metric = nullptr) {
  double dt = std::numeric_limits<double>::infinity();
#pragma omp parallel for schedule(static) num_threads(threads) reduction(min : dt)
  for (std::size_t i = 0; i < p.n_real; ++i) {
    if (p.frozen[i]) continue;
    dt = std::min(dt, particle_admissible_dt(p, deriv, i, metric));
  }
  return dt;
}

}  // namespace relsph::solver

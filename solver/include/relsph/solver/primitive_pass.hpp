#pragma once
// The two conversions between the numerical variables (S, eps) and the primitives (n, v, P, u)
// over a particle set, in flat space and on a curved metric (SPEC.md §2-§3):
//   conserved_from_primitives: the initial state, primitives -> (S, eps);
//   recover_primitives: every stage, (N, S, eps) -> primitives, by recovery.hpp per particle.
#include <cmath>
#include <cstddef>
#include <sstream>
#include <vector>

#include "relsph/solver/errors.hpp"
#include "relsph/solver/metric.hpp"
#include "relsph/solver/metric_terms.hpp"
#include "relsph/solver/particles.hpp"
#include "relsph/solver/recovery.hpp"

namespace relsph::solver {

/// What a recovery pass did (RunCounters).
struct RecoveryTally {
  long iterations = 0;
  long cold_floor = 0;  ///< recoveries that found the state at the cold limit (P set to 0)
  long recoveries = 0;
};

/// Particle i's numerical variables from its primitives (conserved_from_primitives; the
/// driven layers of a radial flow, every stage). `thermal_density`: the computing-frame density
/// the thermal state is taken at (the summed N, or the profile's). Throws InputError for a state
/// that is not physical.
template <class Physics>
void conserved_from_primitive(const typename Physics::Eos& eos, ParticleSet<Physics::D>& p,
                              std::size_t i, const LocalMetric<Physics::D>* metric,
                              double thermal_density) {
  constexpr int D = Physics::D;
  using Metric = typename Physics::Metric;
  constexpr bool curved = !Metric::is_flat;
  // Flat: gamma from the placement, n = N / gamma. Curved: N* = sqrt(-g) Theta n with
  // Theta = u^t from the coordinate velocity, and gamma holds the Eulerian W = alpha Theta.
  double gamma = p.gamma[i];
  double density_factor = gamma;  // N / n
  if constexpr (curved) {
    const LocalMetric<D>& m = *metric;
    const double theta = coordinate_lorentz_factor<D>(m, p.v[i]);
    if (!std::isfinite(theta)) {
      std::ostringstream msg;
      msg << "velocity " << p.v[i].transpose() << " of particle " << p.id[i]
          << " at x = " << p.x[i].transpose() << " is not timelike in the " << Metric::name
          << " metric";
      throw InputError(msg.str());
    }
    gamma = m.alpha * theta;
    density_factor = m.sqrt_minus_g() * theta;
    p.gamma[i] = gamma;
  } else {
    (void)metric;
  }
  const double n = p.N[i] / density_factor;
  const double n_thermal = thermal_density / density_factor;
  const double u = eos.internal_energy_from_pressure(n_thermal, p.P[i]);
  p.P[i] = eos.pressure(n, u);
  const double y = eos.enthalpy_excess(n, u);
  const double w = 1.0 + y;
  p.n[i] = n;
  p.u[i] = u;
  p.y[i] = y;
  p.cs[i] = std::sqrt(eos.sound_speed_squared(n, u));
  if constexpr (curved) {
    const double theta = gamma / metric->alpha;
    p.S[i] = canonical_momentum<D>(*metric, p.v[i], theta, w);
    p.eps[i] = p.S[i].dot(p.v[i]) + (1.0 + u) / theta;  // SPEC.md §3
  } else {
    p.S[i] = gamma * w * p.v[i];
    p.eps[i] = gamma * w - p.P[i] / p.N[i];
  }
  if (!std::isfinite(p.eps[i]) || !(p.P[i] >= 0.0)) {
    std::ostringstream msg;
    msg << "unphysical state of particle " << p.id[i] << " at x = " << p.x[i].transpose()
        << ": N = " << p.N[i] << ", P = " << p.P[i] << ", gamma = " << gamma;
    throw InputError(msg.str());
  }
}

/// The numerical variables of the real particles from their primitives: `p` holds x, v, gamma
/// (flat space: from the placement), P and the summed N; `metric_points` the metric at each
/// particle (curved metrics only). The thermal state comes from P and the summed density, or,
/// with `profile_density` (the placement's N per particle), from P and the profile (the exact
/// entropy across a jump). Throws InputError for a state that is not physical.
template <class Physics>
void conserved_from_primitives(const typename Physics::Eos& eos, ParticleSet<Physics::D>& p,
                               const std::vector<LocalMetric<Physics::D>>& metric_points,
                               const std::vector<double>* profile_density) {
  constexpr bool curved = !Physics::Metric::is_flat;
  for (std::size_t i = 0; i < p.n_real; ++i) {
    conserved_from_primitive<Physics>(eos, p, i, curved ? &metric_points[i] : nullptr,
                                      profile_density ? (*profile_density)[i] : p.N[i]);
  }
}

/// The primitives of every real, unfrozen particle from (N, S, eps) (curved metrics: the flat
/// recovery on the Eulerian variables, metric_terms.hpp). A failed recovery stops the run with
/// a NumericalError naming the particle, its state and (t, step). With `due`, only the selected
/// particles.
template <class Physics>
RecoveryTally recover_primitives(const typename Physics::Eos& eos, ParticleSet<Physics::D>& p,
                                 const std::vector<LocalMetric<Physics::D>>& metric_points,
                                 int threads, double t, long step,
                                 const ParticleMask* due = nullptr) {
  constexpr int D = Physics::D;
  using Metric = typename Physics::Metric;
  constexpr bool curved = !Metric::is_flat;
  const std::size_t nr = p.n_real;
  long failed = -1;
  long iterations = 0;
  long floors = 0;
  long count = 0;
#pragma omp parallel for schedule(static) num_threads(threads) \
    reduction(+ : iterations, floors, count)
  for (std::size_t i = 0; i < nr; ++i) {
    if (p.frozen[i] || !selected(due, i)) continue;
    double N = p.N[i];
    double S2 = 0.0;
    double eps = p.eps[i];
    if constexpr (curved) {
      const LocalMetric<D>& m = metric_points[i];
      N /= m.sqrt_gamma;
      S2 = spatial_norm2_upper<D>(m, p.S[i]);
      eps = eulerian_energy<D>(m, p.S[i], eps);
    } else {
      S2 = p.S[i].squaredNorm();
    }
    const Primitive q = recover(eos, N, S2, eps, p.y[i]);
    iterations += q.iterations;
    ++count;
    if (q.status == RecoveryStatus::Failed) {
#pragma omp critical
      failed = static_cast<long>(i);
      continue;
    }
    if (q.status == RecoveryStatus::ColdFloor) ++floors;
    p.y[i] = q.y;
    p.gamma[i] = q.gamma;
    p.n[i] = q.n;
    p.P[i] = q.P;
    p.u[i] = q.u;
    p.cs[i] = std::sqrt(eos.sound_speed_squared(q.n, q.u));
    if constexpr (curved) {
      p.v[i] = coordinate_velocity<D>(metric_points[i], p.S[i], q.gamma, 1.0 + q.y);
    } else {
      p.v[i] = p.S[i] / (q.gamma * (1.0 + q.y));
    }
  }
  if (failed >= 0) {
    const auto i = static_cast<std::size_t>(failed);
    std::ostringstream msg;
    msg.precision(17);
    msg << "conservative-to-primitive recovery failed for particle " << p.id[i]
        << " at x = " << p.x[i].transpose() << " (t = " << t << ", step " << step
        << "): N = " << p.N[i] << ", S = " << p.S[i].transpose() << ", eps = " << p.eps[i];
    if constexpr (curved) {
      const LocalMetric<D>& m = metric_points[i];
      msg << "; the Eulerian energy (eps + beta.S)/alpha = "
          << eulerian_energy<D>(m, p.S[i], p.eps[i])
          << " is below the cold limit sqrt(1 + gamma^ij S_i S_j) = "
          << std::sqrt(1.0 + spatial_norm2_upper<D>(m, p.S[i])) << " (" << Metric::name
          << " metric)";
    } else {
      msg << "; eps is below the cold limit sqrt(1 + S^2) = "
          << std::sqrt(1.0 + p.S[i].squaredNorm());
    }
    throw NumericalError(msg.str());
  }
  return {iterations, floors, count};
}

}  // namespace relsph::solver

#pragma once
// The Runge–Kutta step of Simulation (included at the end of simulation.hpp): the SSP schemes of
// integrator.hpp, each stage a forward-Euler step from the stage's rates.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <sstream>

namespace relsph::solver {

/// One Runge–Kutta step, its size limited by dt_limit; returns the step taken.
///
/// Every stage is a convex combination of forward-Euler steps, and the admissible set
/// eps >= sqrt(1 + S^2) (the cold limit, independent of N) is convex, so the stages stay
/// admissible if each Euler step does. The step size is therefore also limited so that the
/// Euler step of stage 1 keeps at least half of each particle's thermal excess
/// eps - sqrt(1 + S^2); if a later stage still leaves the set, the step is redone at half size.
template <class PhysicsT>
double Simulation<PhysicsT>::runge_kutta_step(double dt_limit) {
  wrap_periodic(p_, params_.domain);
  sort_real_particles();
  apply_radial_zones();
  const std::size_t nr = p_.n_real;
  x0_.assign(p_.x.begin(), p_.x.begin() + static_cast<long>(nr));
  s0_.assign(p_.S.begin(), p_.S.begin() + static_cast<long>(nr));
  e0_.assign(p_.eps.begin(), p_.eps.begin() + static_cast<long>(nr));
  h0_.save(p_);
  double dt = 0.0;
  double dt_cap = dt_limit;
  for (int attempt = 0;; ++attempt) {
    bool admissible = true;
    double stage_fraction = 0.0;  // the stage's time is t + stage_fraction dt
    for (int k = 0; k < rk_.stages && admissible; ++k) {
      // Curved metric: the previous stage's result is checked where it landed, with this
      // stage's metric, before the recovery (prepare_stage returns false if it left the set).
      // The switch is updated once per step, at the first attempt's first stage: a redone step
      // starts from the same state with the same K (a second update would decay K again over
      // the previous step, and see no change of div v, so no compression, at the shock).
      if (!prepare_stage(k == 0 && attempt == 0, t_ + stage_fraction * dt, curved && k > 0)) {
        admissible = false;
        break;
      }
      compute_derivatives<Physics>(p_, nb_, params_.dissipation, factors_, deriv_, params_.threads);
      if (k == 0) {
        if constexpr (with_K) switch_.record_signal_speeds(deriv_.vsig_min, nr);
        dt = step_size(dt_cap, dt_limit);
      }
      const double a = rk_.a[static_cast<std::size_t>(k)];
      const double b = rk_.b[static_cast<std::size_t>(k)];
      stage_fraction = b * (stage_fraction + 1.0);
      const double t_next = t_ + stage_fraction * dt;
      const bool last_stage = k + 1 == rk_.stages;
      int outside = 0;
      if constexpr (curved) {
        if (last_stage) metric_points_.begin_landing(nr, t_next);
      }
#pragma omp parallel for schedule(static) num_threads(params_.threads) reduction(+ : outside)
      for (std::size_t i = 0; i < nr; ++i) {
        const V s_euler = p_.S[i] + dt * deriv_.dS[i];
        const double e_euler = p_.eps[i] + dt * deriv_.deps[i];
        if constexpr (!curved) {
          if (below_cold_limit(s_euler, e_euler)) ++outside;
        }
        p_.x[i] = a * x0_[i] + b * (p_.x[i] + dt * p_.v[i]);
        p_.S[i] = a * s0_[i] + b * s_euler;
        p_.eps[i] = a * e0_[i] + b * e_euler;
        if constexpr (curved) {
          // The admissible set depends on the position through the metric, so convexity does
          // not carry over from the Euler steps: each stage is checked where it lands (the last
          // one here, the others by the next stage's metric, MetricPoints::admissible).
          if (last_stage) {
            const bool inside = metric_points_.land(i, metric_, p_.x[i], p_.S[i], p_.eps[i]);
            if (!p_.frozen[i] && !inside) ++outside;
          }
        }
      }
      if (outside > 0) admissible = false;
    }
    if (fail_next_step_) {
      fail_next_step_ = false;
      admissible = false;
    }
    if (admissible) break;
    ++counters_.rejected;
    std::copy(x0_.begin(), x0_.end(), p_.x.begin());
    std::copy(s0_.begin(), s0_.end(), p_.S.begin());
    std::copy(e0_.begin(), e0_.end(), p_.eps.begin());
    h0_.restore(p_);
    dt_cap = 0.5 * dt;
    if (attempt > 60) {
      std::ostringstream msg;
      msg << "step " << steps_ << " at t = " << t_ << ": no step size keeps the Runge-Kutta "
          << "stages admissible (last tried dt = " << dt << ")";
      throw NumericalError(msg.str());
    }
  }
  t_ += dt;
  ++steps_;
  dt_prev_ = dt;
  check_finite();
  return dt;
}

}  // namespace relsph::solver

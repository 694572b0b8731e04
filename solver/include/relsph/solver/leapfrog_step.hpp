#pragma once
// The one-step kick-drift-kick leapfrog of Simulation (included at the end of simulation.hpp).
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <sstream>

namespace relsph::solver {

/// One kick-drift-kick leapfrog step with one evaluation of the rates R = (dS/dt, deps/dt):
///   S^{n+1/2} = S^n + dt/2 R^n                                  kick
///   x^{n+1}   = x^n + dt v(S^{n+1/2}, eps^{n+1/2})               drift (v by the recovery)
///   R^{n+1}   = R(x^{n+1}; S^n + dt R^n, eps^n + dt deps^n)      rates at the predicted state
///   S^{n+1}   = S^{n+1/2} + dt/2 R^{n+1}                        kick
/// (likewise eps). R^{n+1} serves the next step's first kick. Each kick adds antisymmetric
/// pair terms times one dt, so sum nu S and sum nu eps are conserved as in the Runge–Kutta
/// schemes. The predicted state is a forward-Euler step, which the admissibility limit keeps
/// admissible, and so is the half kick (the mean of the two), except for a particle already
/// at the cold limit, which the limit does not guard: both are checked, and so is the last
/// kick once the rates are known; the step is redone at half size if one leaves the set.
/// After a step the primitives (cs, gamma, v) are those of the predicted state; a
/// synchronise() for output recovers those of the final state, which the next step's Courant
/// limit then sees, so the leapfrog's steps depend at O(dt) on the output times.
/// The recovery of v takes N^n: v depends on S and eps alone when P/n is a function of u
/// alone (the ideal gas and Taub–Mathews: eps = gamma (1 + u) + (P/n)(gamma - 1/gamma)).
template <class PhysicsT>
double Simulation<PhysicsT>::leapfrog_step(double dt_limit) {
  wrap_periodic(p_, params_.domain);
  sort_real_particles();  // the rates of the last step follow the particles
  const std::size_t nr = p_.n_real;
  if (!rates_current_) {
    prepare_stage(true, t_);
    compute_derivatives<Physics>(p_, nb_, params_.dissipation, factors_, deriv_, params_.threads);
    if constexpr (with_K) switch_.record_signal_speeds(deriv_.vsig_min, nr);
    rates_current_ = true;
  }
  x0_.assign(p_.x.begin(), p_.x.begin() + static_cast<long>(nr));
  s0_.assign(p_.S.begin(), p_.S.begin() + static_cast<long>(nr));
  e0_.assign(p_.eps.begin(), p_.eps.begin() + static_cast<long>(nr));
  h0_.save(p_);
  s_half_.resize(nr);
  e_half_.resize(nr);
  const double dt_prev = dt_prev_;
  // A rejected attempt has advanced the switch (K and its history, in prepare_stage): the
  // retry starts from the state of the step's start.
  if constexpr (with_K) {
    k0_.assign(p_.K.begin(), p_.K.begin() + static_cast<long>(nr));
    switch_start_ = switch_;
  }
  const auto leaves_set = [&](std::size_t i, const V& S, double eps) {
    return !p_.frozen[i] && below_cold_limit(S, eps);
  };
  // The predicted state S^n + dt R^n, eps^n + dt deps^n: checked before the drift, then set for
  // the rates R^{n+1} (recomputing it costs less than storing it).
  const auto predicted_S = [&](std::size_t i, double dt) { return V(s0_[i] + dt * deriv_.dS[i]); };
  const auto predicted_eps = [&](std::size_t i, double dt) { return e0_[i] + dt * deriv_.deps[i]; };
  double dt = step_size(dt_limit, dt_limit);
  for (int attempt = 0;; ++attempt) {
    const double half = 0.5 * dt;
    int outside = 0;
    // The half kick and the predicted state are checked as well: the admissibility limit does
    // not guard a particle that starts at the cold limit.
#pragma omp parallel for schedule(static) num_threads(params_.threads) reduction(+ : outside)
    for (std::size_t i = 0; i < nr; ++i) {
      s_half_[i] = s0_[i] + half * deriv_.dS[i];
      e_half_[i] = e0_[i] + half * deriv_.deps[i];
      if (leaves_set(i, s_half_[i], e_half_[i]) ||
          leaves_set(i, predicted_S(i, dt), predicted_eps(i, dt)))
        ++outside;
    }
    if (outside == 0) {
      std::copy(s_half_.begin(), s_half_.end(), p_.S.begin());
      std::copy(e_half_.begin(), e_half_.end(), p_.eps.begin());
      recover_primitives();  // v at the half step
#pragma omp parallel for schedule(static) num_threads(params_.threads)
      for (std::size_t i = 0; i < nr; ++i) {
        p_.x[i] = x0_[i] + dt * p_.v[i];
        p_.S[i] = predicted_S(i, dt);
        p_.eps[i] = predicted_eps(i, dt);
      }
      dt_prev_ = dt;  // the switch's rise and decay over this step (prepare_stage)
      prepare_stage(true, t_ + dt);
      compute_derivatives<Physics>(p_, nb_, params_.dissipation, factors_, deriv_next_,
                                   params_.threads);
#pragma omp parallel for schedule(static) num_threads(params_.threads) reduction(+ : outside)
      for (std::size_t i = 0; i < nr; ++i) {
        p_.S[i] = s_half_[i] + half * deriv_next_.dS[i];
        p_.eps[i] = e_half_[i] + half * deriv_next_.deps[i];
        if (leaves_set(i, p_.S[i], p_.eps[i])) ++outside;
      }
      if (outside == 0) break;
    }
    ++counters_.rejected;
    std::copy(x0_.begin(), x0_.end(), p_.x.begin());
    std::copy(s0_.begin(), s0_.end(), p_.S.begin());
    std::copy(e0_.begin(), e0_.end(), p_.eps.begin());
    h0_.restore(p_);
    if constexpr (with_K) {
      std::copy(k0_.begin(), k0_.end(), p_.K.begin());
      switch_ = switch_start_;
    }
    dt_prev_ = dt_prev;
    if (attempt > 60) {
      std::ostringstream msg;
      msg << "step " << steps_ << " at t = " << t_ << ": no step size keeps the leapfrog's "
          << "kicks admissible (last tried dt = " << dt << ")";
      throw NumericalError(msg.str());
    }
    dt *= 0.5;
  }
  std::swap(deriv_, deriv_next_);
  if constexpr (with_K) switch_.record_signal_speeds(deriv_.vsig_min, nr);
  t_ += dt;
  ++steps_;
  check_finite();
  return dt;
}

}  // namespace relsph::solver

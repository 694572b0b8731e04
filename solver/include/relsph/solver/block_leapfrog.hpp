#pragma once
// The leapfrog with individual (block) time steps, time.block_levels (Simulation, included at
// the end of simulation.hpp). Each particle takes the kick-drift-kick step of leapfrog_step
// over its own step dt_a on the schedule of block_schedule.hpp:
//   at its step start t_a:  S_a^{1/2} = S_a + dt_a/2 R_a,  v_a from S_a^{1/2} (the drift's)
//   at every event t:       x_a = x_a(t_a) + (t - t_a) v_a          (every particle)
//                           S~_a = S_a(t_a) + (t - t_a) R_a          (the due particles)
//   at its step end t_a':   R_a' = R(x; S~), S_a' = S_a^{1/2} + (t_a' - t_a - dt_a)/2 R_a
//                           + (t_a' - t_a)/2 R_a'
// (likewise eps). The middle term corrects the half kick of a step that a neighbour's limiter
// cut short (t_a' - t_a < dt_a); it vanishes otherwise. An event updates the density and the
// primitives of the active particles and two layers of their neighbours (the due particles:
// the first layer enters the active particles' pair terms, the second the first layer's
// gradients), the switch and the rates of the active ones only.
//
// What it keeps and what it gives up: each particle's state follows the leapfrog of its own
// step, so on one rung it is leapfrog_step (time.block_levels = 0 gives the same steps; a test
// holds the two equal). Across rungs the pair terms act on the two partners over different
// times, so sum nu S and sum nu eps are no longer exact invariants (their drift is measured,
// summary.json "conservation"). A cycle whose last kick leaves the admissible set is redone
// from its start at half the length.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <sstream>

namespace relsph::solver {

/// The cycle's shortest step as a fraction of the shortest particle limit (begin_block_cycle).
inline constexpr double kCycleMargin = 0.9;

/// The limiter's sweeps settle in a few (a rung changes by kRungGap per neighbour); this many
/// means a fault, and stops the run.
inline constexpr int kMaxLimiterSweeps = 64;

template <class PhysicsT>
double Simulation<PhysicsT>::block_leapfrog_step(double dt_limit) {
  using Tick = BlockSchedule::Tick;
  const std::size_t nr = p_.n_real;
  if (!rates_current_) {
    wrap_periodic(p_, params_.domain);
    sort_real_particles();
    prepare_stage(true, t_);
    compute_derivatives<Physics>(p_, nb_, params_.dissipation, factors_, deriv_, params_.threads);
    if constexpr (with_K) switch_.record_signal_speeds(deriv_.vsig_min, nr);
    rates_current_ = true;
  }
  if (!in_cycle_) begin_block_cycle(dt_limit);

  // Who takes part: the particles whose step ends at the next event, and (from the neighbour
  // lists of the last event, before the particles move and are re-sorted) their neighbours.
  const Tick now = schedule_.now();
  const Tick next = schedule_.next_event();
  active_.assign(nr, 0);
  std::size_t n_active = 0;
  std::size_t n_moving = 0;
  for (std::size_t i = 0; i < nr; ++i) {
    if (p_.frozen[i]) continue;
    ++n_moving;
    if (schedule_.step_end(i) == next) {
      active_[i] = 1;
      ++n_active;
    }
  }
  if (n_active == n_moving) {
    due_.assign(nr, 1);
  } else {
    mark_due();
  }

  // Every particle drifts from its step start (a frozen one with its given velocity, from the
  // cycle's start); the due ones take their predicted state.
#pragma omp parallel for schedule(static) num_threads(params_.threads)
  for (std::size_t i = 0; i < nr; ++i) {
    const double tau = schedule_.elapsed(i, next);
    p_.x[i] = x0_[i] + tau * v_drift_[i];
    if (due_[i] && !p_.frozen[i]) {
      p_.S[i] = s0_[i] + tau * deriv_.dS[i];
      p_.eps[i] = e0_[i] + tau * deriv_.deps[i];
    }
  }
  wrap_periodic(p_, params_.domain);
  sort_real_particles();

  // The rates of the active particles at the predicted state.
  elapsed_.assign(nr, 0.0);
  for (std::size_t i = 0; i < nr; ++i)
    if (active_[i]) elapsed_[i] = schedule_.elapsed(i, next);
  const double t_next = schedule_.time_of(next);
  const BlockMasks masks{&due_, &active_, &elapsed_};
  prepare_stage(true, t_next, false, &masks);
  check_partners_due();
  compute_derivatives<Physics>(p_, nb_, params_.dissipation, factors_, deriv_next_, params_.threads,
                               &due_, &active_);

  // The active particles' last half kick (with the correction of a step cut short).
  int outside = 0;
#pragma omp parallel for schedule(static) num_threads(params_.threads) reduction(+ : outside)
  for (std::size_t i = 0; i < nr; ++i) {
    if (!active_[i]) continue;
    const double tau = elapsed_[i];
    const double kick = schedule_.kick_dt(i);
    V s = s_half_[i];
    double e = e_half_[i];
    if (tau != kick) {
      s += 0.5 * (tau - kick) * deriv_.dS[i];
      e += 0.5 * (tau - kick) * deriv_.deps[i];
    }
    const double half = 0.5 * tau;
    p_.S[i] = s + half * deriv_next_.dS[i];
    p_.eps[i] = e + half * deriv_next_.deps[i];
    if (below_cold_limit(p_.S[i], p_.eps[i])) ++outside;
  }
  if (fail_next_step_) {
    fail_next_step_ = false;
    outside = 1;
  }
  if (outside > 0) {
    restart_block_cycle();
    return 0.0;
  }
  for (std::size_t i = 0; i < nr; ++i) {
    if (!active_[i]) continue;
    deriv_.dS[i] = deriv_next_.dS[i];
    deriv_.deps[i] = deriv_next_.deps[i];
    deriv_.vsig_max[i] = deriv_next_.vsig_max[i];
    deriv_.vsig_min[i] = deriv_next_.vsig_min[i];
    deriv_.vsig_courant[i] = deriv_next_.vsig_courant[i];
  }
  if constexpr (with_K) switch_.record_signal_speeds(deriv_.vsig_min, nr, &active_);

  const double dt_event = schedule_.duration(next - now);
  schedule_.advance_to(next);
  t_ = t_next;
  ++steps_;
  counters_.particle_steps += static_cast<long>(n_active);
  dt_prev_ = dt_event;
  if (schedule_.cycle_done()) {
    in_cycle_ = false;  // every particle is at the end of its step: synchronised
    cycle_cap_ = std::numeric_limits<double>::infinity();
    cycle_scale_ = 1.0;
    cycle_retries_ = 0;
  } else {
    // The active particles start their next steps.
    for (std::size_t i = 0; i < nr; ++i) {
      if (!active_[i]) continue;
      x0_[i] = p_.x[i];
      s0_[i] = p_.S[i];
      e0_[i] = p_.eps[i];
    }
    choose_rungs(active_, next);
    begin_block_steps(active_);
  }
  check_finite();
  return dt_event;
}

/// A new cycle from a synchronised state: its length Delta is the shortest step any particle may
/// take times the largest power of two, at most 2^block_levels, that no particle's own limit
/// exceeds (and within dt_limit); every particle starts a step at tick 0.
template <class PhysicsT>
void Simulation<PhysicsT>::begin_block_cycle(double dt_limit) {
  const std::size_t nr = p_.n_real;
  p_cycle_ = p_;
  deriv_cycle_ = deriv_;
  particle_steps_cycle_ = counters_.particle_steps;
  if constexpr (with_K) switch_start_ = switch_;
  t_cycle_ = t_;
  steps_cycle_ = steps_;

  // A redone cycle (restart_block_cycle) halves every particle's limit, as the one-step leapfrog
  // halves its step.
  const double dt_shortest = cycle_scale_ * step_size(cycle_cap_, dt_limit);
  cycle_floor_ = dt_shortest;
  rung_want_.assign(nr, std::numeric_limits<double>::infinity());
  double dt_longest = 0.0;
  for (std::size_t i = 0; i < nr; ++i) {
    if (p_.frozen[i]) continue;
    rung_want_[i] = cycle_scale_ * block_step_limit(i);
    if (std::isfinite(rung_want_[i])) dt_longest = std::max(dt_longest, rung_want_[i]);
  }
  // Delta = 2^m kCycleMargin dt_shortest: a particle whose limit falls by up to 10 % during the
  // cycle (one entering the shock) keeps the finest rung instead of halving the step of every
  // particle on it for the rest of the cycle (blast_strong at 1600 particles: 32 736 -> 26 142
  // events). On one rung (block_levels = 0) the cycle is the one-step leapfrog's step.
  int m = 0;
  while (m < params_.block_levels && std::ldexp(dt_shortest, m + 1) <= dt_longest) ++m;
  const double anchor = params_.block_levels > 0 ? kCycleMargin * dt_shortest : dt_shortest;
  const double delta = std::min({std::ldexp(anchor, m), dt_limit, cycle_cap_});
  schedule_.start_cycle(t_, delta, nr);
  in_cycle_ = true;

  x0_.assign(p_.x.begin(), p_.x.begin() + static_cast<long>(nr));
  s0_.assign(p_.S.begin(), p_.S.begin() + static_cast<long>(nr));
  e0_.assign(p_.eps.begin(), p_.eps.begin() + static_cast<long>(nr));
  s_half_.resize(nr);
  e_half_.resize(nr);
  v_drift_.assign(p_.v.begin(), p_.v.begin() + static_cast<long>(nr));  // frozen: their own
  all_.assign(nr, 1);
  for (std::size_t i = 0; i < nr; ++i)
    if (p_.frozen[i]) all_[i] = 0;
  choose_rungs(all_, 0);
  begin_block_steps(all_);
}

/// The rungs of the particles in `which`, starting steps at `tick` (into rung_start_): the finest
/// whose step fits the particle's own limits (rung_want_ at the cycle start, else its present
/// rates), finer still while its half kick or its predicted end state would leave the admissible
/// set, no coarser than the tick's grid allows, and at most BlockSchedule::kRungGap coarser than
/// any neighbour's (the others keep the rung of the step they are in).
template <class PhysicsT>
void Simulation<PhysicsT>::choose_rungs(const ParticleMask& which, BlockSchedule::Tick tick) {
  const std::size_t nr = p_.n_real;
  std::vector<std::int64_t>& rung = rung_start_;
  rung.resize(nr);
  list_members(which);
  const int coarsest = BlockSchedule::coarsest_rung_at(tick);
  for (const std::size_t i : members_) {
    const double want = tick == 0 ? rung_want_[i] : cycle_scale_ * block_step_limit(i);
    int r = std::max(coarsest, schedule_.rung_for(want));
    for (;; ++r) {
      const double dt = schedule_.step_of_rung(r);
      const bool inside =
          !below_cold_limit<D>(s0_[i] + (0.5 * dt) * deriv_.dS[i],
                               e0_[i] + (0.5 * dt) * deriv_.deps[i]) &&
          !below_cold_limit<D>(s0_[i] + dt * deriv_.dS[i], e0_[i] + dt * deriv_.deps[i]);
      if (inside) break;
      if (r >= BlockSchedule::kMaxRung) {
        std::ostringstream msg;
        msg << "step " << steps_ << " at t = " << t_ << ": no block step of particle " << p_.id[i]
            << " keeps its kicks admissible (last tried dt = " << dt << ")";
        throw NumericalError(msg.str());
      }
    }
    rung[i] = r;
  }
  // The limiter, iterated to its fixed point (a finer rung only helps admissibility: the states
  // of a shorter step lie between those checked above). A rung only ever gets finer, so the
  // fixed point does not depend on the order of the sweeps; they alternate in direction, so that
  // a rung propagates along a chain of neighbours in either direction within one sweep.
  const auto rung_of = [&](std::size_t b) -> std::int64_t {
    return which[b] ? rung[b] : schedule_.rung(b);
  };
  bool changed = true;
  const auto relax = [&](std::size_t i) {
    std::int64_t r = rung[i];
    for_each_neighbour(i, [&](std::size_t b) {
      if (!p_.frozen[b]) r = std::max<std::int64_t>(r, rung_of(b) - BlockSchedule::kRungGap);
    });
    if (r != rung[i]) {
      rung[i] = r;
      changed = true;
    }
  };
  for (int sweep = 0; changed; ++sweep) {
    if (sweep == kMaxLimiterSweeps) {
      std::ostringstream msg;
      msg << "step " << steps_ << " at t = " << t_ << ": the block steps' neighbour limiter did "
          << "not settle in " << kMaxLimiterSweeps << " sweeps";
      throw NumericalError(msg.str());
    }
    changed = false;
    if (sweep % 2 == 0) {
      for (auto it = members_.begin(); it != members_.end(); ++it) relax(*it);
    } else {
      for (auto it = members_.rbegin(); it != members_.rend(); ++it) relax(*it);
    }
  }
}

/// The particles in `which` start a step on rung rung_start_ at the present tick: the first
/// half kick, the recovery of the drift velocity, and the limiter's wake-up of coarser
/// neighbours.
template <class PhysicsT>
void Simulation<PhysicsT>::begin_block_steps(const ParticleMask& which) {
  list_members(which);
  for (const std::size_t i : members_) {
    const int r = static_cast<int>(rung_start_[i]);
    const double dt = schedule_.step_of_rung(r);
    s_half_[i] = s0_[i] + (0.5 * dt) * deriv_.dS[i];
    e_half_[i] = e0_[i] + (0.5 * dt) * deriv_.deps[i];
    schedule_.begin_step(i, r);
    p_.S[i] = s_half_[i];
    p_.eps[i] = e_half_[i];
  }
  recover_primitives(&which);
  for (const std::size_t i : members_) {
    v_drift_[i] = p_.v[i];
    const int r = schedule_.rung(i);
    for_each_neighbour(i, [&](std::size_t b) {
      if (!which[b] && !p_.frozen[b]) schedule_.wake(b, r);
    });
  }
}

/// members_: the indices of the particles in `which`, in order.
template <class PhysicsT>
void Simulation<PhysicsT>::list_members(const ParticleMask& which) {
  members_.clear();
  for (std::size_t i = 0; i < p_.n_real; ++i)
    if (which[i]) members_.push_back(i);
}

/// Every pair partner of an active particle must have been due (its density and primitives of
/// this event): the third layer of due_ covers the pairs that come within reach as the particles
/// move; one that still was not due stops the run rather than pairing with a stale state.
template <class PhysicsT>
void Simulation<PhysicsT>::check_partners_due() const {
  const std::size_t nr = p_.n_real;
  for (std::size_t i = 0; i < nr; ++i) {
    if (!active_[i]) continue;
    nb_.for_each_symmetric(i, [&](std::size_t image) {
      const std::size_t b = p_.source[image];
      if (b == i || due_[b] || p_.frozen[b]) return;
      const double reach = Kernel::support * std::max(p_.h[i], p_.h[image]);
      if (!(pair_distance<D>(p_.x[i], p_.x[image]) < reach)) return;  // listed, out of reach
      std::ostringstream msg;
      msg << "block time steps: at step " << steps_ << " (t = " << t_ << ") particle " << p_.id[b]
          << " came within reach of the active particle " << p_.id[i]
          << " without being updated (it lay beyond two layers of neighbours)";
      throw NumericalError(msg.str());
    });
  }
}

/// Particle i's own step limit: the Courant limit, at SolverParams::block_cfl but not below the
/// cycle's shortest step (nor above the limit at cfl), and the admissibility limit.
template <class PhysicsT>
double Simulation<PhysicsT>::block_step_limit(std::size_t i) const {
  double courant = particle_courant_dt(p_, deriv_, i, params_.cfl, params_.courant_speed);
  if (params_.block_cfl > 0.0 && params_.block_cfl < params_.cfl) {
    const double slow =
        particle_courant_dt(p_, deriv_, i, params_.block_cfl, params_.courant_speed);
    courant = std::min(courant, std::max(slow, cycle_floor_));
  }
  return std::min(courant, particle_admissible_dt(p_, deriv_, i, metric_points_or_null()));
}

/// due_: the active particles (1), their neighbours (2) and their neighbours' neighbours (3),
/// from the neighbour lists of the last event: the particles move before the lists are made
/// again, and the third layer covers pairs that come within reach meanwhile (gradients and pair
/// factors on the first two layers only change the results of blast_strong).
template <class PhysicsT>
void Simulation<PhysicsT>::mark_due() {
  const std::size_t nr = p_.n_real;
  due_.assign(active_.begin(), active_.end());
  for (std::uint8_t layer = 1; layer <= 2; ++layer) {
    for (std::size_t i = 0; i < nr; ++i) {
      if (due_[i] != layer) continue;
      for_each_neighbour(i, [&](std::size_t b) {
        if (due_[b] == 0) due_[b] = static_cast<std::uint8_t>(layer + 1);
      });
    }
  }
}

/// A last kick left the admissible set: back to the cycle's start, to redo it at half length.
template <class PhysicsT>
void Simulation<PhysicsT>::restart_block_cycle() {
  ++counters_.rejected;
  counters_.particle_steps = particle_steps_cycle_;  // the work counters keep the redone work
  const double length = schedule_.cycle_length();
  p_ = p_cycle_;
  deriv_ = deriv_cycle_;
  if constexpr (with_K) switch_ = switch_start_;
  t_ = t_cycle_;
  steps_ = steps_cycle_;
  in_cycle_ = false;
  // The neighbour lists belong to the failed event's particle order and ghosts: made again for
  // the restored ones (p_cycle_ holds the ghosts of the cycle's start), for the limiter and the
  // first event's due particles.
  nb_.build(p_.x, p_.size(), params_.threads);
  radius_.resize(p_.size());
  for (std::size_t i = 0; i < p_.size(); ++i) radius_[i] = Kernel::support * p_.h[i];
  nb_.build_symmetric(radius_, p_.n_real, params_.threads);
  cycle_cap_ = 0.5 * length;
  cycle_scale_ *= 0.5;
  if (++cycle_retries_ > 60) {
    std::ostringstream msg;
    msg << "step " << steps_ << " at t = " << t_ << ": no cycle length keeps the block steps' "
        << "kicks admissible (last tried " << length << ")";
    throw NumericalError(msg.str());
  }
}

}  // namespace relsph::solver

#pragma once
// The SR-SPH time evolution: one Simulation per compile-time Physics configuration. Each stage
// (SPEC.md §2):
//   ghosts (ghosts.hpp) -> neighbour build -> density and h (density.hpp) -> recovery
//   (primitive_pass.hpp) -> symmetric neighbours -> [first stage, switch: K
//   (dissipation_switch.hpp)] -> forces (forces.hpp)
// and the stages are combined by an SSP Runge–Kutta scheme (integrator.hpp), or one such
// evaluation per step drives a kick-drift-kick leapfrog (leapfrog_step), with the step size
// limits of time_step.hpp; or the leapfrog takes individual (block) time steps
// (block_leapfrog.hpp, on the schedule of block_schedule.hpp).
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <variant>
#include <vector>

#include "relsph/solver/block_schedule.hpp"
#include "relsph/solver/density.hpp"
#include "relsph/solver/dissipation_switch.hpp"
#include "relsph/solver/errors.hpp"
#include "relsph/solver/forces.hpp"
#include "relsph/solver/geometry.hpp"
#include "relsph/solver/ghosts.hpp"
#include "relsph/solver/integrator.hpp"
#include "relsph/solver/metric.hpp"
#include "relsph/solver/metric_points.hpp"
#include "relsph/solver/metric_terms.hpp"
#include "relsph/solver/neighbours.hpp"
#include "relsph/solver/particle_order.hpp"
#include "relsph/solver/particles.hpp"
#include "relsph/solver/physics.hpp"
#include "relsph/solver/primitive_pass.hpp"
#include "relsph/solver/recovery.hpp"
#include "relsph/solver/time_step.hpp"

namespace relsph::solver {

struct SolverParams {
  double eta = 1.5;
  double cfl = 0.3;
  CourantSpeed courant_speed = CourantSpeed::Lab;  ///< time_step.hpp
  std::string integrator = "rk3";
  /// The leapfrog's individual time steps: up to 2^block_levels between the longest and the
  /// shortest step of a cycle (block_leapfrog.hpp); -1: one step for all. 0 runs the block
  /// scheduler on a single rung, the same steps as -1 (a test of the scheduler).
  int block_levels = -1;
  /// Block time steps: the Courant number of the particles whose own limit is longer than the
  /// cycle's shortest step (0: cfl). The leapfrog's error in smooth flow grows with the Courant
  /// number, so that those particles, which the one-step leapfrog takes at the shortest step,
  /// keep part of that accuracy (block_leapfrog.hpp).
  double block_cfl = 0.0;
  DissipationParams dissipation;
  Domain domain;
  int threads = 1;
  /// Initial thermal state: false sets u from the given P and the summed density (uniform
  /// pressure at t = 0); true sets it from P and the given profile density (the exact entropy,
  /// so a jump in density does not smear the entropy over the kernel support at t = 0).
  bool thermal_from_profile = false;
  /// A step below this size stops the run with a diagnosis instead of crawling on (0: off).
  double dt_min = 0.0;
};

/// What the run did besides evolving: iteration counts and every floor applied.
struct RunCounters {
  long density_iterations = 0;
  long recovery_iterations = 0;
  long recoveries = 0;
  long cold_floor = 0;  ///< recoveries that found the state at the cold limit (P set to 0)
  long resorts = 0;     ///< steps at which particles changed order along x
  long admissibility_limited = 0;  ///< steps whose size the admissibility limit set
  long rejected = 0;        ///< steps redone with half the size (a stage left the admissible set)
  long particle_steps = 0;  ///< block time steps: the particle steps completed (else 0)
};

template <int D>
struct Totals {
  double baryons = 0.0;
  Vec<D> momentum = Vec<D>::Zero();
  double energy = 0.0;
};

template <class PhysicsT>
class Simulation {
 public:
  using Physics = PhysicsT;
  static constexpr int D = Physics::D;
  using Kernel = typename Physics::Kernel;
  using Eos = typename Physics::Eos;
  using Diss = typename Physics::Dissipation;
  using Metric = typename Physics::Metric;
  using V = Vec<D>;
  static constexpr bool curved = !Metric::is_flat;
  static constexpr bool with_omega = Physics::grad_h;
  static constexpr bool with_K = Diss::evolves;

  /// `initial` holds the real particles with x, nu, a guess of h, v, gamma, P, frozen, id and
  /// (switch) K. Frozen particles also carry their exact N, and h consistent with it. In a curved
  /// metric v is the coordinate velocity dx^i/dt and N the computing-frame density N*.
  Simulation(const Eos& eos, const SolverParams& params, ParticleSet<D> initial,
             Metric metric = Metric{})
      : eos_(eos),
        params_(params),
        leapfrog_(is_leapfrog(params.integrator)),
        block_(leapfrog_ && params.block_levels >= 0),
        rk_(leapfrog_ ? RungeKutta{} : make_runge_kutta(params.integrator)),
        metric_(metric),
        p_(std::move(initial)) {
    if constexpr (curved) {
      if (leapfrog_) throw InputError("the leapfrog integrator is built for flat space only");
    }
    if (params.block_levels >= 0 && !leapfrog_) {
      throw InputError("block time steps (time.block_levels) need the leapfrog integrator");
    }
    if constexpr (curved) {
      factors_.metric = &metric_points_.points();
    }
    factors_.flow_courant = params_.courant_speed == CourantSpeed::Flow;
    p_.n_real = p_.x.size();
    p_.resize(p_.n_real, with_omega, with_K);
    if constexpr (with_omega) std::fill(p_.omega.begin(), p_.omega.end(), 1.0);
    for (std::size_t i = 0; i < p_.n_real; ++i) {
      p_.source[i] = i;
      p_.mirror[i] = 0;
    }
    sort_real_particles();
    initialise_from_primitives();
  }

  const ParticleSet<D>& particles() const { return p_; }
  double time() const { return t_; }
  long steps() const { return steps_; }
  const RunCounters& counters() const { return counters_; }
  double last_dt() const { return dt_prev_; }
  /// Every particle at time(): always, except between the events of a block-step cycle.
  bool synchronised() const { return !in_cycle_; }

  Totals<D> totals() const {
    Totals<D> t;
    for (std::size_t i = 0; i < p_.n_real; ++i) {
      t.baryons += p_.nu[i];
      t.momentum += p_.nu[i] * p_.S[i];
      t.energy += p_.nu[i] * p_.eps[i];
    }
    return t;
  }

  /// One Runge–Kutta step, its size limited by dt_limit; returns the step taken.
  ///
  /// Every stage is a convex combination of forward-Euler steps, and the admissible set
  /// eps >= sqrt(1 + S^2) (the cold limit, independent of N) is convex, so the stages stay
  /// admissible if each Euler step does. The step size is therefore also limited so that the
  /// Euler step of stage 1 keeps at least half of each particle's thermal excess
  /// eps - sqrt(1 + S^2); if a later stage still leaves the set, the step is redone at half size.
  double step(double dt_limit) {
    if (block_) return block_leapfrog_step(dt_limit);
    if (leapfrog_) return leapfrog_step(dt_limit);
    wrap_periodic(p_, params_.domain);
    sort_real_particles();
    const std::size_t nr = p_.n_real;
    x0_.assign(p_.x.begin(), p_.x.begin() + static_cast<long>(nr));
    s0_.assign(p_.S.begin(), p_.S.begin() + static_cast<long>(nr));
    e0_.assign(p_.eps.begin(), p_.eps.begin() + static_cast<long>(nr));
    double dt = 0.0;
    double dt_cap = dt_limit;
    for (int attempt = 0;; ++attempt) {
      bool admissible = true;
      double stage_fraction = 0.0;  // the stage's time is t + stage_fraction dt
      for (int k = 0; k < rk_.stages && admissible; ++k) {
        // Curved metric: the previous stage's result is checked where it landed, with this
        // stage's metric, before the recovery (prepare_stage returns false if it left the set).
        if (!prepare_stage(k == 0, t_ + stage_fraction * dt, curved && k > 0)) {
          admissible = false;
          break;
        }
        compute_derivatives<Physics>(p_, nb_, params_.dissipation, factors_, deriv_,
                                     params_.threads);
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
            if (e_euler < std::sqrt(1.0 + s_euler.squaredNorm()) * (1.0 - kColdTolerance))
              ++outside;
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
      if (admissible) break;
      ++counters_.rejected;
      std::copy(x0_.begin(), x0_.end(), p_.x.begin());
      std::copy(s0_.begin(), s0_.end(), p_.S.begin());
      std::copy(e0_.begin(), e0_.end(), p_.eps.begin());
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

  /// Brings density and primitives up to date with the current state (for output). With block
  /// time steps only between cycles, where every particle is synchronised.
  void synchronise() {
    require_synchronised("synchronise");
    wrap_periodic(p_, params_.domain);
    sort_real_particles();
    prepare_stage(false, t_);
  }

  /// The rates of the current state (density, primitives, ghosts and dS/dt, deps/dt brought up to
  /// date, as the first stage of a step would): for tests that compare them with a brute-force
  /// pair sum. particles() then includes the ghosts of this stage.
  const Derivatives<D>& evaluate_rates() {
    require_synchronised("evaluate_rates");
    wrap_periodic(p_, params_.domain);
    sort_real_particles();
    prepare_stage(false, t_);
    compute_derivatives<Physics>(p_, nb_, params_.dissipation, factors_, deriv_, params_.threads);
    return deriv_;
  }

 private:
  // ---------------------------------------------------------------------------------------------
  /// The step size from the rates in deriv_: the Courant and admissibility limits and dt_cap; a
  /// step below SolverParams::dt_min (and below dt_limit) stops the run with a diagnosis.
  double step_size(double dt_cap, double dt_limit) {
    const double dt_cfl =
        courant_dt(p_, deriv_, params_.cfl, params_.threads, params_.courant_speed);
    const double dt_adm = admissible_dt(p_, deriv_, params_.threads, metric_points_or_null());
    const double dt = std::min({dt_cfl, dt_adm, dt_cap});
    if (dt_adm < dt_cfl && dt_adm < dt_cap) ++counters_.admissibility_limited;
    if (dt < params_.dt_min && dt < dt_limit) {
      std::ostringstream msg;
      msg << "time step collapsed to dt = " << dt << " at t = " << t_ << " (step " << steps_
          << "): Courant limit " << dt_cfl << ", admissibility limit " << dt_adm
          << (dt_adm < dt_cfl ? " (the thermal energy of some particle is nearly spent)" : "");
      throw NumericalError(msg.str());
    }
    return dt;
  }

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
  double leapfrog_step(double dt_limit) {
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
    s_half_.resize(nr);
    e_half_.resize(nr);
    const double dt_prev = dt_prev_;
    // A rejected attempt has advanced the switch (K and its history, in prepare_stage): the
    // retry starts from the state of the step's start.
    if constexpr (with_K) {
      k0_.assign(p_.K.begin(), p_.K.begin() + static_cast<long>(nr));
      switch_start_ = switch_;
    }
    const auto below_cold_limit = [&](std::size_t i, const V& S, double eps) {
      return !p_.frozen[i] && eps < std::sqrt(1.0 + S.squaredNorm()) * (1.0 - kColdTolerance);
    };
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
        if (below_cold_limit(i, s_half_[i], e_half_[i]) ||
            below_cold_limit(i, s0_[i] + dt * deriv_.dS[i], e0_[i] + dt * deriv_.deps[i]))
          ++outside;
      }
      if (outside == 0) {
        std::copy(s_half_.begin(), s_half_.end(), p_.S.begin());
        std::copy(e_half_.begin(), e_half_.end(), p_.eps.begin());
        recover_primitives();  // v at the half step
#pragma omp parallel for schedule(static) num_threads(params_.threads)
        for (std::size_t i = 0; i < nr; ++i) {
          p_.x[i] = x0_[i] + dt * p_.v[i];
          p_.S[i] = s0_[i] + dt * deriv_.dS[i];
          p_.eps[i] = e0_[i] + dt * deriv_.deps[i];
        }
        dt_prev_ = dt;  // the switch's rise and decay over this step (prepare_stage)
        prepare_stage(true, t_ + dt);
        compute_derivatives<Physics>(p_, nb_, params_.dissipation, factors_, deriv_next_,
                                     params_.threads);
#pragma omp parallel for schedule(static) num_threads(params_.threads) reduction(+ : outside)
        for (std::size_t i = 0; i < nr; ++i) {
          p_.S[i] = s_half_[i] + half * deriv_next_.dS[i];
          p_.eps[i] = e_half_[i] + half * deriv_next_.deps[i];
          if (below_cold_limit(i, p_.S[i], p_.eps[i])) ++outside;
        }
        if (outside == 0) break;
      }
      ++counters_.rejected;
      std::copy(x0_.begin(), x0_.end(), p_.x.begin());
      std::copy(s0_.begin(), s0_.end(), p_.S.begin());
      std::copy(e0_.begin(), e0_.end(), p_.eps.begin());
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

  void initialise_from_primitives() {
    // Density of the initial positions; frozen particles keep the N they were given.
    const std::vector<double> profile_density(p_.N.begin(),
                                              p_.N.begin() + static_cast<long>(p_.n_real));
    prepare_density();
    update_metric(t_);
    conserved_from_primitives<Physics>(eos_, p_, metric_points_.points(),
                                       params_.thermal_from_profile ? &profile_density : nullptr);
    if constexpr (with_K) switch_.reset(p_.n_real, params_.dissipation.entropy_trigger);
  }

  void sort_real_particles() {
    const bool reordered = order_.sort(p_, steps_, [&](const auto& permute) {
      if constexpr (with_K) switch_.for_each_field(permute);
      if (leapfrog_ && rates_current_) {
        permute(deriv_.dS);
        permute(deriv_.deps);
        permute(deriv_.vsig_max);
        permute(deriv_.vsig_min);
        permute(deriv_.vsig_courant);
      }
      if (block_ && in_cycle_) {
        for (auto* f : {&x0_, &s0_, &s_half_, &v_drift_}) permute(*f);
        for (auto* f : {&e0_, &e_half_}) permute(*f);
        permute(active_);
        permute(due_);
        schedule_.for_each_field(permute);
      }
    });
    if (reordered) ++counters_.resorts;
  }

  Reach reach() const {
    return ghost_reach(
        p_, params_.domain, [&](std::size_t i) { return Kernel::support * p_.h[i]; },
        params_.threads);
  }

  // Ghosts depend on h (their reach) and h on the ghosts (the density sums): the ghosts are made
  // with a margin over the reach of the previous h, and made again, wider, if the new h needs it.
  void prepare_density(const ParticleMask* due = nullptr) {
    Reach have = reach();
    for (int attempt = 0;; ++attempt) {
      const double margin = 1.25 * (1 << attempt);
      Reach built = have;
      for (int d = 0; d < D; ++d) {
        built.lower[d] *= margin;
        built.upper[d] *= margin;
      }
      ghosts_.build(p_, params_.domain, built, with_omega, with_K);
      nb_.build(p_.x, p_.size(), params_.threads);
      if constexpr (!Neighbours<D>::reuses_candidates) {
        // One traversal per stage: the pair lists, made for the last h with the density's slack,
        // serve the density iteration and, trimmed, the force loops (prepare_stage).
        GhostBuilder<D>::copy_from_sources(p_, GhostCopy::Density);
        radius_.resize(p_.size());
        for (std::size_t i = 0; i < p_.size(); ++i)
          radius_[i] = kCandidateSlack * Kernel::support * p_.h[i];
        nb_.build_symmetric(radius_, p_.n_real, params_.threads);
      }
      if constexpr (Neighbours<D>::reuses_candidates)
        ranges_.assign(p_.size(), typename Neighbours<D>::Candidates{});
      const DensityStats stats = solve_density<Kernel, D, Physics::grad_h>(
          p_, nb_, params_.eta, params_.threads,
          Neighbours<D>::reuses_candidates ? &ranges_ : nullptr, due);
      counters_.density_iterations += stats.iterations;
      const Reach need = reach();
      check_support_fits_period(p_, params_.domain, Kernel::support, t_, steps_ == 0);
      bool covered = true;
      for (int d = 0; d < D; ++d) {
        const Axis& ax = params_.domain.axis[static_cast<std::size_t>(d)];
        covered = covered && (need.lower[d] <= built.lower[d] || !ax.lower_has_ghosts()) &&
                  (need.upper[d] <= built.upper[d] || !ax.upper_has_ghosts());
        have.lower[d] = std::max(have.lower[d], need.lower[d]);
        have.upper[d] = std::max(have.upper[d], need.upper[d]);
      }
      if (covered) break;
      if (attempt > 6) throw NumericalError("ghost region could not cover the kernel supports");
    }
    GhostBuilder<D>::copy_from_sources(p_, GhostCopy::Density);
  }

  void recover_primitives(const ParticleMask* due = nullptr) {
    const RecoveryTally tally = solver::recover_primitives<Physics>(
        eos_, p_, metric_points_.points(), params_.threads, t_, steps_, due);
    counters_.recovery_iterations += tally.iterations;
    counters_.cold_floor += tally.cold_floor;
    counters_.recoveries += tally.recoveries;
    GhostBuilder<D>::copy_from_sources(p_, GhostCopy::State);
  }

  /// `block` (block time steps): only its due particles' density and primitives, and the switch
  /// of its active ones.
  bool prepare_stage(bool first_stage, double stage_time, bool check_admissible = false,
                     const BlockMasks* block = nullptr) {
    const ParticleMask* due = block ? block->due : nullptr;
    prepare_density(due);
    update_metric(stage_time);
    if constexpr (curved) {
      if (check_admissible && !metric_points_.admissible(p_, params_.threads)) return false;
    } else {
      (void)check_admissible;
    }
    recover_primitives(due);
    radius_.resize(p_.size());
    for (std::size_t i = 0; i < p_.size(); ++i) radius_[i] = Kernel::support * p_.h[i];
    if constexpr (Neighbours<D>::reuses_candidates) {
      nb_.build_symmetric(radius_, p_.n_real, params_.threads, &ranges_);
    } else if (nb_.lists_cover(radius_)) {
      nb_.compact(radius_, params_.threads);
    } else {
      nb_.build_symmetric(radius_, p_.n_real, params_.threads);
    }
    if constexpr (with_K) {
      if (first_stage)
        switch_.update(p_, nb_, params_.dissipation, dt_prev_, params_.threads, block);
    }
    return true;
  }

  // The metric at every particle (ghosts included) at the stage's time; nothing in flat space.
  void update_metric(double stage_time) {
    if constexpr (curved) {
      metric_points_.update(metric_, stage_time, p_, params_.threads);
    } else {
      (void)stage_time;
    }
  }
  const std::vector<LocalMetric<D>>* metric_points_or_null() const {
    return curved ? &metric_points_.points() : nullptr;
  }

  void check_finite() const {
    for (std::size_t i = 0; i < p_.n_real; ++i) {
      if (!p_.x[i].allFinite() || !p_.S[i].allFinite() || !std::isfinite(p_.eps[i])) {
        std::ostringstream msg;
        msg.precision(17);
        msg << "non-finite state after step " << steps_ << " (t = " << t_ << ") for particle "
            << p_.id[i] << ": x = " << p_.x[i].transpose() << ", S = " << p_.S[i].transpose()
            << ", eps = " << p_.eps[i] << ", N = " << p_.N[i] << ", h = " << p_.h[i];
        throw NumericalError(msg.str());
      }
    }
  }

  void require_synchronised(const char* what) const {
    if (in_cycle_)
      throw std::logic_error(std::string("Simulation::") + what +
                             ": the particles are between the events of a block-step cycle");
  }

  // Block time steps (block_leapfrog.hpp).
  double block_leapfrog_step(double dt_limit);
  void begin_block_cycle(double dt_limit);
  void choose_rungs(const ParticleMask& which, BlockSchedule::Tick tick);
  void begin_block_steps(const ParticleMask& which);
  void mark_due();
  double block_step_limit(std::size_t i) const;
  void restart_block_cycle();
  template <class F>
  void for_each_neighbour(std::size_t i, F&& f) const {
    nb_.for_each_symmetric(i, [&](std::size_t b) {
      const std::size_t real = p_.source[b];
      if (real != i) f(real);
    });
  }

  Eos eos_;
  SolverParams params_;
  bool leapfrog_ = false;
  bool block_ = false;
  RungeKutta rk_;
  [[no_unique_address]] Metric metric_;
  MetricPoints<Metric, D> metric_points_;  ///< curved metric: at the particles (empty if flat)
  ParticleSet<D> p_;
  Neighbours<D> nb_;
  GhostBuilder<D> ghosts_;
  ForceFactors<D> factors_;
  Derivatives<D> deriv_;
  Derivatives<D> deriv_next_;   ///< leapfrog: the rates at the end of the step being taken
  bool rates_current_ = false;  ///< leapfrog: deriv_ holds the rates of the present state
  std::vector<V> s_half_;
  std::vector<double> e_half_;
  std::vector<double> k0_;  ///< leapfrog: K at the step's start, for a retry
  [[no_unique_address]] std::conditional_t<with_K, DissipationSwitch<Physics>, std::monostate>
      switch_start_;  ///< leapfrog: the switch at the step's start, for a retry
  [[no_unique_address]] std::conditional_t<with_K, DissipationSwitch<Physics>, std::monostate>
      switch_;
  std::vector<V> x0_;  ///< block steps: the state at each particle's step start
  std::vector<V> s0_;
  std::vector<double> e0_;
  BlockSchedule schedule_;
  bool in_cycle_ = false;
  ParticleMask active_;                   ///< the particles whose step ends at this event
  ParticleMask due_;                      ///< the active ones and two layers of their neighbours
  ParticleMask all_;                      ///< every particle
  std::vector<double> elapsed_;           ///< the active particles' steps ending now
  std::vector<double> rung_want_;         ///< cycle start: each particle's own step limit
  std::vector<std::int64_t> rung_start_;  ///< the rungs choose_rungs gives begin_block_steps
  std::vector<V> v_drift_;                ///< the velocity of the half-kicked state (the drift's)
  ParticleSet<D> p_cycle_;                ///< the cycle's start, for a retry at half its length
  Derivatives<D> deriv_cycle_;
  double t_cycle_ = 0.0;
  long steps_cycle_ = 0;
  double cycle_cap_ = std::numeric_limits<double>::infinity();
  double cycle_floor_ = 0.0;  ///< the cycle's shortest step: no particle needs a shorter one
  int cycle_retries_ = 0;
  std::vector<double> radius_;
  std::vector<typename Neighbours<D>::Candidates> ranges_;
  ParticleOrder<D> order_;
  double t_ = 0.0;
  double dt_prev_ = 0.0;
  long steps_ = 0;
  RunCounters counters_;
};

}  // namespace relsph::solver

#include "relsph/solver/block_leapfrog.hpp"  // IWYU pragma: keep (Simulation's block steps)

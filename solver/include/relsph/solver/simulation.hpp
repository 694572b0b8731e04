#pragma once
// The SR-SPH time evolution: one Simulation per compile-time Physics configuration. Each stage
// (SPEC.md §2):
//   ghosts (ghosts.hpp) -> neighbour build -> density and h (density.hpp) -> recovery
//   (primitive_pass.hpp) -> symmetric neighbours -> [first stage, switch: K
//   (dissipation_switch.hpp)] -> forces (forces.hpp)
// and the stages are combined by an SSP Runge–Kutta scheme (integrator.hpp, runge_kutta_step.hpp),
// or one such evaluation per step drives a kick-drift-kick leapfrog (leapfrog_step.hpp), with the
// step size limits of time_step.hpp; or the leapfrog takes individual (block) time steps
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
#include "relsph/solver/point_state.hpp"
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
  /// The pressure terms with the integral-approach gradients (integral_gradients.hpp).
  bool integral_gradients = false;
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
  /// physics.gradient = "integral": particle-stages whose neighbours were too close to a line
  /// (a plane) for the matrix, which took the kernel gradient (integral_gradients.hpp)
  long integral_fallbacks = 0;
  long absorbed = 0;  ///< radial flows: particles removed inside domain.absorb_radius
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
    factors_.integral_gradients = params_.integral_gradients;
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

  /// Radial flows (Domain::zones): the exact state that the particles of the driven layers take
  /// at their event (t, x) at every stage (radial_inflow.hpp). Needed, and only
  /// accepted, when the domain has zones.
  void drive_layers_with(DrivenState<D> state) {
    if (!params_.domain.zones.active())
      throw InputError("driven layers need the radial zones of domain.inner_radius/outer_radius");
    if (leapfrog_) throw InputError("driven layers are built for the Runge-Kutta integrators");
    driven_state_ = std::move(state);
  }

  const ParticleSet<D>& particles() const { return p_; }
  /// The rates and signal speeds of the last evaluation, in the particles' current order (the
  /// leapfrog keeps them for the next step's first kick and Courant limit).
  const Derivatives<D>& rates() const { return deriv_; }
  double time() const { return t_; }
  long steps() const { return steps_; }
  RunCounters counters() const {
    RunCounters c = counters_;
    c.integral_fallbacks = factors_.integral_fallbacks;
    return c;
  }
  double last_dt() const { return dt_prev_; }
  /// Every particle at time(): always, except between the events of a block-step cycle.
  bool synchronised() const { return !in_cycle_; }
  /// The next step counts as leaving the admissible set, so that it is redone (Runge–Kutta: at
  /// half the size; block time steps: the next event's last kick, and the cycle from its start).
  /// For the tests of the retry paths: no physical set-up tried reaches the block steps' one.
  void fail_next_step_for_testing() { fail_next_step_ = true; }

  Totals<D> totals() const {
    Totals<D> t;
    for (std::size_t i = 0; i < p_.n_real; ++i) {
      t.baryons += p_.nu[i];
      t.momentum += p_.nu[i] * p_.S[i];
      t.energy += p_.nu[i] * p_.eps[i];
    }
    return t;
  }

  /// One step, its size limited by dt_limit; returns the step taken (block time steps: one
  /// event, 0 for a cycle that is redone).
  double step(double dt_limit) {
    if (block_) return block_leapfrog_step(dt_limit);
    if (leapfrog_) return leapfrog_step(dt_limit);
    return runge_kutta_step(dt_limit);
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

  // The integrators (runge_kutta_step.hpp, leapfrog_step.hpp, block_leapfrog.hpp).
  double runge_kutta_step(double dt_limit);
  double leapfrog_step(double dt_limit);

  void initialise_from_primitives() {
    // Density of the initial positions; frozen particles keep the N they were given.
    const std::vector<double> profile_density(p_.N.begin(),
                                              p_.N.begin() + static_cast<long>(p_.n_real));
    // The placed h has no history: the first solve starts from it (density.hpp).
    std::fill(p_.h_time.begin(), p_.h_time.end(), std::numeric_limits<double>::quiet_NaN());
    std::fill(p_.h_rate.begin(), p_.h_rate.end(), 0.0);
    prepare_density(t_);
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

  // Radial zones (radial_zones.hpp): removal inside the absorbing radius and the driven layers.
  void apply_radial_zones();
  bool drives(std::size_t i, double time) const;  ///< frozen, outside the absorbing radius
  template <class F>
  void for_each_driven(const char* what, double time, F&& f);
  void drive_layer_density(double time);
  void drive_layer_state(double time);

  // Stage preparation (stage_preparation.hpp): ghosts, density and h, primitives, pair lists.
  Reach reach() const;
  void prepare_density(double stage_time, const ParticleMask* due = nullptr);
  void recover_primitives(const ParticleMask* due = nullptr);
  /// `block` (block time steps): only its due particles' density and primitives, and the switch
  /// of its active ones (stage_preparation.hpp).
  bool prepare_stage(bool first_stage, double stage_time, bool check_admissible = false,
                     const BlockMasks* block = nullptr);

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
  double block_leapfrog_step(double dt_limit);  ///< one event
  void begin_block_cycle(double dt_limit);
  void choose_rungs(const ParticleMask& which, BlockSchedule::Tick tick);
  void begin_block_steps(const ParticleMask& which);
  void list_members(const ParticleMask& which);
  void mark_due();
  void check_partners_due() const;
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
  SmoothingLengthHistory h0_;  ///< Runge-Kutta and one-step leapfrog: h at the step's start
  BlockSchedule schedule_;
  bool in_cycle_ = false;
  ParticleMask active_;                   ///< the particles whose step ends at this event
  ParticleMask due_;                      ///< the active ones and two layers of their neighbours
  ParticleMask all_;                      ///< every particle
  std::vector<double> elapsed_;           ///< the active particles' steps ending now
  std::vector<double> rung_want_;         ///< cycle start: each particle's own step limit
  std::vector<std::int64_t> rung_start_;  ///< the rungs choose_rungs gives begin_block_steps
  std::vector<std::size_t> members_;      ///< scratch: the particles of a mask (list_members)
  std::vector<V> v_drift_;                ///< the velocity of the half-kicked state (the drift's)
  ParticleSet<D> p_cycle_;                ///< the cycle's start, for a retry at half its length
  Derivatives<D> deriv_cycle_;
  double t_cycle_ = 0.0;
  long steps_cycle_ = 0;
  double cycle_cap_ = std::numeric_limits<double>::infinity();
  double cycle_scale_ = 1.0;  ///< 2^-k after k redone cycles: every particle's limit scaled
  long particle_steps_cycle_ = 0;
  double cycle_floor_ = 0.0;  ///< the cycle's shortest step: no particle needs a shorter one
  int cycle_retries_ = 0;
  bool fail_next_step_ = false;
  std::vector<double> radius_;
  std::vector<typename Neighbours<D>::Candidates> ranges_;
  ParticleOrder<D> order_;
  DrivenState<D> driven_state_;  ///< radial flows: the driven layers' state (else empty)
  ParticleMask keep_;            ///< scratch: the particles apply_radial_zones keeps
  double t_ = 0.0;
  double dt_prev_ = 0.0;
  long steps_ = 0;
  RunCounters counters_;
};

}  // namespace relsph::solver

// The integrators and the stage preparation, defined out of the class (one file each).
#include "relsph/solver/block_leapfrog.hpp"     // IWYU pragma: keep
#include "relsph/solver/leapfrog_step.hpp"      // IWYU pragma: keep
#include "relsph/solver/radial_zones.hpp"       // IWYU pragma: keep
#include "relsph/solver/runge_kutta_step.hpp"   // IWYU pragma: keep
#include "relsph/solver/stage_preparation.hpp"  // IWYU pragma: keep

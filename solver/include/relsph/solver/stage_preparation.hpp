#pragma once
// The preparation of a stage of Simulation (included at the end of simulation.hpp): ghosts,
// neighbour build, density and h, recovery of the primitives, the symmetric pair lists and, on a
// first stage, the dissipation switch; with block masks, for the due particles only.
#include <algorithm>
#include <cstddef>

namespace relsph::solver {

template <class PhysicsT>
Reach Simulation<PhysicsT>::reach() const {
  return ghost_reach(
      p_, params_.domain, [&](std::size_t i) { return Kernel::support * p_.h[i]; },
      params_.threads);
}

// Ghosts depend on h (their reach) and h on the ghosts (the density sums): the ghosts are made
// with a margin over the reach of the previous h, and made again, wider, if the new h needs it.
template <class PhysicsT>
void Simulation<PhysicsT>::prepare_density(double stage_time, const ParticleMask* due) {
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
        p_, nb_, params_.eta, params_.threads, stage_time,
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

template <class PhysicsT>
void Simulation<PhysicsT>::recover_primitives(const ParticleMask* due) {
  const RecoveryTally tally = solver::recover_primitives<Physics>(eos_, p_, metric_points_.points(),
                                                                  params_.threads, t_, steps_, due);
  counters_.recovery_iterations += tally.iterations;
  counters_.cold_floor += tally.cold_floor;
  counters_.recoveries += tally.recoveries;
  GhostBuilder<D>::copy_from_sources(p_, GhostCopy::State);
}

/// `block` (block time steps): only its due particles' density and primitives, and the switch
/// of its active ones.
template <class PhysicsT>
bool Simulation<PhysicsT>::prepare_stage(bool first_stage, double stage_time, bool check_admissible,
                                         const BlockMasks* block) {
  const ParticleMask* due = block ? block->due : nullptr;
  if (driven_state_) drive_layer_density(stage_time);
  prepare_density(stage_time, due);
  update_metric(stage_time);
  if (driven_state_) drive_layer_state(stage_time);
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
    if (first_stage) switch_.update(p_, nb_, params_.dissipation, dt_prev_, params_.threads, block);
  }
  return true;
}

}  // namespace relsph::solver

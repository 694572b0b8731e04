#pragma once
// The radial zones of Simulation (included at the end of simulation.hpp; geometry.hpp,
// RadialZones): the boundaries of a radial flow about its centre (the origin, or a moving hole:
// radii are then rest-frame distances from it at the time they are taken).
//   - At the start of every step, the particles inside the absorbing radius are removed (counted
//     in RunCounters::absorbed), and every particle is flagged driven or not by its radius: a
//     particle of the outer reservoir that has crossed the outer radius inwards becomes an SPH
//     particle, and one that has crossed the inner radius becomes driven.
//   - At every stage, a driven particle takes the exact state at its event (t, x): N* and h
//     before the density sums (drive_layer_density), and (S, eps) with the primitives once the
//     stage's metric is known (drive_layer_state). Its position follows the integrator with that
//     velocity, so it moves on the flow's stream line to the integrator's order.
// Driven particles are frozen particles whose state is not their initial one: everything else
// (no rates, no time-step limit, no switch) is what frozen particles already have.
#include <array>
#include <cmath>
#include <cstddef>
#include <exception>
#include <limits>
#include <sstream>
#include <string>

namespace relsph::solver {

template <class PhysicsT>
void Simulation<PhysicsT>::apply_radial_zones() {
  const RadialZones& z = params_.domain.zones;
  if (!z.active()) return;
  if (!driven_state_)
    throw std::logic_error("Simulation: radial zones without a driven state (drive_layers_with)");
  const std::size_t nr = p_.n_real;
  keep_.assign(nr, 1);
  for (std::size_t i = 0; i < nr; ++i) keep_[i] = z.radius<D>(t_, p_.x[i]) >= z.absorb ? 1 : 0;
  counters_.absorbed += static_cast<long>(order_.remove(p_, keep_, [&](const auto& apply) {
    if constexpr (with_K) switch_.for_each_field(apply);
  }));
  // The outermost particle in each of six caps (within 18 degrees) about axes of the centre's
  // rest frame, the first along its motion: the inflow runs through the reservoir alike in every
  // direction about a hole at rest, while about a moving one the computing frame's time slices it
  // unevenly, and it runs out first behind the hole (on -V). Supports reach gamma times further
  // along V in the rest frame (a computing-frame slice is stretched so), hence the margins' gamma.
  const std::array<std::array<double, 3>, 3> axes = rest_frame_axes(z.motion);
  const double stretch = z.motion.gamma();
  constexpr double kCap = 0.95;  // cos 18 deg
  std::array<double, 6> r_far{};
  std::array<double, 6> h_far{};
  for (std::size_t i = 0; i < p_.n_real; ++i) {
    const std::array<double, 3> rel = z.relative<D>(t_, p_.x[i]);
    const double r = z.radius<D>(t_, p_.x[i]);
    p_.frozen[i] = z.driven(r) ? 1 : 0;
    for (std::size_t a = 0; a < 3; ++a) {
      const double along = rel[0] * axes[a][0] + rel[1] * axes[a][1] + rel[2] * axes[a][2];
      if (std::abs(along) < kCap * r) continue;
      const std::size_t cap = 2 * a + (along < 0.0 ? 1 : 0);
      if (r > r_far[cap]) {
        r_far[cap] = r;
        h_far[cap] = p_.h[i];
      }
    }
    // An SPH particle needs driven neighbours across its whole support inside the inner radius.
    if (!p_.frozen[i] && r - stretch * Kernel::support * p_.h[i] < z.absorb) {
      std::ostringstream msg;
      msg << "domain.absorb_radius = " << z.absorb << ": the driven layer from it to "
          << "domain.inner_radius = " << z.inner << " is thinner than the kernel support "
          << stretch * Kernel::support * p_.h[i] << " of particle " << p_.id[i] << " at r = " << r
          << " (t = " << t_ << "); lower the absorbing radius or raise the inner one";
      throw NumericalError(msg.str());
    }
  }
  // The outer reservoir moves inwards with the flow: it must cover the supports of the SPH
  // particles at the outer radius for the whole run, in every direction.
  // (A cap without particles, in a run of lower dimension or a sparse reservoir, is not judged.)
  for (std::size_t c = 0; c < 6 && std::isfinite(z.outer); ++c) {
    if (r_far[c] == 0.0 || r_far[c] >= z.outer + stretch * Kernel::support * h_far[c]) continue;
    const std::string towards = !z.motion.identity()
                                    ? (c == 0   ? "ahead of the hole"
                                       : c == 1 ? "behind the hole"
                                                : "across its motion")
                                    : std::string("towards ") + (c % 2 ? "-" : "+") + "xyz"[c / 2];
    std::ostringstream msg;
    msg << "the outer driven layer has run out at t = " << t_ << " (step " << steps_
        << "): its outermost particle " << towards << " is at r = " << r_far[c]
        << ", within a kernel support (" << stretch * Kernel::support * h_far[c]
        << ") of domain.outer_radius = " << z.outer
        << "; place the shells further out (initial.r_max) or end the run earlier";
    throw NumericalError(msg.str());
  }
}

// Each pass runs over the driven particles in parallel; an error at one (a state that is not
// physical there) is raised after the loop as a NumericalError naming the particle (one of them
// if several fail). A driven particle that has crossed the absorbing radius during this step is
// left as it was: it is removed at the next step's start, and no SPH particle's support reaches
// it (apply_radial_zones checks that), while the flow it would take inside may lie beyond the
// profile's range or near the singularity.
template <class PhysicsT>
bool Simulation<PhysicsT>::drives(std::size_t i, double time) const {
  const RadialZones& z = params_.domain.zones;
  return p_.frozen[i] && z.radius<D>(time, p_.x[i]) >= z.absorb;
}

template <class PhysicsT>
template <class F>
void Simulation<PhysicsT>::for_each_driven(const char* what, double time, F&& f) {
  const std::size_t nr = p_.n_real;
  std::string error;
#pragma omp parallel for schedule(static) num_threads(params_.threads)
  for (std::size_t i = 0; i < nr; ++i) {
    if (!drives(i, time)) continue;
    try {
      f(i);
    } catch (const std::exception& e) {
      std::ostringstream msg;
      msg.precision(17);
      msg << "driven layer (" << what << ") at t = " << time << ", step " << steps_ << ": particle "
          << p_.id[i] << " at r = " << params_.domain.zones.radius<D>(time, p_.x[i]) << ": "
          << e.what();
#pragma omp critical
      if (error.empty()) error = msg.str();
    }
  }
  if (!error.empty()) throw NumericalError(error);
}

template <class PhysicsT>
void Simulation<PhysicsT>::drive_layer_density(double time) {
  for_each_driven("density", time, [&](std::size_t i) {
    const PointState<D> q = driven_state_(time, p_.x[i]);
    p_.N[i] = q.N;
    p_.h[i] = params_.eta * std::pow(p_.nu[i] / q.N, 1.0 / D);
    p_.h_time[i] = std::numeric_limits<double>::quiet_NaN();  // set, not solved (density.hpp)
    p_.h_rate[i] = 0.0;
    p_.P[i] = q.P;
    p_.v[i] = q.v;
    p_.gamma[i] = q.W;
  });
}

template <class PhysicsT>
void Simulation<PhysicsT>::drive_layer_state(double time) {
  for_each_driven("state", time, [&](std::size_t i) {
    const LocalMetric<D>* m = nullptr;
    if constexpr (curved) m = &metric_points_.points()[i];
    conserved_from_primitive<Physics>(eos_, p_, i, m, p_.N[i]);
  });
}

}  // namespace relsph::solver

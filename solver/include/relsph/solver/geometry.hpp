#pragma once
// The computational box: per-axis extents and boundary kinds, periodic wrapping, and how far
// beyond each face ghost images must reach (SPEC.md §2, "Boundaries"). Each face is
//   periodic: images of the particles near the opposite face, shifted by the period;
//   wall:     mirror images x_g = 2 x_w - x with the normal components of v and S reversed;
//   frozen:   the particles next to it are flagged at set-up and keep their initial state;
//   open:     nothing (a free end).
// Only the first D axes of a Domain are used by a D-dimensional run. Ghosts themselves are made
// by GhostBuilder (ghosts.hpp), axis after axis, so that edges and corners get their images.
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <string>

#include "relsph/solver/errors.hpp"
#include "relsph/solver/lorentz_boost.hpp"
#include "relsph/solver/particles.hpp"

namespace relsph::solver {

enum class BoundaryKind { Open, Periodic, Wall, Frozen };

inline BoundaryKind parse_boundary(const std::string& s) {
  if (s == "open") return BoundaryKind::Open;
  if (s == "periodic") return BoundaryKind::Periodic;
  if (s == "wall") return BoundaryKind::Wall;
  if (s == "frozen") return BoundaryKind::Frozen;
  throw InputError("unknown boundary '" + s + "' (known: open, periodic, wall, frozen)");
}

inline const char* boundary_name(BoundaryKind k) {
  switch (k) {
    case BoundaryKind::Open:
      return "open";
    case BoundaryKind::Periodic:
      return "periodic";
    case BoundaryKind::Wall:
      return "wall";
    case BoundaryKind::Frozen:
      return "frozen";
  }
  return "?";
}

/// One axis of the box: [min, max] and the kinds of its lower and upper faces.
struct Axis {
  double min = 0.0;
  double max = 1.0;
  BoundaryKind lower = BoundaryKind::Open;
  BoundaryKind upper = BoundaryKind::Open;
  double length() const { return max - min; }
  bool periodic() const { return lower == BoundaryKind::Periodic; }
  /// Faces that ghosts must cover (periodic images and mirrors; open and frozen faces need none).
  bool lower_has_ghosts() const {
    return lower == BoundaryKind::Periodic || lower == BoundaryKind::Wall;
  }
  bool upper_has_ghosts() const {
    return upper == BoundaryKind::Periodic || upper == BoundaryKind::Wall;
  }
};

/// The spherical zones of a radial flow about its centre (domain.inner_radius, outer_radius,
/// absorb_radius; radial_inflow.hpp): particles at r < inner or r > outer are driven, at every
/// stage, by the scene's stationary state at their position (the flow's boundary conditions; the
/// outer layer is the reservoir that feeds the inflow); particles at r < absorb are removed at
/// the start of a step. The centre is the origin, or a hole moving with the boost `motion`
/// (metric.type = boosted_kerr_schild): then r is the distance in the hole's rest frame.
/// Inactive by default.
struct RadialZones {
  double inner = 0.0;
  double outer = std::numeric_limits<double>::infinity();
  double absorb = 0.0;
  LorentzBoost motion;  ///< of the centre, which passes the origin at t = 0
  bool active() const { return inner > 0.0 || std::isfinite(outer) || absorb > 0.0; }
  bool driven(double r) const { return r < inner || r > outer; }
  /// The position of x at time t relative to the centre, in the centre's rest frame.
  template <int D>
  std::array<double, 3> relative(double t, const Vec<D>& x) const {
    std::array<double, 4> e{t, 0.0, 0.0, 0.0};
    for (int d = 0; d < D; ++d) e[static_cast<std::size_t>(d) + 1] = x[d];
    if (!motion.identity()) e = motion.to_rest(e);
    return {e[1], e[2], e[3]};
  }
  /// The radius of x at time t (|x| about a centre at rest).
  template <int D>
  double radius(double t, const Vec<D>& x) const {
    if (motion.identity()) return x.norm();
    const std::array<double, 3> r = relative<D>(t, x);
    return std::sqrt(r[0] * r[0] + r[1] * r[1] + r[2] * r[2]);
  }
};

/// Orthonormal axes of a moving centre's rest frame, the first along its motion (the coordinate
/// axes for a centre at rest).
inline std::array<std::array<double, 3>, 3> rest_frame_axes(const LorentzBoost& motion) {
  if (motion.identity()) return {{{1.0, 0.0, 0.0}, {0.0, 1.0, 0.0}, {0.0, 0.0, 1.0}}};
  const double speed = std::sqrt(motion.speed2());
  const std::array<double, 3> e1{motion.velocity[0] / speed, motion.velocity[1] / speed,
                                 motion.velocity[2] / speed};
  // The coordinate axis least aligned with e1, made orthogonal to it, then e3 = e1 x e2.
  std::size_t k = 0;
  for (std::size_t d = 1; d < 3; ++d) {
    if (std::abs(e1[d]) < std::abs(e1[k])) k = d;
  }
  std::array<double, 3> e2{0.0, 0.0, 0.0};
  e2[k] = 1.0;
  const double proj = e1[k];
  double norm = 0.0;
  for (std::size_t d = 0; d < 3; ++d) {
    e2[d] -= proj * e1[d];
    norm += e2[d] * e2[d];
  }
  norm = std::sqrt(norm);
  for (double& c : e2) c /= norm;
  const std::array<double, 3> e3{e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2],
                                 e1[0] * e2[1] - e1[1] * e2[0]};
  return {e1, e2, e3};
}

struct Domain {
  std::array<Axis, 3> axis{};
  RadialZones zones;
  const Axis& x() const { return axis[0]; }
  Axis& x() { return axis[0]; }
  /// The volume (length, area) of the first D axes.
  double volume(int dimension) const {
    double v = 1.0;
    for (int d = 0; d < dimension; ++d) v *= axis[static_cast<std::size_t>(d)].length();
    return v;
  }
};

/// Ghost reach per face: how far beyond it images are needed.
struct Reach {
  std::array<double, 3> lower{};
  std::array<double, 3> upper{};
};

/// How far beyond each face ghosts must reach for supports `support` (per real particle). A pair
/// across a face interacts when d_a + d_b < support max(h_a, h_b), d being the distance to the
/// face, which is as low as -overshoot for a particle that has moved past the face during the
/// step. Hence images are needed out to R + overshoot, R the largest support of a particle with
/// d < support + overshoot. Periodic faces pair with each other, so they share the larger reach.
template <int D, class SupportOf>
Reach ghost_reach(const ParticleSet<D>& p, const Domain& dom, SupportOf support_of, int threads) {
  Reach out;
  for (int d = 0; d < D; ++d) {
    const auto k = static_cast<std::size_t>(d);
    const Axis& ax = dom.axis[k];
    if (!ax.lower_has_ghosts() && !ax.upper_has_ghosts()) continue;
    double overshoot = 0.0;
#pragma omp parallel for schedule(static) num_threads(threads) reduction(max : overshoot)
    for (std::size_t i = 0; i < p.n_real; ++i) {
      overshoot = std::max({overshoot, ax.min - p.x[i][d], p.x[i][d] - ax.max});
    }
    double l = 0.0;
    double r = 0.0;
#pragma omp parallel for schedule(static) num_threads(threads) reduction(max : l, r)
    for (std::size_t i = 0; i < p.n_real; ++i) {
      const double support = support_of(i);
      if (p.x[i][d] - ax.min < support + overshoot) l = std::max(l, support);
      if (ax.max - p.x[i][d] < support + overshoot) r = std::max(r, support);
    }
    if (ax.periodic()) l = r = std::max(l, r);
    out.lower[k] = l + overshoot;
    out.upper[k] = r + overshoot;
  }
  return out;
}

/// Periodic axes keep the real particles inside [min, max).
template <int D>
void wrap_periodic(ParticleSet<D>& p, const Domain& dom) {
  for (int d = 0; d < D; ++d) {
    const Axis& ax = dom.axis[static_cast<std::size_t>(d)];
    if (!ax.periodic()) continue;
    const double len = ax.length();
    for (std::size_t i = 0; i < p.n_real; ++i) {
      double& x = p.x[i][d];
      if (x >= ax.max || x < ax.min) {
        x = ax.min + std::fmod(x - ax.min, len);
        if (x < ax.min) x += len;
        if (x >= ax.max) x -= len;
      }
    }
  }
}

}  // namespace relsph::solver

#pragma once
// Ghost particles for periodic and mirror faces (geometry.hpp), made by one mechanism: axis
// after axis, every particle present so far (real ones and the ghosts of earlier axes) within
// the reach of a face gets an image across it, so edges and corners are covered by images of
// images. A ghost records the real particle it images (`source`) and the axes it was mirrored
// across (`mirror`); its fields are copied from the source through the field registry
// (particles.hpp) when the source's density and primitives are known. The same mechanism would
// fill the halo of a neighbouring domain in a decomposed run.
#include <cstddef>
#include <sstream>
#include <vector>

#include "relsph/solver/errors.hpp"
#include "relsph/solver/geometry.hpp"
#include "relsph/solver/particles.hpp"

namespace relsph::solver {

template <int D>
class GhostBuilder {
 public:
  /// Regenerates ghost positions and identities, and copies the fields marked GhostCopy::Build.
  void build(ParticleSet<D>& p, const Domain& dom, const Reach& reach, bool with_omega,
             bool with_K) {
    const std::size_t nr = p.n_real;
    std::size_t total = nr;
    const auto add = [&](std::size_t from, int d, double x_new, bool mirrored) {
      if (total >= p.size()) p.resize(total + 1, with_omega, with_K);
      p.x[total] = p.x[from];
      p.x[total][d] = x_new;
      p.source[total] = p.source[from];
      p.mirror[total] = static_cast<std::uint8_t>(p.mirror[from] ^ (mirrored ? 1u << d : 0u));
      p.id[total] = -1;
      ++total;
    };
    p.resize(std::max(p.size(), nr), with_omega, with_K);
    for (int d = 0; d < D; ++d) {
      const auto k = static_cast<std::size_t>(d);
      const Axis& ax = dom.axis[k];
      const std::size_t present = total;
      const double len = ax.length();
      // Images made at the lower face come from particles near the upper face (periodic) or the
      // lower face (wall), and vice versa.
      for (std::size_t i = 0; i < present; ++i) {
        const double x = p.x[i][d];
        if (ax.periodic()) {
          if (x >= ax.max - reach.lower[k]) add(i, d, x - len, false);
          if (x <= ax.min + reach.upper[k]) add(i, d, x + len, false);
        } else {
          if (ax.lower == BoundaryKind::Wall && x <= ax.min + reach.lower[k])
            add(i, d, 2.0 * ax.min - x, true);
          if (ax.upper == BoundaryKind::Wall && x >= ax.max - reach.upper[k])
            add(i, d, 2.0 * ax.max - x, true);
        }
      }
    }
    p.resize(total, with_omega, with_K);
    copy_from_sources(p, GhostCopy::Build);
  }

  /// Copies the fields of one stage (GhostCopy::Density or ::State) from the sources; mirrored
  /// axes reverse the components of vector fields marked mirror_flips.
  static void copy_from_sources(ParticleSet<D>& p, GhostCopy stage) {
    const std::size_t nr = p.n_real;
    const std::size_t total = p.size();
    const std::vector<std::size_t>& source = p.source;
    const std::vector<std::uint8_t>& mirror = p.mirror;
    p.for_each_field([&](const FieldInfo& info, auto& field) {
      if (info.ghost != stage || field.size() < total) return;
      for (std::size_t g = nr; g < total; ++g) field[g] = field[source[g]];
      if constexpr (requires { field[0][0]; }) {
        if (!info.mirror_flips) return;
        for (std::size_t g = nr; g < total; ++g) {
          for (int d = 0; d < D; ++d) {
            if (mirror[g] & (1u << d)) field[g][d] = -field[g][d];
          }
        }
      }
    });
  }
};

/// Sets every ghost's entry of a per-particle rank-2 tensor T_ij (both indices spatial: the slope
/// dS_i/dx_j, an inverse moment matrix) to its source's: a mirror across axis d reverses x_d and
/// S_d, so T_ij changes sign when exactly one of i, j is d.
template <int D, class Tensor>
void copy_tensor_to_ghosts(const ParticleSet<D>& p, std::vector<Tensor>& t) {
  for (std::size_t g = p.n_real; g < p.size(); ++g) {
    Tensor m = t[p.source[g]];
    for (int d = 0; d < D; ++d) {
      if (p.mirror[g] & (1u << d)) {
        m.row(d) *= -1.0;
        m.col(d) *= -1.0;
      }
    }
    t[g] = m;
  }
}

/// A pair sees one image of each particle only while every kernel support (support times h)
/// is below half of each periodic extent (one image per face). Refuses the state otherwise:
/// InputError at the start (`initial`), NumericalError later (t for the message).
template <int D>
void check_support_fits_period(const ParticleSet<D>& p, const Domain& dom, double support, double t,
                               bool initial) {
  if constexpr (D > 1) {
    double widest = 0.0;
    std::size_t at = 0;
    for (std::size_t i = 0; i < p.n_real; ++i) {
      if (p.h[i] > widest) {
        widest = p.h[i];
        at = i;
      }
    }
    for (int d = 0; d < D; ++d) {
      const Axis& ax = dom.axis[static_cast<std::size_t>(d)];
      if (ax.periodic() && support * widest > 0.5 * ax.length()) {
        std::ostringstream msg;
        msg << "the kernel support 2h = " << support * widest << " of particle " << p.id[at]
            << " exceeds half the periodic extent of axis "
            << "xyz"[d] << " (length " << ax.length() << ")"
            << " (t = " << t << "): the box needs more lattice rows across, or a higher resolution";
        if (initial) throw InputError(msg.str());
        throw NumericalError(msg.str());
      }
    }
  } else {
    (void)p, (void)dom, (void)support, (void)t, (void)initial;
  }
}

}  // namespace relsph::solver

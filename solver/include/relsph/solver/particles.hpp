#pragma once
// Structure-of-arrays particle storage with one field registry. Real particles occupy
// [0, n_real); boundary ghosts follow. Every field is declared once, in `visit_fields`, with
// what the generic operations need to know about it:
//   - which physics options need it (`omega` only with grad-h terms, `K` only when the
//     dissipation parameter evolves): resize() allocates only those;
//   - when a ghost copies it from its source (at build, after the density stage, after the
//     recovery), and whether its components flip sign at a mirror;
//   - whether the real-particle permutation moves it, and whether it is written to output.
// Resizing, sorting, ghost refresh and tabulation for output all loop over this registry, so a
// new field is one line here.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "relsph/solver/vector.hpp"

namespace relsph::solver {

/// When a ghost takes a field from the real particle it images.
enum class GhostCopy : std::uint8_t {
  None,     ///< set by the ghost builder itself (position, identity) or never read on ghosts
  Build,    ///< when the ghost is made (needed by the density sums)
  Density,  ///< after the density and smoothing-length stage
  State,    ///< after the recovery of the primitives
};
/// Which physics options a field exists for.
enum class Needs : std::uint8_t { Always, GradH, EvolvingK };

struct FieldInfo {
  const char* name;
  GhostCopy ghost;
  Needs needs;
  bool mirror_flips;  ///< a vector whose components change sign across a mirror
  bool permuted;      ///< moved with the real particles when they are re-ordered
  bool output;        ///< written to the HDF5 files
};

/// A selection of particles (1: selected), indexed like the real particles: the block time steps
/// (block_schedule.hpp) update only the particles that take part in an event. Null selects all.
using ParticleMask = std::vector<std::uint8_t>;
inline bool selected(const ParticleMask* mask, std::size_t i) {
  return mask == nullptr || (*mask)[i] != 0;
}

/// What a block-step event updates: the `due` particles' density, primitives and gradients (the
/// active ones and their neighbours), the `active` ones' rates and switch, each over its own last
/// step `elapsed[i]`.
struct BlockMasks {
  const ParticleMask* due = nullptr;
  const ParticleMask* active = nullptr;
  const std::vector<double>* elapsed = nullptr;
};

template <int D>
struct ParticleSet {
  using V = Vec<D>;

  std::size_t n_real = 0;

  // Lagrangian state (evolved) and the invariant baryon number.
  std::vector<V> x;
  std::vector<V> S;         ///< canonical momentum per baryon
  std::vector<double> eps;  ///< canonical energy per baryon
  std::vector<double> nu;   ///< baryon number
  // Derived each stage: density and smoothing length, then the primitives.
  std::vector<double> h;
  std::vector<double> N;      ///< computing-frame baryon density
  std::vector<double> omega;  ///< grad-h factor Ω (grad-h only)
  std::vector<V> v;
  std::vector<double> gamma;  ///< Lorentz factor
  std::vector<double> n;      ///< rest-frame density N / gamma
  std::vector<double> P;
  std::vector<double> u;   ///< specific internal energy
  std::vector<double> y;   ///< enthalpy excess w - 1
  std::vector<double> cs;  ///< sound speed
  std::vector<double> K;   ///< dissipation parameter (evolving K only)
  // The smoothing length's history, for the starting guess of the next h iteration
  // (density.hpp): the time of the last solve (NaN: h was set, not solved) and the rate dh/dt
  // between the last two.
  std::vector<double> h_time;
  std::vector<double> h_rate;
  // Bookkeeping.
  std::vector<std::int64_t> id;  ///< ghosts: -1
  std::vector<std::uint8_t> frozen;
  std::vector<std::size_t> source;   ///< ghost: the real particle it images; real: itself
  std::vector<std::uint8_t> mirror;  ///< ghost: bit d set if mirrored across a face of axis d

  std::size_t size() const { return x.size(); }

  /// Calls f(info, field) for every field of the registry (const or not).
  template <class Self, class F>
  static void visit_fields(Self& s, F&& f) {
    using G = GhostCopy;
    using O = Needs;
    f(FieldInfo{"x", G::None, O::Always, false, true, true}, s.x);
    f(FieldInfo{"v", G::State, O::Always, true, true, true}, s.v);
    f(FieldInfo{"S", G::State, O::Always, true, true, true}, s.S);
    f(FieldInfo{"nu", G::Build, O::Always, false, true, true}, s.nu);
    f(FieldInfo{"h", G::Density, O::Always, false, true, true}, s.h);
    f(FieldInfo{"N", G::Density, O::Always, false, true, true}, s.N);
    f(FieldInfo{"omega", G::Density, O::GradH, false, true, false}, s.omega);
    f(FieldInfo{"n", G::State, O::Always, false, true, true}, s.n);
    f(FieldInfo{"P", G::State, O::Always, false, true, true}, s.P);
    f(FieldInfo{"u", G::State, O::Always, false, true, true}, s.u);
    f(FieldInfo{"eps", G::State, O::Always, false, true, true}, s.eps);
    f(FieldInfo{"gamma", G::State, O::Always, false, true, false}, s.gamma);
    f(FieldInfo{"y", G::State, O::Always, false, true, false}, s.y);
    f(FieldInfo{"cs", G::State, O::Always, false, true, false}, s.cs);
    f(FieldInfo{"K", G::State, O::EvolvingK, false, true, true}, s.K);
    f(FieldInfo{"h_time", G::None, O::Always, false, true, false}, s.h_time);
    f(FieldInfo{"h_rate", G::None, O::Always, false, true, false}, s.h_rate);
    f(FieldInfo{"frozen", G::Build, O::Always, false, true, true}, s.frozen);
    f(FieldInfo{"id", G::None, O::Always, false, true, true}, s.id);
    f(FieldInfo{"source", G::None, O::Always, false, false, false}, s.source);
    f(FieldInfo{"mirror", G::None, O::Always, false, false, false}, s.mirror);
  }
  template <class F>
  void for_each_field(F&& f) {
    visit_fields(*this, f);
  }
  template <class F>
  void for_each_field(F&& f) const {
    visit_fields(*this, f);
  }

  static bool needed(Needs needs, bool with_omega, bool with_K) {
    return needs == Needs::Always || (needs == Needs::GradH && with_omega) ||
           (needs == Needs::EvolvingK && with_K);
  }

  /// Resizes every field the options need to `total` entries (capacity is kept, so ghosts
  /// regenerated each stage do not allocate once the largest count has been seen).
  void resize(std::size_t total, bool with_omega, bool with_K) {
    for_each_field([&](const FieldInfo& info, auto& field) {
      if (needed(info.needs, with_omega, with_K)) field.resize(total);
    });
  }
};

}  // namespace relsph::solver

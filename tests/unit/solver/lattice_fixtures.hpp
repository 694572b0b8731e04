#pragma once
// The cubic test lattice of the solver's unit tests: side^D cell-centred sites in the unit box.
#include <cstddef>

#include "relsph/solver/vector.hpp"

namespace relsph::solver::lattice_test {

/// Site i of the lattice (i runs fastest along x), each coordinate moved by shift() lattice
/// spacings; shift is called once per axis, x first (a random jitter, or 0).
template <int D, class Shift>
Vec<D> lattice_site(std::size_t i, int side, Shift&& shift) {
  const auto s = static_cast<std::size_t>(side);
  Vec<D> x;
  for (int d = 0; d < D; ++d, i /= s) {
    x[d] = (static_cast<double>(i % s) + 0.5 + shift()) / side;
  }
  return x;
}

template <int D>
Vec<D> lattice_site(std::size_t i, int side) {
  return lattice_site<D>(i, side, [] { return 0.0; });
}

}  // namespace relsph::solver::lattice_test

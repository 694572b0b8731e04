#pragma once
// A state given at a point of the box: what the multi-D placements evaluate
// (placement_multi_d.cpp), and what the driven layers of a radial flow take at every stage
// (radial_inflow.hpp, Simulation::drive_layers_with).
#include <functional>

#include "relsph/solver/vector.hpp"

namespace relsph::solver {

/// Computing-frame density (N* = sqrt(-g) u^t n in a curved metric), pressure, velocity (the
/// coordinate velocity dx^i/dt in a curved metric) and Lorentz factor (flat space).
template <int D>
struct PointState {
  double N = 1.0;
  double P = 0.0;
  double W = 1.0;
  Vec<D> v = Vec<D>::Zero();
};

template <int D>
using PointProfile = std::function<PointState<D>(const Vec<D>&)>;

/// A state given at events (t, x): what driven layers take (stationary about a hole at rest, and
/// moving with a moving one).
template <int D>
using DrivenState = std::function<PointState<D>(double, const Vec<D>&)>;

}  // namespace relsph::solver

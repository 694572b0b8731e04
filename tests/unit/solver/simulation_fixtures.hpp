#pragma once
// Shared set-ups of the Simulation tests (test_simulation.cpp, test_leapfrog.cpp): a uniform
// 1-D lattice and the solver parameters of a unit box.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <random>

#include "relsph/solver/simulation.hpp"

namespace relsph::solver::sim_test {

using Switched1D = Physics<1, CubicSpline, IdealGasEos, SwitchedDissipation, true>;

inline ParticleSet<1> lattice_1d(std::size_t n, double xmin, double xmax, double N, double P,
                                 double eta) {
  ParticleSet<1> p;
  p.resize(n, false, true);
  const double dx = (xmax - xmin) / n;
  for (std::size_t i = 0; i < n; ++i) {
    p.x[i][0] = xmin + (i + 0.5) * dx;
    p.nu[i] = N * dx;
    p.h[i] = eta * dx;
    p.N[i] = N;
    p.v[i][0] = 0.0;
    p.gamma[i] = 1.0;
    p.P[i] = P;
    p.frozen[i] = 0;
    p.id[i] = static_cast<std::int64_t>(i);
    p.K[i] = 0.5;
  }
  return p;
}

/// A lattice of n particles on [0, 1] with random velocities in (-vmax, vmax) and pressures in
/// (0.1, 10), drawn per particle in that order from a generator seeded with `seed`.
inline ParticleSet<1> random_flow_1d(std::size_t n, unsigned seed, double vmax) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> vel(-vmax, vmax);
  std::uniform_real_distribution<double> pres(0.1, 10.0);
  ParticleSet<1> p = lattice_1d(n, 0.0, 1.0, 1.0, 1.0, 1.0);
  for (std::size_t i = 0; i < n; ++i) {
    p.v[i][0] = vel(rng);
    p.gamma[i] = 1.0 / std::sqrt(1.0 - p.v[i][0] * p.v[i][0]);
    p.P[i] = pres(rng);
  }
  return p;
}

inline SolverParams params_1d(BoundaryKind left, BoundaryKind right, double eta = 1.0) {
  SolverParams s;
  s.eta = eta;
  s.cfl = 0.3;
  s.domain.x() = {0.0, 1.0, left, right};
  return s;
}

}  // namespace relsph::solver::sim_test

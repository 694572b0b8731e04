#pragma once
// The angular momentum of a flow that moves as a whole at velocity V, about its centre
// X(t) = X0 + V t (the boosted vortex):
//   J = sum_a nu_a (r_a - X(t)) x S_a + (X(t) - X0) x P,   P = sum_a nu_a S_a,
// with r_a the periodic image nearest to X(t). The pair forces of SR-SPH act along the line of
// centres (R10 eqs. 2.27-2.28 and the dissipative terms both go as e_ab), S_a is parallel to v_a in
// flat space, and dP/dt = 0, so dJ/dt = 0 up to the time integration (J is quadratic in the
// state, not one of the linear invariants that Runge-Kutta steps keep exactly) and to pairs across
// the periodic seam, whose forces vanish where the flow is uniform.
#include <Eigen/Dense>
#include <cstddef>

#include "relsph/solver/geometry.hpp"
#include "relsph/solver/particles.hpp"

namespace relsph::solver {

/// J (three components; in 2-D only z) of the real particles about X0 + V t.
template <int D>
Eigen::Vector3d angular_momentum_about(const ParticleSet<D>& p, const Domain& dom, const Vec<D>& x0,
                                       const Vec<D>& velocity, double t) {
  const Vec<D> centre = x0 + t * velocity;
  Eigen::Vector3d j = Eigen::Vector3d::Zero();
  Eigen::Vector3d momentum = Eigen::Vector3d::Zero();
  for (std::size_t a = 0; a < p.n_real; ++a) {
    Vec<D> r = p.x[a] - centre;
    for (int d = 0; d < D; ++d) {
      const Axis& ax = dom.axis[static_cast<std::size_t>(d)];
      if (!ax.periodic()) continue;
      const double len = ax.length();
      r[d] -= len * std::round(r[d] / len);
    }
    Eigen::Vector3d r3 = Eigen::Vector3d::Zero();
    Eigen::Vector3d s3 = Eigen::Vector3d::Zero();
    r3.head<D>() = r;
    s3.head<D>() = p.S[a];
    j += p.nu[a] * r3.cross(s3);
    momentum += p.nu[a] * s3;
  }
  Eigen::Vector3d shift = Eigen::Vector3d::Zero();
  shift.head<D>() = t * velocity;
  return j + shift.cross(momentum);
}

}  // namespace relsph::solver

#pragma once
// The angular momentum of a flow that moves as a whole at velocity V, about its centre
// X(t) = X0 + V t (the boosted vortex):
//   J = sum_a nu_a (r_a - X(t)) x S_a + (X(t) - X0) x P,   P = sum_a nu_a S_a.
// The pair forces of SR-SPH act along the line of centres (R10 eqs. 2.27-2.28 and the
// dissipative terms both go as e_ab), S_a is parallel to v_a in flat space, and dP/dt = 0, so
// dJ/dt = 0 up to the time integration (J is quadratic in the state, not one of the linear
// invariants that Runge-Kutta steps keep exactly). A periodic box breaks the rotational symmetry:
// the pairs across its seam exert a net torque wherever the flow there is not uniform.
//
// r_a follows each particle continuously from where it started (by id): its start relative to
// X0 plus its displacement relative to the moving centre, the latter taken as the nearest
// periodic image. So a particle that drifts across the seam does not jump by a period (valid
// while each particle moves less than half a period relative to the centre).
#include <Eigen/Dense>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <vector>

#include "relsph/solver/geometry.hpp"
#include "relsph/solver/particles.hpp"

namespace relsph::solver {

template <int D>
class AngularMomentumMeter {
 public:
  /// Records where every real particle starts (ids 0 .. n-1), at time t0.
  AngularMomentumMeter(const ParticleSet<D>& p, const Domain& dom, const Vec<D>& x0,
                       const Vec<D>& velocity, double t0)
      : dom_(dom), x0_(x0), velocity_(velocity), t0_(t0), start_(p.n_real) {
    for (std::size_t a = 0; a < p.n_real; ++a) {
      const auto id = static_cast<std::size_t>(p.id[a]);
      if (p.id[a] < 0 || id >= p.n_real)
        throw std::logic_error("AngularMomentumMeter: particle ids must be 0 .. n-1");
      start_[id] = p.x[a];
    }
  }

  /// J (three components; in 2-D only z) of the real particles at time t.
  Eigen::Vector3d measure(const ParticleSet<D>& p, double t) const {
    Eigen::Vector3d j = Eigen::Vector3d::Zero();
    Eigen::Vector3d momentum = Eigen::Vector3d::Zero();
    for (std::size_t a = 0; a < p.n_real; ++a) {
      const Vec<D>& start = start_[static_cast<std::size_t>(p.id[a])];
      Vec<D> moved = p.x[a] - start - (t - t0_) * velocity_;
      Vec<D> from = start - x0_ - t0_ * velocity_;
      for (int d = 0; d < D; ++d) {
        const Axis& ax = dom_.axis[static_cast<std::size_t>(d)];
        if (!ax.periodic()) continue;
        const double len = ax.length();
        moved[d] -= len * std::floor(moved[d] / len + 0.5);
        from[d] -= len * std::floor(from[d] / len + 0.5);
      }
      Eigen::Vector3d r3 = Eigen::Vector3d::Zero();
      Eigen::Vector3d s3 = Eigen::Vector3d::Zero();
      r3.head<D>() = from + moved;
      s3.head<D>() = p.S[a];
      j += p.nu[a] * r3.cross(s3);
      momentum += p.nu[a] * s3;
    }
    Eigen::Vector3d shift = Eigen::Vector3d::Zero();
    shift.head<D>() = t * velocity_;
    return j + shift.cross(momentum);
  }

 private:
  Domain dom_;
  Vec<D> x0_;
  Vec<D> velocity_;
  double t0_;
  std::vector<Vec<D>> start_;
};

}  // namespace relsph::solver

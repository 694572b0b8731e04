#pragma once
// Exact references for the scenes (SPEC.md §4), built from a scene's initial state with the
// exact/ library, and the "finest run" reference of self-convergence scenes.
#include <array>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "relsph/exact/state.hpp"
#include "relsph/solver/output.hpp"
#include "relsph/solver/scene.hpp"

namespace relsph::verification {

using exact::SampledState;

class Reference {
 public:
  virtual ~Reference() = default;
  virtual std::string name() const = 0;
  /// The reference state at (x, t).
  virtual SampledState at(double x, double t) const = 0;
  /// The average over [x_l, x_r] at time t.
  virtual SampledState average(double x_l, double x_r, double t) const = 0;
  /// Positions of discontinuities at time t (where a particle's volume needs averaging).
  virtual std::vector<double> discontinuities(double t) const {
    (void)t;
    return {};
  }
};

/// The exact reference named by the scene's [verify] reference (riemann, advection, wall_shock,
/// simple_wave). Throws for "self" (see SampledRunReference). A Riemann problem with
/// initial.waves (2-D/3-D, periodic) has two interfaces per period; its reference is the
/// superposition of the two 1-D solutions, and a time.t_end at or after their waves meet is
/// refused (InputError naming the scene and key).
std::unique_ptr<Reference> make_exact_reference(const solver::Scene& scene);

/// The Riemann problem of the scene made periodic on its line (two interfaces per period: left |
/// right at initial.x0 and right | left at the ends), valid until their waves meet (refused
/// otherwise, naming time.t_end).
std::unique_ptr<Reference> make_periodic_riemann_reference(const solver::Scene& scene);

/// The exact reference of a scene on a curved background (metric_reference.cpp): gauge_wave
/// (a Minkowski advection profile in gauge-wave coordinates) or periodic_lapse (the hydrostatic or
/// stationary state of the static lapse). Its W is N*/n, so W rho is the computing-frame N*.
std::unique_ptr<Reference> make_metric_reference(const solver::Scene& scene);

/// A genuinely multi-dimensional exact solution, evaluated at a point of the box.
struct PointSample {
  double rho = 0.0;  ///< rest-frame density
  double p = 0.0;
  double W = 1.0;
  std::array<double, 3> v{0.0, 0.0, 0.0};
  double N() const { return W * rho; }
};
class PointReference {
 public:
  virtual ~PointReference() = default;
  virtual std::string name() const = 0;
  virtual PointSample at(const double* x, int dimension, double t) const = 0;
  /// The radius that [verify] region and the radial gates measure: |x| about the origin, or the
  /// rest-frame distance from a moving centre.
  virtual double radius(const double* x, int dimension, double t) const {
    (void)t;
    double r2 = 0.0;
    for (int d = 0; d < dimension; ++d) r2 += x[d] * x[d];
    return std::sqrt(r2);
  }
  /// Whether the flow is radial about the centre: then the harness also measures "ur", the
  /// radial four-velocity radial_flux / (r^2 n).
  virtual bool radial() const { return false; }
  /// r^2 N* v^r about the centre, in its rest frame, of the state (N*, n, v) at (x, t): the
  /// baryons per unit time and solid angle that cross the sphere there (sqrt(-g) = 1). About the
  /// origin: r^2 N* v.x/r.
  virtual double radial_flux(const double* x, int dimension, double t, double N, double n,
                             const double* v) const {
    (void)n;
    const double r = radius(x, dimension, t);
    double vr = 0.0;
    for (int d = 0; d < dimension; ++d) vr += v[d] * x[d] / r;
    return r * r * N * vr;
  }
};

/// True for the references evaluated at points (vortex, noh, michel): their scenes are not planar.
bool is_point_reference(const std::string& reference);
/// True for the point references of a radial flow (michel; PointReference::radial() of their
/// instances): their scenes also measure "ur".
bool is_radial_reference(const std::string& reference);
/// The point reference of the scene ([verify] reference = vortex, noh or michel).
std::unique_ptr<PointReference> make_point_reference(const solver::Scene& scene);

/// The exact trajectory of a test particle (trajectory_reference.cpp): test-particle scenes are
/// measured by the position error at the final time, not by field norms.
class TrajectoryReference {
 public:
  virtual ~TrajectoryReference() = default;
  virtual std::string name() const = 0;
  virtual std::array<double, 3> position(double t) const = 0;
  /// The metric's radius of a point (Boyer–Lindquist r for Kerr–Schild).
  virtual double radius(const std::array<double, 3>& x) const = 0;
};
/// True for "geodesic".
bool is_trajectory_reference(const std::string& reference);
std::unique_ptr<TrajectoryReference> make_trajectory_reference(const solver::Scene& scene);

/// A finished run used as the reference of a coarser one: its particle fields interpolated
/// linearly in x (1-D).
class SampledRunReference final : public Reference {
 public:
  explicit SampledRunReference(const solver::ParticleTable& finest);
  std::string name() const override { return "finest run (self-convergence)"; }
  SampledState at(double x, double t) const override;
  SampledState average(double x_l, double x_r, double t) const override;

 private:
  std::vector<double> x_, N_, n_, v_, P_;
};

}  // namespace relsph::verification

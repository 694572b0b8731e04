#pragma once
// Geodesic of a cold test particle in the Kerr metric, integrated numerically in Cartesian
// Kerr–Schild coordinates (exact/kerr_schild.hpp; multid_gr_tests.md §B1). This is what a
// fixed-metric code with P = 0 must reproduce: with S_i = w u_i the momentum equation
// dS_i/dt = (sqrt(-g)/2N*) T^{mu nu} d_i g_{mu nu} is the geodesic equation (§B1 "Reduction").
//
// Hamilton's equations for the covariant spatial components u_i, with the Hamiltonian
// (1/2) g^{mu nu} u_mu u_nu and g^{mu nu} = eta^{mu nu} - 2 H l^mu l^nu, parametrised by the
// coordinate time t (u^t > 0 everywhere, also inside the horizon):
//   dx^i/dt = u^i / u^t,  u^i = u_i - 2 H l_i (l.u),  u^t = E + 2 H (l.u),
//   du_i/dt = (1/u^t) d_i[H (l.u)^2] = [d_i H (l.u)^2 + 2 H (l.u) (d_i l_j) u_j] / u^t,
// where l.u = l^mu u_mu = E + l_j u_j and E = -u_t follows from u.u = -1
// (KerrSchild::energy_from_spatial). E and L = x u_y - y u_x are constants of the exact motion;
// along the numerical solution they drift only by the integration error, so they serve as
// checks. Integrator: GSL's embedded Runge–Kutta Prince–Dormand (8, 9) (gsl_odeiv2_step_rk8pd),
// local error per step below epsrel (|y_i| + scale_i), scale = the starting radius for x^i and the
// orbital four-velocity scale for u_i.
#include <vector>

#include "relsph/exact/kerr_schild.hpp"

namespace relsph::exact {

/// The particle at one coordinate time.
struct GeodesicPoint {
  double t = 0.0;
  Vec3 x{};        ///< Kerr–Schild Cartesian position
  Vec3 v{};        ///< coordinate velocity dx^i/dt
  Vec4 u_lower{};  ///< u_mu (u_t = -E from the normalisation)
  Vec4 u_upper{};  ///< u^mu
  double r = 0.0;  ///< Boyer–Lindquist radius

  double energy() const { return -u_lower[0]; }  ///< E = -u_t
  double angular_momentum() const { return KerrSchild::angular_momentum(x, u_lower); }
};

class Geodesic {
 public:
  /// The particle at x0 with coordinate velocity v0 = dx/dt at time t0. Throws exact::Error if
  /// v0 is not timelike at x0 or epsrel is not in [1e-15, 1e-3].
  Geodesic(const KerrSchild& metric, const Vec3& x0, const Vec3& v0, double t0 = 0.0,
           double epsrel = 1e-13);
  /// The same, from the covariant spatial four-velocity u_i.
  static Geodesic from_covariant(const KerrSchild& metric, const Vec3& x0, const Vec3& u0_lower,
                                 double t0 = 0.0, double epsrel = 1e-13);

  const KerrSchild& metric() const { return metric_; }
  const GeodesicPoint& initial() const { return initial_; }
  double energy() const { return initial_.energy(); }  ///< E = -u_t at t0
  double angular_momentum() const { return initial_.angular_momentum(); }

  /// The particle at time t (before or after t0), integrated from t0. Throws exact::Error if
  /// the integration fails (e.g. the particle reaches the singularity).
  GeodesicPoint at(double t) const;
  /// The particle at each of `times`, in the given order, by one integration per run of
  /// times that moves monotonically away from t0 (the same values as at() to the tolerance).
  std::vector<GeodesicPoint> trajectory(const std::vector<double>& times) const;

  /// Right-hand side of the ODE system y = (x^i, u_i) in coordinate time.
  void rhs(const double* y, double* dydt) const;

 private:
  struct Covariant {};
  Geodesic(Covariant, const KerrSchild& metric, const Vec3& x0, const Vec3& u0_lower, double t0,
           double epsrel);
  GeodesicPoint point(double t, const double* y) const;

  KerrSchild metric_;
  GeodesicPoint initial_;
  double epsrel_;
  double scale_x_ = 1.0;
  double scale_u_ = 1.0;
};

}  // namespace relsph::exact

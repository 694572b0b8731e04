#pragma once
// Bound equatorial geodesic of a test particle in the Kerr metric (a = 0: Schwarzschild), by
// quadrature in Boyer–Lindquist coordinates (Carter 1968; Bardeen, Press & Teukolsky 1972;
// multid_gr_tests.md §B1, the precessing orbit). Units G = c = 1. With Delta = r^2 - 2Mr + a^2,
// P = E (r^2 + a^2) - a L and the Carter constant Q = 0 (equatorial):
//   r^2 dr/dtau = ±sqrt(R),  R = P^2 - Delta [r^2 + (L - a E)^2],
//   r^2 dphi/dtau = -(a E - L) + a P / Delta,
//   r^2 dt/dtau = -a (a E - L) + (r^2 + a^2) P / Delta,
//   R / r = (E^2 - 1) r^3 + 2M r^2 + [a^2 (E^2 - 1) - L^2] r + 2M (L - a E)^2
//         = (1 - E^2)(r_a - r)(r - r_p)(r - r_3)   (bound: E < 1, r_3 < r_p < r_a).
// The substitution r = r_p + (r_a - r_p)(1 - cos chi)/2 (chi = 0 at periastron, pi at
// apastron) removes the inverse-square-root singularities at the turning points:
//   dtau/dchi = r^(3/2) / sqrt((1 - E^2)(r - r_3)),
// and t(chi), phi(chi) follow by adaptive Gauss–Kronrod quadrature (GSL QAG) at 1e-13.
// Radial period T_r = 2 t(pi), azimuth per radial period Delta phi = 2 phi(pi), periastron
// advance Delta phi - 2 pi. T_r and Delta phi are the same in Kerr–Schild coordinates, which
// differ from Boyer–Lindquist ones by functions of r only (KerrSchild::time_offset,
// azimuth_offset).
#include "relsph/exact/kerr_schild.hpp"

namespace relsph::exact {

class BoundOrbit {
 public:
  /// The orbit of specific energy E < 1 and angular momentum L; throws exact::Error unless
  /// the radial potential has three real roots r_3 < r_p < r_a with r_p outside the horizon.
  BoundOrbit(double energy, double angular_momentum, const KerrSchild& metric = KerrSchild());
  /// The orbit through the equatorial point x (x_z = 0) with coordinate velocity v (v_z = 0) in
  /// Kerr–Schild Cartesian coordinates: E = -u_t, L = x u_y - y u_x of u_mu = g_{mu nu} u^nu
  /// (e.g. §B1: x = (90, 0, 0), v = (0, 0.0521157, 0)).
  static BoundOrbit from_start(const KerrSchild& metric, const Vec3& x, const Vec3& v);

  const KerrSchild& metric() const { return metric_; }
  double energy() const { return energy_; }
  double angular_momentum() const { return l_; }
  double periastron() const { return r_p_; }
  double apastron() const { return r_a_; }
  double third_root() const { return r_3_; }  ///< r_3 >= 0, the innermost root of R / r
  /// R(r) / r^4 = (dr/dtau)^2, the radial "kinetic energy" (zero at the turning points).
  double radial_function(double r) const;

  double radial_period() const { return t_r_; }           ///< T_r in coordinate time
  double proper_radial_period() const { return tau_r_; }  ///< in proper time
  double azimuth_per_radial_period() const { return phi_r_; }
  double periastron_advance() const;  ///< Delta phi - 2 pi (a = 0: > 0)

  /// Boyer–Lindquist r, time, azimuth and proper time from the periastron passage.
  struct Point {
    double chi = 0.0;
    double r = 0.0;
    double t = 0.0;
    double phi = 0.0;
    double tau = 0.0;
    double dr_dt = 0.0;  ///< Boyer–Lindquist dr/dt (> 0 moving out)
  };
  /// At anomaly chi in [0, pi] (outbound from the periastron).
  Point at_anomaly(double chi) const;
  /// At coordinate time t after a periastron passage (any t; the orbit is periodic in r, and
  /// phi grows by Delta phi per radial period). Brent on t(chi).
  Point at_time(double t) const;

 private:
  double radius_at(double chi) const;
  double dt_dtau(double r) const;
  double dphi_dtau(double r) const;
  double dtau_dchi(double r) const;

  KerrSchild metric_;
  double energy_;
  double l_;
  double r_p_ = 0.0;
  double r_a_ = 0.0;
  double r_3_ = 0.0;
  double t_r_ = 0.0;
  double tau_r_ = 0.0;
  double phi_r_ = 0.0;
};

}  // namespace relsph::exact

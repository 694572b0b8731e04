#pragma once
// Circular equatorial geodesic in the Kerr metric (Bardeen, Press & Teukolsky 1972, ApJ 178,
// 347, eqs. 2.12-2.16; multid_gr_tests.md §B1 "Circular orbits"). Units G = c = 1. The orbit
// is prograde for a > 0 and retrograde for a < 0 (the hole's spin along -z); a = 0 is
// Schwarzschild. With D = r^(3/4) sqrt(r^(3/2) - 3M sqrt(r) + 2a sqrt(M)):
//   Omega = dphi/dt = sqrt(M) / (r^(3/2) + a sqrt(M)),
//   u^t = (r^(3/2) + a sqrt(M)) / D,
//   E = -u_t = (r^(3/2) - 2M sqrt(r) + a sqrt(M)) / D,
//   L = u_phi = sqrt(M) (r^2 - 2a sqrt(M r) + a^2) / D,
// and the epicyclic frequencies of small radial and vertical oscillations (in coordinate time)
//   kappa^2 = Omega^2 (1 - 6M/r + 8a sqrt(M)/r^(3/2) - 3a^2/r^2),
//   Omega_z^2 = Omega^2 (1 - 4a sqrt(M)/r^(3/2) + 3a^2/r^2).
// dr = 0 on the orbit, so Omega and u^t are the same in Boyer–Lindquist and Kerr–Schild
// coordinates; in Kerr–Schild Cartesian coordinates x + i y = (r + i a) e^{i phi},
// phi = phi0 + Omega t (exact/kerr_schild.hpp).
#include "relsph/exact/kerr_schild.hpp"

namespace relsph::exact {

class CircularOrbit {
 public:
  /// Boyer–Lindquist radius r outside the circular photon orbit, azimuth phi0 at t = 0.
  /// Throws exact::Error if no timelike circular orbit exists at r.
  explicit CircularOrbit(double r, const KerrSchild& metric = KerrSchild(), double phi0 = 0.0);

  const KerrSchild& metric() const { return metric_; }
  double radius() const { return r_; }
  double angular_velocity() const { return omega_; }  ///< Omega
  double period() const;                              ///< 2 pi / Omega
  double ut() const { return ut_; }                   ///< u^t
  double energy() const { return energy_; }           ///< E = -u_t
  double angular_momentum() const { return l_; }      ///< L = u_phi
  /// kappa^2 and Omega_z^2 (negative when the orbit is unstable to that perturbation).
  double radial_epicyclic_squared() const;
  double vertical_epicyclic_squared() const;
  bool stable() const { return radial_epicyclic_squared() > 0.0; }
  /// Innermost stable circular orbit r_ms of this metric, for the orbit's sense of rotation
  /// (Bardeen, Press & Teukolsky 1972, eq. 2.21).
  double isco() const;

  /// Kerr–Schild Cartesian position and coordinate velocity at time t.
  Vec3 position(double t) const;
  Vec3 velocity(double t) const;
  Vec4 four_velocity(double t) const;  ///< u^mu in Kerr–Schild coordinates

 private:
  KerrSchild metric_;
  double r_;
  double phi0_;
  double omega_ = 0.0;
  double ut_ = 0.0;
  double energy_ = 0.0;
  double l_ = 0.0;
};

}  // namespace relsph::exact

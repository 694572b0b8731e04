#pragma once
// Radial infall of a cold test particle from rest at r0 in the Schwarzschild metric
// (multid_gr_tests.md §B1 "Radial infall"; Misner, Thorne & Wheeler 1973, §25.5 and §31.4).
// Units G = c = 1, mass M (1 by default). Both clocks read 0 at the start.
//
//   E = sqrt(1 - 2M/r0),  dr/dtau = -w,  w = sqrt(2M/r - 2M/r0),
//   Schwarzschild time  t_S(r)  = int_r^r0 E dr' / [(1 - 2M/r') w(r')]            (r > 2M),
//   Kerr–Schild time    t_KS(r) = t_S(r) + 2M ln[(r - 2M)/(r0 - 2M)]
//                               = int_r^r0 (q^2 + q + 1 - q0 (q + 1)) / [w (E + q w)] dr',
// q = 2M/r', q0 = 2M/r0; the second form has no horizon singularity (the factor 1 - q
// cancels), so t_KS is finite and smooth through r = 2M, down to r -> 0. It is evaluated by
// adaptive Gauss–Kronrod quadrature (GSL QAG) in eta with r' = r0 cos^2 eta, which removes the
// 1/w endpoint singularity at r0 (dr'/w = 2 r0 cos^2 eta d eta / sqrt(q0)); t_S follows from it
// with the logarithm in closed form, accurate up to the horizon.
// Proper time in closed form: tau(r) = sqrt(r0^3 / 2M) (eta + sin eta cos eta) (MTW eq. 31.3
// with its cycloid parameter 2 eta).
// Motion along a fixed direction n: x = r n in Kerr–Schild Cartesian coordinates (radial lines
// are the same in both coordinate systems).
namespace relsph::exact {

class RadialInfall {
 public:
  /// From rest at r0 > 2M (mass M > 0). Throws exact::Error otherwise.
  explicit RadialInfall(double r0, double mass = 1.0);

  double start_radius() const { return r0_; }
  double mass() const { return mass_; }
  double energy() const { return energy_; }  ///< E = -u_t = sqrt(1 - 2M/r0)

  /// dr/dtau = -sqrt(2M/r - 2M/r0), for 0 < r <= r0.
  double radial_four_velocity(double r) const;
  /// Proper time from the start to radius r (0 < r <= r0).
  double proper_time(double r) const;
  /// Schwarzschild coordinate time from the start to radius r (2M < r <= r0).
  double schwarzschild_time(double r) const;
  /// Kerr–Schild (ingoing) time from the start to radius r (0 < r <= r0).
  double kerr_schild_time(double r) const;
  /// u^t in Kerr–Schild coordinates, (q^2 + q + 1 - q0 (q + 1)) / (E + q w), finite at 2M.
  double kerr_schild_ut(double r) const;
  /// dr/dt_KS = -w / u^t_KS and dr/dt_S = -w (1 - 2M/r) / E.
  double kerr_schild_velocity(double r) const;
  double schwarzschild_velocity(double r) const;

  /// The radius at Kerr–Schild time t >= 0 (Brent on t_KS(r)); t must be below the
  /// Kerr–Schild time at which the particle reaches r = r_min (default 1e-3 r0).
  double radius_at_kerr_schild_time(double t, double r_min_fraction = 1e-3) const;
  /// The radius at Schwarzschild time t >= 0 (always > 2M).
  double radius_at_schwarzschild_time(double t) const;

 private:
  double eta_of(double r, const char* what, bool outside_horizon) const;
  double r0_;
  double mass_;
  double energy_;
  double q0_;
};

}  // namespace relsph::exact

#pragma once
// Michel (relativistic Bondi) accretion: steady, spherical, adiabatic inflow of a polytrope
// P = K n^Gamma onto a Schwarzschild black hole, on the transonic solution through the sonic
// radius r_c (Michel 1972; Hawley, Smarr & Wilson 1984, eqs. 68-75 as cited in Athena++/AthenaK
// gr_bondi.cpp; multid_gr_tests.md §B2). Units G = c = 1, mass M.
//
// With the polytropic index N = 1/(Gamma - 1), T = P/n, n = (T/K)^N, h = 1 + (N + 1) T and
// u = u^r < 0 (radial four-velocity, the same in Schwarzschild and Kerr–Schild coordinates):
//   critical point  u_c^2 = M / (2 r_c)  (71),  T_c = [N/(N + 1)] u_c^2 / [1 - (N + 3) u_c^2] (74),
//   mass flux       C1 = T_c^N u_c r_c^2 = r^2 T^N |u|  (68),
//   Bernoulli       C2 = h_c^2 (1 - 3M/(2 r_c)) = h^2 (1 - 2M/r + u^2) = (h u_t)^2  (69),
// so at each r, T is a root of
//   F(T; r) = (1 + (N + 1) T)^2 (1 - 2M/r + C1^2 / (r^4 T^(2N))) - C2  (75).
// For r > 2M, F has exactly two roots, separated by its minimum, where the gas moves at the
// local sound speed relative to a static observer (c_s^2 = v^2 = u^2 / (1 - 2M/r + u^2), with
// c_s^2 = (N + 1) T / (N h)); the lower-T root is supersonic, the upper one subsonic. The
// transonic solution takes the supersonic root inside r_c and the subsonic one outside; for
// r <= 2M only the supersonic root exists. The separator and the root are found by Brent's
// method (GSL); at() asserts the branch and a relative Bernoulli residual <= 1e-13.
// Kerr–Schild u^t (no horizon singularity): with f = 1 - 2M/r,
//   u^t_KS = u^t_S + (2M/r) u / f = (1 + (1 + 2M/r) u^2) / (sqrt(f + u^2) - (2M/r) u).
namespace relsph::exact {

/// The flow at one radius.
struct MichelState {
  double r = 0.0;
  double n = 0.0;      ///< rest-frame density (T/K)^N
  double P = 0.0;      ///< pressure K n^Gamma
  double T = 0.0;      ///< P / n
  double h = 1.0;      ///< specific enthalpy 1 + (N + 1) T
  double ur = 0.0;     ///< u^r < 0
  double u_t = 0.0;    ///< covariant u_t = -sqrt(1 - 2M/r + u^2) (both coordinate systems)
  double ut = 0.0;     ///< Schwarzschild u^t = -u_t / (1 - 2M/r) (r > 2M; infinite otherwise)
  double ut_ks = 0.0;  ///< Kerr–Schild u^t (finite for every r > 0)
  double cs2 = 0.0;    ///< c_s^2 = Gamma P / (n h)
  /// u^2 / (1 - 2M/r + u^2): the squared speed relative to a static observer for r > 2M
  /// (exceeds 1 inside the horizon, where no static observer exists).
  double v2 = 0.0;
  bool supersonic = false;  ///< v2 > cs2

  double schwarzschild_velocity() const { return ur / ut; }   ///< dr/dt_S
  double kerr_schild_velocity() const { return ur / ut_ks; }  ///< dr/dt_KS
};

class MichelAccretion {
 public:
  /// 1 < Gamma <= 2, sonic radius r_c > (N + 3) M / 2 (T_c > 0), K > 0, M > 0, and C2 > 1 (the
  /// flow starts from rest at infinity; fails for Gamma > 5/3). Throws exact::Error otherwise.
  explicit MichelAccretion(double gamma, double sonic_radius = 8.0, double K = 1.0,
                           double mass = 1.0);

  double gamma() const { return gamma_; }
  double polytropic_index() const { return index_; }  ///< N = 1/(Gamma - 1)
  double sonic_radius() const { return r_c_; }
  double mass() const { return mass_; }

  double critical_four_velocity() const { return -u_c_; }  ///< u^r at r_c, -sqrt(M/(2 r_c))
  double critical_temperature() const { return T_c_; }     ///< T_c = P/n at r_c
  double critical_density() const;                         ///< n_c = (T_c/K)^N
  /// c_s^2 at r_c = M / (2 r_c - 3M), independent of Gamma.
  double critical_sound_speed_squared() const;
  double mass_flux_constant() const { return c1_; }  ///< C1 = r^2 T^N |u^r|
  double bernoulli_constant() const { return c2_; }  ///< C2 = (h u_t)^2
  /// Mdot = -4 pi r^2 n u^r = 4 pi C1 / K^N > 0, the rest mass crossing any sphere per unit
  /// time (inwards).
  double accretion_rate() const;

  /// The relative Bernoulli residual of temperature T at radius r: F(T; r) over the sum of the
  /// magnitudes of its terms, h^2 (1 + 2M/r + u^2) + C2 (within a factor 3 of C2 for r >~ 2M;
  /// far larger deep inside the horizon, where h^2 u^2 and h^2 2M/r nearly cancel).
  double bernoulli_residual(double r, double T) const;
  /// The transonic solution at r > 0 (r = r_c: the critical point).
  MichelState at(double r) const;

 private:
  double bernoulli(double r, double T) const;  // F(T; r)
  double bernoulli_scale(double r, double T) const;
  double separator(double r) const;  // T of the minimum of F (r > 2M)
  MichelState state(double r, double T) const;

  double gamma_;
  double r_c_;
  double K_;
  double mass_;
  double index_ = 0.0;
  double u_c_ = 0.0;
  double T_c_ = 0.0;
  double c1_ = 0.0;
  double c2_ = 0.0;
  double c2m1_ = 0.0;  // C2 - 1 without cancellation
};

}  // namespace relsph::exact

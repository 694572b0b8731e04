#pragma once
// The Kerr metric in horizon-penetrating Cartesian Kerr–Schild coordinates (t, x, y, z)
// (Misner, Thorne & Wheeler 1973, Box 33.2 and eq. 33.5; multid_gr_tests.md §B1). Units
// G = c = 1; the mass M and spin a (|a| <= M) are parameters, M = 1 by default.
//
//   g_{mu nu} = eta_{mu nu} + 2 H l_mu l_nu,   g^{mu nu} = eta^{mu nu} - 2 H l^mu l^nu,
//   H = M r^3 / (r^4 + a^2 z^2),
//   l_mu = (1, (r x + a y) / (r^2 + a^2), (r y - a x) / (r^2 + a^2), z / r),  l^mu = eta^{mu nu}
//   l_nu,
// where r is the Boyer–Lindquist radius, r^4 - (R^2 - a^2) r^2 - a^2 z^2 = 0, R^2 = x^2 + y^2 +
// z^2. Relation to Boyer–Lindquist (t_BL, r, theta, phi_BL), with Delta = r^2 - 2 M r + a^2:
//   x + i y = (r + i a) e^{i phi} sin theta,  z = r cos theta,
//   dt = dt_BL + (2 M r / Delta) dr,  dphi = dphi_BL + (a / Delta) dr;
// for a = 0: t = t_Schw + 2 M ln|r / 2M - 1| + const. t increases along every future-directed
// timelike curve, also inside the horizon r_+ = M + sqrt(M^2 - a^2).
// Killing quantities (the same in both coordinate systems, since the two differ by functions of
// r only): the specific energy E = -u_t and the axial angular momentum L = u_phi = x u_y - y u_x.
#include <array>

namespace relsph::exact {

using Vec3 = std::array<double, 3>;
using Vec4 = std::array<double, 4>;
using Mat4 = std::array<Vec4, 4>;

class KerrSchild {
 public:
  /// Mass M > 0 and spin a with |a| <= M. Throws exact::Error otherwise.
  explicit KerrSchild(double mass = 1.0, double spin = 0.0);

  double mass() const { return mass_; }
  double spin() const { return spin_; }
  double outer_horizon() const;  ///< r_+ = M + sqrt(M^2 - a^2)
  double inner_horizon() const;  ///< r_- = M - sqrt(M^2 - a^2)

  /// Boyer–Lindquist radius r of the point x (r > 0 off the ring singularity).
  double radius(const Vec3& x) const;
  /// The Cartesian point with Boyer–Lindquist r, polar angle theta and Kerr–Schild azimuth phi.
  Vec3 cartesian(double r, double theta, double phi) const;
  /// Kerr–Schild azimuth phi of a point: arg(x + i y) - arg(r + i a).
  double azimuth(const Vec3& x) const;

  /// The Kerr–Schild scalar H, the spatial part l_i of the null vector (l_0 = 1; l^i = l_i,
  /// l^0 = -1) and, when asked for, their derivatives with respect to x^k.
  struct Fields {
    double r = 0.0;
    double H = 0.0;
    Vec3 l{};
    Vec3 dr{};                 ///< dr / dx^k
    Vec3 dH{};                 ///< dH / dx^k
    std::array<Vec3, 3> dl{};  ///< dl[k][i] = d l_i / d x^k
  };
  Fields fields(const Vec3& x, bool derivatives = false) const;

  Mat4 metric(const Vec3& x) const;          ///< g_{mu nu}
  Mat4 inverse_metric(const Vec3& x) const;  ///< g^{mu nu}
  /// d g_{mu nu} / d x^k for k = 0, 1, 2 (x, y, z); the metric is stationary, d_t g = 0.
  Mat4 metric_derivative(const Vec3& x, int k) const;
  double sqrt_minus_det() const { return 1.0; }  ///< sqrt(-g) = 1 in Kerr–Schild form

  Vec4 lower(const Vec3& x, const Vec4& u_upper) const;  ///< u_mu = g_{mu nu} u^nu
  Vec4 raise(const Vec3& x, const Vec4& u_lower) const;  ///< u^mu = g^{mu nu} u_nu

  /// The four-velocity u^mu = u^t (1, v) of a particle at x with coordinate velocity
  /// v^i = dx^i/dt; throws exact::Error unless v is timelike there.
  Vec4 four_velocity(const Vec3& x, const Vec3& v) const;
  /// E = -u_t of a unit timelike future-directed four-velocity with spatial covariant
  /// components u_i at x: the positive root of g^{mu nu} u_mu u_nu = -1, written with l.u = E + s,
  /// s = l_i u_i: E = [-2 H s + sqrt((1 + 2 H)(1 + |u|^2) - 2 H s^2)] / (1 + 2 H).
  double energy_from_spatial(const Vec3& x, const Vec3& u_lower) const;
  /// The full covariant four-velocity (u_t = -E from energy_from_spatial, u_i).
  Vec4 covariant_from_spatial(const Vec3& x, const Vec3& u_lower) const;

  /// L = x u_y - y u_x for covariant components u_mu.
  static double angular_momentum(const Vec3& x, const Vec4& u_lower) {
    return x[0] * u_lower[2] - x[1] * u_lower[1];
  }
  /// g_{mu nu} u^mu u^nu (= -1 for a unit timelike vector).
  double norm(const Vec3& x, const Vec4& u_upper) const;

  /// t - t_BL as a function of r: int (2 M r / Delta) dr, in closed form, with the constant
  /// chosen so that it vanishes at r = r_ref. Defined for r, r_ref off the horizons. For a = 0
  /// this is 2 M ln[(r - 2M) / (r_ref - 2M)].
  double time_offset(double r, double r_ref) const;
  /// phi - phi_BL as a function of r: int (a / Delta) dr, vanishing at r = r_ref.
  double azimuth_offset(double r, double r_ref) const;

 private:
  double mass_;
  double spin_;
};

}  // namespace relsph::exact

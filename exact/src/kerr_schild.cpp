#include "relsph/exact/kerr_schild.hpp"

#include <cmath>
#include <numbers>
#include <sstream>

#include "relsph/exact/error.hpp"

namespace relsph::exact {

KerrSchild::KerrSchild(double mass, double spin) : mass_(mass), spin_(spin) {
  std::ostringstream msg;
  if (!(mass > 0.0) || !std::isfinite(mass)) {
    msg << "Kerr–Schild metric: the mass M must be positive, got " << mass;
  } else if (!(std::abs(spin) <= mass)) {
    msg << "Kerr–Schild metric: the spin must satisfy |a| <= M = " << mass << ", got " << spin;
  }
  if (!msg.str().empty()) throw Error(msg.str());
}

double KerrSchild::outer_horizon() const {
  return mass_ + std::sqrt((mass_ - spin_) * (mass_ + spin_));
}

double KerrSchild::inner_horizon() const {
  return mass_ - std::sqrt((mass_ - spin_) * (mass_ + spin_));
}

double KerrSchild::radius(const Vec3& x) const {
  // r^2 is the positive root of r^4 - (R^2 - a^2) r^2 - a^2 z^2 = 0, in the form without
  // cancellation for either sign of R^2 - a^2.
  const double a2 = spin_ * spin_;
  const double q = x[0] * x[0] + x[1] * x[1] + x[2] * x[2] - a2;
  const double disc = std::sqrt(q * q + 4.0 * a2 * x[2] * x[2]);
  const double r2 = q >= 0.0 ? 0.5 * (q + disc) : 2.0 * a2 * x[2] * x[2] / (disc - q);
  return std::sqrt(r2);
}

Vec3 KerrSchild::cartesian(double r, double theta, double phi) const {
  const double s = std::sin(theta);
  const double c = (theta == 0.5 * std::numbers::pi) ? 0.0 : std::cos(theta);  // z = 0 exactly
  return {s * (r * std::cos(phi) - spin_ * std::sin(phi)),
          s * (r * std::sin(phi) + spin_ * std::cos(phi)), r * c};
}

double KerrSchild::azimuth(const Vec3& x) const {
  return std::atan2(x[1], x[0]) - std::atan2(spin_, radius(x));
}

KerrSchild::Fields KerrSchild::fields(const Vec3& x, bool derivatives) const {
  const double a = spin_;
  const double a2 = a * a;
  Fields f;
  const double r = radius(x);
  f.r = r;
  const double r2 = r * r;
  const double D = r2 + a2;
  const double Q = r2 * r2 + a2 * x[2] * x[2];
  f.H = mass_ * r2 * r / Q;
  f.l = {(r * x[0] + a * x[1]) / D, (r * x[1] - a * x[0]) / D, x[2] / r};
  if (!derivatives) return f;
  for (int k = 0; k < 3; ++k) {
    // From the quartic for r: dr/dx^k = r (r^2 x_k + a^2 z delta_kz) / (r^4 + a^2 z^2).
    const double dz = (k == 2) ? 1.0 : 0.0;
    const double drk = r * (r2 * x[k] + a2 * x[2] * dz) / Q;
    f.dr[k] = drk;
    f.dH[k] = mass_ * 3.0 * r2 * drk / Q - f.H * (4.0 * r2 * r * drk + 2.0 * a2 * x[2] * dz) / Q;
    const double dx = (k == 0) ? 1.0 : 0.0;
    const double dy = (k == 1) ? 1.0 : 0.0;
    f.dl[k][0] = (x[0] * drk + r * dx + a * dy) / D - f.l[0] * 2.0 * r * drk / D;
    f.dl[k][1] = (x[1] * drk + r * dy - a * dx) / D - f.l[1] * 2.0 * r * drk / D;
    f.dl[k][2] = dz / r - x[2] * drk / r2;
  }
  return f;
}

Mat4 KerrSchild::metric(const Vec3& x) const {
  const Fields f = fields(x);
  const Vec4 l{1.0, f.l[0], f.l[1], f.l[2]};
  Mat4 g{};
  for (int m = 0; m < 4; ++m) {
    for (int n = 0; n < 4; ++n) {
      const double eta = (m == n) ? (m == 0 ? -1.0 : 1.0) : 0.0;
      g[m][n] = eta + 2.0 * f.H * l[m] * l[n];
    }
  }
  return g;
}

Mat4 KerrSchild::inverse_metric(const Vec3& x) const {
  const Fields f = fields(x);
  const Vec4 l_up{-1.0, f.l[0], f.l[1], f.l[2]};
  Mat4 g{};
  for (int m = 0; m < 4; ++m) {
    for (int n = 0; n < 4; ++n) {
      const double eta = (m == n) ? (m == 0 ? -1.0 : 1.0) : 0.0;
      g[m][n] = eta - 2.0 * f.H * l_up[m] * l_up[n];
    }
  }
  return g;
}

Mat4 KerrSchild::metric_derivative(const Vec3& x, int k) const {
  if (k < 0 || k > 2) {
    throw Error("Kerr–Schild metric: the derivative direction k must be 0, 1 or 2 (x, y, z), got " +
                std::to_string(k));
  }
  const Fields f = fields(x, true);
  const Vec4 l{1.0, f.l[0], f.l[1], f.l[2]};
  const Vec4 dl{0.0, f.dl[k][0], f.dl[k][1], f.dl[k][2]};
  Mat4 dg{};
  for (int m = 0; m < 4; ++m) {
    for (int n = 0; n < 4; ++n) {
      dg[m][n] = 2.0 * (f.dH[k] * l[m] * l[n] + f.H * (dl[m] * l[n] + l[m] * dl[n]));
    }
  }
  return dg;
}

Vec4 KerrSchild::lower(const Vec3& x, const Vec4& u) const {
  const Mat4 g = metric(x);
  Vec4 out{};
  for (int m = 0; m < 4; ++m) {
    for (int n = 0; n < 4; ++n) out[m] += g[m][n] * u[n];
  }
  return out;
}

Vec4 KerrSchild::raise(const Vec3& x, const Vec4& u) const {
  const Mat4 g = inverse_metric(x);
  Vec4 out{};
  for (int m = 0; m < 4; ++m) {
    for (int n = 0; n < 4; ++n) out[m] += g[m][n] * u[n];
  }
  return out;
}

double KerrSchild::norm(const Vec3& x, const Vec4& u) const {
  const Vec4 ul = lower(x, u);
  return ul[0] * u[0] + ul[1] * u[1] + ul[2] * u[2] + ul[3] * u[3];
}

Vec4 KerrSchild::four_velocity(const Vec3& x, const Vec3& v) const {
  const Vec4 w{1.0, v[0], v[1], v[2]};
  const double n = norm(x, w);
  if (!(n < 0.0)) {
    std::ostringstream msg;
    msg << "Kerr–Schild metric: the coordinate velocity (" << v[0] << ", " << v[1] << ", " << v[2]
        << ") at (" << x[0] << ", " << x[1] << ", " << x[2]
        << ") is not timelike (g_{mu nu} v^mu v^nu = " << n << ")";
    throw Error(msg.str());
  }
  const double ut = 1.0 / std::sqrt(-n);
  return {ut, ut * v[0], ut * v[1], ut * v[2]};
}

double KerrSchild::energy_from_spatial(const Vec3& x, const Vec3& u) const {
  const Fields f = fields(x);
  const double s = f.l[0] * u[0] + f.l[1] * u[1] + f.l[2] * u[2];
  const double q = 1.0 + u[0] * u[0] + u[1] * u[1] + u[2] * u[2];
  const double two_h = 2.0 * f.H;
  return (-two_h * s + std::sqrt((1.0 + two_h) * q - two_h * s * s)) / (1.0 + two_h);
}

Vec4 KerrSchild::covariant_from_spatial(const Vec3& x, const Vec3& u) const {
  return {-energy_from_spatial(x, u), u[0], u[1], u[2]};
}

namespace {
void require_off_horizon(double r, double r_plus, double r_minus, const char* what) {
  if (!(r > 0.0) || r == r_plus || r == r_minus || !std::isfinite(r)) {
    std::ostringstream msg;
    msg << "Kerr–Schild metric: " << what << " needs r > 0 off the horizons r = " << r_plus << ", "
        << r_minus << ", got " << r;
    throw Error(msg.str());
  }
}
}  // namespace

double KerrSchild::time_offset(double r, double r_ref) const {
  const double rp = outer_horizon();
  const double rm = inner_horizon();
  require_off_horizon(r, rp, rm, "the time offset");
  require_off_horizon(r_ref, rp, rm, "the time offset");
  const double M = mass_;
  if (rp == rm) {  // extremal: Delta = (r - M)^2
    return 2.0 * M * (std::log(std::abs((r - M) / (r_ref - M))) - M / (r - M) + M / (r_ref - M));
  }
  // 2 M r / Delta = (2 M / (r_+ - r_-)) [r_+ / (r - r_+) - r_- / (r - r_-)].
  double value = rp * std::log(std::abs((r - rp) / (r_ref - rp)));
  if (rm > 0.0) value -= rm * std::log(std::abs((r - rm) / (r_ref - rm)));
  return 2.0 * M * value / (rp - rm);
}

double KerrSchild::azimuth_offset(double r, double r_ref) const {
  if (spin_ == 0.0) return 0.0;
  const double rp = outer_horizon();
  const double rm = inner_horizon();
  require_off_horizon(r, rp, rm, "the azimuth offset");
  require_off_horizon(r_ref, rp, rm, "the azimuth offset");
  if (rp == rm) return -spin_ / (r - mass_) + spin_ / (r_ref - mass_);
  // a / Delta = (a / (r_+ - r_-)) [1 / (r - r_+) - 1 / (r - r_-)].
  return spin_ / (rp - rm) *
         std::log(std::abs((r - rp) * (r_ref - rm) / ((r_ref - rp) * (r - rm))));
}

}  // namespace relsph::exact

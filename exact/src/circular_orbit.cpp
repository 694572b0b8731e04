#include "relsph/exact/circular_orbit.hpp"

#include <cmath>
#include <numbers>
#include <sstream>

#include "relsph/exact/error.hpp"

namespace relsph::exact {

CircularOrbit::CircularOrbit(double r, const KerrSchild& metric, double phi0)
    : metric_(metric), r_(r), phi0_(phi0) {
  const double M = metric.mass();
  const double a = metric.spin();
  const double sm = std::sqrt(M);
  const double sr = std::sqrt(r);
  const double r32 = r * sr;
  const double photon = r32 - 3.0 * M * sr + 2.0 * a * sm;  // > 0 outside the photon orbit
  std::ostringstream msg;
  if (!std::isfinite(r) || !(r > metric.outer_horizon())) {
    msg << "circular orbit: the radius must lie outside the horizon r_+ = "
        << metric.outer_horizon() << ", got " << r;
  } else if (!(photon > 0.0)) {
    msg << "circular orbit: r = " << r << " is inside the circular photon orbit for a = " << a
        << " (r^(3/2) - 3M sqrt(r) + 2a sqrt(M) = " << photon << " <= 0)";
  } else if (!std::isfinite(phi0)) {
    msg << "circular orbit: the start azimuth must be finite, got " << phi0;
  }
  if (!msg.str().empty()) throw Error(msg.str());
  const double D = std::pow(r, 0.75) * std::sqrt(photon);
  omega_ = sm / (r32 + a * sm);
  ut_ = (r32 + a * sm) / D;
  energy_ = (r32 - 2.0 * M * sr + a * sm) / D;
  l_ = sm * (r * r - 2.0 * a * sm * sr + a * a) / D;
}

double CircularOrbit::period() const { return 2.0 * std::numbers::pi / omega_; }

double CircularOrbit::radial_epicyclic_squared() const {
  const double M = metric_.mass();
  const double a = metric_.spin();
  const double r = r_;
  return omega_ * omega_ *
         (1.0 - 6.0 * M / r + 8.0 * a * std::sqrt(M) / (r * std::sqrt(r)) - 3.0 * a * a / (r * r));
}

double CircularOrbit::vertical_epicyclic_squared() const {
  const double M = metric_.mass();
  const double a = metric_.spin();
  const double r = r_;
  return omega_ * omega_ *
         (1.0 - 4.0 * a * std::sqrt(M) / (r * std::sqrt(r)) + 3.0 * a * a / (r * r));
}

double CircularOrbit::isco() const {
  const double M = metric_.mass();
  const double chi = metric_.spin() / M;  // signed: > 0 prograde
  const double z1 =
      1.0 + std::cbrt(1.0 - chi * chi) * (std::cbrt(1.0 + chi) + std::cbrt(1.0 - chi));
  const double z2 = std::sqrt(3.0 * chi * chi + z1 * z1);
  const double sign = chi >= 0.0 ? 1.0 : -1.0;
  return M * (3.0 + z2 - sign * std::sqrt((3.0 - z1) * (3.0 + z1 + 2.0 * z2)));
}

Vec3 CircularOrbit::position(double t) const {
  // x + i y = (r + i a) e^{i phi} in the equatorial plane (z = 0 exactly).
  const double phi = phi0_ + omega_ * t;
  const double a = metric_.spin();
  return {r_ * std::cos(phi) - a * std::sin(phi), r_ * std::sin(phi) + a * std::cos(phi), 0.0};
}

Vec3 CircularOrbit::velocity(double t) const {
  const Vec3 x = position(t);
  return {-omega_ * x[1], omega_ * x[0], 0.0};
}

Vec4 CircularOrbit::four_velocity(double t) const {
  const Vec3 v = velocity(t);
  return {ut_, ut_ * v[0], ut_ * v[1], ut_ * v[2]};
}

}  // namespace relsph::exact

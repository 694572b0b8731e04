#include "relsph/exact/radial_infall.hpp"

#include <cmath>
#include <sstream>

#include "gsl_tools.hpp"
#include "relsph/exact/error.hpp"

namespace relsph::exact {

RadialInfall::RadialInfall(double r0, double mass) : r0_(r0), mass_(mass) {
  std::ostringstream msg;
  if (!(mass > 0.0) || !std::isfinite(mass)) {
    msg << "radial infall: the mass M must be positive, got " << mass;
  } else if (!(r0 > 2.0 * mass) || !std::isfinite(r0)) {
    msg << "radial infall: the start radius r0 must lie outside the horizon 2M = " << 2.0 * mass
        << ", got " << r0;
  }
  if (!msg.str().empty()) throw Error(msg.str());
  q0_ = 2.0 * mass / r0;
  energy_ = std::sqrt(1.0 - q0_);
}

double RadialInfall::eta_of(double r, const char* what, bool outside_horizon) const {
  const double r_min = outside_horizon ? 2.0 * mass_ : 0.0;
  if (!(r > r_min && r <= r0_)) {
    std::ostringstream msg;
    msg << "radial infall: " << what << " needs " << r_min << " < r <= r0 = " << r0_ << ", got "
        << r;
    throw Error(msg.str());
  }
  return std::acos(std::sqrt(r / r0_));  // r = r0 cos^2 eta
}

double RadialInfall::radial_four_velocity(double r) const {
  eta_of(r, "dr/dtau", false);
  return -std::sqrt(2.0 * mass_ / r - q0_);
}

double RadialInfall::proper_time(double r) const {
  const double eta = eta_of(r, "the proper time", false);
  return std::sqrt(r0_ * r0_ * r0_ / (2.0 * mass_)) * (eta + std::sin(eta) * std::cos(eta));
}

double RadialInfall::schwarzschild_time(double r) const {
  eta_of(r, "the Schwarzschild time", true);
  // t_S = t_KS - 2M ln[(r - 2M)/(r0 - 2M)]: the logarithmic horizon singularity of the
  // Schwarzschild integrand in closed form, the smooth rest by quadrature.
  return kerr_schild_time(r) - 2.0 * mass_ * std::log((r - 2.0 * mass_) / (r0_ - 2.0 * mass_));
}

double RadialInfall::kerr_schild_ut(double r) const {
  eta_of(r, "u^t", false);
  const double q = 2.0 * mass_ / r;
  const double w = std::sqrt(q - q0_);
  return (q * q + q + 1.0 - q0_ * (q + 1.0)) / (energy_ + q * w);
}

double RadialInfall::kerr_schild_time(double r) const {
  const double eta = eta_of(r, "the Kerr–Schild time", false);
  const double c = 2.0 * r0_ / std::sqrt(q0_);
  auto integrand = [&](double e) {
    const double c2 = std::cos(e) * std::cos(e);
    const double q = q0_ / c2;
    const double w = std::sqrt(q0_) * std::tan(e);
    return c * c2 * (q * q + q + 1.0 - q0_ * (q + 1.0)) / (energy_ + q * w);
  };
  return detail::integrate(integrand, 0.0, eta, "radial infall: Kerr–Schild time");
}

double RadialInfall::kerr_schild_velocity(double r) const {
  return radial_four_velocity(r) / kerr_schild_ut(r);
}

double RadialInfall::schwarzschild_velocity(double r) const {
  eta_of(r, "dr/dt_S", true);
  return radial_four_velocity(r) * (1.0 - 2.0 * mass_ / r) / energy_;
}

double RadialInfall::radius_at_kerr_schild_time(double t, double r_min_fraction) const {
  if (!(r_min_fraction > 0.0 && r_min_fraction < 1.0)) {
    throw Error("radial infall: r_min_fraction must be in (0, 1)");
  }
  if (!(t >= 0.0)) {
    std::ostringstream msg;
    msg << "radial infall: the Kerr–Schild time must be >= 0, got " << t;
    throw Error(msg.str());
  }
  if (t == 0.0) return r0_;
  const double r_min = r_min_fraction * r0_;
  const double t_max = kerr_schild_time(r_min);
  if (!(t <= t_max)) {
    std::ostringstream msg;
    msg << "radial infall: the Kerr–Schild time " << t << " is past t_KS(r_min = " << r_min
        << ") = " << t_max;
    throw Error(msg.str());
  }
  return detail::find_root([&](double r) { return kerr_schild_time(r) - t; }, r_min, r0_,
                           "radial infall: radius at Kerr–Schild time");
}

double RadialInfall::radius_at_schwarzschild_time(double t) const {
  if (!(t >= 0.0) || !std::isfinite(t)) {
    std::ostringstream msg;
    msg << "radial infall: the Schwarzschild time must be finite and >= 0, got " << t;
    throw Error(msg.str());
  }
  if (t == 0.0) return r0_;
  // t_S grows without bound as r -> 2M: move the lower bracket towards the horizon.
  const double rh = 2.0 * mass_;
  double delta = 0.5 * (r0_ - rh);
  while (schwarzschild_time(rh + delta) <= t) {
    delta *= 0.5;
    if (delta < 1e-13 * rh) {
      throw Error("radial infall: the Schwarzschild time is too late to resolve the radius");
    }
  }
  return detail::find_root([&](double r) { return schwarzschild_time(r) - t; }, rh + delta, r0_,
                           "radial infall: radius at Schwarzschild time");
}

}  // namespace relsph::exact

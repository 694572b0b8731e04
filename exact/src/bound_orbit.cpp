#include "relsph/exact/bound_orbit.hpp"

#include <gsl/gsl_poly.h>

#include <cmath>
#include <numbers>
#include <sstream>

#include "gsl_tools.hpp"
#include "relsph/exact/error.hpp"

namespace relsph::exact {

namespace {
constexpr double kPi = std::numbers::pi;

// Newton steps on the cubic p(r) = c[3] r^3 + c[2] r^2 + c[1] r + c[0], kept only while they
// reduce |p|.
double polish(const double* c, double r) {
  for (int it = 0; it < 4; ++it) {
    const double p = ((c[3] * r + c[2]) * r + c[1]) * r + c[0];
    const double dp = (3.0 * c[3] * r + 2.0 * c[2]) * r + c[1];
    if (dp == 0.0) break;
    const double next = r - p / dp;
    const double pn = ((c[3] * next + c[2]) * next + c[1]) * next + c[0];
    if (!(std::abs(pn) < std::abs(p))) break;
    r = next;
  }
  return r;
}
}  // namespace

BoundOrbit::BoundOrbit(double energy, double angular_momentum, const KerrSchild& metric)
    : metric_(metric), energy_(energy), l_(angular_momentum) {
  std::ostringstream msg;
  if (!(energy > 0.0 && energy < 1.0)) {
    msg << "bound orbit: the specific energy must satisfy 0 < E < 1, got " << energy;
  } else if (!std::isfinite(angular_momentum)) {
    msg << "bound orbit: the angular momentum must be finite, got " << angular_momentum;
  }
  if (!msg.str().empty()) throw Error(msg.str());

  const double M = metric.mass();
  const double a = metric.spin();
  const double E = energy;
  const double L = angular_momentum;
  const double c3 = (E - 1.0) * (E + 1.0);
  const double c[4] = {2.0 * M * (L - a * E) * (L - a * E), a * a * c3 - L * L, 2.0 * M, c3};
  double roots[3] = {0.0, 0.0, 0.0};
  const int n =
      gsl_poly_solve_cubic(c[2] / c3, c[1] / c3, c[0] / c3, &roots[0], &roots[1], &roots[2]);
  if (n == 3) {
    for (double& r : roots) r = polish(c, r);
  }
  r_3_ = roots[0];
  r_p_ = roots[1];
  r_a_ = roots[2];
  if (n != 3 || !(r_p_ < r_a_) || !(r_p_ > metric.outer_horizon())) {
    std::ostringstream bad;
    bad << "bound orbit: E = " << E << ", L = " << L << " (a = " << a
        << ") is not a bound orbit outside the horizon (the radial potential has ";
    if (n != 3) {
      bad << "one real turning point, r = " << roots[0] << ")";
    } else {
      bad << "turning points " << r_3_ << ", " << r_p_ << ", " << r_a_
          << "; r_+ = " << metric.outer_horizon() << ")";
    }
    throw Error(bad.str());
  }
  const Point half = at_anomaly(kPi);
  t_r_ = 2.0 * half.t;
  phi_r_ = 2.0 * half.phi;
  tau_r_ = 2.0 * half.tau;
}

BoundOrbit BoundOrbit::from_start(const KerrSchild& metric, const Vec3& x, const Vec3& v) {
  if (x[2] != 0.0 || v[2] != 0.0) {
    std::ostringstream msg;
    msg << "bound orbit: the start must be equatorial (z = 0, v_z = 0), got z = " << x[2]
        << ", v_z = " << v[2];
    throw Error(msg.str());
  }
  const Vec4 u = metric.lower(x, metric.four_velocity(x, v));
  return BoundOrbit(-u[0], KerrSchild::angular_momentum(x, u), metric);
}

double BoundOrbit::radial_function(double r) const {
  const double M = metric_.mass();
  const double a = metric_.spin();
  const double E = energy_;
  const double e2m1 = (E - 1.0) * (E + 1.0);
  const double k = l_ - a * E;
  return e2m1 + 2.0 * M / r + (a * a * e2m1 - l_ * l_) / (r * r) + 2.0 * M * k * k / (r * r * r);
}

double BoundOrbit::periastron_advance() const { return phi_r_ - 2.0 * kPi; }

double BoundOrbit::radius_at(double chi) const {
  return r_p_ + (r_a_ - r_p_) * 0.5 * (1.0 - std::cos(chi));
}

double BoundOrbit::dtau_dchi(double r) const {
  const double E = energy_;
  return r * std::sqrt(r / ((1.0 - E) * (1.0 + E) * (r - r_3_)));
}

double BoundOrbit::dt_dtau(double r) const {
  const double M = metric_.mass();
  const double a = metric_.spin();
  const double E = energy_;
  const double delta = r * r - 2.0 * M * r + a * a;
  const double P = E * (r * r + a * a) - a * l_;
  return (-a * (a * E - l_) + (r * r + a * a) * P / delta) / (r * r);
}

double BoundOrbit::dphi_dtau(double r) const {
  const double M = metric_.mass();
  const double a = metric_.spin();
  const double E = energy_;
  const double delta = r * r - 2.0 * M * r + a * a;
  const double P = E * (r * r + a * a) - a * l_;
  return (-(a * E - l_) + a * P / delta) / (r * r);
}

BoundOrbit::Point BoundOrbit::at_anomaly(double chi) const {
  if (!(chi >= 0.0 && chi <= kPi)) {
    std::ostringstream msg;
    msg << "bound orbit: the anomaly chi must be in [0, pi], got " << chi;
    throw Error(msg.str());
  }
  Point p;
  p.chi = chi;
  p.r = radius_at(chi);
  p.tau = detail::integrate([&](double c) { return dtau_dchi(radius_at(c)); }, 0.0, chi,
                            "bound orbit: proper time");
  p.t = detail::integrate(
      [&](double c) {
        const double r = radius_at(c);
        return dt_dtau(r) * dtau_dchi(r);
      },
      0.0, chi, "bound orbit: coordinate time");
  p.phi = detail::integrate(
      [&](double c) {
        const double r = radius_at(c);
        return dphi_dtau(r) * dtau_dchi(r);
      },
      0.0, chi, "bound orbit: azimuth");
  const double dr_dchi = 0.5 * (r_a_ - r_p_) * std::sin(chi);
  p.dr_dt = dr_dchi / (dt_dtau(p.r) * dtau_dchi(p.r));
  return p;
}

BoundOrbit::Point BoundOrbit::at_time(double t) const {
  if (!std::isfinite(t)) throw Error("bound orbit: the time must be finite");
  const double periods = std::floor(t / t_r_);
  double s = t - periods * t_r_;  // in [0, T_r)
  const bool inbound = s > 0.5 * t_r_;
  if (inbound) s = t_r_ - s;  // mirror: r(T_r - s) = r(s), phi(T_r - s) = Delta phi - phi(s)
  double chi = 0.0;
  if (s > 0.0) {
    auto time_at = [&](double c) {
      return detail::integrate(
          [&](double cc) {
            const double r = radius_at(cc);
            return dt_dtau(r) * dtau_dchi(r);
          },
          0.0, c, "bound orbit: coordinate time");
    };
    chi = detail::find_root([&](double c) { return time_at(c) - s; }, 0.0, kPi,
                            "bound orbit: anomaly at time", 1e-15, 1e-15);
  }
  Point p = at_anomaly(chi);
  if (inbound) {
    p.phi = phi_r_ - p.phi;
    p.dr_dt = -p.dr_dt;
  }
  p.phi += periods * phi_r_;
  p.t = t;
  return p;
}

}  // namespace relsph::exact

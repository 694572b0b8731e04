#include "relsph/exact/geodesic.hpp"

#include <gsl/gsl_errno.h>
#include <gsl/gsl_odeiv2.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <sstream>

#include "gsl_tools.hpp"
#include "relsph/exact/error.hpp"

namespace relsph::exact {

namespace {

std::string where(const Vec3& x) {
  std::ostringstream s;
  s << "(" << x[0] << ", " << x[1] << ", " << x[2] << ")";
  return s.str();
}

Vec3 spatial_lower(const KerrSchild& metric, const Vec3& x0, const Vec3& v0) {
  const Vec4 u = metric.lower(x0, metric.four_velocity(x0, v0));
  return {u[1], u[2], u[3]};
}

int call_rhs(double /*t*/, const double y[], double dydt[], void* params) {
  static_cast<const Geodesic*>(params)->rhs(y, dydt);
  for (int i = 0; i < 6; ++i) {
    if (!std::isfinite(dydt[i])) return GSL_EBADFUNC;
  }
  return GSL_SUCCESS;
}

// One Prince–Dormand (8, 9) driver integrating in one direction.
class Driver {
 public:
  Driver(const Geodesic& g, double direction, double epsrel, const double* scale)
      : sys_{&call_rhs, nullptr, 6, const_cast<Geodesic*>(&g)},
        driver_(gsl_odeiv2_driver_alloc_scaled_new(&sys_, gsl_odeiv2_step_rk8pd, direction, epsrel,
                                                   epsrel, 1.0, 0.0, scale),
                &gsl_odeiv2_driver_free) {
    if (!driver_) throw Error("geodesic: could not allocate the GSL ODE driver");
    // A bound on the work of one request (about a second): a time span far beyond any orbit
    // of interest fails with GSL's "exceeded max number of iterations" instead of running on.
    gsl_odeiv2_driver_set_nmax(driver_.get(), 1'000'000);
  }
  void apply(double* t, double t1, double* y) {
    const int status = gsl_odeiv2_driver_apply(driver_.get(), t, t1, y);
    if (status != GSL_SUCCESS) {
      std::ostringstream msg;
      msg << "geodesic: the ODE integration failed at t = " << *t << ", position (" << y[0] << ", "
          << y[1] << ", " << y[2] << ") (" << gsl_strerror(status) << ")";
      throw Error(msg.str());
    }
  }

 private:
  gsl_odeiv2_system sys_;
  std::unique_ptr<gsl_odeiv2_driver, decltype(&gsl_odeiv2_driver_free)> driver_;
};

}  // namespace

Geodesic::Geodesic(const KerrSchild& metric, const Vec3& x0, const Vec3& v0, double t0,
                   double epsrel)
    : Geodesic(Covariant{}, metric, x0, spatial_lower(metric, x0, v0), t0, epsrel) {}

Geodesic Geodesic::from_covariant(const KerrSchild& metric, const Vec3& x0, const Vec3& u0_lower,
                                  double t0, double epsrel) {
  return Geodesic(Covariant{}, metric, x0, u0_lower, t0, epsrel);
}

Geodesic::Geodesic(Covariant, const KerrSchild& metric, const Vec3& x0, const Vec3& u0_lower,
                   double t0, double epsrel)
    : metric_(metric), epsrel_(epsrel) {
  std::ostringstream msg;
  if (!(epsrel >= 1e-15 && epsrel <= 1e-3)) {
    msg << "geodesic: the relative tolerance must be in [1e-15, 1e-3], got " << epsrel;
  } else if (!std::isfinite(t0)) {
    msg << "geodesic: the start time must be finite, got " << t0;
  } else {
    for (int i = 0; i < 3; ++i) {
      if (!std::isfinite(x0[i]) || !std::isfinite(u0_lower[i])) {
        msg << "geodesic: the start position and four-velocity must be finite";
        break;
      }
    }
  }
  if (msg.str().empty()) {
    const double r0 = metric.radius(x0);
    if (!(r0 > 0.0)) {
      msg << "geodesic: the start " << where(x0) << " is on the singularity";
    } else {
      scale_x_ = std::hypot(std::hypot(x0[0], x0[1]), x0[2]);
      // Four-velocity scale: the larger of |u_i| and the orbital sqrt(M / r0).
      const double u0 = std::hypot(std::hypot(u0_lower[0], u0_lower[1]), u0_lower[2]);
      scale_u_ = std::max(u0, std::sqrt(metric.mass() / r0));
    }
  }
  if (!msg.str().empty()) throw Error(msg.str());
  const double y[6] = {x0[0], x0[1], x0[2], u0_lower[0], u0_lower[1], u0_lower[2]};
  initial_ = point(t0, y);
}

void Geodesic::rhs(const double* y, double* dydt) const {
  const Vec3 x{y[0], y[1], y[2]};
  const Vec3 u{y[3], y[4], y[5]};
  const KerrSchild::Fields f = metric_.fields(x, true);
  const double E = metric_.energy_from_spatial(x, u);
  const double s = f.l[0] * u[0] + f.l[1] * u[1] + f.l[2] * u[2];
  const double lu = E + s;  // l^mu u_mu with l^t = -1
  const double ut = E + 2.0 * f.H * lu;
  for (int i = 0; i < 3; ++i) {
    dydt[i] = (u[i] - 2.0 * f.H * f.l[i] * lu) / ut;
    const double dl_u = f.dl[i][0] * u[0] + f.dl[i][1] * u[1] + f.dl[i][2] * u[2];
    dydt[3 + i] = (f.dH[i] * lu * lu + 2.0 * f.H * lu * dl_u) / ut;
  }
}

GeodesicPoint Geodesic::point(double t, const double* y) const {
  GeodesicPoint p;
  p.t = t;
  p.x = {y[0], y[1], y[2]};
  p.u_lower = metric_.covariant_from_spatial(p.x, {y[3], y[4], y[5]});
  p.u_upper = metric_.raise(p.x, p.u_lower);
  for (int i = 0; i < 3; ++i) p.v[i] = p.u_upper[1 + i] / p.u_upper[0];
  p.r = metric_.radius(p.x);
  return p;
}

GeodesicPoint Geodesic::at(double t) const { return trajectory({t}).front(); }

std::vector<GeodesicPoint> Geodesic::trajectory(const std::vector<double>& times) const {
  detail::install_gsl_error_policy();
  const double scale[6] = {scale_x_, scale_x_, scale_x_, scale_u_, scale_u_, scale_u_};
  const double t0 = initial_.t;
  std::vector<GeodesicPoint> out;
  out.reserve(times.size());
  std::unique_ptr<Driver> driver;
  double direction = 0.0;
  double t = t0;
  double y[6];
  for (double target : times) {
    if (!std::isfinite(target)) throw Error("geodesic: a requested time is not finite");
    if (target == t0) {
      out.push_back(initial_);
      continue;
    }
    const double dir = target > t0 ? 1.0 : -1.0;
    // Continue the current run only if the target lies further from t0 in the same direction.
    if (!driver || dir != direction || (target - t) * dir < 0.0) {
      direction = dir;
      // First step: a small fraction of the dynamical time r^(3/2) / sqrt(M).
      const double step = 1e-3 * scale_x_ * std::sqrt(scale_x_ / metric_.mass());
      driver = std::make_unique<Driver>(*this, dir * step, epsrel_, scale);
      t = t0;
      const Vec3& x0 = initial_.x;
      const Vec4& u0 = initial_.u_lower;
      y[0] = x0[0];
      y[1] = x0[1];
      y[2] = x0[2];
      y[3] = u0[1];
      y[4] = u0[2];
      y[5] = u0[3];
    }
    if (target != t) driver->apply(&t, target, y);
    out.push_back(point(target, y));
  }
  return out;
}

}  // namespace relsph::exact

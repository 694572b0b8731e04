// Initial profiles in a curved metric (initial_conditions.hpp, make_metric_profile). Computed
// here from the line elements, independently of the exact/ references that verify the runs.
//
// Gauge wave (multid_gr_tests.md §B4): flat spacetime in the coordinates of
// ds^2 = H(-dt^2 + dx^2) + dy^2 + dz^2, H = 1 - A sin(2 pi (x - t)/d). With
// F(u) = u - (A d/2 pi)(cos(2 pi u/d) - 1) (dF = H du), the Minkowski coordinates are
// T = (F(t - x) + t + x)/2, X = (t + x - F(t - x))/2, and a four-velocity (u^T, u^X) is
// u^t = ((u^T - u^X)/H + u^T + u^X)/2, u^x = (u^T + u^X - (u^T - u^X)/H)/2.
// The t = 0 slice is the Minkowski slice T(x) >= 0; an advected profile n(X - V T) is exact there.
//
// Static lapse (§B3): ds^2 = -alpha^2 dt^2 + B dx^2 + dy^2 + dz^2. A stationary flow has
// alpha sqrt(B) n u^x = C1 (baryon flux) and h alpha sqrt(1 + B (u^x)^2) = C2 (Bernoulli, d_t is
// Killing), so n(x) is the root of F(n) = h(n) alpha sqrt(1 + C1^2/(alpha^2 n^2)) - C2 on the
// branch of n(0) (subsonic: above the minimum of F; supersonic: below it). C1 = 0 is the
// hydrostatic state h alpha = const.
#include <cmath>
#include <numbers>
#include <sstream>

#include "relsph/solver/errors.hpp"
#include "relsph/solver/initial_conditions.hpp"

namespace relsph::solver {

namespace {

InitialProfile gauge_wave_profile(const Scene& scene, const InitialProfile& flat) {
  const double A = scene.metric.amplitude;
  const double d = scene.metric.wavelength;
  const double k = 2.0 * std::numbers::pi / d;
  const double lo = scene.line.min;
  const double len = scene.line.length();
  const auto F = [=](double u) { return u - (A / k) * (std::cos(k * u) - 1.0); };
  // The flat state at Minkowski (T, X): a uniform-velocity profile advected, n0(X - V T), with X
  // wrapped onto the periodic line. (For a Riemann problem whose interfaces sit where T = 0,
  // the slice meets each state only outside the fans, where this is exact too.)
  struct Flat {
    double n, V, W, P;
  };
  const auto flat_at = [=](double T, double X) {
    const auto wrap = [&](double s) {
      if (s >= lo && s < lo + len) return s;
      double w = std::fmod(s - lo, len);
      if (w < 0.0) w += len;
      return lo + w;
    };
    const double X0 = wrap(X);
    const double s = wrap(X0 - flat.velocity(X0) * T);
    const double W = flat.lorentz(s);
    return Flat{flat.lab_density(s) / W, flat.velocity(s), W, flat.pressure(s)};
  };
  // The state at the t = 0 point x of the gauge-wave chart.
  struct Point {
    double n, ut, ux, H, P;
  };
  const auto at = [=](double x) {
    const double T = 0.5 * (F(-x) + x);
    const double X = 0.5 * (x - F(-x));
    const Flat q = flat_at(T, X);
    const double n = q.n;
    const double H = 1.0 - A * std::sin(k * x);
    const double uT = q.W;
    const double uX = q.W * q.V;
    const double ut = 0.5 * ((uT - uX) / H + uT + uX);
    const double ux = 0.5 * (uT + uX - (uT - uX) / H);
    return Point{n, ut, ux, H, q.P};
  };
  InitialProfile p;
  p.lab_density = [=](double x) {
    const Point q = at(x);
    return q.H * q.ut * q.n;  // N* = sqrt(-g) u^t n, sqrt(-g) = H
  };
  p.pressure = [=](double x) { return at(x).P; };
  p.breaks = flat.breaks;  // interfaces where T = 0 map to themselves
  p.velocity = [=](double x) {
    const Point q = at(x);
    return q.ux / q.ut;
  };
  p.lorentz = [=](double x) {
    const Point q = at(x);
    return std::sqrt(q.H) * q.ut;  // the Eulerian W = alpha u^t, alpha = sqrt(H)
  };
  return p;
}

InitialProfile stationary_lapse_profile(const Scene& scene) {
  const double a = scene.metric.lapse_amplitude;
  const double b = scene.metric.radial_amplitude;
  const double G = scene.gamma;
  const double K = scene.initial.K;
  const double n0 = scene.initial.rho_ref;
  const double u0 = scene.initial.ux;
  const double k = 2.0 * std::numbers::pi;
  const auto alpha = [=](double x) { return 1.0 + a * std::sin(k * x); };
  const auto B = [=](double x) { return 1.0 + b * std::cos(k * x); };
  const auto enthalpy = [=](double n) { return 1.0 + G / (G - 1.0) * K * std::pow(n, G - 1.0); };
  const double C1 = alpha(0.0) * std::sqrt(B(0.0)) * n0 * u0;
  const double C2 = enthalpy(n0) * alpha(0.0) * std::sqrt(1.0 + B(0.0) * u0 * u0);
  const auto F = [=](double n, double x) {
    const double al = alpha(x);
    return enthalpy(n) * al * std::sqrt(1.0 + C1 * C1 / (al * al * n * n)) - C2;
  };
  // dF/dn changes sign once, at the local sonic density; find it by bisection on the slope
  // (for C1 = 0, F increases everywhere and the minimum is at n -> 0).
  const auto slope = [=](double n, double x) {
    const double dn = 1e-7 * n;
    return F(n + dn, x) - F(n - dn, x);
  };
  const auto sonic_density = [=](double x) {
    if (C1 == 0.0) return 0.0;
    double lo = 1e-12;
    double hi = 1e12;
    for (int it = 0; it < 200 && hi / lo > 1.0 + 1e-14; ++it) {
      const double mid = std::sqrt(lo * hi);
      if (slope(mid, x) < 0.0) {
        lo = mid;
      } else {
        hi = mid;
      }
    }
    return std::sqrt(lo * hi);
  };
  const double nc0 = sonic_density(0.0);
  const bool subsonic = n0 >= nc0;
  const auto density = [=](double x) {
    const double nc = sonic_density(x);
    // The root of F on the branch of n(0): a bracket [nc, big] or [tiny, nc], then bisection.
    double lo = subsonic ? std::max(nc, 1e-300) : 1e-300;
    double hi = subsonic ? 1e12 : nc;
    if (C1 != 0.0 && F(nc, x) > 0.0) {
      std::ostringstream msg;
      msg << scene.origin << ": initial.ux = " << u0
          << ": the stationary flow has no state at x = " << x
          << " (the Bernoulli function's minimum exceeds its constant: the flow would choke)";
      throw InputError(msg.str());
    }
    for (int it = 0; it < 400; ++it) {
      const double mid = 0.5 * (lo + hi);
      const double f = F(mid, x);
      if ((f > 0.0) == subsonic) {
        hi = mid;
      } else {
        lo = mid;
      }
      if (hi - lo <= 1e-16 * hi) break;
    }
    return 0.5 * (lo + hi);
  };
  const auto ux_at = [=](double x, double n) { return C1 / (alpha(x) * std::sqrt(B(x)) * n); };
  InitialProfile p;
  p.lab_density = [=](double x) {
    const double n = density(x);
    const double ux = ux_at(x, n);
    const double ut = std::sqrt(1.0 + B(x) * ux * ux) / alpha(x);
    return alpha(x) * std::sqrt(B(x)) * ut * n;  // N* = sqrt(-g) u^t n
  };
  p.pressure = [=](double x) { return K * std::pow(density(x), G); };
  p.velocity = [=](double x) {
    const double n = density(x);
    const double ux = ux_at(x, n);
    const double ut = std::sqrt(1.0 + B(x) * ux * ux) / alpha(x);
    return ux / ut;
  };
  p.lorentz = [=](double x) {
    const double n = density(x);
    const double ux = ux_at(x, n);
    return std::sqrt(1.0 + B(x) * ux * ux);  // W = alpha u^t
  };
  return p;
}

}  // namespace

InitialProfile make_metric_profile(const Scene& scene, const InitialProfile& flat) {
  if (scene.metric.type == "gauge_wave") return gauge_wave_profile(scene, flat);
  if (scene.metric.type == "static_lapse") return stationary_lapse_profile(scene);
  throw InputError(scene.origin + ": metric.type = '" + scene.metric.type +
                   "' has no initial profile for initial.type = '" + scene.initial.type + "'");
}

}  // namespace relsph::solver

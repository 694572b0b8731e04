#include "relsph/exact/michel.hpp"

#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>
#include <string>

#include "gsl_tools.hpp"
#include "relsph/exact/error.hpp"

namespace relsph::exact {

namespace {
// Multiplies x by factor until done(x) holds (at most 400 times).
template <class Done>
double expand(double x, double factor, Done done, const char* what) {
  for (int i = 0; i < 400; ++i) {
    if (done(x)) return x;
    x *= factor;
  }
  throw Error(std::string("Michel accretion: could not bracket the ") + what);
}
}  // namespace

MichelAccretion::MichelAccretion(double gamma, double sonic_radius, double K, double mass)
    : gamma_(gamma), r_c_(sonic_radius), K_(K), mass_(mass) {
  std::ostringstream msg;
  if (!(gamma > 1.0 && gamma <= 2.0)) {
    msg << "Michel accretion: Gamma must satisfy 1 < Gamma <= 2, got " << gamma;
  } else if (!(K > 0.0) || !std::isfinite(K)) {
    msg << "Michel accretion: the adiabat constant K must be positive, got " << K;
  } else if (!(mass > 0.0) || !std::isfinite(mass)) {
    msg << "Michel accretion: the mass M must be positive, got " << mass;
  } else {
    const double index = 1.0 / (gamma - 1.0);
    const double r_min = 0.5 * (index + 3.0) * mass;
    if (!(sonic_radius > r_min) || !std::isfinite(sonic_radius)) {
      msg << "Michel accretion: the sonic radius must exceed (N + 3) M / 2 = " << r_min
          << " for Gamma = " << gamma << " (T_c > 0), got " << sonic_radius;
    }
  }
  if (!msg.str().empty()) throw Error(msg.str());

  index_ = 1.0 / (gamma - 1.0);
  const double N = index_;
  const double uc2 = mass / (2.0 * sonic_radius);  // (71)
  u_c_ = std::sqrt(uc2);
  T_c_ = N / (N + 1.0) * uc2 / (1.0 - (N + 3.0) * uc2);          // (74)
  c1_ = std::pow(T_c_, N) * u_c_ * sonic_radius * sonic_radius;  // (68)
  const double zc = (N + 1.0) * T_c_;
  const double eps = 1.5 * mass / sonic_radius;
  c2_ = (1.0 + zc) * (1.0 + zc) * (1.0 - eps);  // (69)
  c2m1_ = zc * (2.0 + zc) - (1.0 + zc) * (1.0 + zc) * eps;
  // C2 = h_inf^2: the inflow starts from rest at infinity only if C2 > 1. For large r_c,
  // C2 - 1 ~ (2N - 3) M / (2 r_c), so Gamma > 5/3 (N < 3/2) has no such solution (Bondi's limit).
  if (!(c2m1_ > 0.0)) {
    std::ostringstream bad;
    bad << "Michel accretion: Gamma = " << gamma << " with sonic radius " << sonic_radius
        << " gives C2 = h_inf^2 = " << c2_ << " <= 1: the transonic flow does not reach infinity";
    throw Error(bad.str());
  }
}

double MichelAccretion::critical_density() const { return std::pow(T_c_ / K_, index_); }

double MichelAccretion::critical_sound_speed_squared() const {
  return mass_ / (2.0 * r_c_ - 3.0 * mass_);
}

double MichelAccretion::accretion_rate() const {
  return 4.0 * std::numbers::pi * c1_ / std::pow(K_, index_);
}

double MichelAccretion::bernoulli(double r, double T) const {
  // (h^2 - 1) + h^2 (u^2 - 2M/r) - (C2 - 1): the same F, without the cancellation of h^2 - C2
  // when h is close to 1.
  const double z = (index_ + 1.0) * T;
  const double h = 1.0 + z;
  const double u = c1_ / (r * r * std::pow(T, index_));
  return z * (2.0 + z) + h * h * (u * u - 2.0 * mass_ / r) - c2m1_;
}

double MichelAccretion::bernoulli_scale(double r, double T) const {
  const double h = 1.0 + (index_ + 1.0) * T;
  const double u = c1_ / (r * r * std::pow(T, index_));
  return h * h * (1.0 + 2.0 * mass_ / r + u * u) + c2_;
}

double MichelAccretion::bernoulli_residual(double r, double T) const {
  return bernoulli(r, T) / bernoulli_scale(r, T);
}

double MichelAccretion::separator(double r) const {
  // g(T) = z/(1 + z) - N u^2/(f + u^2) (the sign of dF/dT), which rises monotonically from -N
  // (T -> 0) to 1 (T -> infinity); its root is the minimum of F, where c_s^2 = v^2.
  const double f = 1.0 - 2.0 * mass_ / r;
  auto g = [&](double T) {
    const double z = (index_ + 1.0) * T;
    const double u = c1_ / (r * r * std::pow(T, index_));
    return z / (1.0 + z) - index_ * u * u / (f + u * u);
  };
  const double lo = expand(
      T_c_, 0.5, [&](double T) { return !(g(T) > 0.0); }, "sonic separator");
  const double hi = expand(
      T_c_, 2.0, [&](double T) { return !(g(T) < 0.0); }, "sonic separator");
  if (lo == hi) return lo;
  return detail::find_root(g, lo, hi, "Michel accretion: sonic separator");
}

MichelState MichelAccretion::state(double r, double T) const {
  MichelState s;
  const double N = index_;
  const double q = 2.0 * mass_ / r;
  const double f = 1.0 - q;
  s.r = r;
  s.T = T;
  s.n = std::pow(T / K_, N);
  s.P = s.n * T;
  s.h = 1.0 + (N + 1.0) * T;
  s.ur = -c1_ / (r * r * std::pow(T, N));
  const double u2 = s.ur * s.ur;
  const double root = std::sqrt(f + u2);
  s.u_t = -root;
  s.ut = f > 0.0 ? root / f : std::numeric_limits<double>::infinity();
  s.ut_ks = (1.0 + (1.0 + q) * u2) / (root - q * s.ur);
  s.cs2 = gamma_ * T / s.h;
  s.v2 = u2 / (f + u2);
  s.supersonic = s.v2 > s.cs2;
  return s;
}

MichelState MichelAccretion::at(double r) const {
  if (!(r > 0.0) || !std::isfinite(r)) {
    std::ostringstream msg;
    msg << "Michel accretion: the radius must be positive and finite, got " << r;
    throw Error(msg.str());
  }
  if (r == r_c_) return state(r, T_c_);
  auto F = [&](double T) { return bernoulli(r, T); };
  auto positive = [&](double T) { return F(T) > 0.0; };
  const double f = 1.0 - 2.0 * mass_ / r;
  double T = 0.0;
  bool degenerate = false;
  if (f > 0.0) {
    const double Ts = separator(r);
    if (!(F(Ts) < 0.0)) {
      // So close to r_c that the two roots merge in floating point: the double root.
      T = Ts;
      degenerate = true;
    } else if (r < r_c_) {  // supersonic: the root below the separator
      const double lo = expand(0.5 * Ts, 0.5, positive, "supersonic root");
      T = detail::find_root(F, lo, Ts, "Michel accretion: supersonic root");
    } else {  // subsonic: the root above it
      const double hi = expand(2.0 * Ts, 2.0, positive, "subsonic root");
      T = detail::find_root(F, Ts, hi, "Michel accretion: subsonic root");
    }
  } else {
    // Inside the horizon F falls monotonically from +infinity (T -> 0) to -C2 where
    // 1 - 2M/r + u^2 = 0, at T_max = (C1^2 / (-f r^4))^(1/2N): one (supersonic) root.
    double hi = T_c_;
    if (f < 0.0) {
      hi = std::pow(c1_ * c1_ / (-f * r * r * r * r), 0.5 / index_);
    } else {
      hi = expand(
          hi, 2.0, [&](double x) { return F(x) < 0.0; }, "root at the horizon");
    }
    const double lo = expand(0.5 * hi, 0.5, positive, "root inside the horizon");
    T = detail::find_root(F, lo, hi, "Michel accretion: root inside the horizon");
  }
  const MichelState s = state(r, T);
  std::ostringstream msg;
  if (!degenerate && f > 0.0 && s.supersonic != (r < r_c_)) {
    msg << "Michel accretion: the root at r = " << r << " is on the "
        << (s.supersonic ? "supersonic" : "subsonic") << " branch (v^2 = " << s.v2
        << ", c_s^2 = " << s.cs2 << "), not the transonic one";
  } else if (!(std::abs(bernoulli_residual(r, T)) <= 1e-13)) {
    msg << "Michel accretion: the Bernoulli residual at r = " << r << " is "
        << bernoulli_residual(r, T) << " relative, above 1e-13";
  }
  if (!msg.str().empty()) throw Error(msg.str());
  return s;
}

}  // namespace relsph::exact

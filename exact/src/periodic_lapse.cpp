#include "relsph/exact/periodic_lapse.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>
#include <string>

#include "gsl_tools.hpp"
#include "relsph/exact/error.hpp"

namespace relsph::exact {

namespace {
constexpr double kTwoPi = 2.0 * std::numbers::pi;

template <class Done>
double expand(double x, double factor, Done done, const char* what) {
  for (int i = 0; i < 400; ++i) {
    if (done(x)) return x;
    x *= factor;
  }
  throw Error(std::string("periodic lapse flow: could not bracket the ") + what);
}
}  // namespace

double LapseMetric::alpha(double x) const {
  return 1.0 + alpha_amplitude * std::sin(kTwoPi * x / period);
}
double LapseMetric::B(double x) const { return 1.0 + b_amplitude * std::cos(kTwoPi * x / period); }
double LapseMetric::dalpha_dx(double x) const {
  return alpha_amplitude * kTwoPi / period * std::cos(kTwoPi * x / period);
}
double LapseMetric::dB_dx(double x) const {
  return -b_amplitude * kTwoPi / period * std::sin(kTwoPi * x / period);
}
double LapseMetric::sqrt_minus_g(double x) const { return alpha(x) * std::sqrt(B(x)); }

double LapseFlowState::sqrt_minus_g() const { return alpha * std::sqrt(B); }

PeriodicLapseFlow::PeriodicLapseFlow(double gamma, double K, double n0, double u0,
                                     const LapseMetric& metric)
    : gamma_(gamma), K_(K), metric_(metric), n0_(n0) {
  std::ostringstream msg;
  if (!(gamma > 1.0 && gamma <= 2.0)) {
    msg << "periodic lapse flow: Gamma must satisfy 1 < Gamma <= 2, got " << gamma;
  } else if (!(K > 0.0) || !std::isfinite(K)) {
    msg << "periodic lapse flow: the adiabat constant K must be positive, got " << K;
  } else if (!(n0 > 0.0) || !std::isfinite(n0)) {
    msg << "periodic lapse flow: the density n(0) must be positive, got " << n0;
  } else if (!std::isfinite(u0)) {
    msg << "periodic lapse flow: the four-velocity u^x(0) must be finite, got " << u0;
  } else if (!(std::abs(metric.alpha_amplitude) < 1.0)) {
    msg << "periodic lapse flow: the lapse amplitude must satisfy |A_alpha| < 1, got "
        << metric.alpha_amplitude;
  } else if (!(std::abs(metric.b_amplitude) < 1.0)) {
    msg << "periodic lapse flow: the metric amplitude must satisfy |A_B| < 1, got "
        << metric.b_amplitude;
  } else if (!(metric.period > 0.0) || !std::isfinite(metric.period)) {
    msg << "periodic lapse flow: the period must be positive, got " << metric.period;
  }
  if (!msg.str().empty()) throw Error(msg.str());

  const double a0 = metric.alpha(0.0);
  const double b0 = metric.B(0.0);
  c1_ = a0 * std::sqrt(b0) * n0 * u0;
  c2_ = enthalpy(n0) * a0 * std::sqrt(1.0 + b0 * u0 * u0);
  if (u0 == 0.0) {
    branch_ = LapseBranch::Hydrostatic;
    // h = C2 / alpha must exceed 1 wherever alpha is largest.
    const double a_max = 1.0 + std::abs(metric.alpha_amplitude);
    if (!(c2_ > a_max)) {
      msg << "periodic lapse flow: the hydrostatic state h alpha = " << c2_
          << " needs h alpha > max alpha = " << a_max << " (n(0) = " << n0 << " is too cold)";
      throw Error(msg.str());
    }
    return;
  }
  const LapseFlowState s0 = state(0.0, n0);
  if (s0.v2() == s0.cs2) {
    msg << "periodic lapse flow: the flow is exactly sonic at x = 0 (u^x(0) = " << u0
        << "); the branch is undefined";
    throw Error(msg.str());
  }
  branch_ = s0.v2() < s0.cs2 ? LapseBranch::Subsonic : LapseBranch::Supersonic;

  // The flow exists iff F(n_s(x); x) < 0 for every x: find the largest minimum over one period
  // on a grid, then refine it by golden-section search.
  auto fmin = [&](double x) { return bernoulli(x, sonic_density(x)); };
  constexpr int kGrid = 256;
  const double L = metric.period;
  int i_max = 0;
  double f_max = fmin(0.0);
  for (int i = 1; i < kGrid; ++i) {
    const double f = fmin(L * i / kGrid);
    if (f > f_max) {
      f_max = f;
      i_max = i;
    }
  }
  double a = L * (i_max - 1) / kGrid;
  double b = L * (i_max + 1) / kGrid;
  const double g = 0.5 * (std::sqrt(5.0) - 1.0);
  for (int it = 0; it < 100 && b - a > 1e-12 * L; ++it) {
    const double c = b - g * (b - a);
    const double d = a + g * (b - a);
    if (fmin(c) > fmin(d)) {
      b = d;
    } else {
      a = c;
    }
  }
  const double x_worst = 0.5 * (a + b);
  f_max = std::max(f_max, fmin(x_worst));
  if (!(f_max < 0.0)) {
    msg << "periodic lapse flow: no stationary flow with n(0) = " << n0 << ", u^x(0) = " << u0
        << " exists: at x = " << x_worst << " even the sonic density gives h alpha sqrt(1 + "
        << "B u^2) above C2 = " << c2_ << " (the flow chokes)";
    throw Error(msg.str());
  }
}

double PeriodicLapseFlow::enthalpy(double n) const {
  return 1.0 + gamma_ / (gamma_ - 1.0) * K_ * std::pow(n, gamma_ - 1.0);
}

double PeriodicLapseFlow::bernoulli(double x, double n) const {
  const double a = metric_.alpha(x);
  const double w = c1_ / n;  // alpha sqrt(B) u^x
  return enthalpy(n) * std::sqrt(a * a + w * w) - c2_;
}

double PeriodicLapseFlow::bernoulli_residual(double x, double n) const {
  return bernoulli(x, n) / c2_;
}

double PeriodicLapseFlow::sonic_density(double x) const {
  if (branch_ == LapseBranch::Hydrostatic) {
    throw Error("periodic lapse flow: the hydrostatic state has no sonic density");
  }
  // g(n) = c_s^2(n) - v^2(n) rises monotonically with n (c_s^2 up, v^2 down): its root is the
  // minimum of F.
  const double a = metric_.alpha(x);
  auto g = [&](double n) {
    const double w2 = c1_ * c1_ / (a * a * n * n);
    const double k = gamma_ * K_ * std::pow(n, gamma_ - 1.0);
    return k / (1.0 + k / (gamma_ - 1.0)) - w2 / (1.0 + w2);
  };
  const double lo = expand(
      n0_, 0.5, [&](double n) { return !(g(n) > 0.0); }, "sonic density");
  const double hi = expand(
      n0_, 2.0, [&](double n) { return !(g(n) < 0.0); }, "sonic density");
  if (lo == hi) return lo;
  return detail::find_root(g, lo, hi, "periodic lapse flow: sonic density");
}

double PeriodicLapseFlow::density(double x) const {
  if (branch_ == LapseBranch::Hydrostatic) {
    // Tolman: h alpha = C2.
    const double z = c2_ / metric_.alpha(x) - 1.0;
    return std::pow(z * (gamma_ - 1.0) / (gamma_ * K_), 1.0 / (gamma_ - 1.0));
  }
  auto F = [&](double n) { return bernoulli(x, n); };
  auto positive = [&](double n) { return F(n) > 0.0; };
  const double ns = sonic_density(x);
  if (!(F(ns) < 0.0)) {
    std::ostringstream msg;
    msg << "periodic lapse flow: no " << (branch_ == LapseBranch::Subsonic ? "sub" : "super")
        << "sonic root at x = " << x << " (F(n_s) = " << F(ns) << " >= 0)";
    throw Error(msg.str());
  }
  if (branch_ == LapseBranch::Subsonic) {
    const double hi = expand(2.0 * ns, 2.0, positive, "subsonic root");
    return detail::find_root(F, ns, hi, "periodic lapse flow: subsonic root");
  }
  const double lo = expand(0.5 * ns, 0.5, positive, "supersonic root");
  return detail::find_root(F, lo, ns, "periodic lapse flow: supersonic root");
}

LapseFlowState PeriodicLapseFlow::state(double x, double n) const {
  LapseFlowState s;
  s.x = x;
  s.n = n;
  s.P = K_ * std::pow(n, gamma_);
  s.h = enthalpy(n);
  s.alpha = metric_.alpha(x);
  s.B = metric_.B(x);
  s.ux = c1_ / (s.alpha * std::sqrt(s.B) * n);
  s.ut = std::sqrt(1.0 + s.B * s.ux * s.ux) / s.alpha;
  s.cs2 = gamma_ * s.P / (n * s.h);
  return s;
}

LapseFlowState PeriodicLapseFlow::at(double x) const {
  if (!std::isfinite(x)) throw Error("periodic lapse flow: x must be finite");
  const LapseFlowState s = state(x, density(x));
  std::ostringstream msg;
  if (branch_ != LapseBranch::Hydrostatic &&
      (s.v2() < s.cs2) != (branch_ == LapseBranch::Subsonic)) {
    msg << "periodic lapse flow: the root at x = " << x << " left the "
        << (branch_ == LapseBranch::Subsonic ? "subsonic" : "supersonic") << " branch";
  } else if (!(std::abs(bernoulli(x, s.n)) <= 1e-13 * c2_)) {
    msg << "periodic lapse flow: the Bernoulli residual at x = " << x << " is "
        << bernoulli(x, s.n) / c2_ << " relative, above 1e-13";
  }
  if (!msg.str().empty()) throw Error(msg.str());
  return s;
}

}  // namespace relsph::exact

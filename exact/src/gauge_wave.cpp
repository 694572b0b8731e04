#include "relsph/exact/gauge_wave.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>
#include <utility>

#include "gsl_tools.hpp"
#include "relsph/exact/advection.hpp"
#include "relsph/exact/error.hpp"

namespace relsph::exact {

namespace {
constexpr double kTwoPi = 2.0 * std::numbers::pi;
}

GaugeWave::GaugeWave(double amplitude, double wavelength)
    : amplitude_(amplitude), wavelength_(wavelength) {
  std::ostringstream msg;
  if (!(std::abs(amplitude) < 1.0)) {
    msg << "gauge wave: the amplitude must satisfy |A| < 1 (H > 0), got " << amplitude;
  } else if (!(wavelength > 0.0) || !std::isfinite(wavelength)) {
    msg << "gauge wave: the wavelength d must be positive, got " << wavelength;
  }
  if (!msg.str().empty()) throw Error(msg.str());
}

double GaugeWave::H(double t, double x) const {
  return 1.0 - amplitude_ * std::sin(kTwoPi * (x - t) / wavelength_);
}

double GaugeWave::dH_dx(double t, double x) const {
  return -kTwoPi * amplitude_ / wavelength_ * std::cos(kTwoPi * (x - t) / wavelength_);
}

double GaugeWave::F(double u) const {
  // u + (A d / 2 pi)(1 - cos(2 pi u / d)) with 1 - cos w = 2 sin^2(w / 2), no cancellation.
  const double s = std::sin(0.5 * kTwoPi * u / wavelength_);
  return u + amplitude_ * wavelength_ / kTwoPi * 2.0 * s * s;
}

double GaugeWave::F_inverse(double U) const {
  if (!std::isfinite(U)) throw Error("gauge wave: F_inverse needs a finite argument");
  // 0 <= (F(u) - u) / A <= d / pi, so u lies within |A| d / pi of U.
  const double width = std::abs(amplitude_) * wavelength_ / std::numbers::pi;
  if (width == 0.0) return U;
  const double scale = std::max(std::abs(U), wavelength_);
  double u = detail::find_root([&](double v) { return F(v) - U; }, U - width, U + width,
                               "gauge wave: inverse of F", 4e-16, 1e-16 * scale);
  // One Newton step (F' = H(u) >= 1 - |A|) removes the bracket's last ulps.
  u -= (F(u) - U) / (1.0 + amplitude_ * std::sin(kTwoPi * u / wavelength_));
  return u;
}

GaugeWave::Event GaugeWave::to_minkowski(double t, double x) const {
  const double f = F(t - x);
  return {0.5 * (f + t + x), 0.5 * (t + x - f)};
}

GaugeWave::Event GaugeWave::from_minkowski(double T, double X) const {
  // t + x = T + X and t - x = F^{-1}(T - X).
  const double u = F_inverse(T - X);
  const double v = T + X;
  return {0.5 * (v + u), 0.5 * (v - u)};
}

GaugeWave::Vector GaugeWave::velocity_from_minkowski(double t, double x, double uT_minus_uX,
                                                     double uT_plus_uX) const {
  const double minus = uT_minus_uX / H(t, x);  // u^t - u^x
  return {0.5 * (uT_plus_uX + minus), 0.5 * (uT_plus_uX - minus)};
}

GaugeWave::Vector GaugeWave::velocity_to_minkowski(double t, double x, double ut, double ux) const {
  const double minus = H(t, x) * (ut - ux);  // u^T - u^X
  const double plus = ut + ux;
  return {0.5 * (plus + minus), 0.5 * (plus - minus)};
}

GaugeWaveSolution::GaugeWaveSolution(const GaugeWave& wave, FlatSolution flat,
                                     std::shared_ptr<const Eos> eos)
    : wave_(wave), flat_(std::move(flat)), eos_(std::move(eos)) {
  if (!flat_) throw Error("gauge-wave solution: the flat-space solution is empty");
  if (!eos_) throw Error("gauge-wave solution: the equation of state is null");
}

GaugeWaveSolution GaugeWaveSolution::sine(const GaugeWave& wave, double n_mean, double n_amplitude,
                                          double P, double V, double gamma) {
  const Advection adv = Advection::sine(n_mean, n_amplitude, P, V, 0.0, 1.0);
  return GaugeWaveSolution(
      wave, [adv](double T, double X) { return adv.at(X, T); }, std::make_shared<IdealGas>(gamma));
}

GaugeWaveState GaugeWaveSolution::at(double t, double x) const {
  const GaugeWave::Event m = wave_.to_minkowski(t, x);
  const SampledState s = flat_(m.t, m.x);
  // u^T -+ u^X = W (1 -+ v) with W^2 (1 - v)(1 + v) = 1 + (W v_t)^2: the smaller of the two
  // from the larger, without cancellation.
  const double uy = s.W * s.vt;
  double minus = s.W * (1.0 - s.vx);
  double plus = s.W * (1.0 + s.vx);
  if (s.vx > 0.0) {
    minus = (1.0 + uy * uy) / plus;
  } else if (s.vx < 0.0) {
    plus = (1.0 + uy * uy) / minus;
  }
  const GaugeWave::Vector u = wave_.velocity_from_minkowski(t, x, minus, plus);
  GaugeWaveState g;
  g.t = t;
  g.x = x;
  g.T = m.t;
  g.X = m.x;
  g.n = s.rho;
  g.P = s.p;
  g.h = eos_->enthalpy(s.rho, s.p);
  g.H = wave_.H(t, x);
  g.ut = u.time;
  g.ux = u.space;
  g.uy = uy;
  return g;
}

}  // namespace relsph::exact

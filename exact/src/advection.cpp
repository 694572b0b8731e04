#include "relsph/exact/advection.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>

#include "gsl_tools.hpp"

namespace relsph::exact {

Advection::Advection(Profile rho0, double p, double v, double xmin, double xmax,
                     std::vector<double> jumps)
    : rho0_(std::move(rho0)), p_(p), v_(v), xmin_(xmin), xmax_(xmax), jumps_(std::move(jumps)) {
  std::ostringstream msg;
  if (!rho0_) {
    msg << "advection: no density profile given";
  } else if (!(std::abs(v) < 1.0)) {
    msg << "advection: |v| must be < 1, got " << v;
  } else if (!(p >= 0.0)) {
    msg << "advection: pressure must be non-negative, got " << p;
  } else if (!(xmax > xmin)) {
    msg << "advection: needs xmax > xmin";
  }
  if (!msg.str().empty()) throw Error(msg.str());
  w_ = 1.0 / std::sqrt((1.0 - v) * (1.0 + v));
}

Advection Advection::sine(double rho_mean, double amplitude, double p, double v, double xmin,
                          double xmax) {
  if (!(std::abs(amplitude) < rho_mean)) {
    throw Error("advection: the sine amplitude must be smaller than the mean density");
  }
  const double k = 2.0 * std::numbers::pi / (xmax - xmin);
  return Advection([=](double x) { return rho_mean + amplitude * std::sin(k * (x - xmin)); }, p, v,
                   xmin, xmax);
}

Advection Advection::square(double rho_in, double rho_out, double x_lo, double x_hi, double p,
                            double v, double xmin, double xmax) {
  if (!(rho_in > 0.0) || !(rho_out > 0.0)) throw Error("advection: densities must be positive");
  return Advection([=](double x) { return (x >= x_lo && x < x_hi) ? rho_in : rho_out; }, p, v, xmin,
                   xmax, {x_lo, x_hi});
}

double Advection::wrap(double x) const {
  const double len = xmax_ - xmin_;
  double y = std::fmod(x - xmin_, len);
  if (y < 0.0) y += len;
  return xmin_ + y;
}

SampledState Advection::at(double x, double t) const {
  SampledState s;
  s.rho = rho0_(wrap(x - v_ * t));
  s.p = p_;
  s.vx = v_;
  s.W = w_;
  return s;
}

SampledState Advection::cell_average(double x_l, double x_r, double t) const {
  if (!(x_r > x_l)) throw Error("advection: cell average needs x_r > x_l");
  // Integrate the initial profile over the pre-image [x_l - v t, x_r - v t], split at every
  // periodic image of a jump.
  const double a = x_l - v_ * t;
  const double b = x_r - v_ * t;
  const double len = xmax_ - xmin_;
  std::vector<double> cuts{a, b};
  for (double j : jumps_) {
    const double first = j + std::ceil((a - j) / len) * len;
    for (double c = first; c < b; c += len) {
      if (c > a) cuts.push_back(c);
    }
  }
  std::sort(cuts.begin(), cuts.end());
  double sum = 0.0;
  for (std::size_t i = 0; i + 1 < cuts.size(); ++i) {
    const double lo = cuts[i];
    const double hi = cuts[i + 1];
    if (hi <= lo) continue;
    sum += detail::integrate([&](double y) { return rho0_(wrap(y)); }, lo, hi,
                             "advection cell average", 1e-12);
  }
  SampledState s = at(0.5 * (x_l + x_r), t);
  s.rho = sum / (x_r - x_l);
  return s;
}

}  // namespace relsph::exact

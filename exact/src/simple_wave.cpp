#include "relsph/exact/simple_wave.hpp"

#include <gsl/gsl_deriv.h>
#include <gsl/gsl_min.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>

#include "gsl_tools.hpp"

namespace relsph::exact {

SimpleWave::SimpleWave(std::shared_ptr<const Eos> eos, double rho_ref, double p_ref, double v_ref,
                       ProfileKind kind, Profile profile, SimpleWaveDomain domain)
    : eos_(std::move(eos)),
      rho_ref_(rho_ref),
      p_ref_(p_ref),
      kind_(kind),
      profile_(std::move(profile)),
      domain_(domain) {
  if (!eos_) throw Error("simple wave: no EOS given");
  if (!profile_) throw Error("simple wave: no initial profile given");
  if (!(rho_ref > 0.0) || !(p_ref > 0.0)) {
    std::ostringstream msg;
    msg << "simple wave: reference density and pressure must be positive, got rho = " << rho_ref
        << ", p = " << p_ref;
    throw Error(msg.str());
  }
  if (!(std::abs(v_ref) < 1.0)) {
    std::ostringstream msg;
    msg << "simple wave: reference velocity must satisfy |v| < 1, got " << v_ref;
    throw Error(msg.str());
  }
  if (!(domain.xmax > domain.xmin)) throw Error("simple wave: domain needs xmax > xmin");
  j_minus_ = std::atanh(v_ref) - eos_->riemann_invariant_integral(rho_ref, p_ref);
  compute_breaking_time();
}

SimpleWave SimpleWave::from_velocity(std::shared_ptr<const Eos> eos, double rho_ref, double p_ref,
                                     double v_ref, Profile v0, SimpleWaveDomain domain) {
  return SimpleWave(std::move(eos), rho_ref, p_ref, v_ref, ProfileKind::Velocity, std::move(v0),
                    domain);
}

SimpleWave SimpleWave::from_density(std::shared_ptr<const Eos> eos, double rho_ref, double p_ref,
                                    double v_ref, Profile rho0, SimpleWaveDomain domain) {
  return SimpleWave(std::move(eos), rho_ref, p_ref, v_ref, ProfileKind::Density, std::move(rho0),
                    domain);
}

SimpleWave SimpleWave::isentropic_pulse(double gamma, const IsentropicPulse& pulse) {
  if (!(pulse.L > 0.0) || !(pulse.K > 0.0) || !(pulse.rho_ref > 0.0) || !(pulse.alpha > -1.0)) {
    throw Error("isentropic pulse: needs L > 0, K > 0, rho_ref > 0 and alpha > -1");
  }
  const auto rho0 = [pulse](double x) {
    const double q = x / pulse.L;
    if (std::abs(q) >= 1.0) return pulse.rho_ref;
    const double f = std::pow(q * q - 1.0, 4);
    return pulse.rho_ref * (1.0 + pulse.alpha * f);
  };
  return from_density(std::make_shared<IdealGas>(gamma), pulse.rho_ref,
                      pulse.K * std::pow(pulse.rho_ref, gamma), 0.0, rho0,
                      SimpleWaveDomain{false, -pulse.L, pulse.L});
}

SimpleWave SimpleWave::periodic_velocity_bump(double gamma, double rho_ref, double p_ref,
                                              double v_max, double xmin, double xmax) {
  if (!(std::abs(v_max) < 1.0)) throw Error("simple wave: the bump needs |v_max| < 1");
  const double len = xmax - xmin;
  const auto v0 = [=](double x) {
    const double s = std::sin(std::numbers::pi * (x - xmin) / len);
    return v_max * s * s;
  };
  return from_velocity(std::make_shared<IdealGas>(gamma), rho_ref, p_ref, 0.0, v0,
                       SimpleWaveDomain{true, xmin, xmax});
}

FlowState SimpleWave::state_with_invariant(double value, double rapidity) const {
  if (!(value > 0.0)) {
    std::ostringstream msg;
    msg << "simple wave: the profile needs I = artanh(v) - J- = " << value
        << " <= 0 (the flow would be a vacuum)";
    throw Error(msg.str());
  }
  const double p = eos_->isentrope_pressure_with_invariant(rho_ref_, p_ref_, value);
  return FlowState{eos_->isentrope_density(rho_ref_, p_ref_, p), p, rapidity, 0.0};
}

double SimpleWave::wrap(double x) const {
  if (!domain_.periodic) return x;
  const double len = domain_.xmax - domain_.xmin;
  double y = std::fmod(x - domain_.xmin, len);
  if (y < 0.0) y += len;
  return domain_.xmin + y;
}

FlowState SimpleWave::initial(double x0) const {
  const double x = wrap(x0);
  const double value = profile_(x);
  if (!std::isfinite(value)) throw Error("simple wave: the initial profile is not finite");
  if (kind_ == ProfileKind::Velocity) {
    if (!(std::abs(value) < 1.0)) {
      std::ostringstream msg;
      msg << "simple wave: velocity profile gives |v| = " << std::abs(value)
          << " >= 1 at x = " << x;
      throw Error(msg.str());
    }
    const double phi = std::atanh(value);
    return state_with_invariant(phi - j_minus_, phi);
  }
  if (!(value > 0.0)) {
    std::ostringstream msg;
    msg << "simple wave: density profile gives rho = " << value << " <= 0 at x = " << x;
    throw Error(msg.str());
  }
  const double p = eos_->isentrope_pressure(rho_ref_, p_ref_, value);
  const double phi = j_minus_ + eos_->riemann_invariant_integral(value, p);
  return FlowState{value, p, phi, 0.0};
}

double SimpleWave::characteristic_speed(double x0) const {
  const FlowState s = initial(x0);
  return std::tanh(s.rapidity + std::atanh(eos_->sound_speed(s.rho, s.p)));
}

double SimpleWave::characteristic_slope(double x0) const {
  gsl_function fn;
  fn.function = [](double x, void* self) {
    return static_cast<const SimpleWave*>(self)->characteristic_speed(x);
  };
  fn.params = const_cast<SimpleWave*>(this);
  double result = 0.0;
  double abserr = 0.0;
  detail::install_gsl_error_policy();
  gsl_deriv_central(&fn, x0, 1e-4 * (domain_.xmax - domain_.xmin), &result, &abserr);
  return result;
}

// t_break = -1 / min d(lambda+)/d(x0): a scan of the profile, then Brent minimisation (GSL)
// around the smallest sample.
void SimpleWave::compute_breaking_time() {
  const int samples = 2000;
  const double a = domain_.xmin;
  const double dx = (domain_.xmax - domain_.xmin) / samples;
  int best = 0;
  double best_slope = std::numeric_limits<double>::infinity();
  for (int i = 0; i <= samples; ++i) {
    const double slope = characteristic_slope(a + i * dx);
    if (slope < best_slope) {
      best_slope = slope;
      best = i;
    }
  }
  double x_lo = a + std::max(best - 1, 0) * dx;
  double x_hi = a + std::min(best + 1, samples) * dx;
  double x_mid = a + best * dx;
  if (best > 0 && best < samples) {
    gsl_function fn;
    fn.function = [](double x, void* self) {
      return static_cast<const SimpleWave*>(self)->characteristic_slope(x);
    };
    fn.params = this;
    std::unique_ptr<gsl_min_fminimizer, decltype(&gsl_min_fminimizer_free)> m(
        gsl_min_fminimizer_alloc(gsl_min_fminimizer_brent), &gsl_min_fminimizer_free);
    if (gsl_min_fminimizer_set(m.get(), &fn, x_mid, x_lo, x_hi) == GSL_SUCCESS) {
      for (int it = 0; it < 100; ++it) {
        if (gsl_min_fminimizer_iterate(m.get()) != GSL_SUCCESS) break;
        x_lo = gsl_min_fminimizer_x_lower(m.get());
        x_hi = gsl_min_fminimizer_x_upper(m.get());
        if (gsl_min_test_interval(x_lo, x_hi, 1e-12 * (domain_.xmax - domain_.xmin), 0.0) ==
            GSL_SUCCESS) {
          break;
        }
      }
      best_slope = std::min(best_slope, gsl_min_fminimizer_f_minimum(m.get()));
    }
  }
  t_break_ = best_slope < 0.0 ? -1.0 / best_slope : std::numeric_limits<double>::infinity();
}

double SimpleWave::foot_point(double x, double t) const {
  if (t == 0.0) return x;
  // x0 + lambda(x0) t is increasing in x0 before breaking, and |lambda| < 1 brackets the root.
  const auto g = [&](double x0) { return x0 + characteristic_speed(x0) * t - x; };
  return detail::find_root(g, x - t, x + t, "simple-wave characteristic foot", 0.0,
                           1e-15 * std::max(1.0, std::abs(x)));
}

SampledState SimpleWave::at(double x, double t) const {
  if (!(t >= 0.0)) throw Error("simple wave: time must be non-negative");
  if (t >= t_break_) {
    std::ostringstream msg;
    msg << "simple wave: t = " << t << " is at or after the breaking time t_break = " << t_break_
        << "; the characteristic solution is multivalued there";
    throw Error(msg.str());
  }
  return SampledState::from_flow(initial(foot_point(x, t)));
}

SampledState SimpleWave::cell_average(double x_l, double x_r, double t) const {
  if (!(x_r > x_l)) throw Error("simple wave: cell average needs x_r > x_l");
  SampledState out;
  double* fields[5] = {&out.rho, &out.p, &out.vx, &out.W, nullptr};
  for (int f = 0; f < 4; ++f) {
    const auto value = [&](double x) {
      const SampledState s = at(x, t);
      const double v[4] = {s.rho, s.p, s.vx, s.W};
      return v[f];
    };
    *fields[f] =
        detail::integrate(value, x_l, x_r, "simple-wave cell average", 1e-11) / (x_r - x_l);
  }
  out.vt = 0.0;
  return out;
}

}  // namespace relsph::exact

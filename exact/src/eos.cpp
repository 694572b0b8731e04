#include "relsph/exact/eos.hpp"

#include <cmath>
#include <functional>
#include <sstream>

#include "gsl_tools.hpp"

namespace relsph::exact {

namespace {
void require_positive(double value, const char* what, const char* where) {
  if (!(value > 0.0) || !std::isfinite(value)) {
    std::ostringstream msg;
    msg << where << ": " << what << " must be positive and finite, got " << value;
    throw Error(msg.str());
  }
}
}  // namespace

double Eos::sound_speed(double rho, double p) const {
  return std::sqrt(sound_speed_squared(rho, p));
}

double Eos::isentrope_density(double rho0, double p0, double p) const {
  return isentrope_density_numerical(rho0, p0, p);
}
double Eos::riemann_invariant_integral(double rho, double p) const {
  return riemann_invariant_integral_numerical(rho, p);
}
double Eos::isentrope_pressure(double rho0, double p0, double rho) const {
  return isentrope_pressure_numerical(rho0, p0, rho);
}
double Eos::isentrope_pressure_with_invariant(double rho0, double p0, double invariant) const {
  return isentrope_pressure_with_invariant_numerical(rho0, p0, invariant);
}

namespace {
// Root in s = ln p of an increasing function g(p) - target, widening a bracket around ln p0
// by e^2 at a time (bounded).
double solve_increasing_in_log_pressure(const std::function<double(double)>& g, double target,
                                        double p0, const std::string& what) {
  const auto f = [&](double lp) { return g(std::exp(lp)) - target; };
  double lo = std::log(p0) - 1.0;
  double hi = std::log(p0) + 1.0;
  for (int i = 0; i < 400 && f(lo) > 0.0; ++i) lo -= 2.0;
  for (int i = 0; i < 400 && f(hi) < 0.0; ++i) hi += 2.0;
  return std::exp(detail::find_root(f, lo, hi, what, 0.0, 1e-15));
}
}  // namespace

double Eos::isentrope_pressure_numerical(double rho0, double p0, double rho) const {
  require_positive(rho, "density", "isentrope pressure");
  return solve_increasing_in_log_pressure(
      [&](double p) { return std::log(isentrope_density(rho0, p0, p)); }, std::log(rho), p0,
      "isentrope pressure");
}

double Eos::isentrope_pressure_with_invariant_numerical(double rho0, double p0,
                                                        double invariant) const {
  require_positive(invariant, "Riemann-invariant integral", "isentrope pressure");
  return solve_increasing_in_log_pressure(
      [&](double p) { return riemann_invariant_integral(isentrope_density(rho0, p0, p), p); },
      invariant, p0, "isentrope pressure from the Riemann invariant");
}

double Eos::taub_enthalpy_excess(double rho_a, double p_a, double p_b) const {
  return taub_enthalpy_excess_numerical(rho_a, p_a, p_b);
}

// d ln(rho)/d ln(p) = p / (rho h c_s^2) along an isentrope, integrated in s = ln p.
double Eos::isentrope_density_numerical(double rho0, double p0, double p) const {
  require_positive(rho0, "density", "isentrope");
  require_positive(p0, "pressure", "isentrope");
  if (p == 0.0) return 0.0;
  require_positive(p, "pressure", "isentrope");
  if (p == p0) return rho0;
  double y[1] = {std::log(rho0)};
  const auto rhs = [this](double s, const double* yy, double* dy) {
    const double pp = std::exp(s);
    const double rho = std::exp(yy[0]);
    dy[0] = pp / (rho * enthalpy(rho, pp) * sound_speed_squared(rho, pp));
  };
  detail::integrate_ode(rhs, 1, std::log(p0), std::log(p), y, "isentrope density");
  return std::exp(y[0]);
}

// I = ∫ c_s d ln(rho) = ∫ p/(rho h c_s) d ln(p), integrated down the isentrope until c_s < 1e-6;
// the remaining tail is the non-relativistic polytrope value 2 c_s/(Gamma_eff - 1), whose
// error is O(c_s^3) ~ 1e-18.
double Eos::riemann_invariant_integral_numerical(double rho, double p) const {
  require_positive(rho, "density", "Riemann invariant");
  if (p == 0.0) return 0.0;
  require_positive(p, "pressure", "Riemann invariant");
  double y[2] = {std::log(rho), 0.0};
  const auto rhs = [this](double s, const double* yy, double* dy) {
    const double pp = std::exp(s);
    const double r = std::exp(yy[0]);
    const double h = enthalpy(r, pp);
    const double cs2 = sound_speed_squared(r, pp);
    dy[0] = pp / (r * h * cs2);
    dy[1] = pp / (r * h * std::sqrt(cs2));
  };
  double s = std::log(p);
  for (int chunk = 0; chunk < 2000; ++chunk) {
    const double pp = std::exp(s);
    const double r = std::exp(y[0]);
    const double cs2 = sound_speed_squared(r, pp);
    const double cs = std::sqrt(cs2);
    if (cs < 1e-6) {
      const double gamma_eff = r * enthalpy(r, pp) * cs2 / pp;
      return -y[1] + 2.0 * cs / (gamma_eff - 1.0);
    }
    detail::integrate_ode(rhs, 2, s, s - 2.0, y, "Riemann invariant integral", 1e-14);
    s -= 2.0;
  }
  throw Error("Riemann invariant integral: sound speed did not decay along the isentrope");
}

// Root of T(z_b) = (z_b - z_a)(2 + z_a + z_b) - (h_b/rho_b + h_a/rho_a)(p_b - p_a),
// rho_b = rho(z_b, p_b); T(z_a) < 0 and T grows like h_b^2 (1 - dp/(4 p_b)) > 0.
double Eos::taub_enthalpy_excess_numerical(double rho_a, double p_a, double p_b) const {
  require_positive(rho_a, "density", "Taub adiabat");
  if (!(p_b > p_a) || p_a < 0.0) {
    throw Error("Taub adiabat: needs p_b > p_a >= 0");
  }
  const double z_a = enthalpy_excess(rho_a, p_a);
  const double dp = p_b - p_a;
  const auto taub = [&](double z_b) {
    const double rho_b = density_from_enthalpy_excess(z_b, p_b);
    return (z_b - z_a) * (2.0 + z_a + z_b) - ((1.0 + z_b) / rho_b + (1.0 + z_a) / rho_a) * dp;
  };
  double lo = z_a;
  double hi = std::max(2.0 * z_a, dp / rho_a);
  int expansions = 0;
  while (taub(hi) < 0.0) {
    lo = hi;
    hi *= 2.0;
    if (++expansions > 2000) throw Error("Taub adiabat: could not bracket the post-shock enthalpy");
  }
  return detail::find_root(taub, lo, hi, "Taub adiabat");
}

// ---------------------------------------------------------------------------------------------
IdealGas::IdealGas(double gamma) : gamma_(gamma) {
  if (!(gamma > 1.0 && gamma <= 2.0)) {
    std::ostringstream msg;
    msg << "ideal gas: Gamma must satisfy 1 < Gamma <= 2, got " << gamma;
    throw Error(msg.str());
  }
}

std::string IdealGas::name() const {
  std::ostringstream s;
  s << "ideal gas (Gamma = " << gamma_ << ")";
  return s.str();
}

double IdealGas::enthalpy_excess(double rho, double p) const {
  return gamma_ / (gamma_ - 1.0) * p / rho;
}
double IdealGas::internal_energy(double rho, double p) const { return p / ((gamma_ - 1.0) * rho); }
double IdealGas::sound_speed_squared(double rho, double p) const {
  return gamma_ * p / (rho * enthalpy(rho, p));
}
double IdealGas::density_from_enthalpy_excess(double z, double p) const {
  return gamma_ * p / ((gamma_ - 1.0) * z);
}
double IdealGas::isentrope_density(double rho0, double p0, double p) const {
  require_positive(rho0, "density", "isentrope");
  require_positive(p0, "pressure", "isentrope");
  if (p < 0.0) throw Error("isentrope: negative pressure");
  return rho0 * std::pow(p / p0, 1.0 / gamma_);
}
double IdealGas::isentrope_pressure(double rho0, double p0, double rho) const {
  require_positive(rho0, "density", "isentrope");
  if (rho < 0.0) throw Error("isentrope: negative density");
  return p0 * std::pow(rho / rho0, gamma_);
}
double IdealGas::isentrope_pressure_with_invariant(double rho0, double p0, double invariant) const {
  require_positive(invariant, "Riemann-invariant integral", "isentrope pressure");
  const double s = std::sqrt(gamma_ - 1.0);
  const double cs = s * std::tanh(0.5 * s * invariant);
  const double cs2 = cs * cs;
  const double theta = cs2 * (gamma_ - 1.0) / (gamma_ * (gamma_ - 1.0 - cs2));  // p / rho
  // p / rho = K rho^(Gamma-1) with K = p0 / rho0^Gamma.
  const double rho = rho0 * std::pow(theta * rho0 / p0, 1.0 / (gamma_ - 1.0));
  return theta * rho;
}
double IdealGas::riemann_invariant_integral(double rho, double p) const {
  const double s = std::sqrt(gamma_ - 1.0);
  return 2.0 / s * std::atanh(sound_speed(rho, p) / s);
}
// h_b^2 (1 - k) + k h_b - c = 0 with k = (Gamma-1)(p_b-p_a)/(Gamma p_b), c = h_a^2 + h_a [p]/rho_a
// becomes, for z_b = h_b - 1, (1-k) z^2 + (2-k) z - (c-1) = 0, whose positive root is taken in
// the form 2(c-1) / ((2-k) + sqrt((2-k)^2 + 4 (1-k)(c-1))), with c - 1 = z_a (2 + z_a) + h_a
// [p]/rho_a.
double IdealGas::taub_enthalpy_excess(double rho_a, double p_a, double p_b) const {
  if (!(p_b > p_a) || p_a < 0.0) throw Error("Taub adiabat: needs p_b > p_a >= 0");
  const double z_a = enthalpy_excess(rho_a, p_a);
  const double dp = p_b - p_a;
  const double k = (gamma_ - 1.0) * dp / (gamma_ * p_b);
  const double one_minus_k = (p_b + (gamma_ - 1.0) * p_a) / (gamma_ * p_b);
  const double c_minus_1 = z_a * (2.0 + z_a) + (1.0 + z_a) * dp / rho_a;
  const double b = 2.0 - k;
  return 2.0 * c_minus_1 / (b + std::sqrt(b * b + 4.0 * one_minus_k * c_minus_1));
}

// ---------------------------------------------------------------------------------------------
std::string TaubMathews::name() const { return "Taub-Mathews"; }

// z = 5/2 Θ + (sqrt(9/4 Θ² + 1) - 1).
double TaubMathews::enthalpy_excess(double rho, double p) const {
  const double theta = p / rho;
  const double q = 2.25 * theta * theta;
  return 2.5 * theta + q / (std::sqrt(q + 1.0) + 1.0);
}
// eps = h - 1 - Θ = 3/2 Θ + (sqrt(9/4 Θ² + 1) - 1), the bracket written without cancellation.
double TaubMathews::internal_energy(double rho, double p) const {
  const double theta = p / rho;
  const double q = 2.25 * theta * theta;
  return 1.5 * theta + q / (std::sqrt(q + 1.0) + 1.0);
}
// c_s^2 = Θ (5h - 8Θ) / (3 h (h - Θ))  (Mignone, Plewa & Bodo 2005).
double TaubMathews::sound_speed_squared(double rho, double p) const {
  const double theta = p / rho;
  const double h = enthalpy(rho, p);
  return theta * (5.0 * h - 8.0 * theta) / (3.0 * h * (h - theta));
}
// 4Θ² - 5hΘ + h² - 1 = 0, smaller root Θ = 2(h² - 1)/(5h + sqrt(9h² + 16)), h² - 1 = z(2 + z).
double TaubMathews::density_from_enthalpy_excess(double z, double p) const {
  const double h = 1.0 + z;
  const double theta = 2.0 * z * (2.0 + z) / (5.0 * h + std::sqrt(9.0 * h * h + 16.0));
  return p / theta;
}

std::unique_ptr<Eos> make_eos(const std::string& name, double gamma) {
  if (name == "ideal") return std::make_unique<IdealGas>(gamma);
  if (name == "taub-mathews") return std::make_unique<TaubMathews>();
  throw Error("unknown EOS '" + name + "' (known: ideal, taub-mathews)");
}

}  // namespace relsph::exact

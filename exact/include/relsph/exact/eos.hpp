#pragma once
// Equation-of-state interface of the exact solvers (SPEC.md §1, §4).
//
// Thermodynamics is written in terms of the rest-frame density rho, the pressure p and the
// specific enthalpy h = 1 + eps + p/rho (units c = 1, energies per baryon rest mass). The
// interface trades in the enthalpy excess z = h - 1 rather than h so that cold gas
// (z ~ 1e-12) keeps full relative precision.
// A new EOS implements the four primitive relations; the isentrope, the Riemann-invariant
// integral and the Taub adiabat have numerical default implementations (GSL ODE and root
// finding), which an EOS may override with closed forms.
#include <memory>
#include <string>

namespace relsph::exact {

class Eos {
 public:
  virtual ~Eos() = default;

  virtual std::string name() const = 0;
  /// Enthalpy excess z = h - 1 = eps + p/rho.
  virtual double enthalpy_excess(double rho, double p) const = 0;
  /// Specific internal energy eps(rho, p).
  virtual double internal_energy(double rho, double p) const = 0;
  /// Squared relativistic sound speed c_s^2 = (dp/de)_s.
  virtual double sound_speed_squared(double rho, double p) const = 0;
  /// Inverse of z(rho, p) at fixed p > 0: the density whose enthalpy excess is z.
  virtual double density_from_enthalpy_excess(double z, double p) const = 0;

  /// Density at pressure p on the isentrope through (rho0, p0): d rho/d p = 1/(h c_s^2).
  virtual double isentrope_density(double rho0, double p0, double p) const;
  /// I(rho, p) = ∫_0^rho c_s d rho'/rho' along the isentrope through (rho, p); the
  /// Riemann invariants are J± = artanh(v) ± I (SPEC.md §4, simple waves).
  virtual double riemann_invariant_integral(double rho, double p) const;
  /// Inverse of isentrope_density: the pressure at density rho on the isentrope through (rho0, p0).
  virtual double isentrope_pressure(double rho0, double p0, double rho) const;
  /// The pressure on the isentrope through (rho0, p0) at which I(rho, p) equals `invariant` > 0.
  virtual double isentrope_pressure_with_invariant(double rho0, double p0, double invariant) const;
  /// Enthalpy excess z_b behind a shock of pressure p_b > p_a running into (rho_a, p_a):
  /// the root of the Taub adiabat [h^2] = (h_b/rho_b + h_a/rho_a)(p_b - p_a).
  virtual double taub_enthalpy_excess(double rho_a, double p_a, double p_b) const;

  // The numerical defaults, callable directly so that tests can compare them with an
  // override's closed form.
  double isentrope_density_numerical(double rho0, double p0, double p) const;
  double riemann_invariant_integral_numerical(double rho, double p) const;
  double taub_enthalpy_excess_numerical(double rho_a, double p_a, double p_b) const;
  double isentrope_pressure_numerical(double rho0, double p0, double rho) const;
  double isentrope_pressure_with_invariant_numerical(double rho0, double p0,
                                                     double invariant) const;

  double enthalpy(double rho, double p) const { return 1.0 + enthalpy_excess(rho, p); }
  double sound_speed(double rho, double p) const;
};

/// Ideal gas p = (Gamma - 1) rho eps, 1 < Gamma <= 2 (causal). All derived relations in
/// closed form.
class IdealGas final : public Eos {
 public:
  explicit IdealGas(double gamma);
  double gamma() const { return gamma_; }

  std::string name() const override;
  double enthalpy_excess(double rho, double p) const override;
  double internal_energy(double rho, double p) const override;
  double sound_speed_squared(double rho, double p) const override;
  double density_from_enthalpy_excess(double z, double p) const override;
  /// rho0 (p/p0)^(1/Gamma).
  double isentrope_density(double rho0, double p0, double p) const override;
  /// p0 (rho/rho0)^Gamma.
  double isentrope_pressure(double rho0, double p0, double rho) const override;
  /// (2/sqrt(Gamma-1)) artanh(c_s/sqrt(Gamma-1)).
  double riemann_invariant_integral(double rho, double p) const override;
  /// Inverts the closed form: c_s = sqrt(Gamma-1) tanh(I sqrt(Gamma-1)/2), then
  /// p/rho = c_s^2 (Gamma-1) / (Gamma (Gamma-1-c_s^2)) on the adiabat p = K rho^Gamma.
  double isentrope_pressure_with_invariant(double rho0, double p0, double invariant) const override;
  /// Positive root of the Marti & Mueller (1994) quadratic, eq. (31), rewritten for z = h - 1
  /// in cancellation-free form.
  double taub_enthalpy_excess(double rho_a, double p_a, double p_b) const override;

 private:
  double gamma_;
};

/// Taub–Mathews EOS (Mathews 1971, Mignone, Plewa & Bodo 2005): h = 5/2 Θ + sqrt(9/4 Θ² + 1),
/// Θ = p/rho. Uses the numerical isentrope, invariant and Taub adiabat of the base class.
class TaubMathews final : public Eos {
 public:
  std::string name() const override;
  double enthalpy_excess(double rho, double p) const override;
  double internal_energy(double rho, double p) const override;
  double sound_speed_squared(double rho, double p) const override;
  double density_from_enthalpy_excess(double z, double p) const override;
};

/// Parses "ideal" (needs gamma) or "taub-mathews".
std::unique_ptr<Eos> make_eos(const std::string& name, double gamma);

}  // namespace relsph::exact

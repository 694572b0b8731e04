#pragma once
// Relativistic simple waves (SPEC.md §4): isentropic flow with a uniform Riemann invariant
// J- = artanh(v) - I(rho, p), I = ∫ c_s d rho/rho. Each state (v, c_s) is carried unchanged along
// the straight C+ characteristic dx/dt = lambda+ = (v + c_s)/(1 + v c_s) until neighbouring
// characteristics cross at t_break = -1 / min(d lambda+/d x0).
#include <functional>
#include <memory>

#include "relsph/exact/eos.hpp"
#include "relsph/exact/state.hpp"

namespace relsph::exact {

/// Where the initial profile lives: a periodic interval [xmin, xmax), or the whole line with
/// the profile uniform outside [xmin, xmax] (the interval searched for the breaking time).
struct SimpleWaveDomain {
  bool periodic = false;
  double xmin = 0.0;
  double xmax = 1.0;
};

/// Smooth isentropic pulse (Zhang & MacFadyen 2006, ApJS 164, 255, §4.1.3 type):
/// rho0(x) = rho_ref (1 + alpha f(x/L)), f(q) = (q^2 - 1)^4 for |q| < 1 (0 outside),
/// p = K rho^Gamma, J- fixed by the unperturbed gas at rest.
struct IsentropicPulse {
  double rho_ref = 1.0;
  double K = 100.0;
  double alpha = 1.0;
  double L = 0.3;
};

class SimpleWave {
 public:
  using Profile = std::function<double(double)>;

  /// Velocity profile v0(x); the thermodynamic state follows from J- (fixed by the reference
  /// state (rho_ref, p_ref) moving at v_ref) on the isentrope through (rho_ref, p_ref).
  static SimpleWave from_velocity(std::shared_ptr<const Eos> eos, double rho_ref, double p_ref,
                                  double v_ref, Profile v0, SimpleWaveDomain domain);
  /// Density profile rho0(x) on the same isentrope; the velocity follows from J-.
  static SimpleWave from_density(std::shared_ptr<const Eos> eos, double rho_ref, double p_ref,
                                 double v_ref, Profile rho0, SimpleWaveDomain domain);
  /// The Zhang & MacFadyen pulse for an ideal gas of index gamma (on the whole line).
  static SimpleWave isentropic_pulse(double gamma, const IsentropicPulse& pulse);
  /// Scene 7: a periodic velocity bump v0(x) = v_max sin^2(pi (x - xmin)/(xmax - xmin)) on gas
  /// that is at rest with (rho_ref, p_ref) where v = 0; ideal gas of index gamma.
  static SimpleWave periodic_velocity_bump(double gamma, double rho_ref, double p_ref, double v_max,
                                           double xmin, double xmax);

  double j_minus() const { return j_minus_; }
  /// Initial state at x0 (wrapped into the domain when periodic).
  FlowState initial(double x0) const;
  /// lambda+ of the initial state at x0.
  double characteristic_speed(double x0) const;
  /// -1 / min over x0 of d lambda+/d x0 (infinite when no characteristics converge).
  double breaking_time() const { return t_break_; }
  /// The foot x0 of the C+ characteristic through (x, t): x = x0 + lambda+(x0) t.
  double foot_point(double x, double t) const;
  /// The exact state at (x, t); throws Error for t >= breaking_time().
  SampledState at(double x, double t) const;
  /// Average of rho, p, v, W, N over [x_l, x_r] at time t (GSL quadrature).
  SampledState cell_average(double x_l, double x_r, double t) const;

  const Eos& eos() const { return *eos_; }
  const SimpleWaveDomain& domain() const { return domain_; }

  /// The state on this wave's isentrope whose Riemann-invariant integral I equals `value`.
  FlowState state_with_invariant(double value, double rapidity) const;

 private:
  enum class ProfileKind { Velocity, Density };
  SimpleWave(std::shared_ptr<const Eos> eos, double rho_ref, double p_ref, double v_ref,
             ProfileKind kind, Profile profile, SimpleWaveDomain domain);
  double wrap(double x) const;
  double characteristic_slope(double x0) const;
  void compute_breaking_time();

  std::shared_ptr<const Eos> eos_;
  double rho_ref_;
  double p_ref_;
  double j_minus_;
  ProfileKind kind_;
  Profile profile_;
  SimpleWaveDomain domain_;
  double t_break_ = 0.0;
};

}  // namespace relsph::exact

#pragma once
// Static and stationary flow through a periodic lapse, 1-D planar (multid_gr_tests.md §B3).
// Metric ds^2 = -alpha(x)^2 dt^2 + B(x) dx^2 + dy^2 + dz^2, sqrt(-g) = alpha sqrt(B), with
//   alpha = 1 + A_alpha sin(2 pi x / L),  B = 1 + A_B cos(2 pi x / L)
// (§B3 example: A_alpha = 0.1, A_B = 0.2, L = 1). Polytrope P = K n^Gamma,
// h = 1 + Gamma K n^(Gamma - 1) / (Gamma - 1), c_s^2 = Gamma K n^(Gamma - 1) / h.
// Steady flow conserves (d_t is a Killing vector)
//   C1 = alpha sqrt(B) n u^x                       (continuity),
//   C2 = -h u_t = h alpha sqrt(1 + B (u^x)^2)      (Bernoulli),
// both fixed by n(0) = n0 and u^x(0) = u0. With B (u^x)^2 = C1^2 / (alpha^2 n^2), n(x) is a root of
//   F(n; x) = h(n) alpha sqrt(1 + C1^2 / (alpha^2 n^2)) - C2,
// where B enters only through u^x = C1 / (alpha sqrt(B) n). F -> +infinity for n -> 0 and
// n -> infinity and has one minimum, at the density n_s where the flow is sonic (c_s^2 equals
// v^2 = B (u^x)^2 / (1 + B (u^x)^2), the speed relative to the static observer). The root above
// n_s is subsonic, the one below supersonic; the flow keeps the branch of x = 0 everywhere
// (asserted), and it exists only if F(n_s(x); x) < 0 for every x (checked on construction).
// Roots by Brent's method (GSL). u0 = 0 is the hydrostatic (Tolman) state h alpha = const:
//   n(x) = [((h(n0) alpha(0) / alpha(x)) - 1) (Gamma - 1) / (Gamma K)]^(1/(Gamma - 1)).
// SPH variables (multid_gr_tests.md, notation): Theta = u^t = sqrt(1 + B (u^x)^2) / alpha,
// N* = sqrt(-g) u^t n, S_x = h B u^x, eps-hat = -h u_t - P / (n u^t).
namespace relsph::exact {

/// The metric functions of §B3.
struct LapseMetric {
  double alpha_amplitude = 0.1;  ///< A_alpha, |A_alpha| < 1
  double b_amplitude = 0.2;      ///< A_B, |A_B| < 1
  double period = 1.0;           ///< L > 0

  double alpha(double x) const;
  double B(double x) const;
  double dalpha_dx(double x) const;
  double dB_dx(double x) const;
  double sqrt_minus_g(double x) const;  ///< alpha sqrt(B)
};

/// The flow at one x.
struct LapseFlowState {
  double x = 0.0;
  double n = 0.0;   ///< rest-frame density
  double P = 0.0;   ///< pressure
  double h = 1.0;   ///< specific enthalpy
  double ux = 0.0;  ///< u^x
  double ut = 1.0;  ///< u^t
  double alpha = 1.0;
  double B = 1.0;
  double cs2 = 0.0;  ///< c_s^2

  double vx() const { return ux / ut; }  ///< coordinate velocity dx/dt
  double u_t() const { return -alpha * alpha * ut; }
  /// Squared speed relative to the static observer, B (u^x)^2 / (1 + B (u^x)^2).
  double v2() const { return B * ux * ux / (1.0 + B * ux * ux); }
  double sqrt_minus_g() const;
  double mass_flux() const { return sqrt_minus_g() * n * ux; }           ///< C1
  double N_star() const { return sqrt_minus_g() * ut * n; }              ///< N* = sqrt(-g) u^t n
  double Sx() const { return h * B * ux; }                               ///< S_x = h u_x
  double canonical_energy() const { return -h * u_t() - P / (n * ut); }  ///< eps-hat
};

enum class LapseBranch { Hydrostatic, Subsonic, Supersonic };

class PeriodicLapseFlow {
 public:
  /// 1 < Gamma <= 2, K > 0, n0 = n(0) > 0, u0 = u^x(0) (0: hydrostatic). Throws exact::Error
  /// for bad parameters, a flow that is sonic at x = 0, or one that cannot stay on its branch
  /// through the whole period.
  PeriodicLapseFlow(double gamma, double K, double n0, double u0,
                    const LapseMetric& metric = LapseMetric());

  const LapseMetric& metric() const { return metric_; }
  double gamma() const { return gamma_; }
  LapseBranch branch() const { return branch_; }
  double mass_flux() const { return c1_; }           ///< C1 = alpha sqrt(B) n u^x
  double bernoulli_constant() const { return c2_; }  ///< C2 = -h u_t

  /// F(n; x) / C2, the relative Bernoulli residual of density n at x.
  double bernoulli_residual(double x, double n) const;
  /// The sonic density n_s(x), the minimum of F (flowing cases only).
  double sonic_density(double x) const;
  /// The state at any x (periodic).
  LapseFlowState at(double x) const;

 private:
  double enthalpy(double n) const;
  double bernoulli(double x, double n) const;  // F(n; x)
  double density(double x) const;
  LapseFlowState state(double x, double n) const;

  double gamma_;
  double K_;
  LapseMetric metric_;
  LapseBranch branch_ = LapseBranch::Hydrostatic;
  double c1_ = 0.0;
  double c2_ = 0.0;
  double n0_ = 1.0;
};

}  // namespace relsph::exact

#pragma once
// Artificial dissipation (SPEC.md §2, after Chow & Monaghan 1997 and Rosswog 2010):
//   (dS_a/dt)_diss   = - sum_b nu_b Pi_ab gradbar_a W_ab,
//   (deps_a/dt)_diss = - sum_b nu_b Omega_ab . gradbar_a W_ab,
//   Pi_ab    = - K_ab v_sig,ab / Nbar_ab (S*_a - S*_b) . e_ab,
//   Omega_ab = - K_ab v_sig,ab / Nbar_ab (eps*_a - eps*_b) e_ab,
// with the line-of-sight Lorentz factor gamma*_k = (1 - (v_k . e_ab)^2)^(-1/2) in
// S*_k = gamma*_k w_k v_k and eps*_k = gamma*_k w_k - P_k/N_k. Both terms act on approaching
// pairs only by default. The energy term may be switched to all pairs (then it also conducts
// across contacts), but eps* holds the kinetic energy too, and on receding pairs (rarefactions)
// its differences then drive spurious heating: on the mild shock tube with constant K = 0.5 at
// 800 particles, L1(n) is 0.196 on all pairs against 0.077 on approaching pairs only.
//
// The policies: NoDissipation (no terms, no K array), ConstantDissipation (one K), and
// SwitchedDissipation, the time-dependent K_a of Rosswog (2010, §2.5 of the published version),
// whose triggers and rise/decay law live in dissipation_switch.hpp.
#include <algorithm>
#include <cmath>

namespace relsph::solver {

/// The slope limiter of reconstruction-limited dissipation (reconstruction.hpp).
enum class SlopeLimiter { None, VanLeer, Minmod };

struct DissipationParams {
  double K = 0.5;             ///< constant scheme: the dissipation parameter
  double K_min = 0.0;         ///< switch: floor the parameter decays to
  double K_max = 1.0;         ///< switch: ceiling of the triggers
  double decay = 20.0;        ///< switch: tau = decay h / min v_sig (Rosswog 2010: 20)
  double A_shock = 0.8;       ///< switch: K_shock = K_max A/(A_shock + A), A = h |grad N|/N
  double A_noise = 5.0;       ///< switch: K_noise = K_max A/(A_noise + A)
  double noise_floor = 1e-3;  ///< switch: noise trigger only where sum |div v| > floor c_s/h
  /// switch: the shock trigger needs -div v > shock_floor c_s/h, so that round-off motion in a
  /// smooth flow does not count as compression (sine advection at 400 particles: L1(n) 1.8e-4
  /// with no floor, against 2.1e-5 without dissipation).
  double shock_floor = 1e-3;
  /// switch: shock strength from h |grad P|/P instead of h |grad N|/N (Rosswog 2010), so that
  /// contact discontinuities, which jump in N but not in P, do not trigger dissipation.
  bool pressure_indicator = false;
  bool energy_all_pairs = false;  ///< energy term on receding pairs too
  /// K_ab scaled by the reconstruction limiter f_ab of reconstruction.hpp (one extra gradient
  /// pass per stage where some K > 0), with this slope limiter.
  SlopeLimiter reconstruction = SlopeLimiter::None;
  /// reconstruction: an approaching pair gets at least the fraction w/(M c_s) of K_ab, w its
  /// relative approach speed and c_s the mean sound speed, so that a compression the particles
  /// do not resolve (a shock, w ~ c_s) keeps its full dissipation (reconstruction.hpp,
  /// compression_floor); 0: the limiter alone.
  double reconstruction_mach = 0.0;
  bool noise_trigger = true;
  bool shock_trigger = true;
  /// switch: the entropy trigger of dissipation_switch.hpp, between the rates E_0 and E_1
  /// (Rosswog 2020: 1e-4 and 5e-2).
  bool entropy_trigger = false;
  double entropy_rate_low = 1e-4;
  double entropy_rate_high = 5e-2;
};

struct NoDissipation {
  static constexpr const char* name = "none";
  static constexpr bool enabled = false;
  static constexpr bool evolves = false;
};
struct ConstantDissipation {
  static constexpr const char* name = "constant";
  static constexpr bool enabled = true;
  static constexpr bool evolves = false;
};
struct SwitchedDissipation {
  static constexpr const char* name = "switch";
  static constexpr bool enabled = true;
  static constexpr bool evolves = true;
};

/// The characteristic speeds lambda± of a fluid with velocity component v_par along the line
/// of sight, squared transverse velocity v_perp2, Lorentz factor gamma and sound speed cs:
/// lambda± = [v_par (1 - c^2) ± c sqrt((1 - v^2)(1 - v_par^2 - v_perp^2 c^2))] / (1 - v^2 c^2),
/// with 1 - v^2 = gamma^-2 and 1 - v_par^2 - v_perp^2 c^2 = gamma^-2 + v_perp^2 (1 - c^2) so that
/// nothing is formed by cancellation when gamma >> 1.
inline void signal_speeds(double v_par, double v_perp2, double gamma, double cs, double& lp,
                          double& lm) {
  const double c2 = cs * cs;
  const double inv_g2 = 1.0 / (gamma * gamma);
  const double v2 = v_par * v_par + v_perp2;
  // Along the line of sight (v_perp2 = 0, every 1-D call) the root is cs / gamma^2: the rounded
  // square root of a rounded square returns its argument, so this skips a sqrt and changes no bit.
  const double root =
      v_perp2 == 0.0 ? cs * inv_g2 : cs * std::sqrt(inv_g2 * (inv_g2 + v_perp2 * (1.0 - c2)));
  const double den = 1.0 - v2 * c2;
  lp = (v_par * (1.0 - c2) + root) / den;
  lm = (v_par * (1.0 - c2) - root) / den;
}

/// max(0, lambda+, -lambda-): the largest speed at which a signal leaves the particle along the
/// line of sight.
inline double extreme_signal_speed(double v_par, double v_perp2, double gamma, double cs) {
  double lp = 0.0;
  double lm = 0.0;
  signal_speeds(v_par, v_perp2, gamma, cs, lp, lm);
  return std::max({0.0, lp, -lm});
}

}  // namespace relsph::solver

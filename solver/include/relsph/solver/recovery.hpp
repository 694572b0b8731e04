#pragma once
// Conservative -> primitive recovery (SPEC.md §2): from the computing-frame density N, the
// canonical momentum S and energy eps per baryon, find the enthalpy excess y = w - 1 with
//   f(y) = gamma (1 + y) - P(n, y)/N - eps = 0,   gamma = sqrt(1 + S^2/(1 + y)^2),  n = N/gamma,
// (eps + P/N = gamma w). gamma is never formed from 1 - v^2. Newton's method inside a bracket
// [0, eps/(1 - beta)] (beta = sup P/(n w) of the EOS, so f > 0 at the upper end), falling back to
// bisection. f is increasing for every causal EOS.
// If f(0) > 0 the data lie below the cold limit: within round-off of it the state is cold
// (y = 0, status ColdFloor, counted by the caller); beyond that the state is unphysical.
#include <cmath>
#include <limits>

#include "relsph/solver/eos.hpp"
#include "relsph/solver/vector.hpp"

namespace relsph::solver {

enum class RecoveryStatus { Ok, ColdFloor, Failed };

struct Primitive {
  double y = 0.0;      ///< enthalpy excess w - 1
  double gamma = 1.0;  ///< Lorentz factor
  double n = 0.0;      ///< rest-frame density
  double P = 0.0;
  double u = 0.0;  ///< specific internal energy
  RecoveryStatus status = RecoveryStatus::Ok;
  int iterations = 0;
};

/// Relative size, in units of eps, of the round-off in the data within which a state just
/// below the cold limit is accepted as cold.
inline constexpr double kColdTolerance = 64.0 * std::numeric_limits<double>::epsilon();

/// Whether (S, eps) lies below the flat cold limit eps >= sqrt(1 + S^2) beyond that round-off:
/// the integrators' check that a stage or kick left the admissible set.
template <int D>
inline bool below_cold_limit(const Vec<D>& S, double eps) {
  return eps < std::sqrt(1.0 + S.squaredNorm()) * (1.0 - kColdTolerance);
}

namespace detail {
/// The residual f(y) of the recovery and its derivative. Generic EOS: through P(n, y).
template <class Eos>
double recovery_residual(const Eos& eos, double N, double S2, double eps, double y, double& dfdy,
                         double& gamma, double& n, double& P) {
  const double w = 1.0 + y;
  const double gw = std::sqrt(w * w + S2);  // gamma w
  gamma = gw / w;
  n = N / gamma;
  P = eos.pressure_from_enthalpy_excess(n, y);
  // d(gamma w)/dy = 1/gamma; d gamma/dy = -S^2 / (w^3 gamma); dn/dy = -N gamma'/gamma^2.
  const double dgamma = -S2 / (w * w * w * gamma);
  const double dn = -N * dgamma / (gamma * gamma);
  dfdy = 1.0 / gamma - (eos.dpressure_dy(n, y) + eos.dpressure_dn(n, y) * dn) / N;
  return gw - P / N - eps;
}

/// Ideal gas: P/N = beta y w / G with G = gamma w = sqrt(w^2 + S^2), so one square root and one
/// division per evaluation: f = G - beta y w / G - eps,
/// f' = w/G - beta [(1 + 2y)/G - y w^2/G^3].
inline double recovery_residual(const IdealGasEos& eos, double N, double S2, double eps, double y,
                                double& dfdy, double& gamma, double& n, double& P) {
  const double beta = eos.pressure_bound();
  const double w = 1.0 + y;
  const double g = std::sqrt(w * w + S2);
  const double ginv = 1.0 / g;
  gamma = g / w;
  n = N * w * ginv;
  const double p_over_n = beta * y * w * ginv;  // P/N
  P = p_over_n * N;
  dfdy = w * ginv - beta * ginv * ((1.0 + 2.0 * y) - y * w * w * ginv * ginv);
  return g - p_over_n - eps;
}
}  // namespace detail

template <class Eos>
Primitive recover(const Eos& eos, double N, double S2, double eps, double y_guess) {
  Primitive out;
  const auto residual = [&](double y, double& dfdy, double& gamma, double& n, double& P) {
    return detail::recovery_residual(eos, N, S2, eps, y, dfdy, gamma, n, P);
  };

  double dfdy = 0.0;
  double gamma = 1.0;
  double n = N;
  double P = 0.0;
  double lo = 0.0;
  double hi = eps / (1.0 - eos.pressure_bound());
  // The cold limit f(0) = sqrt(1 + S^2) - eps >= 0 (no root with y > 0) is tested only when the
  // iteration heads for y <= 0, or when there is no usable previous solution.
  bool cold_checked = false;
  const auto at_cold_limit = [&]() -> bool {
    cold_checked = true;
    const double f0 = residual(0.0, dfdy, gamma, n, P);
    if (f0 < 0.0) return false;
    out.status = f0 <= kColdTolerance * eps ? RecoveryStatus::ColdFloor : RecoveryStatus::Failed;
    out.gamma = gamma;
    out.n = n;
    return true;
  };
  double y = y_guess;
  if (!(y > lo && y < hi)) {
    if (at_cold_limit()) return out;
    y = std::min(-residual(0.0, dfdy, gamma, n, P) / dfdy, 0.5 * hi);  // one Newton step from 0
  }
  for (int it = 1; it <= 200; ++it) {
    const double f = residual(y, dfdy, gamma, n, P);
    out.iterations = it;
    if (f > 0.0) {
      hi = y;
    } else {
      lo = y;
    }
    if (std::abs(f) <= 4.0 * std::numeric_limits<double>::epsilon() * eps) break;
    double next = y - f / dfdy;
    if (!(next > lo && next < hi)) {
      if (!(next > 0.0) && lo == 0.0 && !cold_checked && at_cold_limit()) return out;
      next = 0.5 * (lo + hi);
    }
    // Converged: the next step moves y by less than 1e-15 y (or the bracket is that small), so y
    // is at the root to that round-off, and gamma, n and P are those evaluated at y.
    if (std::abs(next - y) <= 1e-15 * y || hi - lo <= 1e-15 * hi) break;
    y = next;
    if (it == 200) out.status = RecoveryStatus::Failed;
  }
  out.y = y;
  out.gamma = gamma;
  out.n = n;
  out.P = P;
  out.u = eos.internal_energy_from_enthalpy_excess(n, y);
  if (!std::isfinite(y) || !std::isfinite(gamma)) out.status = RecoveryStatus::Failed;
  return out;
}

}  // namespace relsph::solver

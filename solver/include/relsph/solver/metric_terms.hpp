#pragma once
// Where a curved metric enters the SPH equations (SPEC.md §3; Rosswog 2010, CQG 27, 114108),
// one function each, for a particle at a LocalMetric<D> (metric.hpp) with coordinate velocity
// v^i = dx^i/dt, v^mu = (1, v^i):
//   Theta = (-g_mu_nu v^mu v^nu)^(-1/2) = u^t,  N* = sqrt(-g) Theta n,
//   S_i = Theta w g_i_mu v^mu,                   eps^ = S_i v^i + (1 + u)/Theta.
// In the 3+1 split (lapse alpha, shift beta^i, spatial metric gamma_ij) the Eulerian velocity is
// V^i = (v^i + beta^i)/alpha, its Lorentz factor W = alpha Theta, and
//   S_i = w W V_i,   (eps^ + beta^i S_i)/alpha = W w - P/(N*/sqrt(gamma)),
// which is the flat-space relation eps = gamma w - P/N with N -> N*/sqrt(gamma), gamma -> W and
// S^2 -> gamma^ij S_i S_j: the recovery is the flat one on these mapped variables.
// The source terms follow from T^mu_nu = n w u^mu u^nu + P g^mu_nu and sqrt(-g) n Theta = N*:
//   (sqrt(-g)/(2 N*)) T^mu_nu d_l g_mu_nu = (w Theta / 2) v^mu v^nu d_l g_mu_nu
//                                          + (sqrt(-g) P / N*) d_l ln sqrt(-g).
#include <algorithm>
#include <cmath>

#include "relsph/solver/dissipation.hpp"
#include "relsph/solver/metric.hpp"
#include "relsph/solver/vector.hpp"

namespace relsph::solver {

/// v^mu = (1, v^1..v^D): the coordinate velocity with its time component.
template <int D>
Eigen::Matrix<double, D + 1, 1> four_velocity_direction(const Vec<D>& v) {
  Eigen::Matrix<double, D + 1, 1> w;
  w[0] = 1.0;
  w.template tail<D>() = v;
  return w;
}

/// Theta = u^t = (-g_mu_nu v^mu v^nu)^(-1/2); NaN if v is not timelike.
template <int D>
double coordinate_lorentz_factor(const LocalMetric<D>& m, const Vec<D>& v) {
  const Eigen::Matrix<double, D + 1, 1> w = four_velocity_direction<D>(v);
  return 1.0 / std::sqrt(-(w.dot(m.g * w)));
}

/// The canonical momentum S_i = Theta w g_i_mu v^mu (lower index, first D components).
template <int D>
Vec<D> canonical_momentum(const LocalMetric<D>& m, const Vec<D>& v, double theta, double w) {
  const Eigen::Matrix<double, D + 1, 1> lowered = m.g * four_velocity_direction<D>(v);
  Vec<D> S;
  for (int d = 0; d < D; ++d) S[d] = theta * w * lowered[d + 1];
  return S;
}

/// gamma^ij S_i S_j over the run's D components (the metric is block-diagonal in the others).
template <int D>
double spatial_norm2_upper(const LocalMetric<D>& m, const Vec<D>& S) {
  return S.dot(m.gamma_inv * S);
}
template <int D>
double spatial_dot_upper(const LocalMetric<D>& m, const Vec<D>& a, const Vec<D>& b) {
  return a.dot(m.gamma_inv * b);
}

/// The flat-space energy of the recovery, (eps^ + beta^i S_i)/alpha.
template <int D>
double eulerian_energy(const LocalMetric<D>& m, const Vec<D>& S, double eps) {
  return (eps + m.beta.dot(S)) / m.alpha;
}

/// The coordinate velocity v^i = alpha V^i - beta^i from the recovered W and w:
/// V^i = gamma^ij S_j / (w W).
template <int D>
Vec<D> coordinate_velocity(const LocalMetric<D>& m, const Vec<D>& S, double W, double w) {
  return m.alpha * (m.gamma_inv * S) / (w * W) - m.beta;
}

/// The source terms per baryon, d_l for l = 0 (t) .. D: (w Theta/2) v^mu v^nu d_l g_mu_nu +
/// (sqrt(-g) P/N*) d_l ln sqrt(-g). dS_i/dt gains source[i+1], deps^/dt loses source[0].
template <int D>
Eigen::Matrix<double, D + 1, 1> metric_source(const LocalMetric<D>& m, const Vec<D>& v,
                                              double theta, double w, double pressure_per_density) {
  const Eigen::Matrix<double, D + 1, 1> vmu = four_velocity_direction<D>(v);
  Eigen::Matrix<double, D + 1, 1> s;
  for (int l = 0; l <= D; ++l) {
    s[l] = 0.5 * w * theta * vmu.dot(m.dg[static_cast<std::size_t>(l)] * vmu) +
           pressure_per_density * m.dlog_sqrt_minus_g[static_cast<std::size_t>(l)];
  }
  return s;
}

/// The extreme coordinate speeds dx/dt along the unit coordinate direction e of the
/// characteristics of a fluid with Eulerian velocity V^i, its Lorentz factor W and sound speed
/// cs (Banyuls et al. 1997): lambda = alpha sqrt(gamma^ee) lambda_flat(V_n, V_perp^2) - beta^e,
/// V_n = V^e / sqrt(gamma^ee) the component along the unit normal of the local frame.
/// Sets lp, lm to lambda+ and lambda-.
template <int D>
void coordinate_signal_speeds(const LocalMetric<D>& m, const Vec<D>& v, double W, double cs,
                              const Vec<D>& e, double& lp, double& lm) {
  const auto gi = m.gamma_inv;
  const Vec<D> beta = m.beta;
  const Vec<D> V_up = (v + beta) / m.alpha;
  const double gee = e.dot(gi * e);
  const double root_gee = std::sqrt(gee);
  const double V_n = V_up.dot(e) / root_gee;
  double V_perp2 = 0.0;  // 1-D: the velocity lies along e (its square V2 - V_n^2 is round-off)
  if constexpr (D > 1) {
    const double V2 = (W * W - 1.0) / (W * W);
    V_perp2 = std::max(0.0, V2 - V_n * V_n);
  }
  signal_speeds(V_n, V_perp2, W, cs, lp, lm);
  const double scale = m.alpha * root_gee;
  const double beta_e = beta.dot(e);
  lp = scale * lp - beta_e;
  lm = scale * lm - beta_e;
}

/// max(0, lambda+, -lambda-) of coordinate_signal_speeds.
template <int D>
double extreme_coordinate_signal_speed(const LocalMetric<D>& m, const Vec<D>& v, double W,
                                       double cs, const Vec<D>& e) {
  double lp = 0.0;
  double lm = 0.0;
  coordinate_signal_speeds<D>(m, v, W, cs, e, lp, lm);
  return std::max({0.0, lp, -lm});
}

}  // namespace relsph::solver

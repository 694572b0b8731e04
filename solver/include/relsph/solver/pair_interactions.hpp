#pragma once
// The pair physics of SR-SPH, one inline function per interaction, separate from any neighbour
// traversal (the loops in density.hpp, forces.hpp and dissipation_switch.hpp drive them through
// a backend of neighbours.hpp; the brute-force test drives them over all pairs and images).
//   density_pair   N_a = sum_b nu_b W(r_ab, h_a) and sum_b nu_b (D w + q w'), for Omega_a
//                  (Rosswog 2010, R10, eqs. 2.7 and 2.26; SPEC.md §2)
//   force_pair     the pressure terms of dS_a/dt and deps_a/dt (R10 eqs. 2.27, 2.28) and the
//                  dissipative terms (R10 eqs. 2.33-2.35), with the pair signal speed
//   gradient_pair  the linearly exact gradient sums of the switch (R10 §2.5)
//   noise_pair     the velocity-divergence sums of the noise trigger
#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

#include "relsph/solver/dissipation.hpp"
#include "relsph/solver/integral_gradients.hpp"
#include "relsph/solver/kernels.hpp"
#include "relsph/solver/metric.hpp"
#include "relsph/solver/metric_terms.hpp"
#include "relsph/solver/particles.hpp"
#include "relsph/solver/reconstruction.hpp"

namespace relsph::solver {

template <int D>
inline double pair_distance(const Vec<D>& a, const Vec<D>& b) {
  if constexpr (D == 1) {
    return std::abs(a[0] - b[0]);
  } else {
    return (a - b).norm();
  }
}

/// Adds particle b's terms to s0 = sum nu_b w(q) and s1 = sum nu_b (D w + q w'(q)), q = r/h,
/// r = |x_a - x_b|. N = sigma/h^D s0 and sum nu_b dW/dh = -sigma/h^(D+1) s1.
template <class Kernel, int D>
inline void density_pair(double r, double hinv, double nu_b, double& s0, double& s1) {
  const double q = r * hinv;
  if (q >= Kernel::support) return;
  double w = 0.0;
  double dw = 0.0;
  Kernel::shape_and_slope(q, w, dw);
  s0 += nu_b * w;
  s1 += nu_b * (D * w + q * dw);
}

/// Per-particle factors of the force terms, computed once per stage (ghosts included).
template <int D>
struct ForceFactors {
  std::vector<double> alpha;          ///< 1-D: each particle's extreme signal speed
  std::vector<double> hinv;           ///< 1/h
  std::vector<double> grad_norm;      ///< sigma / h^(D+1)
  std::vector<double> pressure_term;  ///< sqrt(-g) P / (N^2 Omega) (flat: P / (N^2 Omega))
  const std::vector<LocalMetric<D>>* metric = nullptr;  ///< curved metric: at every particle
  std::vector<SlopeMatrix<D>> slopes;                   ///< reconstruction: dS/dx at every particle
  /// time.courant_speed = "flow": also sum the pair's signal speed relative to the particles'
  /// own motion (ForceSums::vsig_courant); 1-D: lambda+ and lambda- along +x of every particle.
  bool flow_courant = false;
  std::vector<double> lambda_plus;
  std::vector<double> lambda_minus;
  /// physics.gradient = "integral": the pressure terms take the matrix-corrected gradients of
  /// integral_gradients.hpp, with C at every particle (where `integral_usable`, else the kernel
  /// gradient), and P/(N^2) without Omega.
  bool integral_gradients = false;
  std::vector<IntegralMatrix<D>> integral;
  std::vector<std::uint8_t> integral_usable;
  long integral_fallbacks = 0;  ///< particle-stages that fell back to the kernel gradient
};

/// What the force loop holds of particle a while it visits a's neighbours.
template <int D>
struct ForceSelf {
  std::size_t index;
  Vec<D> x;
  Vec<D> v;
  double hinv;
  double grad_norm;
  double pressure_term;
  double inv_gamma2;
  double w;                                     ///< enthalpy per baryon
  const IntegralMatrix<D>* integral = nullptr;  ///< C_a (integral gradients, where usable)
};

/// Particle a's part of the pair terms, from the stage's factors.
template <int D>
inline ForceSelf<D> make_force_self(const ParticleSet<D>& p, const ForceFactors<D>& f,
                                    std::size_t a) {
  return {a,
          p.x[a],
          p.v[a],
          f.hinv[a],
          f.grad_norm[a],
          f.pressure_term[a],
          1.0 / (p.gamma[a] * p.gamma[a]),
          1.0 + p.y[a],
          f.integral_gradients && f.integral_usable[a] ? &f.integral[a] : nullptr};
}

/// The sums of the force loop for particle a.
template <int D>
struct ForceSums {
  Vec<D> dS = Vec<D>::Zero();
  double deps = 0.0;
  double vsig_max = 0.0;
  double vsig_min = std::numeric_limits<double>::infinity();
  /// flow_courant: max over pairs of the closing signal speed (courant_dt, time_step.hpp).
  double vsig_courant = 0.0;
};

/// Pair b's contribution to dS_a/dt and deps_a/dt:
///   - nu_b [P_a/(N_a^2 Omega_a) grad_a W_ab(h_a) + P_b/(N_b^2 Omega_b) grad_a W_ab(h_b)] and the
///   matching energy term with v_b and v_a (R10 eqs. 2.27-2.28), and, when the dissipation
///   policy is on, - nu_b Pi_ab gradbar W and - nu_b Omega_ab . gradbar W with
///   Pi_ab = -K_ab v_sig,ab / Nbar_ab (S*_a - S*_b).e_ab (dissipation.hpp). Antisymmetric in a, b
///   (with the pair's own signal speed), so sum nu S and sum nu eps are conserved exactly.
template <class Physics>
inline void force_pair(const ParticleSet<Physics::D>& p, const ForceFactors<Physics::D>& f,
                       const DissipationParams& diss, const ForceSelf<Physics::D>& a, std::size_t b,
                       ForceSums<Physics::D>& sum) {
  constexpr int D = Physics::D;
  using Kernel = typename Physics::Kernel;
  using Diss = typename Physics::Dissipation;
  using V = Vec<D>;
  if (b == a.index) return;
  const V r = a.x - p.x[b];
  const double rr = D == 1 ? std::abs(r[0]) : r.norm();
  const double qa = rr * a.hinv;
  const double qb = rr * f.hinv[b];
  if ((qa >= Kernel::support && qb >= Kernel::support) || rr == 0.0) return;
  const V e = r / rr;
  const double dwa = a.grad_norm * Kernel::slope(qa);
  const double dwb = f.grad_norm[b] * Kernel::slope(qb);
  const double pa = a.pressure_term;
  const double pb = f.pressure_term[b];
  const V& vb = p.v[b];
  const double va_par = a.v.dot(e);
  const double vb_par = vb.dot(e);
  const double nu_b = p.nu[b];
  if (f.integral_gradients) {
    // grad_a W_ab(h_a) -> C_a (r_b - r_a) W_ab(h_a), grad_a W_ab(h_b) -> C_b (r_b - r_a) W_ab(h_b)
    // (integral_gradients.hpp; the normalisations as in C), each particle's own choice kept in
    // both of its pairs' terms, so the pair stays antisymmetric.
    const V ga = a.integral ? V(-(*a.integral * r) * Kernel::shape(qa)) : V(dwa * e);
    const V gb = f.integral_usable[b] ? V(-(f.integral[b] * r) * Kernel::shape(qb)) : V(dwb * e);
    sum.dS -= nu_b * (pa * ga + pb * gb);
    sum.deps -= nu_b * (pa * ga.dot(vb) + pb * gb.dot(a.v));
  } else {
    sum.dS -= nu_b * (pa * dwa + pb * dwb) * e;
    sum.deps -= nu_b * (pa * dwa * vb_par + pb * dwb * va_par);
  }

  // Signal speed from the extreme eigenvalues lambda+-, along the line of sight e (from b to a).
  double va_perp2 = 0.0;
  double vb_perp2 = 0.0;
  double vsig = 0.0;
  double lp_a = 0.0, lm_a = 0.0, lp_b = 0.0, lm_b = 0.0;
  if constexpr (D > 1 && !Physics::Metric::is_flat) {
    const std::vector<LocalMetric<D>>& m = *f.metric;
    coordinate_signal_speeds<D>(m[a.index], a.v, p.gamma[a.index], p.cs[a.index], e, lp_a, lm_a);
    coordinate_signal_speeds<D>(m[b], vb, p.gamma[b], p.cs[b], e, lp_b, lm_b);
    vsig = std::max({0.0, lp_a, -lm_a, lp_b, -lm_b});
  } else if constexpr (D > 1) {
    va_perp2 = (a.v - va_par * e).squaredNorm();
    vb_perp2 = (vb - vb_par * e).squaredNorm();
    signal_speeds(va_par, va_perp2, p.gamma[a.index], p.cs[a.index], lp_a, lm_a);
    signal_speeds(vb_par, vb_perp2, p.gamma[b], p.cs[b], lp_b, lm_b);
    vsig = std::max({0.0, lp_a, -lm_a, lp_b, -lm_b});
  } else {
    vsig = std::max(f.alpha[a.index], f.alpha[b]);
    if (f.flow_courant) {
      // Along -x, lambda+ is minus lambda- along +x.
      const bool plus = e[0] > 0.0;
      lp_b = plus ? f.lambda_plus[b] : -f.lambda_minus[b];
      lm_a = plus ? f.lambda_minus[a.index] : -f.lambda_plus[a.index];
    }
  }
  sum.vsig_max = std::max(sum.vsig_max, vsig);
  sum.vsig_min = std::min(sum.vsig_min, vsig);
  if (f.flow_courant) {
    // The speed at which a signal closes the gap between a and b, relative to their own motion:
    // the faster of their waves towards each other in their own frames, lambda+_b - v_b.e and
    // v_a.e - lambda-_a, plus the speed at which they approach (a receding pair keeps the first:
    // its pressure coupling remains). In a uniform flow c_s (1 - v^2)/(1 - |v| c_s), the wave
    // running against the flow: Lagrangian particles see the waves Doppler-shifted. Where the
    // dissipation may act, K v_sig,ab / h is its diffusion rate, so K v_sig,ab bounds the speed
    // from below (K before the reconstruction limiter, for receding pairs too: a later stage may
    // turn them round).
    double closing = std::max(lp_b - vb_par, va_par - lm_a) + std::max(0.0, vb_par - va_par);
    if constexpr (Diss::enabled) {
      double k = diss.K;
      if constexpr (Diss::evolves) k = 0.5 * (p.K[a.index] + p.K[b]);
      closing = std::max(closing, k * vsig);
    }
    sum.vsig_courant = std::max(sum.vsig_courant, closing);
  }

  if constexpr (Diss::enabled) {
    if (!(va_par - vb_par < 0.0) && !diss.energy_all_pairs) return;  // receding: no dissipation
    double k_ab = diss.K;
    if constexpr (Diss::evolves) k_ab = 0.5 * (p.K[a.index] + p.K[b]);
    if (diss.reconstruction != SlopeLimiter::None && k_ab > 0.0) {
      double f_ab = reconstruction_factor(diss.reconstruction, (p.S[a.index] - p.S[b]).dot(e),
                                          directional_slope<D>(f.slopes[a.index], e),
                                          directional_slope<D>(f.slopes[b], e), rr);
      if (diss.reconstruction_mach > 0.0 && f_ab < 1.0) {
        f_ab = std::max(f_ab, compression_floor(va_par, vb_par, p.cs[a.index], p.cs[b],
                                                diss.reconstruction_mach));
      }
      k_ab *= f_ab;
    }
    const double coeff = k_ab * vsig / (0.5 * (p.N[a.index] + p.N[b]));
    const double dw_bar = 0.5 * (dwa + dwb);
    const bool approaching = va_par - vb_par < 0.0;
    // S*_k and eps*_k with gamma*_k = (1 - v_par^2)^(-1/2) = (gamma^-2 + v_perp^2)^(-1/2). In 1-D
    // gamma* = gamma, so they are the particles' own S and eps; in a curved metric the canonical
    // S_i e^i and eps^ themselves.
    double s_a = 0.0, s_b = 0.0, e_a = 0.0, e_b = 0.0;
    if constexpr (D == 1) {
      s_a = p.S[a.index][0] * e[0];
      s_b = p.S[b][0] * e[0];
      e_a = p.eps[a.index];
      e_b = p.eps[b];
    } else if constexpr (!Physics::Metric::is_flat) {
      s_a = p.S[a.index].dot(e);
      s_b = p.S[b].dot(e);
      e_a = p.eps[a.index];
      e_b = p.eps[b];
    } else {
      const double gsa = 1.0 / std::sqrt(a.inv_gamma2 + va_perp2);
      const double gsb = 1.0 / std::sqrt(1.0 / (p.gamma[b] * p.gamma[b]) + vb_perp2);
      const double wb = 1.0 + p.y[b];
      s_a = gsa * a.w * va_par;
      s_b = gsb * wb * vb_par;
      e_a = gsa * a.w - p.P[a.index] / p.N[a.index];
      e_b = gsb * wb - p.P[b] / p.N[b];
    }
    if (approaching) sum.dS += nu_b * coeff * (s_a - s_b) * dw_bar * e;  // - nu_b Pi_ab gradbar W
    sum.deps += nu_b * coeff * (e_a - e_b) * dw_bar;  // - nu_b Omega_ab . gradbar W
  }
}

/// The sums of the linearly exact gradients (R10 §2.5): d_l A = (M^-1)_{kl} sum_b nu_b (A_b -
/// A_a) d_k W_ab, M_{lk} = sum_b nu_b (r_b - r_a)_l d_k W_ab(h_a), for A = v (its divergence), N,
/// P. In 1-D in scalar form, with the kernel's normalisation left out (it cancels in M^-1).
template <int D>
struct GradientSums {
  using M = Eigen::Matrix<double, D, D>;
  M moment = M::Zero();
  M grad_v = M::Zero();
  Vec<D> grad_N = Vec<D>::Zero();
  Vec<D> grad_P = Vec<D>::Zero();
};

template <class Kernel, int D>
inline void gradient_pair(const ParticleSet<D>& p, std::size_t a, double ha, double hinv,
                          std::size_t b, GradientSums<D>& g) {
  using Ops = KernelOps<Kernel, D>;
  if constexpr (D == 1) {
    const double r = p.x[a][0] - p.x[b][0];
    const double q = std::abs(r) * hinv;
    if (b == a || q >= Ops::support || r == 0.0) return;
    // grad_a W_ab = W'(|r|) sign(r); nu_b (x_b - x_a) grad = -nu_b |r| W'.
    const double w = p.nu[b] * Kernel::slope(q) * (r > 0.0 ? 1.0 : -1.0);
    g.moment(0, 0) -= w * r;
    g.grad_v(0, 0) += w * (p.v[b][0] - p.v[a][0]);
    g.grad_N[0] += w * (p.N[b] - p.N[a]);
    g.grad_P[0] += w * (p.P[b] - p.P[a]);
  } else {
    (void)hinv;
    if (b == a) return;
    const Vec<D> r = p.x[a] - p.x[b];
    const double rr = r.norm();
    if (rr == 0.0 || rr >= Ops::support * ha) return;
    const Vec<D> grad = Ops::radial_derivative(rr, ha) / rr * r;  // grad_a W_ab(h_a)
    const double nu_b = p.nu[b];
    g.moment += nu_b * (-r) * grad.transpose();
    g.grad_v += nu_b * (p.v[b] - p.v[a]) * grad.transpose();
    g.grad_N += nu_b * (p.N[b] - p.N[a]) * grad;
    g.grad_P += nu_b * (p.P[b] - p.P[a]) * grad;
  }
}

/// Adds b's velocity divergence to the noise sums s1 = sum div v_b, s2 = sum |div v_b| over the
/// neighbours within h_a.
template <int D>
inline void noise_pair(const ParticleSet<D>& p, std::size_t a, double ha, std::size_t b,
                       const std::vector<double>& div_v, double& s1, double& s2) {
  const double r = pair_distance<D>(p.x[a], p.x[b]);
  if (b == a || r > ha) return;
  s1 += div_v[b];
  s2 += std::abs(div_v[b]);
}

}  // namespace relsph::solver

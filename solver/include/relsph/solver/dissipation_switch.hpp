#pragma once
// The time-dependent dissipation parameter K_a (Rosswog 2010, R10 §2.5, "v3"), all of it in one
// place: the triggers and the rise/decay law.
//   shock trigger: A = h |grad N| / N (or h |grad P| / P) from linearly exact gradients, only
//                  where -div v > shock_floor c_s/h and the compression strengthens;
//   noise trigger: |S1~/S2 - 1| with S1 = sum div v_b, S2 = sum |div v_b| over the neighbours
//                  within h_a (S1~ = -S1 where div v_a < 0), zero below noise_floor c_s/h;
//   entropy trigger (optional, after Rosswog 2020, ApJ 898, 60): the heat taken up per baryon
//                  over the last step, dq = du - Pbar/nbar^2 dn (the first law; EOS-independent,
//                  d ln s for an ideal gas), as a rate E = |dq|/u tau/dt on tau = h/v_sig, and
//                  K_entropy = K_max S(x), S(x) = 6x^5 - 15x^4 + 10x^3,
//                  x = clamp(ln(E/E_0) / ln(E_1/E_0), 0, 1). It does not fire at a contact in
//                  pressure balance, where the noise trigger does;
//   K_des = max(K_max A/(A_shock + A), K_max A_n/(A_noise + A_n), K_entropy), each trigger
//   that is switched off contributing 0;
//   K decays over the last step as dK/dt = -(K - K_min)/tau, tau = decay h / min_b v_sig,ab,
//   then jumps to K_des where that is larger.
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <stdexcept>
#include <vector>

#include "relsph/solver/dissipation.hpp"
#include "relsph/solver/kernels.hpp"
#include "relsph/solver/pair_interactions.hpp"
#include "relsph/solver/particles.hpp"

namespace relsph::solver {

/// K_des of the switch from the shock indicator (only while compression strengthens) and the
/// noise indicator.
inline double desired_dissipation(const DissipationParams& d, double shock_indicator,
                                  bool compressing, double noise_indicator) {
  const double k_shock = compressing && d.shock_trigger
                             ? d.K_max * shock_indicator / (d.A_shock + shock_indicator)
                             : 0.0;
  const double k_noise = d.K_max * noise_indicator / (d.A_noise + noise_indicator);
  return std::max(k_shock, k_noise);
}

/// K_entropy of the entropy trigger from the dimensionless entropy rate E = |dq|/u tau/dt.
inline double entropy_dissipation(const DissipationParams& d, double rate) {
  if (!(rate > d.entropy_rate_low)) return 0.0;
  const double x = std::min(1.0, std::log(rate / d.entropy_rate_low) /
                                     std::log(d.entropy_rate_high / d.entropy_rate_low));
  return d.K_max * x * x * x * (10.0 + x * (-15.0 + 6.0 * x));
}

/// The entropy rate E = |dq|/u tau/dt of one particle between two step boundaries:
/// dq = u1 - u0 - (P0/n0^2 + P1/n1^2)/2 (n1 - n0), tau = h/v_sig.
inline double entropy_rate(double n0, double u0, double p0, double n1, double u1, double p1,
                           double tau, double dt) {
  const double dq = (u1 - u0) - 0.5 * (p0 / (n0 * n0) + p1 / (n1 * n1)) * (n1 - n0);
  const double u = std::max(u0, u1);
  if (!(u > 0.0) || !(dt > 0.0)) return 0.0;
  return std::abs(dq) / u * tau / dt;
}

/// Velocity divergence and |grad N|, |grad P| of every real particle (gradient_pair), or of the
/// `due` ones.
template <class Physics, class Nb>
void compute_gradients(const ParticleSet<Physics::D>& p, const Nb& nb, std::vector<double>& div_v,
                       std::vector<double>& grad_n_norm, std::vector<double>& grad_p_norm,
                       int threads, const ParticleMask* due = nullptr) {
  constexpr int D = Physics::D;
  using Kernel = typename Physics::Kernel;
  using Ops = KernelOps<Kernel, D>;
  const std::size_t nr = p.n_real;
  div_v.resize(p.size());
  grad_n_norm.resize(nr);
  grad_p_norm.resize(nr);
#pragma omp parallel for schedule(static) num_threads(threads)
  for (std::size_t a = 0; a < nr; ++a) {
    if (!selected(due, a)) continue;
    const double ha = p.h[a];
    const double hinv = 1.0 / ha;
    GradientSums<D> g;
    nb.for_each_within(a, Ops::support * ha,
                       [&](std::size_t b) { gradient_pair<Kernel, D>(p, a, ha, hinv, b, g); });
    if constexpr (D == 1) {
      div_v[a] = g.grad_v(0, 0) / g.moment(0, 0);
      grad_n_norm[a] = std::abs(g.grad_N[0] / g.moment(0, 0));
      grad_p_norm[a] = std::abs(g.grad_P[0] / g.moment(0, 0));
    } else {
      const auto inv = g.moment.inverse().eval();
      div_v[a] = (g.grad_v * inv).trace();
      grad_n_norm[a] = (inv.transpose() * g.grad_N).norm();
      grad_p_norm[a] = (inv.transpose() * g.grad_P).norm();
    }
  }
}

/// The noise indicator of every real particle (noise_pair), or of the `active` ones.
template <class Physics, class Nb>
void compute_noise(const ParticleSet<Physics::D>& p, const Nb& nb, const std::vector<double>& div_v,
                   const DissipationParams& diss, std::vector<double>& noise, int threads,
                   const ParticleMask* active = nullptr) {
  constexpr int D = Physics::D;
  const std::size_t nr = p.n_real;
  noise.resize(nr);
#pragma omp parallel for schedule(static) num_threads(threads)
  for (std::size_t a = 0; a < nr; ++a) {
    if (!selected(active, a)) continue;
    const double ha = p.h[a];
    double s1 = 0.0;
    double s2 = 0.0;
    nb.for_each_within(a, ha, [&](std::size_t b) { noise_pair<D>(p, a, ha, b, div_v, s1, s2); });
    if (div_v[a] < 0.0) s1 = -s1;
    noise[a] = (s2 > diss.noise_floor * p.cs[a] / ha && s2 > 0.0) ? std::abs(s1 / s2 - 1.0) : 0.0;
  }
}

/// The switch's state between steps and its update, once per step (first stage).
template <class Physics>
class DissipationSwitch {
 public:
  static constexpr int D = Physics::D;

  /// The history of n_real particles; the entropy trigger's (n, u, P) only where it is on.
  void reset(std::size_t n_real, bool entropy_trigger) {
    div_prev_.assign(n_real, 0.0);
    vsig_min_.assign(n_real, 0.0);
    const std::size_t entropy = entropy_trigger ? n_real : 0;
    n_prev_.assign(entropy, 0.0);
    u_prev_.assign(entropy, 0.0);
    p_prev_.assign(entropy, 0.0);
  }
  /// Calls f on each per-particle field that follows the real particles when they are
  /// re-ordered (an empty field, the entropy trigger's when it is off, is left alone by the
  /// caller: ParticleOrder permutes only fields of the real particles' size).
  template <class F>
  void for_each_field(F&& f) {
    for (std::vector<double>* field : {&div_prev_, &vsig_min_, &n_prev_, &u_prev_, &p_prev_})
      f(*field);
  }

  /// Decays K over the last step `dt_prev` (0 at the start) and raises it to K_des. Block time
  /// steps: only the `active` particles, each over its own last step `elapsed[i]`, from the
  /// gradients of the `due` ones (the active ones and their neighbours).
  template <class Nb>
  void update(ParticleSet<D>& p, const Nb& nb, const DissipationParams& d, double dt_last,
              int threads, const BlockMasks* block = nullptr) {
    const ParticleMask* due = block ? block->due : nullptr;
    const ParticleMask* active = block ? block->active : nullptr;
    const std::size_t nr = p.n_real;
    if (d.entropy_trigger && n_prev_.size() < nr) {
      throw std::logic_error(
          "DissipationSwitch::update: the entropy trigger is on, but reset() was told it is off");
    }
    compute_gradients<Physics>(p, nb, div_, grad_n_, grad_p_, threads, due);
    for (std::size_t g = nr; g < p.size(); ++g) div_[g] = div_[p.source[g]];
    if (d.noise_trigger) {
      compute_noise<Physics>(p, nb, div_, d, noise_, threads, active);
    } else {
      noise_.assign(nr, 0.0);
    }
#pragma omp parallel for schedule(static) num_threads(threads)
    for (std::size_t i = 0; i < nr; ++i) {
      if (p.frozen[i] || !selected(active, i)) continue;
      const double dt_prev = block ? (*block->elapsed)[i] : dt_last;
      if (dt_prev > 0.0 && vsig_min_[i] > 0.0) {
        const double tau = d.decay * p.h[i] / vsig_min_[i];
        p.K[i] = d.K_min + (p.K[i] - d.K_min) * std::exp(-dt_prev / tau);
      }
      const bool compressing = div_[i] < -d.shock_floor * p.cs[i] / p.h[i] &&
                               (dt_prev > 0.0 ? div_[i] - div_prev_[i] < 0.0 : true);
      const double shock = d.pressure_indicator ? p.h[i] * grad_p_[i] / std::max(p.P[i], 1e-300)
                                                : p.h[i] * grad_n_[i] / p.N[i];
      double k_des = desired_dissipation(d, shock, compressing, noise_[i]);
      if (d.entropy_trigger) {
        if (dt_prev > 0.0) {
          const double tau = p.h[i] / std::max(vsig_min_[i], p.cs[i]);
          k_des = std::max(
              k_des, entropy_dissipation(d, entropy_rate(n_prev_[i], u_prev_[i], p_prev_[i], p.n[i],
                                                         p.u[i], p.P[i], tau, dt_prev)));
        }
        n_prev_[i] = p.n[i];
        u_prev_[i] = p.u[i];
        p_prev_[i] = p.P[i];
      }
      p.K[i] = std::max(p.K[i], k_des);
      div_prev_[i] = div_[i];
    }
    for (std::size_t g = nr; g < p.size(); ++g) p.K[g] = p.K[p.source[g]];
  }

  /// Records each real particle's (or each `active` one's) smallest pair signal speed of this
  /// step (the decay time).
  void record_signal_speeds(const std::vector<double>& vsig_min, std::size_t n_real,
                            const ParticleMask* active = nullptr) {
    for (std::size_t i = 0; i < n_real; ++i)
      if (selected(active, i)) vsig_min_[i] = vsig_min[i];
  }

 private:
  std::vector<double> div_;
  std::vector<double> div_prev_;
  std::vector<double> grad_n_;
  std::vector<double> grad_p_;
  std::vector<double> noise_;
  std::vector<double> vsig_min_;
  std::vector<double> n_prev_;  ///< entropy trigger: n, u, P at the last step's first stage
  std::vector<double> u_prev_;
  std::vector<double> p_prev_;
};

}  // namespace relsph::solver

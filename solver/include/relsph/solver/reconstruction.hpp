#pragma once
// Reconstruction-limited dissipation: one limiter factor f_ab in [0, 1] per pair that scales
// K_ab in both dissipative terms (Pi_ab and Omega_ab alike, so the heating keeps the kinetic
// energy it removes and sum nu S, sum nu eps stay exact invariants: f_ab = f_ba).
//
// The canonical momentum S is reconstructed from both particles to the pair midpoint with
// linearly exact slopes G_a = dS/dx (R10 §2.5's gradient estimate, applied to S) limited by a
// function of the ratio of the two directional slopes (van Leer's, as in CRKSPH, Frontiere et
// al. 2017, and MAGMA2, Rosswog 2020; or minmod):
//   g_a = e.G_a.e, A = g_a / g_b, Phi_ab = 4A/(1 + A)^2 (van Leer: Phi (g_a + g_b)/2 is the
//   harmonic mean of the slopes) or 2 min(A, 1/A)/(1 + min(A, 1/A)) (minmod: the smaller slope),
//   0 where the slopes differ in sign,
//   dS^R = (S_a - S_b).e - Phi_ab |r_ab| (g_a + g_b) / 2,
//   f_ab = clamp(dS^R / (S_a - S_b).e, 0, 1).
// In smooth flow the midpoint values agree to O(h^2) and f_ab -> 0; at a discontinuity the
// slopes disagree, Phi -> 0 and the raw jump (f = 1) comes back.
//
// Reconstructing S and eps separately into Pi and Omega drove the thermal energy of some
// particle negative within 50 steps on the mild shock tube (a first test); the common factor
// does not (shock_accuracy.md §2.7).
#include <Eigen/Core>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

#include "relsph/solver/dissipation.hpp"
#include "relsph/solver/ghosts.hpp"
#include "relsph/solver/kernels.hpp"
#include "relsph/solver/particles.hpp"

namespace relsph::solver {

template <int D>
using SlopeMatrix = Eigen::Matrix<double, D, D>;

/// Phi_ab of two slopes, zero when they differ in sign or one vanishes. Symmetric in
/// (g_a, g_b), in [0, 1], 1 for equal slopes.
inline double slope_limiter(SlopeLimiter kind, double g_a, double g_b) {
  if (!(g_a * g_b > 0.0) || kind == SlopeLimiter::None) return 0.0;
  if (kind == SlopeLimiter::Minmod) {
    const double ratio = std::min(g_a / g_b, g_b / g_a);
    return 2.0 * ratio / (1.0 + ratio);
  }
  const double ratio = g_a / g_b;
  return std::min(1.0, 4.0 * ratio / ((1.0 + ratio) * (1.0 + ratio)));
}

/// f_ab from the line-of-sight jump ds = (S_a - S_b).e, the directional slopes g_a, g_b
/// (e.G.e) and the pair distance r. No jump: no limiting (f = 1).
inline double reconstruction_factor(SlopeLimiter kind, double ds, double g_a, double g_b,
                                    double r) {
  if (ds == 0.0) return 1.0;
  const double ds_rec = ds - 0.5 * slope_limiter(kind, g_a, g_b) * r * (g_a + g_b);
  return std::clamp(ds_rec / ds, 0.0, 1.0);
}

/// The limiter's floor for an approaching pair (reconstruction_mach = M > 0): min(1, w/(M c_s)),
/// with w = (v_b - v_a)/(1 - v_a v_b) the relativistic difference of the line-of-sight velocities
/// (e from b to a; w > 0 when they approach) and c_s the pair's mean sound speed. A shock, where
/// neighbours close at a good fraction of the sound speed whatever the resolution, keeps its
/// full K; in smooth flow w/c_s ~ h |grad v|/c_s -> 0 as the resolution grows, and at a
/// contact the velocity is continuous, so the limiter decides there. Symmetric in (a, b).
inline double compression_floor(double va_par, double vb_par, double cs_a, double cs_b,
                                double mach) {
  const double w = (vb_par - va_par) / (1.0 - va_par * vb_par);
  if (!(w > 0.0)) return 0.0;
  const double reference = mach * 0.5 * (cs_a + cs_b);
  return w >= reference ? 1.0 : w / reference;
}

/// The directional slope e.G.e.
template <int D>
inline double directional_slope(const SlopeMatrix<D>& g, const Vec<D>& e) {
  if constexpr (D == 1) {
    return g(0, 0);
  } else {
    return e.dot(g * e);
  }
}

/// The moment and momentum sums of the linearly exact gradient of S at a:
///   M = sum_b nu_b (x_b - x_a) (grad_a W_ab(h_a))^T,  G M = sum_b nu_b (S_b - S_a) grad^T.
template <int D>
struct MomentumSlopeSums {
  SlopeMatrix<D> moment = SlopeMatrix<D>::Zero();
  SlopeMatrix<D> grad_S = SlopeMatrix<D>::Zero();
};

template <class Kernel, int D>
inline void momentum_slope_pair(const ParticleSet<D>& p, std::size_t a, double ha, std::size_t b,
                                MomentumSlopeSums<D>& sums) {
  using Ops = KernelOps<Kernel, D>;
  if (b == a) return;
  const Vec<D> r = p.x[a] - p.x[b];
  const double rr = D == 1 ? std::abs(r[0]) : r.norm();
  if (rr == 0.0 || rr >= Ops::support * ha) return;
  const Vec<D> grad = Ops::radial_derivative(rr, ha) / rr * r;  // grad_a W_ab(h_a)
  const double nu_b = p.nu[b];
  sums.moment -= nu_b * r * grad.transpose();
  sums.grad_S += nu_b * (p.S[b] - p.S[a]) * grad.transpose();
}

/// G_a = dS/dx at every particle (ghosts from their sources: a mirror across axis d reverses
/// S_d and x_d, so G_ij changes sign when exactly one of i, j is d). With a switch
/// (`switched`), only where a pair with K_ab > 0 will use it: the particle or one of its
/// neighbours has K > 0 (elsewhere G is left at 0), so that smooth flow with K = 0 does not pay
/// for the pass.
template <class Kernel, int D, class Nb>
void compute_momentum_slopes(const ParticleSet<D>& p, const Nb& nb, bool switched,
                             std::vector<SlopeMatrix<D>>& slopes, int threads,
                             const ParticleMask* due = nullptr) {
  using Ops = KernelOps<Kernel, D>;
  const std::size_t nr = p.n_real;
  slopes.resize(p.size());
#pragma omp parallel for schedule(static) num_threads(threads)
  for (std::size_t a = 0; a < nr; ++a) {
    if (!selected(due, a)) continue;
    if (switched) {
      bool used = p.K[a] > 0.0;
      if (!used) nb.for_each_symmetric(a, [&](std::size_t b) { used = used || p.K[b] > 0.0; });
      if (!used) {
        slopes[a] = SlopeMatrix<D>::Zero();
        continue;
      }
    }
    const double ha = p.h[a];
    MomentumSlopeSums<D> sums;
    nb.for_each_within(a, Ops::support * ha,
                       [&](std::size_t b) { momentum_slope_pair<Kernel, D>(p, a, ha, b, sums); });
    const double det = sums.moment.determinant();
    slopes[a] = det != 0.0 ? (sums.grad_S * sums.moment.inverse()).eval() : SlopeMatrix<D>::Zero();
  }
  copy_tensor_to_ghosts(p, slopes);
}

}  // namespace relsph::solver

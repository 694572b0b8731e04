#pragma once
// Integral-approach (matrix-corrected) gradients for the pressure terms of the force
// (physics.gradient = "integral"; Garcia-Senz, Cabezon & Escartin 2012, A&A 538, A9; Rosswog
// 2015, MNRAS 448, 3628, for SR-SPH). The kernel gradient grad_a W_ab(h_a) of R10 eqs. 2.27-2.28
// is replaced by
//   G_a(r_ab) = C_a (r_b - r_a) W_ab(h_a),   C_a = [sum_b (nu_b/N_b) (r_b - r_a)(r_b - r_a)^T
//   W_ab(h_a)]^-1,
// so that the gradient estimate sum_b (nu_b/N_b) (f_b - f_a) G_a is exact for any linear f,
// whatever the particle order (with the kernel gradient only on a regular lattice). The force
// uses G in the sum form of R10, whose zeroth-order error on a disordered set remains (about as
// large as the kernel gradient's on jittered lattices): the gain is measured per scene (README).
// Where a particle's neighbours nearly lie on a line (a plane in 3-D), it keeps the kernel
// gradient (integral_moment_usable). The
// pair's other term grad_a W_ab(h_b) becomes -G_b(r_ba) = C_b (r_b - r_a) W_ab(h_b): the pair term
// stays antisymmetric, so sum nu S and sum nu eps are still conserved exactly; it is no longer
// central, so the angular momentum is not (Rosswog 2015 §2.3). As there, the grad-h factor Omega
// is not used with these gradients (it belongs to the kernel gradient's variational derivation).
// The dissipative terms keep the kernel gradient (a central, dissipative pair term).
// The kernel's normalisation cancels between C and W, and is left out of both.
#include <Eigen/Core>
#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <vector>

#include "relsph/solver/errors.hpp"
#include "relsph/solver/ghosts.hpp"
#include "relsph/solver/kernels.hpp"
#include "relsph/solver/particles.hpp"

namespace relsph::solver {

template <int D>
using IntegralMatrix = Eigen::Matrix<double, D, D>;

/// Adds b's term (nu_b/N_b) (r_b - r_a)(r_b - r_a)^T w(|r_ab|/h_a) to the moment of a
/// (unnormalised kernel shape w).
template <class Kernel, int D>
inline void integral_moment_pair(const ParticleSet<D>& p, std::size_t a, double hinv, std::size_t b,
                                 IntegralMatrix<D>& moment) {
  if (b == a) return;
  const Vec<D> r = p.x[b] - p.x[a];
  const double q = (D == 1 ? std::abs(r[0]) : r.norm()) * hinv;
  if (q >= Kernel::support) return;
  moment += (p.nu[b] / p.N[b] * Kernel::shape(q)) * (r * r.transpose());
}

/// The moment's inverse is used only where the moment is well conditioned: its smallest
/// eigenvalue at least this fraction of its largest (a condition number up to 1000, as SWIFT's
/// MAGMA2 allows 999). Neighbours close to a line (a plane in 3-D) make the inverse, and with it
/// the pressure force, grow without bound (a 2-D zigzag row of offset 2e-5 h: |dS/dt| 7.7e4
/// against 3e-4 with the kernel gradient); such a particle takes the kernel gradient instead.
inline constexpr double kIntegralConditionLimit = 1e-3;

/// Whether the moment is finite and well conditioned (kIntegralConditionLimit).
template <int D>
inline bool integral_moment_usable(const IntegralMatrix<D>& moment) {
  if (!moment.allFinite()) return false;
  if constexpr (D == 1) {
    return moment(0, 0) > 0.0;
  } else {
    const Eigen::SelfAdjointEigenSolver<IntegralMatrix<D>> eigen(moment, Eigen::EigenvaluesOnly);
    const auto& lambda = eigen.eigenvalues();  // ascending
    return lambda[D - 1] > 0.0 && lambda[0] >= kIntegralConditionLimit * lambda[D - 1];
  }
}

/// C_a and whether particle a uses it, at every real particle (with `due`, the selected ones and
/// every frozen one, whose C a due partner may read) from its neighbours within its support, and
/// at every ghost from its source. Returns the number of particles that fall back to the kernel
/// gradient (integral_moment_usable); a moment that is not finite stops the run naming the
/// particle (an upstream failure: the positions or densities are not finite).
template <class Kernel, int D, class Nb>
long compute_integral_matrices(const ParticleSet<D>& p, const Nb& nb,
                               std::vector<IntegralMatrix<D>>& matrices,
                               std::vector<std::uint8_t>& usable, int threads,
                               const ParticleMask* due = nullptr) {
  const std::size_t nr = p.n_real;
  matrices.resize(p.size());
  usable.resize(p.size());
  long fallbacks = 0;
  long not_finite = -1;
#pragma omp parallel for schedule(static) num_threads(threads) reduction(+ : fallbacks)
  for (std::size_t a = 0; a < nr; ++a) {
    if (!selected(due, a) && !p.frozen[a]) continue;
    const double hinv = 1.0 / p.h[a];
    IntegralMatrix<D> moment = IntegralMatrix<D>::Zero();
    nb.for_each_within(a, Kernel::support * p.h[a], [&](std::size_t b) {
      integral_moment_pair<Kernel, D>(p, a, hinv, b, moment);
    });
    if (!moment.allFinite()) {
#pragma omp critical
      not_finite =
          not_finite < 0 ? static_cast<long>(a) : std::min(not_finite, static_cast<long>(a));
    }
    usable[a] = integral_moment_usable<D>(moment) ? 1 : 0;
    if (usable[a]) {
      matrices[a] = moment.inverse();
    } else {
      matrices[a] = IntegralMatrix<D>::Zero();
      ++fallbacks;
    }
  }
  if (not_finite >= 0) {
    const auto a = static_cast<std::size_t>(not_finite);
    std::ostringstream msg;
    msg << "integral-approach gradients: the moment matrix of particle " << p.id[a]
        << " at x = " << p.x[a].transpose() << " is not finite (h = " << p.h[a]
        << ", N = " << p.N[a] << ")";
    throw NumericalError(msg.str());
  }
  copy_tensor_to_ghosts(p, matrices);
  for (std::size_t g = nr; g < p.size(); ++g) usable[g] = usable[p.source[g]];
  return fallbacks;
}

}  // namespace relsph::solver

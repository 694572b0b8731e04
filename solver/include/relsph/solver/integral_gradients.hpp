#pragma once
// Integral-approach (matrix-corrected) gradients for the pressure terms of the force
// (physics.gradient = "integral"; Garcia-Senz, Cabezon & Escartin 2012, A&A 538, A9; Rosswog
// 2015, MNRAS 448, 3628, for SR-SPH). The kernel gradient grad_a W_ab(h_a) of R10 eqs. 2.27-2.28
// is replaced by
//   G_a(r_ab) = C_a (r_b - r_a) W_ab(h_a),   C_a = [sum_b (nu_b/N_b) (r_b - r_a)(r_b - r_a)^T
//   W_ab(h_a)]^-1,
// so that sum_b (nu_b/N_b) (f_b - f_a) G_a is the exact gradient of any linear f, whatever the
// particle order (the kernel gradient is exact only on a regular lattice, and its error on a
// disordered one, the "E0" error, is what the pressure force turns into particle noise). The
// pair's other term grad_a W_ab(h_b) becomes -G_b(r_ba) = C_b (r_b - r_a) W_ab(h_b): the pair term
// stays antisymmetric, so sum nu S and sum nu eps are still conserved exactly; it is no longer
// central, so the angular momentum is not (Rosswog 2015 §2.3). As there, the grad-h factor Omega
// is not used with these gradients (it belongs to the kernel gradient's variational derivation).
// The dissipative terms keep the kernel gradient (a central, dissipative pair term).
// The kernel's normalisation cancels between C and W, and is left out of both.
#include <Eigen/Core>
#include <Eigen/LU>
#include <cmath>
#include <cstddef>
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

/// C_a = moment^-1, or a NumericalError naming the particle when its neighbours do not span the
/// D dimensions (a moment without an inverse).
template <int D>
inline IntegralMatrix<D> invert_integral_moment(const IntegralMatrix<D>& moment,
                                                const ParticleSet<D>& p, std::size_t a) {
  const double det = moment.determinant();
  const double scale = std::pow(moment.trace() / D, D);
  if (!(std::abs(det) > 1e-12 * scale) || !std::isfinite(det)) {
    std::ostringstream msg;
    msg << "integral-approach gradients: the neighbours of particle " << p.id[a]
        << " at x = " << p.x[a].transpose() << " do not span " << D
        << " dimensions (moment determinant " << det << " against " << scale
        << "); use physics.gradient = \"kernel\" or more neighbours (physics.eta)";
    throw NumericalError(msg.str());
  }
  return moment.inverse();
}

/// C_a at every real particle (with `due`, the selected ones) from its neighbours within its
/// support, and at every ghost from its source (a mirror across axis d reverses x_d, so C_ij
/// changes sign when exactly one of i, j is d).
template <class Kernel, int D, class Nb>
void compute_integral_matrices(const ParticleSet<D>& p, const Nb& nb,
                               std::vector<IntegralMatrix<D>>& matrices, int threads,
                               const ParticleMask* due = nullptr) {
  const std::size_t nr = p.n_real;
  matrices.resize(p.size());
  long singular = -1;
#pragma omp parallel for schedule(static) num_threads(threads)
  for (std::size_t a = 0; a < nr; ++a) {
    if (!selected(due, a)) continue;
    const double hinv = 1.0 / p.h[a];
    IntegralMatrix<D> moment = IntegralMatrix<D>::Zero();
    nb.for_each_within(a, Kernel::support * p.h[a], [&](std::size_t b) {
      integral_moment_pair<Kernel, D>(p, a, hinv, b, moment);
    });
    try {
      matrices[a] = invert_integral_moment<D>(moment, p, a);
    } catch (const NumericalError&) {
#pragma omp critical
      singular = static_cast<long>(a);
    }
  }
  if (singular >= 0) {
    const auto a = static_cast<std::size_t>(singular);
    IntegralMatrix<D> moment = IntegralMatrix<D>::Zero();
    nb.for_each_within(a, Kernel::support * p.h[a], [&](std::size_t b) {
      integral_moment_pair<Kernel, D>(p, a, 1.0 / p.h[a], b, moment);
    });
    invert_integral_moment<D>(moment, p, a);  // throws the diagnosis
  }
  copy_tensor_to_ghosts(p, matrices);
}

}  // namespace relsph::solver

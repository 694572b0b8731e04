#pragma once
// Density and smoothing length, solved together per particle (SPEC.md §2):
//   N_a = sum_b nu_b W(|r_a - r_b|, h_a),   h_a = eta (nu_a / N_a)^(1/D),
// as the root of F(h) = sum_b nu_b W(r_ab, h) - nu_a (eta/h)^D by Newton's method with a
// bisection safeguard; then the grad-h factor
//   Omega_a = 1 - (dh_a/dN_a) sum_b nu_b dW_ab(h_a)/dh_a,   dh/dN = -h/(D N).
// Frozen particles keep their density. Non-convergence is reported, never ignored.
//
// The iteration starts from h extrapolated linearly in time from the particle's last two solves
// (ParticleSet::h_time, h_rate). The extrapolation's error is second order in the step, so it
// saves one Newton pass where h moves fast (gauge wave at 400 particles: 3.1 -> 2.1 passes per
// particle and stage) and ends the iteration in one pass where the step is small enough for its
// error to fall below the tolerance (gauge wave at 10 000 particles: 2.0 -> 1.23). The guess only
// changes where Newton's method starts: the solution is the same to the tolerance.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <sstream>
#include <vector>

#include "relsph/solver/errors.hpp"
#include "relsph/solver/kernels.hpp"
#include "relsph/solver/neighbours.hpp"
#include "relsph/solver/pair_interactions.hpp"
#include "relsph/solver/particles.hpp"
#include "relsph/solver/threads.hpp"

namespace relsph::solver {

struct DensityStats {
  long iterations = 0;  ///< Newton iterations summed over particles
};

/// Relative tolerance on h of the density iteration. N is always the kernel sum at the stored h;
/// the tolerance bounds how far h may be from eta (nu/N)^(1/D). 1e-9 saves a Newton pass in
/// evolving regions against 1e-12 (mild shock tube: 2.02 -> 1.5 passes per particle and stage)
/// and changes no L1 error in its first four digits.
inline constexpr double kDensityTolerance = 1e-9;

/// Candidates are gathered within kCandidateSlack kernel supports, so that h may grow by 20 %
/// during the iteration before they are gathered again.
inline constexpr double kCandidateSlack = 1.2;

/// Whether a particle last solved `since` ago has a rate to extrapolate along: not when it was
/// solved at this time already (as when the ghosts are widened), nor when no solve gave its h
/// (h_time = NaN, so `since` is NaN).
inline bool extrapolates(double since) { return std::abs(since) > 0.0; }

/// The starting guess of the h iteration: the last h, extrapolated along its rate over the time
/// `since` the last solve where extrapolates(since). A guess that more than halves or doubles h
/// is not trusted: the iteration then starts from the last h.
inline double extrapolated_h(double h, double h_rate, double since) {
  if (!extrapolates(since)) return h;
  const double guess = h + h_rate * since;
  return guess > 0.5 * h && guess < 2.0 * h ? guess : h;
}

/// The real particles' h and its history at a step's start, restored when the step is redone, so
/// that a redone step starts every h iteration where the step taken directly would.
class SmoothingLengthHistory {
 public:
  template <int D>
  void save(const ParticleSet<D>& p) {
    const auto nr = static_cast<long>(p.n_real);
    h_.assign(p.h.begin(), p.h.begin() + nr);
    time_.assign(p.h_time.begin(), p.h_time.begin() + nr);
    rate_.assign(p.h_rate.begin(), p.h_rate.begin() + nr);
  }
  template <int D>
  void restore(ParticleSet<D>& p) const {
    std::copy(h_.begin(), h_.end(), p.h.begin());
    std::copy(time_.begin(), time_.end(), p.h_time.begin());
    std::copy(rate_.begin(), rate_.end(), p.h_rate.begin());
  }

 private:
  std::vector<double> h_, time_, rate_;
};

/// `time` is the stage's time, for the starting guesses. `ranges` (one per particle, may be null;
/// backends whose candidates can be kept only) receives each real particle's candidates, a
/// superset of its kernel support, for reuse by the symmetric neighbour search. With `due`, only
/// the selected particles are solved (the others keep their h, N and Omega).
template <class Kernel, int D, bool GradH, class Nb>
DensityStats solve_density(ParticleSet<D>& p, const Nb& nb, double eta, int threads, double time,
                           std::vector<typename Nb::Candidates>* ranges = nullptr,
                           const ParticleMask* due = nullptr) {
  using Ops = KernelOps<Kernel, D>;
  using Candidates = typename Nb::Candidates;
  const std::size_t nr = p.n_real;
  const double eta_d = Ops::ipow(eta);
  long failed = -1;
  long total_iterations = 0;
#pragma omp parallel for schedule(static) num_threads(threads) reduction(+ : total_iterations)
  for (std::size_t a = 0; a < nr; ++a) {
    const int slot = thread_slot();
    if (p.frozen[a] || !selected(due, a)) continue;
    const Vec<D> xa = p.x[a];
    const double nu_a = p.nu[a];
    const double h_last = p.h[a];
    const double since = time - p.h_time[a];
    double h = extrapolated_h(h_last, p.h_rate[a], since);
    double lo = 0.0;
    double hi = 0.0;  // 0: no upper bound yet
    // Candidates within a slack of 20 % above the support: the kernels filter q >= support, and
    // the range is widened only if h grows beyond the slack during the iteration.
    constexpr double kSlack = kCandidateSlack;
    double h_range = h;
    Candidates range = nb.gather(a, kSlack * Ops::support * h, Candidates{}, slot);
    // sum_b nu_b W(r_ab, h) and sum_b nu_b dW/dh over the candidates in `range`.
    const auto accumulate = [&](double hh, const Candidates& rg, double& w_sum, double& dw_sum) {
      const double hinv = 1.0 / hh;
      const double norm = Ops::norm(hinv);
      double s0 = 0.0;
      double s1 = 0.0;
      nb.for_each_with_distance(rg, xa, [&](std::size_t b, double r) {
        density_pair<Kernel, D>(r, hinv, p.nu[b], s0, s1);
      });
      w_sum = norm * s0;
      dw_sum = -norm * hinv * s1;
    };
    double sum = 0.0;
    double dsum = 0.0;  // sum nu_b dW/dh
    bool converged = false;
    int it = 0;
    for (; it < 100; ++it) {
      if (h > h_range) {
        h_range = h;
        range = nb.gather(a, kSlack * Ops::support * h, range, slot);
      }
      sum = 0.0;
      dsum = 0.0;
      accumulate(h, range, sum, dsum);
      const double target = nu_a * eta_d * Ops::ipow(1.0 / h);
      const double f = sum - target;
      const double df = dsum + D * target / h;
      if (f < 0.0) {
        lo = h;
      } else {
        hi = h;
      }
      double next = h - f / df;
      if (!(next > lo) || (hi > 0.0 && !(next < hi)) || !std::isfinite(next)) {
        next = hi > 0.0 ? 0.5 * (lo + hi) : 2.0 * h;
      }
      if (std::abs(next - h) <= kDensityTolerance * h) {
        // Keep the h at which the sums were taken, so that N and Omega belong exactly to the
        // stored h (which satisfies h = eta (nu/N)^(1/D) to the tolerance).
        converged = true;
        break;
      }
      h = next;
    }
    if (!converged) {
#pragma omp critical
      failed = static_cast<long>(a);
      continue;
    }
    p.h[a] = h;
    p.N[a] = sum;
    if (extrapolates(since)) p.h_rate[a] = (h - h_last) / since;
    p.h_time[a] = time;
    if constexpr (Nb::reuses_candidates) {
      if (ranges) (*ranges)[a] = range;
    }
    if constexpr (GradH) p.omega[a] = 1.0 + h / (D * sum) * dsum;
    total_iterations += it + 1;
  }
  if (failed >= 0) {
    const auto a = static_cast<std::size_t>(failed);
    std::ostringstream msg;
    msg << "density/smoothing-length iteration did not converge for particle " << p.id[a]
        << " at x = " << p.x[a].transpose() << " (nu = " << p.nu[a] << ", last h = " << p.h[a]
        << ", N = " << p.N[a] << ")";
    throw NumericalError(msg.str());
  }
  return {total_iterations};
}

}  // namespace relsph::solver

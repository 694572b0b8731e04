#pragma once
// The metric at the particles of a run on a curved background (SPEC.md §3): evaluated at every
// particle (ghosts included) at each stage's time, and at the real particles where the last
// stage of a step lands, which the next step's first stage reuses where (t, x) are the same.
// Also the admissible set there: (eps + beta.S)/alpha >= sqrt(1 + gamma^ij S_i S_j), which
// depends on the position through the metric (simulation.hpp checks each stage where it lands).
// Flat space never constructs one of these (Simulation's `curved` is false).
#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

#include "relsph/solver/metric.hpp"
#include "relsph/solver/metric_terms.hpp"
#include "relsph/solver/particles.hpp"
#include "relsph/solver/recovery.hpp"

namespace relsph::solver {

template <class Metric, int D>
class MetricPoints {
 public:
  using V = Vec<D>;

  /// The metric at every particle of p at stage_time (reusing the landed values where the
  /// particle has not moved since and the time is the landing time).
  void update(const Metric& metric, double stage_time, const ParticleSet<D>& p, int threads) {
    points_.resize(p.size());
    const bool landed = stage_time == landed_time_;
    const std::size_t cached = landed ? landed_x_.size() : 0;
#pragma omp parallel for schedule(static) num_threads(threads)
    for (std::size_t i = 0; i < p.size(); ++i) {
      if (i < cached && p.x[i] == landed_x_[i]) {
        points_[i] = landed_metric_[i];
      } else {
        points_[i] = metric_at<Metric, D>(metric, stage_time, p.x[i]);
      }
    }
  }

  /// Prepares for n_real landings at time t (the last stage of a step).
  void begin_landing(std::size_t n_real, double t) {
    landed_metric_.resize(n_real);
    landed_x_.resize(n_real);
    landed_time_ = t;
  }
  /// Evaluates the metric where real particle i landed; returns whether (S, eps) is admissible
  /// there. Safe to call concurrently for different i.
  bool land(std::size_t i, const Metric& metric, const V& x, const V& S, double eps) {
    landed_metric_[i] = metric_at<Metric, D>(metric, landed_time_, x);
    landed_x_[i] = x;
    return admissible_at(landed_metric_[i], S, eps);
  }

  /// Every real, unfrozen particle of p in the admissible set at this stage's metric.
  bool admissible(const ParticleSet<D>& p, int threads) const {
    int outside = 0;
#pragma omp parallel for schedule(static) num_threads(threads) reduction(+ : outside)
    for (std::size_t i = 0; i < p.n_real; ++i) {
      if (!p.frozen[i] && !admissible_at(points_[i], p.S[i], p.eps[i])) ++outside;
    }
    return outside == 0;
  }

  /// The metric at every particle, this stage.
  const std::vector<LocalMetric<D>>& points() const { return points_; }

  /// In the admissible set at the metric m: (eps + beta.S)/alpha >= sqrt(1 + gamma^ij S_i S_j).
  static bool admissible_at(const LocalMetric<D>& m, const V& S, double eps) {
    return eulerian_energy<D>(m, S, eps) >=
           std::sqrt(1.0 + spatial_norm2_upper<D>(m, S)) * (1.0 - kColdTolerance);
  }

 private:
  std::vector<LocalMetric<D>> points_;
  std::vector<LocalMetric<D>> landed_metric_;  ///< at the real particles after the last stage
  std::vector<V> landed_x_;                    ///< where landed_metric_ was evaluated
  double landed_time_ = std::numeric_limits<double>::quiet_NaN();  ///< and when
};

}  // namespace relsph::solver

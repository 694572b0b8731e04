#pragma once
// Cold test particles on a fixed metric: P = 0, no SPH sums. With w = 1 the momentum equation
// of SPEC.md §3 is the geodesic equation for the covariant four-velocity, S_i = u_i:
//   dS_i/dt = (Theta/2) v^mu v^nu d_i g_mu_nu,   deps^/dt = -(Theta/2) v^mu v^nu d_t g_mu_nu,
// with eps^ = -u_t = E, and the velocity from the normalisation u.u = -1: W = sqrt(1 + gamma^ij
// S_i S_j) (the Eulerian Lorentz factor), v^i = alpha gamma^ij S_j / W - beta^i, Theta = W/alpha
// (metric_terms.hpp, the recovery with w = 1). Integrated with the SSP Runge–Kutta schemes of
// integrator.hpp at a fixed step (the scene's time.dt), so the error falls at the scheme's order;
// the conserved E = -u_t and, in the equatorial plane, L = x u_y - y u_x measure the drift.
#include <cmath>
#include <sstream>
#include <vector>

#include "relsph/solver/errors.hpp"
#include "relsph/solver/integrator.hpp"
#include "relsph/solver/metric.hpp"
#include "relsph/solver/metric_terms.hpp"
#include "relsph/solver/vector.hpp"

namespace relsph::solver {

template <int D, class Metric>
class TestParticles {
 public:
  using V = Vec<D>;

  /// Particles at x with coordinate velocities v (dx/dt) at t = 0.
  TestParticles(const Metric& metric, const std::vector<V>& x, const std::vector<V>& v,
                const std::string& integrator)
      : metric_(metric),
        rk_(make_runge_kutta(integrator)),
        x_(x),
        S_(x.size()),
        eps_(x.size()),
        v_(v) {
    for (std::size_t i = 0; i < x_.size(); ++i) {
      const LocalMetric<D> m = point(0.0, x_[i]);
      const double theta = coordinate_lorentz_factor<D>(m, v_[i]);
      if (!std::isfinite(theta)) {
        std::ostringstream msg;
        msg << "test particle " << i << ": velocity " << v_[i].transpose()
            << " at x = " << x_[i].transpose() << " is not timelike in the " << Metric::name
            << " metric";
        throw InputError(msg.str());
      }
      S_[i] = canonical_momentum<D>(m, v_[i], theta, 1.0);
      eps_[i] = S_[i].dot(v_[i]) + 1.0 / theta;  // = -u_t for w = 1, u = P = 0
    }
  }

  double time() const { return t_; }
  long steps() const { return steps_; }
  const std::vector<V>& positions() const { return x_; }
  const std::vector<V>& momenta() const { return S_; }
  const std::vector<double>& energies() const { return eps_; }
  const std::vector<V>& velocities() const { return v_; }

  /// E = -u_t of particle i from its position and momentum (not from the evolved eps^).
  double energy(std::size_t i) const {
    const LocalMetric<D> m = point(t_, x_[i]);
    const V v = velocity(m, S_[i]);
    const double theta = std::sqrt(1.0 + spatial_norm2_upper<D>(m, S_[i])) / m.alpha;
    return -theta * (m.g.row(0) * four_velocity_direction<D>(v))(0);
  }
  /// L = x u_y - y u_x (0 in 1-D).
  double angular_momentum(std::size_t i) const {
    if constexpr (D >= 2) {
      return x_[i][0] * S_[i][1] - x_[i][1] * S_[i][0];
    } else {
      (void)i;
      return 0.0;
    }
  }

  /// One step of size dt.
  void step(double dt) {
    const std::size_t n = x_.size();
    std::vector<V> x0 = x_, s0 = S_;
    std::vector<double> e0 = eps_;
    double stage_fraction = 0.0;
    for (int k = 0; k < rk_.stages; ++k) {
      const double a = rk_.a[static_cast<std::size_t>(k)];
      const double b = rk_.b[static_cast<std::size_t>(k)];
      const double t_stage = t_ + stage_fraction * dt;
      for (std::size_t i = 0; i < n; ++i) {
        const LocalMetric<D> m = point(t_stage, x_[i]);
        const V v = velocity(m, S_[i]);
        const double theta = std::sqrt(1.0 + spatial_norm2_upper<D>(m, S_[i])) / m.alpha;
        const auto src = metric_source<D>(m, v, theta, 1.0, 0.0);
        x_[i] = a * x0[i] + b * (x_[i] + dt * v);
        S_[i] = a * s0[i] + b * (S_[i] + dt * src.template tail<D>());
        eps_[i] = a * e0[i] + b * (eps_[i] - dt * src[0]);
      }
      stage_fraction = b * (stage_fraction + 1.0);
    }
    t_ += dt;
    ++steps_;
    for (std::size_t i = 0; i < n; ++i) {
      const LocalMetric<D> m = point(t_, x_[i]);
      v_[i] = velocity(m, S_[i]);
      if (!x_[i].allFinite() || !S_[i].allFinite() || !v_[i].allFinite()) {
        std::ostringstream msg;
        msg << "test particle " << i << " left the metric's domain at t = " << t_ << " (step "
            << steps_ << "): x = " << x_[i].transpose() << ", S = " << S_[i].transpose();
        throw NumericalError(msg.str());
      }
    }
  }

 private:
  LocalMetric<D> point(double t, const V& x) const {
    if constexpr (Metric::is_flat) {
      (void)t;
      (void)x;
      return LocalMetric<D>{};
    } else {
      return metric_at<Metric, D>(metric_, t, x);
    }
  }
  static V velocity(const LocalMetric<D>& m, const V& S) {
    const double W = std::sqrt(1.0 + spatial_norm2_upper<D>(m, S));
    return coordinate_velocity<D>(m, S, W, 1.0);
  }

  [[no_unique_address]] Metric metric_;
  RungeKutta rk_;
  std::vector<V> x_, S_;
  std::vector<double> eps_;
  std::vector<V> v_;
  double t_ = 0.0;
  long steps_ = 0;
};

}  // namespace relsph::solver

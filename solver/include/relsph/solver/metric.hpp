#pragma once
// Metric policies (SPEC.md §3). A metric is a policy of the physics configuration:
//   - Minkowski is flat: every metric term is an `if constexpr` branch that compiles away, so the
//     flat-space code is the special-relativistic code, instruction for instruction;
//   - a curved metric writes its components g_mu_nu(t, x, y, z) once, as a template over the
//     scalar type (`components`); evaluated with dual numbers (dual.hpp) at a particle it gives
//     the 3+1 split (lapse alpha, shift beta^i, spatial metric and its inverse, sqrt(gamma)) and
//     the derivatives d_lambda g_mu_nu that the source terms need (LocalMetric).
// A declared metric that does not provide its components does not satisfy MetricPolicy, and a
// Physics with it does not compile (tests/compile_fail proves it).
//
// Units G = c = M = 1, signature (-,+,+,+). Coordinates are those of the metric's own chart; a
// D-dimensional run uses the first D spatial coordinates, which requires the metric to be
// symmetric in the others on the run's plane or line (checked by `dimension_allowed`).
#include <Eigen/Core>
#include <Eigen/LU>
#include <array>
#include <cmath>
#include <concepts>
#include <numbers>
#include <string>

#include "relsph/solver/dual.hpp"
#include "relsph/solver/lorentz_boost.hpp"

namespace relsph::solver {

template <class T>
using MetricComponents = std::array<std::array<T, 4>, 4>;

struct Minkowski {
  static constexpr const char* name = "minkowski";
  static constexpr bool is_flat = true;
  static constexpr bool is_static = true;
};

/// A metric is usable if it is flat, or if it gives its components as a function of the four
/// coordinates for plain and dual scalars, says whether it depends on time, and which run
/// dimensions its symmetry allows.
template <class M>
concept MetricPolicy = M::is_flat ||
    requires(const M& m, const Dual<2>& c, MetricComponents<Dual<2>>& g, int dimension) {
  { M::is_static } -> std::convertible_to<bool>;
  {m.components(c, c, c, c, g)};
  { m.dimension_allowed(dimension) } -> std::convertible_to<bool>;
};

/// The metric at one event, restricted to a D-dimensional run: the block of t and the run's D
/// coordinates (the metric must be block-diagonal in the others there, `dimension_allowed`),
/// the derivatives along them, and the 3+1 split. Index 0 is t, 1..D the run's coordinates;
/// spatial arrays (beta, gamma_inv) are indexed 0..D-1.
template <int D>
struct LocalMetric {
  using Block = Eigen::Matrix<double, D + 1, D + 1>;
  Block g = Block::Identity();                    ///< g_mu_nu on the block
  std::array<Block, D + 1> dg{};                  ///< dg[l](m, n) = d_l g_mn
  std::array<double, D + 1> dlog_sqrt_minus_g{};  ///< d_l ln sqrt(-g) (the full g)
  double alpha = 1.0;                             ///< lapse
  Eigen::Matrix<double, D, 1> beta = Eigen::Matrix<double, D, 1>::Zero();  ///< shift beta^i
  Eigen::Matrix<double, D, D> gamma_inv = Eigen::Matrix<double, D, D>::Identity();  ///< gamma^ij
  double sqrt_gamma = 1.0;  ///< sqrt(det gamma_ij) of the full spatial metric
  double sqrt_minus_g() const { return alpha * sqrt_gamma; }
};

/// Whether a metric declares itself diagonal (`static constexpr bool is_diagonal = true`):
/// g_mu_nu = 0 for mu != nu everywhere, so no shift and orthogonal axes. metric_at then reads the
/// 3+1 split off the diagonal instead of inverting blocks (the same values to round-off;
/// tests/unit/solver/test_metric.cpp compares both paths and checks the off-diagonal zeros).
template <class M>
constexpr bool is_diagonal_metric() {
  if constexpr (requires { M::is_diagonal; }) {
    return M::is_diagonal;
  } else {
    return false;
  }
}

/// Evaluates a curved metric at (t, x) (x: the run's D coordinates; the others are 0), with
/// dual numbers seeded in t and the D coordinates. The transverse coordinates enter sqrt(-g)
/// through the diagonal of their block. FromDiagonal = false takes the general split for any
/// metric (the tests compare it with the diagonal one).
template <class M, int D, bool FromDiagonal = is_diagonal_metric<M>()>
LocalMetric<D> metric_at(const M& metric, double t, const Eigen::Matrix<double, D, 1>& x) {
  using T = Dual<D + 1>;
  std::array<double, 3> xs{0.0, 0.0, 0.0};
  for (int d = 0; d < D; ++d) xs[static_cast<std::size_t>(d)] = x[d];
  MetricComponents<T> c;
  metric.components(T(t, 0), T(xs[0], 1), T(xs[1], 2), T(xs[2], 3), c);
  LocalMetric<D> m;
  for (int i = 0; i <= D; ++i) {
    for (int j = 0; j <= D; ++j) {
      const T& gij = c[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)];
      m.g(i, j) = gij.v;
      for (int l = 0; l <= D; ++l)
        m.dg[static_cast<std::size_t>(l)](i, j) = gij.d[static_cast<std::size_t>(l)];
    }
  }
  if constexpr (FromDiagonal) {
    // alpha^2 = -g_tt, beta = 0, gamma^ii = 1/g_ii, and d ln sqrt(-g) = (1/2) sum d g_mm / g_mm.
    m.alpha = std::sqrt(-m.g(0, 0));
    double det_gamma = 1.0;
    for (std::size_t k = 1; k < 4; ++k) det_gamma *= c[k][k].v;
    m.sqrt_gamma = std::sqrt(det_gamma);
    for (int i = 0; i < D; ++i) m.gamma_inv(i, i) = 1.0 / m.g(i + 1, i + 1);
    for (std::size_t l = 0; l <= D; ++l) {
      double sum = 0.0;
      for (std::size_t k = 0; k < 4; ++k) sum += c[k][k].d[l] / c[k][k].v;
      m.dlog_sqrt_minus_g[l] = 0.5 * sum;
    }
    return m;
  }
  const Eigen::Matrix<double, D, D> gamma = m.g.template bottomRightCorner<D, D>();
  m.gamma_inv = gamma.inverse();
  const Eigen::Matrix<double, D, 1> beta_lower = m.g.template block<D, 1>(1, 0);
  m.beta = m.gamma_inv * beta_lower;
  m.alpha = std::sqrt(beta_lower.dot(m.beta) - m.g(0, 0));
  double transverse = 1.0;  // det of the transverse (diagonal) block
  std::array<double, D + 1> dlog_transverse{};
  for (int k = D + 1; k < 4; ++k) {
    const T& gkk = c[static_cast<std::size_t>(k)][static_cast<std::size_t>(k)];
    transverse *= gkk.v;
    for (int l = 0; l <= D; ++l)
      dlog_transverse[static_cast<std::size_t>(l)] +=
          0.5 * gkk.d[static_cast<std::size_t>(l)] / gkk.v;
  }
  m.sqrt_gamma = std::sqrt(gamma.determinant() * transverse);
  const typename LocalMetric<D>::Block g_inv = m.g.inverse();
  for (std::size_t l = 0; l <= D; ++l) {
    m.dlog_sqrt_minus_g[l] = 0.5 * (g_inv.cwiseProduct(m.dg[l])).sum() + dlog_transverse[l];
  }
  return m;
}

/// The "apples with apples" gauge wave (flat spacetime in wavy coordinates):
/// ds^2 = H (-dt^2 + dx^2) + dy^2 + dz^2, H = 1 - A sin(2 pi (x - t)/d).
struct GaugeWave {
  static constexpr const char* name = "gauge_wave";
  static constexpr bool is_flat = false;
  static constexpr bool is_static = false;
  static constexpr bool is_diagonal = true;
  double amplitude = 0.1;   ///< A
  double wavelength = 1.0;  ///< d
  static bool dimension_allowed(int) { return true; }
  template <class T>
  void components(const T& t, const T& x, const T&, const T&, MetricComponents<T>& g) const {
    using std::sin;
    const T H = T(1.0) - T(amplitude) * sin(T(2.0 * std::numbers::pi / wavelength) * (x - t));
    g = {};
    g[0][0] = -H;
    g[1][1] = H;
    g[2][2] = T(1.0);
    g[3][3] = T(1.0);
  }
};

/// A static lapse and radial factor along x:
/// ds^2 = -alpha(x)^2 dt^2 + B(x) dx^2 + dy^2 + dz^2,
/// alpha = 1 + a sin(2 pi x), B = 1 + b cos(2 pi x).
struct StaticLapse {
  static constexpr const char* name = "static_lapse";
  static constexpr bool is_flat = false;
  static constexpr bool is_static = true;
  static constexpr bool is_diagonal = true;
  double lapse_amplitude = 0.1;   ///< a
  double radial_amplitude = 0.2;  ///< b
  static bool dimension_allowed(int) { return true; }
  template <class T>
  void components(const T&, const T& x, const T&, const T&, MetricComponents<T>& g) const {
    using std::cos;
    using std::sin;
    const T k(2.0 * std::numbers::pi);
    const T alpha = T(1.0) + T(lapse_amplitude) * sin(k * x);
    g = {};
    g[0][0] = -(alpha * alpha);
    g[1][1] = T(1.0) + T(radial_amplitude) * cos(k * x);
    g[2][2] = T(1.0);
    g[3][3] = T(1.0);
  }
};

/// Kerr (Schwarzschild for spin 0) in horizon-penetrating Cartesian Kerr–Schild coordinates, the
/// hole at the origin, spin along +z: g = eta + f l l with
///   r^4 - (R^2 - a^2) r^2 - a^2 z^2 = 0,  f = 2 M r^3 / (r^4 + a^2 z^2),
///   l = (1, (r x + a y)/(r^2 + a^2), (r y - a x)/(r^2 + a^2), z/r),
/// so sqrt(-g) = 1 everywhere. Time is Kerr–Schild time (t_KS = t_Schw + 2M ln|r/2M - 1| for
/// spin 0). A 1-D run lies on the x axis (spin 0 only: frame dragging would move it off the axis);
/// a 2-D run lies in the equatorial plane.
struct KerrSchild {
  static constexpr const char* name = "kerr_schild";
  static constexpr bool is_flat = false;
  static constexpr bool is_static = true;
  double mass = 1.0;
  double spin = 0.0;  ///< a = J/M, |a| <= M
  bool dimension_allowed(int dimension) const { return dimension >= 2 || spin == 0.0; }
  double horizon_radius() const { return mass + std::sqrt(mass * mass - spin * spin); }
  template <class T>
  void components(const T&, const T& x, const T& y, const T& z, MetricComponents<T>& g) const {
    using std::sqrt;
    const T a(spin);
    const T a2 = a * a;
    const T R2 = x * x + y * y + z * z;
    const T half = T(0.5) * (R2 - a2);
    const T r2 = half + sqrt(half * half + a2 * z * z);
    const T r = sqrt(r2);
    const T f = T(2.0 * mass) * r2 * r / (r2 * r2 + a2 * z * z);
    const std::array<T, 4> l{T(1.0), (r * x + a * y) / (r2 + a2), (r * y - a * x) / (r2 + a2),
                             z / r};
    for (std::size_t i = 0; i < 4; ++i) {
      for (std::size_t j = 0; j < 4; ++j) g[i][j] = f * l[i] * l[j];
    }
    g[0][0] = g[0][0] - T(1.0);
    for (std::size_t i = 1; i < 4; ++i) g[i][i] = g[i][i] + T(1.0);
  }
};

/// A Kerr–Schild hole moving with constant velocity V through the computing frame (the boosted
/// Kerr–Schild metric): the rest-frame metric of KerrSchild, hole at the origin there, carried
/// through the Lorentz boost (lorentz_boost.hpp; the hole is at x = V t). g = eta + f l l keeps its
/// form, with l boosted, so sqrt(-g) stays 1; it depends on t, so the d_t g energy source acts.
/// Set up for 3-D runs (a boost off the axis or plane of a lower-dimensional run would break its
/// symmetry).
struct BoostedKerrSchild {
  static constexpr const char* name = "boosted_kerr_schild";
  static constexpr bool is_flat = false;
  static constexpr bool is_static = false;
  KerrSchild hole;     ///< mass and spin, in the hole's rest frame
  LorentzBoost boost;  ///< the hole's velocity
  static bool dimension_allowed(int dimension) { return dimension == 3; }
  template <class T>
  void components(const T& t, const T& x, const T& y, const T& z, MetricComponents<T>& g) const {
    boosted_components(hole, boost, t, x, y, z, g);
  }
};

/// Declared for the record of what a metric must provide: it has no components, so a Physics
/// with it does not compile (tests/compile_fail/incomplete_metric.cpp).
struct IncompleteMetric {
  static constexpr const char* name = "incomplete";
  static constexpr bool is_flat = false;
  static constexpr bool is_static = true;
};

/// Test hook for the negative control of the gauge wave: a metric whose -(sqrt(-g)/2N*) T d_t g
/// energy source is dropped (policies may set drop_time_source; none but tests do).
template <class M>
constexpr bool keeps_time_source() {
  if constexpr (requires { M::drop_time_source; }) {
    return !M::drop_time_source;
  } else {
    return true;
  }
}

}  // namespace relsph::solver

#pragma once
// A Lorentz boost between the rest frame of a body (barred coordinates) and the computing frame,
// in which the body moves with constant velocity V, |V| < 1, and passes the origin at t = 0.
// With gamma = 1/sqrt(1 - V^2) and (gamma - 1)/V^2 = gamma^2/(1 + gamma) (finite at V = 0):
//   to the rest frame        t' = gamma (t - V.x),   x' = x + [(gamma - 1)(V.x)/V^2 - gamma t] V,
//   to the computing frame   t  = gamma (t' + V.x'), x  = x' + [(gamma - 1)(V.x')/V^2 + gamma t']
//   V.
// The boost is linear, so four-vectors (u^mu) transform as the coordinates, and a metric given in
// the rest frame reads g_mu_nu = J^a_mu J^b_nu g'_ab in the computing frame, J = d x'/d x the
// constant matrix of the first line (boosted_components). Used by the boosted Kerr–Schild metric
// (metric.hpp), the radial zones about a moving hole (geometry.hpp) and its Michel inflow
// (radial_inflow.cpp); the verification's reference boosts with its own matrix
// (point_reference.cpp).
#include <array>
#include <cmath>
#include <cstddef>

namespace relsph::solver {

struct LorentzBoost {
  std::array<double, 3> velocity{0.0, 0.0, 0.0};  ///< V: the body's velocity, computing frame

  double speed2() const {
    return velocity[0] * velocity[0] + velocity[1] * velocity[1] + velocity[2] * velocity[2];
  }
  bool identity() const { return speed2() == 0.0; }
  double gamma() const { return 1.0 / std::sqrt(1.0 - speed2()); }

  /// The event (t, x) of the computing frame in the rest frame: {t', x'}. Templated on the scalar
  /// (dual numbers carry the derivatives through it).
  template <class T>
  std::array<T, 4> to_rest(const std::array<T, 4>& e) const {
    return transform(e, -1.0);
  }
  /// The event (t', x') of the rest frame in the computing frame; also a four-vector u'^mu.
  template <class T>
  std::array<T, 4> to_computing(const std::array<T, 4>& e) const {
    return transform(e, 1.0);
  }

  /// The rest-frame distance from the body of the point x at computing-frame time t.
  double rest_distance(double t, const std::array<double, 3>& x) const {
    const std::array<double, 4> r = to_rest<double>({t, x[0], x[1], x[2]});
    return std::sqrt(r[1] * r[1] + r[2] * r[2] + r[3] * r[3]);
  }

  /// J^a_mu = d x'^a / d x^mu (symmetric for a pure boost).
  std::array<std::array<double, 4>, 4> jacobian_to_rest() const {
    const double g = gamma();
    const double k = g * g / (1.0 + g);
    std::array<std::array<double, 4>, 4> J{};
    J[0][0] = g;
    for (std::size_t i = 0; i < 3; ++i) {
      J[0][i + 1] = -g * velocity[i];
      J[i + 1][0] = -g * velocity[i];
      for (std::size_t j = 0; j < 3; ++j)
        J[i + 1][j + 1] = (i == j ? 1.0 : 0.0) + k * velocity[i] * velocity[j];
    }
    return J;
  }

 private:
  // sign = -1: to the rest frame; +1: to the computing frame.
  template <class T>
  std::array<T, 4> transform(const std::array<T, 4>& e, double sign) const {
    const double g = gamma();
    const double k = g * g / (1.0 + g);
    const T v_dot_x = T(velocity[0]) * e[1] + T(velocity[1]) * e[2] + T(velocity[2]) * e[3];
    const T along = T(k) * v_dot_x + T(sign * g) * e[0];
    std::array<T, 4> out;
    out[0] = T(g) * (e[0] + T(sign) * v_dot_x);
    for (std::size_t i = 0; i < 3; ++i) out[i + 1] = e[i + 1] + along * T(velocity[i]);
    return out;
  }
};

/// The components in the computing frame of a metric given in the body's rest frame:
/// g_mu_nu(x) = J^a_mu J^b_nu g'_ab(x'(x)), J = d x'/d x (SPEC.md §3: a metric is a policy that
/// writes its components; this one writes them through the boost).
template <class T, class RestMetric, class Components>
void boosted_components(const RestMetric& rest, const LorentzBoost& boost, const T& t, const T& x,
                        const T& y, const T& z, Components& g) {
  const std::array<T, 4> e = boost.to_rest<T>({t, x, y, z});
  Components rest_g;
  rest.components(e[0], e[1], e[2], e[3], rest_g);
  const auto J = boost.jacobian_to_rest();
  Components half;  // g'_ab J^b_nu
  for (std::size_t a = 0; a < 4; ++a) {
    for (std::size_t n = 0; n < 4; ++n) {
      T sum(0.0);
      for (std::size_t b = 0; b < 4; ++b) sum = sum + rest_g[a][b] * T(J[b][n]);
      half[a][n] = sum;
    }
  }
  for (std::size_t m = 0; m < 4; ++m) {
    for (std::size_t n = m; n < 4; ++n) {
      T sum(0.0);
      for (std::size_t a = 0; a < 4; ++a) sum = sum + T(J[a][m]) * half[a][n];
      g[m][n] = sum;
      g[n][m] = sum;
    }
  }
}

}  // namespace relsph::solver

#pragma once
// Forward-mode dual numbers: a value and its gradient with respect to N seeded variables. A
// metric policy writes its components g_mu_nu once, as a template over the scalar type;
// evaluated with Dual<D + 1> at a particle of a D-dimensional run (seeds t, x, ..., the run's
// coordinates) it yields the derivatives d_lambda g_mu_nu exact to round-off, so no metric carries
// hand-written (or finite-difference) derivatives of its own.
#include <array>
#include <cmath>
#include <cstddef>

namespace relsph::solver {

template <int N>
struct Dual {
  double v = 0.0;
  std::array<double, N> d{};

  Dual() = default;
  Dual(double value) : v(value) {}  // NOLINT: constants promote implicitly
  /// A variable: d/d(variable `seed`) = 1 (a seed outside [0, N) makes a constant).
  Dual(double value, int seed) : v(value) {
    if (seed >= 0 && seed < N) d[static_cast<std::size_t>(seed)] = 1.0;
  }
};

namespace dual_detail {
template <int N>
inline Dual<N> scaled(const Dual<N>& a, double value, double slope) {
  Dual<N> r(value);
  for (std::size_t k = 0; k < N; ++k) r.d[k] = slope * a.d[k];
  return r;
}
}  // namespace dual_detail

template <int N>
inline Dual<N> operator+(const Dual<N>& a, const Dual<N>& b) {
  Dual<N> r(a.v + b.v);
  for (std::size_t k = 0; k < N; ++k) r.d[k] = a.d[k] + b.d[k];
  return r;
}
template <int N>
inline Dual<N> operator-(const Dual<N>& a, const Dual<N>& b) {
  Dual<N> r(a.v - b.v);
  for (std::size_t k = 0; k < N; ++k) r.d[k] = a.d[k] - b.d[k];
  return r;
}
template <int N>
inline Dual<N> operator-(const Dual<N>& a) {
  return dual_detail::scaled(a, -a.v, -1.0);
}
template <int N>
inline Dual<N> operator*(const Dual<N>& a, const Dual<N>& b) {
  Dual<N> r(a.v * b.v);
  for (std::size_t k = 0; k < N; ++k) r.d[k] = a.d[k] * b.v + a.v * b.d[k];
  return r;
}
template <int N>
inline Dual<N> operator/(const Dual<N>& a, const Dual<N>& b) {
  const double q = a.v / b.v;
  Dual<N> r(q);
  for (std::size_t k = 0; k < N; ++k) r.d[k] = (a.d[k] - q * b.d[k]) / b.v;
  return r;
}
template <int N>
inline Dual<N> sqrt(const Dual<N>& a) {
  const double s = std::sqrt(a.v);
  return dual_detail::scaled(a, s, 0.5 / s);
}
template <int N>
inline Dual<N> sin(const Dual<N>& a) {
  return dual_detail::scaled(a, std::sin(a.v), std::cos(a.v));
}
template <int N>
inline Dual<N> cos(const Dual<N>& a) {
  return dual_detail::scaled(a, std::cos(a.v), -std::sin(a.v));
}
template <int N>
inline Dual<N> log(const Dual<N>& a) {
  return dual_detail::scaled(a, std::log(a.v), 1.0 / a.v);
}

/// Four-variable duals (t, x, y, z): the full derivative set, for tests and test particles.
using Dual4 = Dual<4>;

}  // namespace relsph::solver

#pragma once
// Forward-mode dual numbers over the four spacetime coordinates (t, x, y, z): a value and its
// gradient. A metric policy writes its components g_mu_nu once, as a template over the scalar
// type; evaluated with Dual4 it yields the derivatives d_lambda g_mu_nu exact to round-off, so no
// metric carries hand-written (or finite-difference) derivatives of its own.
#include <array>
#include <cmath>

namespace relsph::solver {

struct Dual4 {
  double v = 0.0;
  std::array<double, 4> d{0.0, 0.0, 0.0, 0.0};

  Dual4() = default;
  Dual4(double value) : v(value) {}  // NOLINT: constants promote implicitly
  Dual4(double value, int seed) : v(value) { d[static_cast<std::size_t>(seed)] = 1.0; }
};

namespace dual_detail {
inline Dual4 scaled(const Dual4& a, double value, double slope) {
  Dual4 r(value);
  for (std::size_t k = 0; k < 4; ++k) r.d[k] = slope * a.d[k];
  return r;
}
}  // namespace dual_detail

inline Dual4 operator+(const Dual4& a, const Dual4& b) {
  Dual4 r(a.v + b.v);
  for (std::size_t k = 0; k < 4; ++k) r.d[k] = a.d[k] + b.d[k];
  return r;
}
inline Dual4 operator-(const Dual4& a, const Dual4& b) {
  Dual4 r(a.v - b.v);
  for (std::size_t k = 0; k < 4; ++k) r.d[k] = a.d[k] - b.d[k];
  return r;
}
inline Dual4 operator-(const Dual4& a) { return dual_detail::scaled(a, -a.v, -1.0); }
inline Dual4 operator*(const Dual4& a, const Dual4& b) {
  Dual4 r(a.v * b.v);
  for (std::size_t k = 0; k < 4; ++k) r.d[k] = a.d[k] * b.v + a.v * b.d[k];
  return r;
}
inline Dual4 operator/(const Dual4& a, const Dual4& b) {
  const double q = a.v / b.v;
  Dual4 r(q);
  for (std::size_t k = 0; k < 4; ++k) r.d[k] = (a.d[k] - q * b.d[k]) / b.v;
  return r;
}
inline Dual4 sqrt(const Dual4& a) {
  const double s = std::sqrt(a.v);
  return dual_detail::scaled(a, s, 0.5 / s);
}
inline Dual4 sin(const Dual4& a) { return dual_detail::scaled(a, std::sin(a.v), std::cos(a.v)); }
inline Dual4 cos(const Dual4& a) { return dual_detail::scaled(a, std::cos(a.v), -std::sin(a.v)); }
inline Dual4 log(const Dual4& a) { return dual_detail::scaled(a, std::log(a.v), 1.0 / a.v); }

/// The value of a plain or dual scalar.
inline double value_of(double a) { return a; }
inline double value_of(const Dual4& a) { return a.v; }

}  // namespace relsph::solver

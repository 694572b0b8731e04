// The metric policies and the places a curved metric enters (metric.hpp, metric_terms.hpp):
// derivatives against finite differences, the 3+1 split against the closed forms of each line
// element, the canonical variables through the recovery and back, the source terms against the
// continuum hydrostatic balance, and the gauge wave's d_t g term as a negative control.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <numbers>
#include <random>

#include "relsph/solver/metric.hpp"
#include "relsph/solver/metric_terms.hpp"
#include "relsph/solver/recovery.hpp"
#include "relsph/solver/run_impl.hpp"
#include "relsph/solver/scene.hpp"

namespace relsph::solver {
namespace {

template <class M>
MetricComponents<double> plain_components(const M& m, double t, const Eigen::Vector3d& x) {
  MetricComponents<Dual4> c;
  m.components(Dual4(t), Dual4(x[0]), Dual4(x[1]), Dual4(x[2]), c);
  MetricComponents<double> g{};
  for (std::size_t i = 0; i < 4; ++i) {
    for (std::size_t j = 0; j < 4; ++j) g[i][j] = c[i][j].v;
  }
  return g;
}

// d_l g_mn from the dual numbers against a fourth-order central difference of the components.
template <class M>
void expect_derivatives_match_differences(const M& m, double t, const Eigen::Vector3d& x) {
  const LocalMetric<3> p = metric_at<M, 3>(m, t, x);
  const double step = 1e-4;
  for (int l = 0; l < 4; ++l) {
    const auto shifted = [&](double by) {
      double ts = t;
      Eigen::Vector3d xs = x;
      if (l == 0) {
        ts += by;
      } else {
        xs[l - 1] += by;
      }
      return plain_components(m, ts, xs);
    };
    const auto p1 = shifted(step), m1 = shifted(-step), p2 = shifted(2 * step),
               m2 = shifted(-2 * step);
    for (std::size_t i = 0; i < 4; ++i) {
      for (std::size_t j = 0; j < 4; ++j) {
        const double fd = (8.0 * (p1[i][j] - m1[i][j]) - (p2[i][j] - m2[i][j])) / (12.0 * step);
        EXPECT_NEAR(p.dg[static_cast<std::size_t>(l)](static_cast<int>(i), static_cast<int>(j)), fd,
                    1e-9)
            << M::name << " d_" << l << " g_" << i << j;
      }
    }
  }
}

TEST(Metric, DualDerivativesMatchFiniteDifferences) {
  expect_derivatives_match_differences(GaugeWave{0.1, 1.0}, 0.37, {0.21, 0.0, 0.0});
  expect_derivatives_match_differences(StaticLapse{0.1, 0.2}, 0.0, {0.63, 0.0, 0.0});
  expect_derivatives_match_differences(KerrSchild{1.0, 0.0}, 0.0, {4.0, -3.0, 1.5});
  expect_derivatives_match_differences(KerrSchild{1.0, 0.9}, 0.0, {4.0, -3.0, 1.5});
}

// A metric that declares itself diagonal has no off-diagonal components anywhere, and its split
// read off the diagonal (metric_at's fast path) equals the general one (block inversions).
template <class M, int D>
void expect_diagonal_split_is_the_general_one(const M& m, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> coordinate(-1.3, 1.7);
  for (int trial = 0; trial < 50; ++trial) {
    const double t = coordinate(rng);
    Eigen::Matrix<double, D, 1> x;
    for (int d = 0; d < D; ++d) x[d] = coordinate(rng);
    Eigen::Vector3d x3 = Eigen::Vector3d::Zero();
    x3.head<D>() = x;
    const MetricComponents<double> g = plain_components(m, t, x3);
    for (std::size_t i = 0; i < 4; ++i) {
      for (std::size_t j = 0; j < 4; ++j) {
        if (i != j) {
          EXPECT_EQ(g[i][j], 0.0) << M::name << " g_" << i << j;
        }
      }
    }
    const LocalMetric<D> fast = metric_at<M, D, true>(m, t, x);
    const LocalMetric<D> general = metric_at<M, D, false>(m, t, x);
    const double tol = 1e-15;
    EXPECT_NEAR(fast.alpha, general.alpha, tol * general.alpha) << M::name << " D=" << D;
    EXPECT_NEAR(fast.sqrt_gamma, general.sqrt_gamma, tol * general.sqrt_gamma) << M::name;
    for (int i = 0; i < D; ++i) {
      EXPECT_NEAR(fast.beta[i], general.beta[i], tol) << M::name;
      for (int j = 0; j < D; ++j)
        EXPECT_NEAR(fast.gamma_inv(i, j), general.gamma_inv(i, j), 2 * tol) << M::name;
    }
    for (std::size_t l = 0; l <= D; ++l) {
      EXPECT_NEAR(fast.dlog_sqrt_minus_g[l], general.dlog_sqrt_minus_g[l], 1e-14) << M::name;
      EXPECT_EQ(fast.dg[l], general.dg[l]) << M::name;
    }
    EXPECT_EQ(fast.g, general.g) << M::name;
  }
}

TEST(Metric, DiagonalMetricsSplitAsTheGeneralFormulaDoes) {
  static_assert(is_diagonal_metric<GaugeWave>() && is_diagonal_metric<StaticLapse>());
  static_assert(!is_diagonal_metric<KerrSchild>());
  std::mt19937_64 rng(17);
  const GaugeWave gw{0.5, 0.7};
  const StaticLapse sl{0.3, 0.4};
  expect_diagonal_split_is_the_general_one<GaugeWave, 1>(gw, rng);
  expect_diagonal_split_is_the_general_one<GaugeWave, 2>(gw, rng);
  expect_diagonal_split_is_the_general_one<GaugeWave, 3>(gw, rng);
  expect_diagonal_split_is_the_general_one<StaticLapse, 1>(sl, rng);
  expect_diagonal_split_is_the_general_one<StaticLapse, 2>(sl, rng);
  expect_diagonal_split_is_the_general_one<StaticLapse, 3>(sl, rng);
}

TEST(Metric, GaugeWaveSplit) {
  const GaugeWave gw{0.1, 1.0};
  const double t = 0.3, x = 0.2;
  const double H = 1.0 - 0.1 * std::sin(2.0 * std::numbers::pi * (x - t));
  const double dH_dx = -0.1 * 2.0 * std::numbers::pi * std::cos(2.0 * std::numbers::pi * (x - t));
  const LocalMetric<1> m = metric_at<GaugeWave, 1>(gw, t, Vec<1>(x));
  EXPECT_NEAR(m.alpha, std::sqrt(H), 1e-15);
  EXPECT_NEAR(m.sqrt_gamma, std::sqrt(H), 1e-15);
  EXPECT_NEAR(m.sqrt_minus_g(), H, 1e-15);
  EXPECT_EQ(m.beta.norm(), 0.0);
  EXPECT_NEAR(m.dlog_sqrt_minus_g[1], dH_dx / H, 1e-14);
  EXPECT_NEAR(m.dlog_sqrt_minus_g[0], -dH_dx / H, 1e-14);  // H depends on x - t
}

TEST(Metric, SchwarzschildKerrSchildSplitOnTheAxis) {
  const KerrSchild ks{1.0, 0.0};
  for (double r : {1.5, 2.0, 3.0, 10.0}) {  // inside, on and outside the horizon
    const LocalMetric<1> m = metric_at<KerrSchild, 1>(ks, 0.0, Vec<1>(r));
    const double f = 2.0 / r;
    EXPECT_NEAR(m.alpha, 1.0 / std::sqrt(1.0 + f), 1e-14) << r;
    EXPECT_NEAR(m.beta[0], f / (1.0 + f), 1e-14) << r;
    EXPECT_NEAR(m.g(1, 1), 1.0 + f, 1e-14) << r;
    EXPECT_NEAR(m.sqrt_minus_g(), 1.0, 1e-14) << r;
    // The full metric on the axis is block-diagonal with an identity transverse block, so the
    // 1-D restriction is exact: the same split from the 3-D evaluation.
    const LocalMetric<3> m3 = metric_at<KerrSchild, 3>(ks, 0.0, Eigen::Vector3d(r, 0.0, 0.0));
    EXPECT_NEAR(m3.g(2, 2), 1.0, 1e-15);
    EXPECT_NEAR(m3.g(1, 2), 0.0, 1e-15);
    EXPECT_NEAR(m3.alpha, m.alpha, 1e-15);
    EXPECT_NEAR(m3.sqrt_minus_g(), m.sqrt_minus_g(), 1e-14);
    EXPECT_NEAR(m3.dlog_sqrt_minus_g[1], m.dlog_sqrt_minus_g[1], 1e-14);
  }
  // Kerr: sqrt(-g) = 1 everywhere, and the horizon at r+ = M + sqrt(M^2 - a^2).
  const KerrSchild kerr{1.0, 0.9};
  const LocalMetric<3> m = metric_at<KerrSchild, 3>(kerr, 0.0, Eigen::Vector3d(2.0, 1.0, -0.7));
  EXPECT_NEAR(m.sqrt_minus_g(), 1.0, 1e-13);
  EXPECT_NEAR(kerr.horizon_radius(), 1.0 + std::sqrt(1.0 - 0.81), 1e-15);
}

// From a primitive state, the canonical S_i, eps^ and N* of metric_terms.hpp, then the flat
// recovery on the Eulerian variables, must give the state back (Kerr, 2-D equatorial plane,
// where the shift and the off-diagonal spatial metric are non-zero).
TEST(Metric, CanonicalVariablesRecoverInKerrSchild) {
  const KerrSchild kerr{1.0, 0.9};
  const IdealGasEos eos{5.0 / 3.0};
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> pos(-8.0, 8.0), speed(-0.6, 0.6), dens(0.1, 3.0),
      pres(0.01, 5.0);
  int checked = 0;
  while (checked < 200) {
    const Vec<2> x(pos(rng), pos(rng));
    if (x.norm() < 2.5) continue;
    const LocalMetric<2> m = metric_at<KerrSchild, 2>(kerr, 0.0, x);
    const Vec<2> v(speed(rng), speed(rng));
    const double theta = coordinate_lorentz_factor<2>(m, v);
    if (!std::isfinite(theta)) continue;  // not timelike at this point
    const double n = dens(rng), P = pres(rng);
    const double u = eos.internal_energy_from_pressure(n, P);
    const double w = 1.0 + eos.enthalpy_excess(n, u);
    const Vec<2> S = canonical_momentum<2>(m, v, theta, w);
    const double eps = S.dot(v) + (1.0 + u) / theta;
    const double Nstar = m.sqrt_minus_g() * theta * n;
    const Primitive q = recover(eos, Nstar / m.sqrt_gamma, spatial_norm2_upper<2>(m, S),
                                eulerian_energy<2>(m, S, eps), 0.0);
    ASSERT_EQ(q.status, RecoveryStatus::Ok);
    const Vec<2> v_back = coordinate_velocity<2>(m, S, q.gamma, 1.0 + q.y);
    EXPECT_NEAR(q.gamma, m.alpha * theta, 1e-11 * q.gamma);
    EXPECT_NEAR(q.n, n, 1e-11 * n);
    EXPECT_NEAR(q.P, P, 1e-10 * P);
    EXPECT_NEAR((v_back - v).norm(), 0.0, 1e-11);
    ++checked;
  }
}

// A gas at rest in the static lapse: the metric source must be the continuum balance term
// -e alpha'/n + alpha P B'/(2 B n) (multid_gr_tests.md §B3), per baryon.
TEST(Metric, StaticSourceIsTheHydrostaticTerm) {
  const StaticLapse sl{0.1, 0.2};
  const double x = 0.31, n = 1.3, P = 0.7, u = 0.9;
  const LocalMetric<1> m = metric_at<StaticLapse, 1>(sl, 0.0, Vec<1>(x));
  const double k = 2.0 * std::numbers::pi;
  const double alpha = 1.0 + 0.1 * std::sin(k * x), dalpha = 0.1 * k * std::cos(k * x);
  const double B = 1.0 + 0.2 * std::cos(k * x), dB = -0.2 * k * std::sin(k * x);
  const double w = 1.0 + u + P / n;
  const double theta = 1.0 / alpha;
  const double Nstar = m.sqrt_minus_g() * theta * n;
  const auto src = metric_source<1>(m, Vec<1>::Zero(), theta, w, m.sqrt_minus_g() * P / Nstar);
  const double e = n * (1.0 + u);
  EXPECT_NEAR(src[1], -e * dalpha / n + alpha * P * dB / (2.0 * B * n), 1e-14);
  EXPECT_EQ(src[0], 0.0);  // static
}

// The signal speeds reduce to the flat ones for alpha = 1, beta = 0, gamma = 1, and scale with
// the coordinate speed of light alpha sqrt(gamma^xx) otherwise.
TEST(Metric, CoordinateSignalSpeeds) {
  const StaticLapse flatish{0.0, 0.0};
  const LocalMetric<1> flat = metric_at<StaticLapse, 1>(flatish, 0.0, Vec<1>(0.2));
  const double v = 0.6, W = 1.25, cs = 0.4;
  EXPECT_NEAR(extreme_coordinate_signal_speed<1>(flat, Vec<1>(v), W, cs, Vec<1>::Ones()),
              extreme_signal_speed(v, 0.0, W, cs), 1e-15);
  // Light: cs -> 1 gives the coordinate light speeds dx/dt = alpha/sqrt(B) (static lapse) and
  // 1 (gauge wave, null cones at 45 degrees) for any fluid velocity.
  const StaticLapse sl{0.1, 0.2};
  const LocalMetric<1> m = metric_at<StaticLapse, 1>(sl, 0.0, Vec<1>(0.2));
  EXPECT_NEAR(extreme_coordinate_signal_speed<1>(m, Vec<1>(0.0), 1.0, 1.0, Vec<1>::Ones()),
              m.alpha * std::sqrt(m.gamma_inv(0, 0)), 1e-14);
  const LocalMetric<1> g = metric_at<GaugeWave, 1>(GaugeWave{0.1, 1.0}, 0.1, Vec<1>(0.7));
  const double vx = 0.3;
  const double Wx = g.alpha * coordinate_lorentz_factor<1>(g, Vec<1>(vx));
  EXPECT_NEAR(extreme_coordinate_signal_speed<1>(g, Vec<1>(vx), Wx, 1.0 - 1e-12, Vec<1>::Ones()),
              1.0, 1e-9);
}

// The negative control of the gauge wave (issue: "dropping the d_t g term fails
// gauge_wave_uniform by O(A)"): a uniform gas at rest in Minkowski space is, in gauge-wave
// coordinates, v^x = (H - 1)/(H + 1). With the -(sqrt(-g)/2N*) T d_t g energy source the run
// follows it to O(dx^2); without it the error is O(A).
struct GaugeWaveWithoutTimeSource : GaugeWave {
  static constexpr bool drop_time_source = true;
};

double gauge_wave_uniform_velocity_error(bool drop_time_source) {
  const Scene scene = parse_scene(R"(
[scene]
name = "gauge_wave_uniform_control"
[physics]
dimension = 1
gamma = "5/3"
eta = 1.0
[dissipation]
scheme = "none"
[time]
t_end = 1.0
[domain]
left = "periodic"
right = "periodic"
[metric]
type = "gauge_wave"
amplitude = 0.1
[initial]
type = "sine"
particles = 100
mean = 1.0
amplitude = 0.0
P = 1.0
)",
                                  "gauge_wave_uniform_control");
  RunOptions options;
  const RunResult r =
      drop_time_source
          ? detail::run_configuration<Physics<1, CubicSpline, IdealGasEos, NoDissipation, true,
                                              GaugeWaveWithoutTimeSource>>(scene, options)
          : detail::run_configuration<
                Physics<1, CubicSpline, IdealGasEos, NoDissipation, true, GaugeWave>>(scene,
                                                                                      options);
  double l1 = 0.0;
  const auto& x = r.final_state.x;
  const auto& v = r.final_state.v;
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double H = 1.0 - 0.1 * std::sin(2.0 * std::numbers::pi * (x[i] - r.time));
    l1 += std::abs(v[i] - (H - 1.0) / (H + 1.0));
  }
  return l1 / static_cast<double>(x.size());
}

TEST(Metric, DroppingTheTimeDerivativeSourceFailsTheGaugeWave) {
  const double with_source = gauge_wave_uniform_velocity_error(false);
  const double without_source = gauge_wave_uniform_velocity_error(true);
  std::cout << "gauge_wave_uniform at 100 particles, L1(v): " << with_source
            << " with the d_t g source, " << without_source << " without\n";
  EXPECT_LT(with_source, 1e-4);     // O(dx^2) at 100 particles: 2.1e-5 measured
  EXPECT_GT(without_source, 1e-2);  // O(A): the fluid's energy no longer follows the metric
}

}  // namespace
}  // namespace relsph::solver

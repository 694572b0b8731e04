// Minkowski solutions in gauge-wave coordinates (exact/gauge_wave.hpp; multid_gr_tests.md §B4):
// the §B4 table of the sine case, the map and its inverse, the pull-back of the flat metric, the
// uniform gas at rest, and the conservation laws with the d_x g and d_t g sources by central
// differences.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <memory>
#include <numbers>

#include "relsph/exact/eos.hpp"
#include "relsph/exact/error.hpp"
#include "relsph/exact/gauge_wave.hpp"

namespace relsph::exact {
namespace {

constexpr double kPi = std::numbers::pi;

TEST(GaugeWave, ReproducesTheSineTable) {
  const GaugeWaveSolution sol = GaugeWaveSolution::sine();
  struct Row {
    double x, vx, theta, nstar, n;
  };
  // §B4 "Values at t = 0.3" (A = 0.1, d = 1, Gamma = 5/3), 12 digits.
  for (const Row& row :
       {Row{0.0, 0.533290064410, 1.129630229643, 0.703434959491, 0.568632426718},
        Row{0.25, 0.511325650894, 1.146047383331, 1.526928587925, 1.292405795329},
        Row{0.5, 0.461596056592, 1.185040695586, 1.521848581650, 1.419189219017},
        Row{0.75, 0.488136920728, 1.163905540843, 0.866514934674, 0.768228623709}}) {
    const GaugeWaveState s = sol.at(0.3, row.x);
    EXPECT_NEAR(s.vx(), row.vx, 5e-13) << "x " << row.x;
    EXPECT_NEAR(s.ut, row.theta, 5e-13) << "x " << row.x;
    EXPECT_NEAR(s.N_star(), row.nstar, 5e-13) << "x " << row.x;
    EXPECT_NEAR(s.n, row.n, 5e-13) << "x " << row.x;
  }
}

TEST(GaugeWave, MapInvertsAndPullsBackTheFlatMetric) {
  for (double A : {0.1, -0.4, 0.9}) {
    for (double d : {1.0, 0.3}) {
      const GaugeWave w(A, d);
      for (const auto& [t, x] : std::array<std::array<double, 2>, 5>{
               {{0.0, 0.0}, {0.3, 0.25}, {1.7, -0.4}, {-2.0, 5.1}, {0.05, 0.77}}}) {
        const GaugeWave::Event m = w.to_minkowski(t, x);
        const GaugeWave::Event back = w.from_minkowski(m.t, m.x);
        EXPECT_NEAR(back.t, t, 1e-14 * (1.0 + std::abs(t)));
        EXPECT_NEAR(back.x, x, 1e-14 * (1.0 + std::abs(x)));
        // T - X = F(t - x), T + X = t + x.
        EXPECT_NEAR(m.t - m.x, w.F(t - x), 1e-15 * (1.0 + std::abs(t - x)));
        EXPECT_NEAR(m.t + m.x, t + x, 1e-15 * (1.0 + std::abs(t + x)));
        // -dT^2 + dX^2 = H (-dt^2 + dx^2): the Jacobian by fourth-order differences.
        const double h = 1e-3 * d;
        auto diff = [&](double dt, double dx) {
          auto at = [&](double c) { return w.to_minkowski(t + c * dt, x + c * dx); };
          const auto p1 = at(h), m1 = at(-h), p2 = at(2 * h), m2 = at(-2 * h);
          return std::array<double, 2>{(8 * (p1.t - m1.t) - (p2.t - m2.t)) / (12 * h),
                                       (8 * (p1.x - m1.x) - (p2.x - m2.x)) / (12 * h)};
        };
        const auto Jt = diff(1.0, 0.0);  // (dT/dt, dX/dt)
        const auto Jx = diff(0.0, 1.0);
        const double H = w.H(t, x);
        EXPECT_NEAR(-Jt[0] * Jt[0] + Jt[1] * Jt[1], -H, 1e-9);
        EXPECT_NEAR(-Jx[0] * Jx[0] + Jx[1] * Jx[1], H, 1e-9);
        EXPECT_NEAR(-Jt[0] * Jx[0] + Jt[1] * Jx[1], 0.0, 1e-9);
        // F' = H(t - x) and the analytic dH.
        const double u = t - x;
        EXPECT_NEAR((w.F(u + h) - w.F(u - h)) / (2 * h), H, 1e-5 * std::abs(A) / d + 1e-12);
        EXPECT_NEAR((w.H(t, x + h) - w.H(t, x - h)) / (2 * h), w.dH_dx(t, x),
                    1e-4 * std::abs(A) / d);
        EXPECT_DOUBLE_EQ(w.dH_dt(t, x), -w.dH_dx(t, x));
      }
      // The t = 0 slice maps to 0 <= T <= A d / 2 pi (A > 0), with T(0, x) in closed form.
      for (double x = 0.0; x < 1.0; x += 0.125) {
        const double T = w.to_minkowski(0.0, x).t;
        EXPECT_NEAR(T, -(A * d / (4 * kPi)) * (std::cos(2 * kPi * x / d) - 1.0), 1e-15);
        if (A > 0) {
          EXPECT_GE(T, 0.0);
        }
      }
    }
  }
}

TEST(GaugeWave, MappedSineIsTheFlatSolution) {
  const GaugeWaveSolution sol = GaugeWaveSolution::sine();
  const double V = 0.5;
  const double W = 1.0 / std::sqrt(1.0 - V * V);
  for (double t : {0.0, 0.3, 1.9}) {
    for (double x : {0.0, 0.1, 0.4, 0.85}) {
      const GaugeWaveState s = sol.at(t, x);
      EXPECT_NEAR(s.n, 1.0 + 0.5 * std::sin(2 * kPi * (s.X - V * s.T)), 1e-15);
      EXPECT_EQ(s.P, 1.0);
      EXPECT_NEAR(s.h, 1.0 + 2.5 * s.P / s.n, 1e-15 * s.h);
      const GaugeWave::Vector u = sol.wave().velocity_to_minkowski(t, x, s.ut, s.ux);
      EXPECT_NEAR(u.time, W, 1e-15);
      EXPECT_NEAR(u.space, W * V, 1e-15);
      EXPECT_NEAR(-s.H * s.ut * s.ut + s.H * s.ux * s.ux + s.uy * s.uy, -1.0, 1e-14);  // u.u
      // Periodic in x with period d = 1.
      const GaugeWaveState p = sol.at(t, x + 1.0);
      EXPECT_NEAR(p.n, s.n, 1e-13);
      EXPECT_NEAR(p.vx(), s.vx(), 1e-13);
      // SPH variables of §B4.
      EXPECT_DOUBLE_EQ(s.N_star(), s.H * s.ut * s.n);
      EXPECT_DOUBLE_EQ(s.Sx(), s.h * s.H * s.ux);
      EXPECT_DOUBLE_EQ(s.canonical_energy(), s.h * s.H * s.ut - s.P / (s.n * s.ut));
    }
  }
}

TEST(GaugeWave, UniformGasAtRest) {
  // §B4: v^x = (H - 1)/(H + 1), Theta = (1 + H)/(2H), N* = n (1 + H)/2, S_x = h (H - 1)/2.
  const auto eos = std::make_shared<IdealGas>(5.0 / 3.0);
  const GaugeWaveSolution sol(
      GaugeWave(),
      [](double, double) {
        return SampledState{2.0, 1.0, 0.0, 0.0, 1.0};
      },
      eos);
  for (double x : {0.0, 0.2, 0.55, 0.9}) {
    const GaugeWaveState s = sol.at(0.7, x);
    const double H = s.H;
    EXPECT_NEAR(s.vx(), (H - 1.0) / (H + 1.0), 1e-16);
    EXPECT_NEAR(s.ut, (1.0 + H) / (2.0 * H), 1e-15);
    EXPECT_NEAR(s.N_star(), 2.0 * (1.0 + H) / 2.0, 1e-15);
    EXPECT_NEAR(s.Sx(), s.h * (H - 1.0) / 2.0, 1e-15);
  }
}

TEST(GaugeWave, UltraRelativisticFlow) {
  // W = 1e6 either way: the mapped four-velocity maps back to (W, W v), and at W = 1e3 the
  // normalisation -H (u^t)^2 + H (u^x)^2 = -1 holds to the 1e6-fold cancellation of its terms.
  const auto eos = std::make_shared<IdealGas>(4.0 / 3.0);
  for (double W : {1e3, 1e6}) {
    for (double sign : {1.0, -1.0}) {
      const double v = sign * std::sqrt((1.0 - 1.0 / W) * (1.0 + 1.0 / W));
      const GaugeWaveSolution sol(
          GaugeWave(0.3, 1.0),
          [&](double, double) {
            return SampledState{1.0, 1.0, v, 0.0, W};
          },
          eos);
      const GaugeWaveState s = sol.at(0.2, 0.6);
      const GaugeWave::Vector u = sol.wave().velocity_to_minkowski(0.2, 0.6, s.ut, s.ux);
      EXPECT_NEAR(u.time, W, 1e-15 * W);
      EXPECT_NEAR(u.space, W * v, 1e-15 * W);
      if (W == 1e3) {
        EXPECT_NEAR(-s.H * s.ut * s.ut + s.H * s.ux * s.ux, -1.0, 1e-9);
      }
    }
  }
}

// Relative residuals of d_mu(sqrt(-g) n u^mu) = 0 and
// d_mu(sqrt(-g) T^mu_nu) = (1/2) sqrt(-g) T^{ab} d_nu g_ab = (1/2) H (T^xx - T^tt) d_nu H
// (g_tt = -H, g_xx = H) at (t, x), central differences of step d; each law is scaled by the sum
// of the magnitudes of its terms.
std::array<double, 3> residuals(const GaugeWaveSolution& sol, double t, double x, double d) {
  auto densities = [&](double tt, double xx) {
    const GaugeWaveState s = sol.at(tt, xx);
    const double e = s.n * s.h;
    const double ut_low = -s.H * s.ut;
    const double ux_low = s.H * s.ux;
    // f[law][mu]: sqrt(-g) (n u^mu, T^mu_t, T^mu_x).
    return std::array<std::array<double, 2>, 3>{
        {{s.H * s.n * s.ut, s.H * s.n * s.ux},
         {s.H * (e * s.ut * ut_low + s.P), s.H * e * s.ux * ut_low},
         {s.H * e * s.ut * ux_low, s.H * (e * s.ux * ux_low + s.P)}}};
  };
  const GaugeWaveState s = sol.at(t, x);
  const double e = s.n * s.h;
  const double ttt = e * s.ut * s.ut - s.P / s.H;
  const double txx = e * s.ux * s.ux + s.P / s.H;
  const double src[3] = {0.0, 0.5 * s.H * (txx - ttt) * sol.wave().dH_dt(t, x),
                         0.5 * s.H * (txx - ttt) * sol.wave().dH_dx(t, x)};
  const auto tp = densities(t + d, x), tm = densities(t - d, x);
  const auto xp = densities(t, x + d), xm = densities(t, x - d);
  std::array<double, 3> out{};
  for (int k = 0; k < 3; ++k) {
    const double dt = (tp[k][0] - tm[k][0]) / (2 * d);
    const double dx = (xp[k][1] - xm[k][1]) / (2 * d);
    out[k] = (dt + dx - src[k]) / (std::abs(dt) + std::abs(dx) + std::abs(src[k]));
  }
  return out;
}

TEST(GaugeWave, SatisfiesTheConservationLawsWithSources) {
  const GaugeWaveSolution sol = GaugeWaveSolution::sine();
  for (double t : {0.3, 1.1}) {
    for (double x : {0.1, 0.35, 0.6, 0.95}) {
      const auto coarse = residuals(sol, t, x, 1e-3);
      const auto fine = residuals(sol, t, x, 1e-4);
      for (int k = 0; k < 3; ++k) {
        EXPECT_LT(std::abs(fine[k]), 1e-6) << "law " << k << " t " << t << " x " << x;
        EXPECT_NEAR(coarse[k] / fine[k], 100.0, 5.0) << "law " << k << " t " << t << " x " << x;
      }
    }
  }
  // Negative control: without the d_t g source the energy law fails at O(A).
  const GaugeWaveSolution rest(
      GaugeWave(),
      [](double, double) {
        return SampledState{1.0, 1.0, 0.0, 0.0, 1.0};
      },
      std::make_shared<IdealGas>(5.0 / 3.0));
  const GaugeWaveState s = rest.at(0.3, 0.1);
  const double e = s.n * s.h;
  const double source = 0.5 * s.H * (e * s.ux * s.ux - e * s.ut * s.ut + 2.0 * s.P / s.H) *
                        rest.wave().dH_dt(0.3, 0.1);
  EXPECT_GT(std::abs(source), 0.05);
  EXPECT_LT(std::abs(residuals(rest, 0.3, 0.1, 1e-4)[1]), 1e-6);
}

TEST(GaugeWave, RejectsBadInput) {
  EXPECT_THROW(GaugeWave(1.0, 1.0), Error);
  EXPECT_THROW(GaugeWave(0.1, 0.0), Error);
  EXPECT_THROW(
      GaugeWaveSolution(GaugeWave(), FlatSolution(), std::make_shared<IdealGas>(5.0 / 3.0)), Error);
  EXPECT_THROW(GaugeWaveSolution(
                   GaugeWave(), [](double, double) { return SampledState{}; }, nullptr),
               Error);
  EXPECT_THROW(GaugeWave().F_inverse(std::nan("")), Error);
}

}  // namespace
}  // namespace relsph::exact

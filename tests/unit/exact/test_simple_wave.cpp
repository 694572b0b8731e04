// Simple waves (exact/simple_wave.hpp): the invariant, characteristic tracing, the breaking time.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "relsph/exact/error.hpp"
#include "relsph/exact/simple_wave.hpp"

namespace relsph::exact {
namespace {

double rel(double a, double b) { return std::abs(a - b) / std::abs(b); }

SimpleWave bump() { return SimpleWave::periodic_velocity_bump(4.0 / 3.0, 1.0, 1.0, 0.5, 0.0, 1.0); }

TEST(SimpleWave, TracedSolutionKeepsJMinusUniform) {
  const SimpleWave w = bump();
  const double t = 0.7 * w.breaking_time();
  for (int i = 0; i < 50; ++i) {
    const double x = i / 50.0;
    const SampledState s = w.at(x, t);
    const double j = std::atanh(s.vx) - w.eos().riemann_invariant_integral(s.rho, s.p);
    EXPECT_LT(std::abs(j - w.j_minus()), 1e-12) << x;
  }
}

// Independent of the tracing: the C+ simple wave obeys d_t v + lambda+ d_x v = 0 and the same
// for the density; checked with centred differences in x and t.
TEST(SimpleWave, SolvesTheAdvectionEquationAlongCPlus) {
  const SimpleWave w = bump();
  const double t = 0.5 * w.breaking_time();
  const double d = 1e-5;
  for (double x : {0.05, 0.3, 0.55, 0.8, 0.95}) {
    const SampledState s = w.at(x, t);
    const double cs = w.eos().sound_speed(s.rho, s.p);
    const double lambda = (s.vx + cs) / (1.0 + s.vx * cs);
    const double dv_dt = (w.at(x, t + d).vx - w.at(x, t - d).vx) / (2 * d);
    const double dv_dx = (w.at(x + d, t).vx - w.at(x - d, t).vx) / (2 * d);
    EXPECT_LT(std::abs(dv_dt + lambda * dv_dx), 1e-7 * (std::abs(dv_dt) + 1e-3)) << x;
    const double dr_dt = (w.at(x, t + d).rho - w.at(x, t - d).rho) / (2 * d);
    const double dr_dx = (w.at(x + d, t).rho - w.at(x - d, t).rho) / (2 * d);
    EXPECT_LT(std::abs(dr_dt + lambda * dr_dx), 1e-7 * (std::abs(dr_dt) + 1e-3)) << x;
  }
}

TEST(SimpleWave, StatesMoveUnchangedAlongStraightCharacteristics) {
  const SimpleWave w = bump();
  const double t = 0.8 * w.breaking_time();
  for (double x0 : {0.1, 0.35, 0.5, 0.72}) {
    const FlowState s0 = w.initial(x0);
    const double x = x0 + w.characteristic_speed(x0) * t;
    const SampledState s = w.at(x, t);
    EXPECT_LT(std::abs(s.vx - s0.vx()), 1e-12);
    EXPECT_LT(rel(s.rho, s0.rho), 1e-12);
  }
}

// The breaking time against a direct test of the characteristic map x0 -> x0 + lambda(x0) t:
// monotone on a fine grid just before t_break, folded just after.
TEST(SimpleWave, BreakingTimeIsWhereCharacteristicsFirstCross) {
  for (const SimpleWave& w : {bump(), SimpleWave::isentropic_pulse(5.0 / 3.0, IsentropicPulse{})}) {
    const double tb = w.breaking_time();
    ASSERT_TRUE(std::isfinite(tb));
    const auto min_spacing = [&](double t) {
      const int n = 20000;
      const double a = w.domain().xmin;
      const double dx = (w.domain().xmax - a) / n;
      double prev = a + w.characteristic_speed(a) * t;
      double smallest = 1e300;
      for (int i = 1; i <= n; ++i) {
        const double x0 = a + i * dx;
        const double x = x0 + w.characteristic_speed(x0) * t;
        smallest = std::min(smallest, (x - prev) / dx);
        prev = x;
      }
      return smallest;
    };
    EXPECT_GT(min_spacing(0.995 * tb), 0.0);
    EXPECT_LT(min_spacing(1.005 * tb), 0.0);
    EXPECT_THROW(w.at(0.5, tb), Error);
    EXPECT_NO_THROW(w.at(0.5, 0.99 * tb));
  }
}

// Zhang & MacFadyen (2006) pulse: an independent characteristic calculation gives
// t_break = 1.211 (research notes), so the scene's end time 0.8 is before breaking.
TEST(SimpleWave, IsentropicPulseBreaksAfterItsEndTime) {
  const SimpleWave w = SimpleWave::isentropic_pulse(5.0 / 3.0, IsentropicPulse{});
  EXPECT_NEAR(w.breaking_time(), 1.211, 0.002);
  const SampledState far = w.at(-0.34, 0.8);
  EXPECT_LT(rel(far.rho, 1.0), 1e-14);
  EXPECT_LT(std::abs(far.vx), 1e-14);
}

TEST(SimpleWave, VelocityAndDensityProfilesDescribeTheSameWave) {
  const SimpleWave a = bump();
  const SimpleWave b = SimpleWave::from_density(
      std::make_shared<IdealGas>(4.0 / 3.0), 1.0, 1.0, 0.0,
      [&](double x) { return a.initial(x).rho; }, SimpleWaveDomain{true, 0.0, 1.0});
  for (double x : {0.0, 0.2, 0.5, 0.77}) {
    EXPECT_LT(std::abs(a.initial(x).vx() - b.initial(x).vx()), 1e-12);
    EXPECT_LT(rel(a.initial(x).p, b.initial(x).p), 1e-12);
  }
  EXPECT_LT(rel(a.breaking_time(), b.breaking_time()), 1e-6);
}

TEST(SimpleWave, RejectsInvalidInput) {
  EXPECT_THROW(SimpleWave::periodic_velocity_bump(4.0 / 3.0, 1.0, 1.0, 1.2, 0.0, 1.0), Error);
  EXPECT_THROW(SimpleWave::periodic_velocity_bump(4.0 / 3.0, -1.0, 1.0, 0.5, 0.0, 1.0), Error);
  const SimpleWave w = bump();
  EXPECT_THROW(w.at(0.5, -1.0), Error);
}

}  // namespace
}  // namespace relsph::exact

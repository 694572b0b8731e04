// The error measures (verification/norms.hpp) on synthetic data with a known error and order.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <string>

#include "relsph/exact/eos.hpp"
#include "relsph/exact/sr_riemann.hpp"
#include "relsph/solver/errors.hpp"
#include "relsph/verification/norms.hpp"

namespace relsph::verification {
namespace {

// A smooth reference: N = W (1 + 0.5 sin 2 pi x), n, v = 0.3, P = 1.
class SmoothReference final : public Reference {
 public:
  std::string name() const override { return "synthetic"; }
  SampledState at(double x, double) const override {
    SampledState s;
    s.rho = 1.0 + 0.5 * std::sin(2.0 * std::numbers::pi * x);
    s.p = 1.0;
    s.vx = 0.3;
    s.W = 1.0 / std::sqrt(1.0 - 0.09);
    return s;
  }
  SampledState average(double a, double b, double t) const override { return at(0.5 * (a + b), t); }
};

// Particles on a uniform grid of spacing dx carrying the reference plus c dx^p sin^2(3x).
solver::ParticleTable perturbed(const Reference& ref, long count, double c, double p) {
  solver::ParticleTable t;
  t.count = static_cast<std::size_t>(count);
  const double dx = 1.0 / count;
  for (long i = 0; i < count; ++i) {
    const double x = (i + 0.5) * dx;
    const SampledState s = ref.at(x, 0.0);
    const double e = c * std::pow(dx, p) * std::pow(std::sin(3.0 * x), 2);
    t.x.push_back(x);
    t.v.push_back(s.vx + e);
    t.N.push_back(s.N() + e);
    t.n.push_back(s.rho - e);
    t.P.push_back(s.p + 2.0 * e);
    t.nu.push_back(t.N.back() * dx);  // V_a = nu_a / N_a = dx
    t.frozen.push_back(0);
  }
  return t;
}

TEST(Norms, RecoverAKnownErrorAndOrder) {
  const SmoothReference ref;
  // ∫_0^1 sin^2(3x) dx = 1/2 - sin(6)/12.
  const double mean = 0.5 - std::sin(6.0) / 12.0;
  std::vector<double> res;
  std::vector<double> err_v;
  std::vector<double> err_p;
  for (long count : {100, 200, 400, 800}) {
    const solver::ParticleTable t = perturbed(ref, count, 3.0, 2.0);
    const ErrorNorms e = l1_errors(t, 0.0, ref, NormOptions{});
    const double dx = 1.0 / count;
    // Midpoint sums of a smooth integrand: exact to O(dx^2) relative.
    EXPECT_NEAR(e.l1.at("v"), 3.0 * dx * dx * mean, 1e-3 * 3.0 * dx * dx * mean);
    EXPECT_NEAR(e.l1.at("P"), 6.0 * dx * dx * mean, 1e-3 * 6.0 * dx * dx * mean);
    EXPECT_NEAR(e.l1_relative.at("P"), e.l1.at("P"), 1e-12);  // mean |P_ref| = 1
    EXPECT_EQ(e.particles_measured, count);
    res.push_back(static_cast<double>(count));
    err_v.push_back(e.l1.at("v"));
    err_p.push_back(e.l1.at("P"));
  }
  EXPECT_NEAR(fitted_order(res, err_v), 2.0, 1e-3);
  for (double o : pairwise_orders(res, err_p)) EXPECT_NEAR(o, 2.0, 1e-3);
}

TEST(Norms, FirstOrderErrorsGiveOrderOne) {
  const SmoothReference ref;
  std::vector<double> res;
  std::vector<double> err;
  for (long count : {64, 128, 256, 512, 1024}) {
    const ErrorNorms e = l1_errors(perturbed(ref, count, 0.7, 1.0), 0.0, ref, NormOptions{});
    res.push_back(static_cast<double>(count));
    err.push_back(e.l1.at("N"));
  }
  EXPECT_NEAR(fitted_order(res, err), 1.0, 1e-3);
}

TEST(Norms, FrozenParticlesAndRegionsAreExcludedAsDeclared) {
  const SmoothReference ref;
  solver::ParticleTable t = perturbed(ref, 100, 0.0, 1.0);
  t.v[3] += 1.0;  // a wrong value on a frozen particle
  t.frozen[3] = 1;
  t.v[90] += 1.0;  // a wrong value outside the region
  NormOptions o;
  o.region_max = 0.8;
  const ErrorNorms e = l1_errors(t, 0.0, ref, o);
  EXPECT_LT(e.l1.at("v"), 1e-15);
  EXPECT_EQ(e.particles_measured, 79);
  o.exclude_frozen = false;
  EXPECT_GT(l1_errors(t, 0.0, ref, o).l1.at("v"), 1e-3);
}

}  // namespace
}  // namespace relsph::verification

namespace relsph::verification {
namespace {

TEST(Norms, TimeToErrorInterpolatesLogLog) {
  // Error ∝ 1/N, time ∝ N^2: L1 = 1e-2 at N = 1000 (t = 1 s) and 5e-3 at N = 2000 (t = 4 s).
  const std::vector<double> n{500, 1000, 2000, 4000};
  const std::vector<double> t{0.25, 1.0, 4.0, 16.0};
  const std::vector<double> e{2e-2, 1e-2, 5e-3, 2.5e-3};
  const TimeToError mid = time_to_error(n, t, e, 7.0710678118654755e-3);  // N = 1414
  EXPECT_NEAR(mid.particles, 1414.2135623730951, 1e-9);
  EXPECT_NEAR(mid.wall_seconds, 2.0, 1e-12);
  EXPECT_FALSE(mid.extrapolated);
  const TimeToError beyond = time_to_error(n, t, e, 1.25e-3);  // N = 8000, t = 64
  EXPECT_TRUE(beyond.extrapolated);
  EXPECT_NEAR(beyond.wall_seconds, 64.0, 1e-9);
}

TEST(Norms, TimeToErrorExtrapolatesAtMostOneDoubling) {
  const std::vector<double> n{500, 1000, 2000, 4000};
  const std::vector<double> t{0.25, 1.0, 4.0, 16.0};
  const std::vector<double> e{2e-2, 1e-2, 5e-3, 2.5e-3};
  // One doubling past either end is extrapolated; two are refused.
  const TimeToError fine = time_to_error(n, t, e, 1.25e-3);  // N = 8000
  EXPECT_TRUE(fine.reached);
  EXPECT_NEAR(fine.particles, 8000.0, 1e-6);
  const TimeToError too_fine = time_to_error(n, t, e, 6.25e-4);  // N = 16000
  EXPECT_FALSE(too_fine.reached);
  EXPECT_TRUE(std::isnan(too_fine.wall_seconds));
  EXPECT_TRUE(std::isnan(too_fine.particles));
  EXPECT_NE(too_fine.note.find("one doubling"), std::string::npos);
  const TimeToError coarse = time_to_error(n, t, e, 4e-2);  // N = 250
  EXPECT_TRUE(coarse.reached);
  EXPECT_NEAR(coarse.wall_seconds, 0.0625, 1e-12);
  EXPECT_FALSE(time_to_error(n, t, e, 8e-2).reached);  // N = 125
  // A broken build: the errors barely fall at the end (the old extrapolation gave 1e87 particles).
  const std::vector<double> flat{2e-2, 1e-2, 9.0e-3, 8.99e-3};
  const TimeToError broken = time_to_error(n, t, flat, 1e-3);
  EXPECT_FALSE(broken.reached);
  EXPECT_TRUE(std::isnan(broken.wall_seconds));
  // Errors that rise at the end are never extrapolated.
  const std::vector<double> rising{2e-2, 1e-2, 5e-3, 6e-3};
  EXPECT_FALSE(time_to_error(n, t, rising, 1e-3).reached);
  EXPECT_NE(time_to_error(n, t, rising, 1e-3).note.find("do not fall"), std::string::npos);
  // A failed run (NaN error) gives no time to error.
  const std::vector<double> nan_error{2e-2, std::numeric_limits<double>::quiet_NaN(), 5e-3, 2.5e-3};
  EXPECT_FALSE(time_to_error(n, t, nan_error, 7e-3).reached);
}

}  // namespace
}  // namespace relsph::verification

namespace relsph::verification {
namespace {

// A step in N (1 -> 4 at x = 0.6), the shape of a shock at rest.
class StepReference final : public Reference {
 public:
  std::string name() const override { return "step"; }
  SampledState at(double x, double) const override {
    SampledState s;
    s.rho = x < 0.6 ? 1.0 : 4.0;
    s.p = 1.0;
    s.vx = 0.0;
    s.W = 1.0;
    return s;
  }
  SampledState average(double a, double b, double t) const override { return at(0.5 * (a + b), t); }
};

TEST(Norms, FrontPositionFindsAShiftedFront) {
  const StepReference ref;
  // Particles, in reverse order, with a smooth front centred at 0.62 (tanh: crosses 2.5 there).
  solver::ParticleTable t;
  const long count = 400;
  for (long i = count - 1; i >= 0; --i) {
    const double x = (i + 0.5) / count;
    t.x.push_back(x);
    t.N.push_back(2.5 + 1.5 * std::tanh((x - 0.62) / 0.01));
    t.n.push_back(t.N.back());
    t.v.push_back(0.0);
    t.P.push_back(1.0);
    t.nu.push_back(1.0 / count);
    t.frozen.push_back(0);
  }
  t.count = static_cast<std::size_t>(count);
  const FrontPosition f = front_position(t, 0.0, ref, "N", 0.5, 0.7);
  EXPECT_DOUBLE_EQ(f.level, 2.5);
  EXPECT_NEAR(f.exact, 0.6, 0.2 / 20000);
  // Linear interpolation between particles 0.0025 apart across a tanh of width 0.01.
  EXPECT_NEAR(f.sph, 0.62, 1e-5);
  // A window that holds no crossing of the reference is an error, not a number.
  EXPECT_THROW(front_position(t, 0.0, ref, "N", 0.65, 0.7), solver::InputError);
}

}  // namespace
}  // namespace relsph::verification

namespace relsph::verification {
namespace {

// N = 1, 3, 1, 3 on [0, 0.3), [0.3, 0.4), [0.4, 0.5), [0.5, 1]: three fronts.
class ThreeFrontReference final : public Reference {
 public:
  std::string name() const override { return "three fronts"; }
  SampledState at(double x, double) const override {
    SampledState s;
    s.rho = (x < 0.3 || (x >= 0.4 && x < 0.5)) ? 1.0 : 3.0;
    s.p = 1.0;
    s.vx = 0.0;
    s.W = 1.0;
    return s;
  }
  SampledState average(double a, double b, double t) const override { return at(0.5 * (a + b), t); }
};

TEST(Norms, AFrontWindowNeedsExactlyOneCrossing) {
  const ThreeFrontReference ref;
  EXPECT_NO_THROW(check_front_window(ref, 0.0, "N", 0.2, 0.35));
  try {
    check_front_window(ref, 0.0, "N", 0.2, 0.6);
    FAIL() << "a window with three crossings was accepted";
  } catch (const solver::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("3 times"), std::string::npos) << e.what();
  }
  EXPECT_THROW(check_front_window(ref, 0.0, "N", 0.2, 0.45),
               solver::InputError);  // no jump: 1 to 1
}

// The Riemann problem made periodic (initial.waves): Marti & Mueller problem 1 on the line of
// a [0, 4] x [0, 2] box with waves [1, 1] (period 4/sqrt 5), the left state moving at v = 0.1
// and x0 off the middle so that nothing is symmetric.
std::string periodic_riemann_scene(double t_end, double x0, double v_left) {
  return R"([scene]
name = "periodic_riemann"
[physics]
dimension = 2
gamma = "5/3"
[time]
t_end = )" +
         std::to_string(t_end) + R"(
[domain]
xmax = 4.0
left = "periodic"
right = "periodic"
ymax = 2.0
bottom = "periodic"
top = "periodic"
[initial]
type = "riemann"
particles = 16
placement = "uniform"
waves = [1, 1]
x0 = )" + std::to_string(x0) +
         R"(
left = { N = 10.0, P = 13.333333333333334, v = )" +
         std::to_string(v_left) + R"( }
right = { N = 1.0, P = 1e-6, v = 0.0 }
[verify]
reference = "riemann"
)";
}

struct PeriodicRiemannCase {
  double period = 4.0 / std::sqrt(5.0);
  double x0 = 0.8;
  exact::FlowState left{10.0 / (1.0 / std::sqrt(1.0 - 0.01)), 13.333333333333334, std::atanh(0.1),
                        0.0};
  exact::FlowState right{1.0, 1e-6, 0.0, 0.0};
  exact::RiemannSolver a{exact::make_eos("ideal", 5.0 / 3.0), left, right};  // at x0
  exact::RiemannSolver b{exact::make_eos("ideal", 5.0 / 3.0), right, left};  // at 0 = period
  static double outer(const exact::Wave& w) {
    return w.kind == exact::WaveKind::Shock ? w.speed : w.head;
  }
  // A's right front meets B's left front across the right state, or B's right front meets A's
  // left front across the left state.
  double meeting_time() const {
    return std::min((period - x0) / (outer(a.right_wave()) - outer(b.left_wave())),
                    x0 / (outer(b.right_wave()) - outer(a.left_wave())));
  }
};

TEST(PeriodicRiemann, IsPeriodicAndEachHalfIsTheSingleRiemannSolution) {
  const PeriodicRiemannCase c;
  ASSERT_EQ(c.a.pattern(), "RS");
  ASSERT_EQ(c.b.pattern(), "SR");
  const double t = 0.3;
  ASSERT_LT(t, c.meeting_time());
  const solver::Scene scene =
      solver::parse_scene(periodic_riemann_scene(t, c.x0, 0.1), "periodic.toml");
  ASSERT_NEAR(scene.line.length(), c.period, 1e-14);
  const auto ref = make_exact_reference(scene);
  const auto same = [](const SampledState& p, const SampledState& q, double tol) {
    EXPECT_NEAR(p.rho, q.rho, tol);
    EXPECT_NEAR(p.p, q.p, tol);
    EXPECT_NEAR(p.vx, q.vx, tol);
    EXPECT_NEAR(p.W, q.W, tol);
  };
  for (int k = 0; k < 200; ++k) {
    const double s = (k + 0.37) * c.period / 200.0;
    // Periodic, one period either way.
    same(ref->at(s + c.period, t), ref->at(s, t), 1e-12);
    same(ref->at(s - c.period, t), ref->at(s, t), 1e-12);
    // The half period around x0 is A's solution; the half around s = 0 B's, with B at s = 0 or
    // s = period; the fronts of A and B lie well inside their halves at this time.
    const double from_a = s - c.x0;
    const double half = 0.5 * c.period;
    if (std::abs(from_a) < 0.5 * half) {
      same(ref->at(s, t), c.a.sample(from_a / t), 1e-12);
    } else if (s < 0.5 * half) {
      same(ref->at(s, t), c.b.sample(s / t), 1e-12);
    } else if (s > c.period - 0.5 * half) {
      same(ref->at(s, t), c.b.sample((s - c.period) / t), 1e-12);
    }
  }
  // Undisturbed states away from both solutions' waves: the left state between B's right front
  // and A's left front, the right state between A's right front and B's left front.
  const double s_left = 0.5 * (PeriodicRiemannCase::outer(c.b.right_wave()) * t + c.x0 +
                               PeriodicRiemannCase::outer(c.a.left_wave()) * t);
  same(ref->at(s_left, t), SampledState::from_flow(c.left), 1e-12);
  const double s_right = 0.5 * (c.x0 + PeriodicRiemannCase::outer(c.a.right_wave()) * t + c.period +
                                PeriodicRiemannCase::outer(c.b.left_wave()) * t);
  same(ref->at(s_right, t), SampledState::from_flow(c.right), 1e-12);
  // Averages: inside A's half the single solution's; across s = 0 the length-weighted
  // combination of B's averages on both sides of its interface (at s = period and s = 0).
  const auto avg_a = c.a.cell_average(c.x0 + 0.15, c.x0 + 0.35, t, c.x0);
  const SampledState m = ref->average(c.x0 + 0.15, c.x0 + 0.35, t);
  EXPECT_NEAR(m.rho, avg_a.rho, 1e-12);
  EXPECT_NEAR(m.p, avg_a.p, 1e-12);
  EXPECT_NEAR(m.vx, avg_a.vx, 1e-12);
  EXPECT_NEAR(m.W, avg_a.W, 1e-12);
  const auto whole = c.b.cell_average(c.period - 0.25, c.period + 0.1, t, c.period);
  for (double shift : {-c.period, 0.0, c.period}) {
    const SampledState across = ref->average(-0.25 + shift, 0.1 + shift, t);
    EXPECT_NEAR(across.rho, whole.rho, 1e-10);
    EXPECT_NEAR(across.p, whole.p, 1e-10);
    EXPECT_NEAR(across.vx, whole.vx, 1e-10);
    EXPECT_NEAR(across.W, whole.W, 1e-10);
  }
  // Every shock and contact of both solutions is listed, with images one period away.
  const std::vector<double> jumps = ref->discontinuities(t);
  const auto listed = [&](double x) {
    return std::any_of(jumps.begin(), jumps.end(),
                       [&](double j) { return std::abs(j - x) < 1e-12; });
  };
  EXPECT_TRUE(listed(c.x0 + c.a.right_wave().speed * t));
  EXPECT_TRUE(listed(c.x0 + c.a.star().vx * t));
  EXPECT_TRUE(listed(c.period + c.b.left_wave().speed * t));
  EXPECT_TRUE(listed(c.period + c.b.star().vx * t));  // B's contact moves towards -s
  EXPECT_TRUE(listed(c.b.star().vx * t));             // and its image below s = 0
  EXPECT_TRUE(listed(c.x0 + c.a.right_wave().speed * t - c.period));
}

TEST(PeriodicRiemann, RefusesAnEndTimeAtOrAfterTheWavesMeet) {
  const PeriodicRiemannCase c;
  const double meet = c.meeting_time();
  const auto build = [&](double t_end) {
    return make_exact_reference(
        solver::parse_scene(periodic_riemann_scene(t_end, c.x0, 0.1), "periodic.toml"));
  };
  EXPECT_NO_THROW(build(meet - 1e-5));
  EXPECT_THROW(build(meet + 1e-5), solver::InputError);
  EXPECT_THROW(build(2.0 * meet), solver::InputError);
  try {
    build(meet + 1e-5);
  } catch (const solver::InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("periodic.toml"), std::string::npos) << what;
    EXPECT_NE(what.find("time.t_end"), std::string::npos) << what;
  }
  // Problem 1 at rest with x0 in the middle: the two shocks (speed 0.828, Marti & Mueller 2003,
  // §6.2.2) meet first, at t = (period/2) / (2 x 0.828) = 0.540.
  const double p = 4.0 / std::sqrt(5.0);
  const auto at_rest = [&](double t_end) {
    return make_exact_reference(
        solver::parse_scene(periodic_riemann_scene(t_end, 0.5 * p, 0.0), "rest.toml"));
  };
  EXPECT_NO_THROW(at_rest(0.5));
  EXPECT_THROW(at_rest(0.545), solver::InputError);
}

TEST(PeriodicRiemann, SceneKeysAreChecked) {
  // x0 lies on the profile line [0, period), and the periodic problem needs the uniform lattice.
  EXPECT_THROW(solver::parse_scene(periodic_riemann_scene(0.3, 1.9, 0.0), "s.toml"),
               solver::InputError);
  std::string equal_nu = periodic_riemann_scene(0.3, 0.8, 0.0);
  equal_nu.replace(equal_nu.find("\"uniform\""), 9, "\"equal_nu\"");
  EXPECT_THROW(solver::parse_scene(equal_nu, "s.toml"), solver::InputError);
  // Without x0 the interface sits in the middle of the period.
  std::string no_x0 = periodic_riemann_scene(0.3, 0.8, 0.0);
  no_x0.erase(no_x0.find("x0 = "), no_x0.find('\n', no_x0.find("x0 = ")) - no_x0.find("x0 = ") + 1);
  EXPECT_NEAR(solver::parse_scene(no_x0, "s.toml").initial.x0, 2.0 / std::sqrt(5.0), 1e-14);
}

}  // namespace
}  // namespace relsph::verification

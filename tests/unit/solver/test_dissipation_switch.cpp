// The triggers of the dissipation switch (dissipation_switch.hpp): K_des of the shock and noise
// indicators, and the entropy trigger's rate and ramp.
#include <gtest/gtest.h>

#include <cmath>

#include "relsph/solver/dissipation_switch.hpp"

namespace relsph::solver {
namespace {

TEST(DissipationSwitch, ShockTriggerOnlyWhileCompressingAndSwitchedOn) {
  DissipationParams d;
  d.K_max = 1.2;
  EXPECT_DOUBLE_EQ(desired_dissipation(d, 0.8, true, 0.0), 0.6);  // A = A_shock: half of K_max
  EXPECT_EQ(desired_dissipation(d, 0.8, false, 0.0), 0.0);
  d.shock_trigger = false;
  EXPECT_EQ(desired_dissipation(d, 0.8, true, 0.0), 0.0);
  EXPECT_DOUBLE_EQ(desired_dissipation(d, 0.8, true, 5.0), 0.6);  // the noise trigger stays
}

// Along an exact adiabat of an ideal gas the heat dq = du - Pbar/nbar^2 dn vanishes to third
// order in dn (trapezoidal rule on P/n^2 = K n^(Gamma-2)); heating by a fraction f of u gives a
// rate f tau/dt.
TEST(DissipationSwitch, EntropyRateVanishesOnAnAdiabatAndMeasuresHeating) {
  const double gamma = 5.0 / 3.0;
  const double k = 0.7;
  const auto u_of = [&](double n) { return k * std::pow(n, gamma - 1.0) / (gamma - 1.0); };
  const auto p_of = [&](double n, double u) { return (gamma - 1.0) * n * u; };
  const double tau = 3.0;
  const double dt = 0.1;
  double previous = 0.0;
  for (double dn : {4e-2, 2e-2, 1e-2}) {
    const double n0 = 1.3;
    const double n1 = n0 * (1.0 + dn);
    const double rate =
        entropy_rate(n0, u_of(n0), p_of(n0, u_of(n0)), n1, u_of(n1), p_of(n1, u_of(n1)), tau, dt);
    // Trapezoid error (n dn)^3/12 f'' of f = K n^(Gamma-2), over u = K n^(Gamma-1)/(Gamma-1).
    const double leading = (2.0 - gamma) * (3.0 - gamma) / 12.0 * (gamma - 1.0) * dn * dn * dn;
    EXPECT_NEAR(rate, leading * tau / dt, 0.2 * leading * tau / dt);
    if (previous > 0.0) {
      EXPECT_NEAR(previous / rate, 8.0, 0.5) << "third order in dn";
    }
    previous = rate;
  }
  const double n = 2.0;
  const double u = u_of(n);
  const double heated = u * 1.01;
  EXPECT_NEAR(entropy_rate(n, u, p_of(n, u), n, heated, p_of(n, heated), tau, dt),
              0.01 / 1.01 * tau / dt, 1e-15);
  EXPECT_EQ(entropy_rate(n, 0.0, 0.0, n, 0.0, 0.0, tau, dt), 0.0);  // cold: no rate
}

TEST(DissipationSwitch, EntropyRampIsSmoothFromLowToHighRate) {
  DissipationParams d;
  d.K_max = 1.5;
  EXPECT_EQ(entropy_dissipation(d, 0.0), 0.0);
  EXPECT_EQ(entropy_dissipation(d, d.entropy_rate_low), 0.0);
  EXPECT_DOUBLE_EQ(entropy_dissipation(d, d.entropy_rate_high), 1.5);
  EXPECT_DOUBLE_EQ(entropy_dissipation(d, 10.0), 1.5);
  // Halfway in log rate: S(1/2) = 1/2.
  EXPECT_NEAR(entropy_dissipation(d, std::sqrt(d.entropy_rate_low * d.entropy_rate_high)), 0.75,
              1e-14);
  double last = 0.0;
  for (double e = 2e-4; e < 5e-2; e *= 1.5) {
    const double k = entropy_dissipation(d, e);
    EXPECT_GT(k, last);
    last = k;
  }
}

}  // namespace
}  // namespace relsph::solver

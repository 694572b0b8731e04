// The wall-shock reference (exact/wall_shock.hpp): the cold closed form against the lab-frame
// jump conditions and against the exact Riemann solver, for W = 1.1 ... 1e6.
#include <gtest/gtest.h>

#include <cmath>

#include "relsph/exact/error.hpp"
#include "relsph/exact/wall_shock.hpp"
#include "riemann_checks.hpp"

namespace relsph::exact {
namespace {

double rel(double a, double b) { return std::abs(a - b) / std::abs(b); }

class WallShockLorentzFactors : public ::testing::TestWithParam<double> {};

TEST_P(WallShockLorentzFactors, ColdClosedFormSatisfiesJumpConditions) {
  const double w = GetParam();
  const double gamma = 4.0 / 3.0;
  const WallShock ws = WallShock::cold(gamma, 1.0, w, 1.0);
  const IdealGas eos(gamma);
  const FlowState shocked{ws.n2(), ws.p2(), 0.0, 0.0};
  // The shock moves towards -x at shock_speed().
  EXPECT_LT(testing::rankine_hugoniot_residual(eos, ws.inflow(), shocked, -ws.shock_speed()),
            1e-13);
  EXPECT_LT(rel(ws.u2(), eos.internal_energy(ws.n2(), ws.p2())), 1e-13);
  EXPECT_LT(rel(ws.lab_compression(), (gamma * w + 1.0) / ((gamma - 1.0) * w)), 1e-14);
}

TEST_P(WallShockLorentzFactors, ColdClosedFormAgreesWithRiemannSolver) {
  const double w = GetParam();
  for (double gamma : {4.0 / 3.0, 5.0 / 3.0}) {
    const WallShock closed = WallShock::cold(gamma, 2.0, w, 1.0);
    const WallShock riemann =
        WallShock::from_riemann(std::make_shared<IdealGas>(gamma), closed.inflow(), 1.0);
    EXPECT_LT(rel(riemann.n2(), closed.n2()), 1e-12);
    EXPECT_LT(rel(riemann.p2(), closed.p2()), 1e-12);
    EXPECT_LT(rel(riemann.shock_speed(), closed.shock_speed()), 1e-12);
  }
}

INSTANTIATE_TEST_SUITE_P(UpToTenToTheSix, WallShockLorentzFactors,
                         ::testing::Values(1.1, 2.0, 10.0, 1e2, 1e3, 5e4, 5e5, 1e6));

TEST(WallShock, UltraRelativisticLimit) {
  const WallShock ws = WallShock::cold(4.0 / 3.0, 1.0 / 5e4, 5e4, 1.0);
  EXPECT_NEAR(ws.shock_speed(), 1.0 / 3.0, 1e-4);
  EXPECT_NEAR(ws.lab_compression(), 4.0, 1e-4);
}

TEST(WallShock, SamplesUpstreamAndShockedStates) {
  const WallShock ws = WallShock::cold(4.0 / 3.0, 1.0, 10.0, 1.0);
  const double xs = 1.0 - ws.shock_speed() * 0.5;
  EXPECT_DOUBLE_EQ(ws.sample(xs - 1e-9, 0.5).rho, 1.0);
  EXPECT_DOUBLE_EQ(ws.sample(xs + 1e-9, 0.5).rho, ws.n2());
  EXPECT_EQ(ws.sample(xs + 1e-9, 0.5).vx, 0.0);
}

TEST(WallShock, RejectsInvalidInflow) {
  EXPECT_THROW(WallShock::cold(4.0 / 3.0, 1.0, 0.5, 1.0), Error);
  EXPECT_THROW(WallShock::cold(4.0 / 3.0, -1.0, 2.0, 1.0), Error);
  EXPECT_THROW(WallShock::cold(3.0, 1.0, 2.0, 1.0), Error);
}

}  // namespace
}  // namespace relsph::exact

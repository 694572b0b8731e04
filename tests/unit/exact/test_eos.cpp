// EOS identities (exact/eos.hpp): closed forms against the generic numerical paths, and the
// thermodynamic consistency of each EOS's sound speed with its enthalpy.
#include <gtest/gtest.h>

#include <cmath>

#include "relsph/exact/eos.hpp"
#include "relsph/exact/error.hpp"

namespace relsph::exact {
namespace {

double rel(double a, double b) { return std::abs(a - b) / std::abs(b); }

class IdealGasClosedForms : public ::testing::TestWithParam<double> {};

TEST_P(IdealGasClosedForms, MatchTheNumericalDefaults) {
  const IdealGas eos(GetParam());
  for (double rho : {1e-3, 1.0, 10.0}) {
    for (double p : {1e-10, 1e-4, 1.0, 1e3}) {
      SCOPED_TRACE(::testing::Message() << "rho " << rho << " p " << p);
      // Riemann-invariant integral: (2/sqrt(G-1)) artanh(c/sqrt(G-1)) vs the ODE to c -> 0.
      EXPECT_LT(rel(eos.riemann_invariant_integral_numerical(rho, p),
                    eos.riemann_invariant_integral(rho, p)),
                1e-10);
      for (double p2 : {0.01 * p, 0.5 * p, 3.0 * p}) {
        EXPECT_LT(
            rel(eos.isentrope_density_numerical(rho, p, p2), eos.isentrope_density(rho, p, p2)),
            1e-11);
      }
      for (double p2 : {1.000001 * p, 2.0 * p, 1e4 * p + 1.0}) {
        EXPECT_LT(rel(eos.taub_enthalpy_excess_numerical(rho, p, p2),
                      eos.taub_enthalpy_excess(rho, p, p2)),
                  1e-12);
      }
      // Inverting I is ill-conditioned for ultra-hot gas (c_s -> sqrt(Gamma-1)); check the
      // forward residual I(rho(p'), p') = I instead of p' = p.
      const double inv = eos.riemann_invariant_integral(rho, p);
      const auto invariant_at = [&](double pp) {
        return eos.riemann_invariant_integral(eos.isentrope_density(rho, p, pp), pp);
      };
      EXPECT_LT(rel(invariant_at(eos.isentrope_pressure_with_invariant(rho, p, inv)), inv), 1e-13);
      EXPECT_LT(
          rel(invariant_at(eos.isentrope_pressure_with_invariant_numerical(rho, p, inv)), inv),
          1e-13);
      EXPECT_LT(rel(eos.isentrope_pressure_numerical(rho, p, 2.0 * rho),
                    eos.isentrope_pressure(rho, p, 2.0 * rho)),
                1e-10);
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Gammas, IdealGasClosedForms,
                         ::testing::Values(1.1, 4.0 / 3.0, 1.4, 5.0 / 3.0, 2.0));

// c_s^2 = (dp/de)_s with the isentrope from the first law d eps = p d rho / rho^2; the partial
// derivatives of eps(rho, p) by central differences.
template <class E>
void expect_consistent_sound_speed(const E& eos) {
  for (double rho : {0.1, 1.0, 30.0}) {
    for (double p : {1e-4, 0.3, 1.0, 50.0}) {
      SCOPED_TRACE(::testing::Message() << eos.name() << " rho " << rho << " p " << p);
      const double dr = 1e-5 * rho;
      const double dp = 1e-5 * p;
      const double de_drho =
          (eos.internal_energy(rho + dr, p) - eos.internal_energy(rho - dr, p)) / (2 * dr);
      const double de_dp =
          (eos.internal_energy(rho, p + dp) - eos.internal_energy(rho, p - dp)) / (2 * dp);
      const double dp_drho_s = (p / (rho * rho) - de_drho) / de_dp;
      const double cs2 = dp_drho_s / eos.enthalpy(rho, p);
      EXPECT_LT(rel(eos.sound_speed_squared(rho, p), cs2), 1e-8);
      // h = 1 + eps + p/rho and the inverse relation.
      EXPECT_LT(rel(eos.enthalpy(rho, p), 1.0 + eos.internal_energy(rho, p) + p / rho), 1e-14);
      EXPECT_LT(rel(eos.density_from_enthalpy_excess(eos.enthalpy_excess(rho, p), p), rho), 1e-12);
    }
  }
}

TEST(Eos, SoundSpeedsAreThermodynamicallyConsistent) {
  expect_consistent_sound_speed(IdealGas(5.0 / 3.0));
  expect_consistent_sound_speed(IdealGas(4.0 / 3.0));
  expect_consistent_sound_speed(TaubMathews());
}

// Taub–Mathews interpolates between Gamma = 5/3 (cold) and Gamma = 4/3 (hot).
TEST(Eos, TaubMathewsLimits) {
  const TaubMathews tm;
  const double theta_small = 1e-8;
  EXPECT_LT(rel(tm.enthalpy_excess(1.0, theta_small), 2.5 * theta_small), 1e-7);
  const double theta_big = 1e8;
  EXPECT_LT(rel(tm.enthalpy(1.0, theta_big), 4.0 * theta_big), 1e-7);
  EXPECT_LT(rel(tm.sound_speed_squared(1.0, theta_big), 1.0 / 3.0), 1e-7);
}

TEST(Eos, ColdGasKeepsRelativePrecisionOfTheEnthalpyExcess) {
  const IdealGas eos(5.0 / 3.0);
  EXPECT_LT(rel(eos.enthalpy_excess(1.0, 1e-15), 2.5e-15), 1e-15);
  const double z = eos.taub_enthalpy_excess(1.0, 1e-14, 2e-14);
  EXPECT_GT(z, 2.5e-14);
  EXPECT_LT(z, 5.0e-14);
}

TEST(Eos, RejectsInvalidParameters) {
  EXPECT_THROW(IdealGas(1.0), Error);
  EXPECT_THROW(IdealGas(2.5), Error);
  EXPECT_THROW(make_eos("polytrope", 1.4), Error);
  const IdealGas eos(1.4);
  EXPECT_THROW(eos.taub_enthalpy_excess(1.0, 1.0, 0.5), Error);
  EXPECT_THROW(eos.isentrope_density(-1.0, 1.0, 1.0), Error);
}

}  // namespace
}  // namespace relsph::exact

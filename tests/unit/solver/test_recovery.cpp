// Conservative -> primitive recovery (solver/recovery.hpp): round trips over gamma in [1, 1e6]
// and u in [1e-12, 1e3] for both EOSs, the cold limit, and unphysical input.
#include <gtest/gtest.h>

#include <cmath>

#include "relsph/solver/eos.hpp"
#include "relsph/solver/recovery.hpp"

namespace relsph::solver {
namespace {

struct Conserved {
  double N, S, eps;
};

template <class Eos>
Conserved conserved(const Eos& eos, double n, double u, double gamma) {
  const double v = std::sqrt((gamma - 1.0) * (gamma + 1.0)) / gamma;
  const double N = gamma * n;
  const double P = eos.pressure(n, u);
  const double w = 1.0 + eos.enthalpy_excess(n, u);
  return {N, gamma * w * v, gamma * w - P / N};
}

// The recovery cannot beat the conditioning of the data: eps and S are stored to round-off, so y
// is determined only to delta_y ~ 4 eps_mach (eps + P/N) / f'(y), with f'(y) = d(gamma w - P/N)/dy.
// At gamma >> 1 that is ~ eps_mach gamma^2: even gamma itself (= sqrt(1 + S^2/w^2)) then carries a
// relative error ~ delta_y / w. Each primitive is required to within 1e-10 where its conditioning
// allows 1e-12, and to within 100 times its conditioning limit elsewhere.
template <class Eos>
void round_trip(const Eos& eos) {
  int checked_tight = 0;
  for (double gamma : {1.0, 1.0 + 1e-8, 1.5, 12.92, 1e2, 1e3, 5e4, 1e5, 1e6}) {
    for (double u : {1e-12, 1e-9, 1e-6, 1e-3, 1.0, 10.0, 1e3}) {
      for (double n : {1e-6, 1.0, 1e4}) {
        SCOPED_TRACE(::testing::Message()
                     << eos.name << " gamma " << gamma << " u " << u << " n " << n);
        const Conserved c = conserved(eos, n, u, gamma);
        const Primitive q = recover(eos, c.N, c.S * c.S, c.eps, -1.0);
        ASSERT_NE(q.status, RecoveryStatus::Failed);
        const double y = eos.enthalpy_excess(n, u);
        // f'(y) = w/sqrt(w^2 + S^2) - (P_y + P_n dn/dy)/N with n = N w/sqrt(w^2 + S^2).
        const double w = 1.0 + y;
        const double root = std::sqrt(w * w + c.S * c.S);
        const double dn_dy = c.N * c.S * c.S / (root * root * root);
        const double slope =
            w / root - (eos.dpressure_dy(n, y) + eos.dpressure_dn(n, y) * dn_dy) / c.N;
        const double delta_y = 4.0 * 2.2e-16 * (c.eps + eos.pressure(n, u) / c.N) / slope;
        const auto bound = [&](double predicted) {
          if (predicted <= 1e-12) {
            ++checked_tight;
            return 1e-10;
          }
          return 100.0 * predicted;
        };
        const double kin = bound(delta_y / (1.0 + y) + 1e-16);
        EXPECT_LE(std::abs(q.gamma / gamma - 1.0), kin);
        EXPECT_LE(std::abs(q.n / n - 1.0), kin);
        if (q.status == RecoveryStatus::Ok) {
          EXPECT_LE(std::abs(q.u / u - 1.0), bound(delta_y / y));
        } else {
          // The cold floor: only where the thermal energy is below the data's resolution.
          EXPECT_GT(delta_y, 0.1 * y);
        }
        EXPECT_GE(q.u, 0.0);
        EXPECT_LT(q.iterations, 60);
      }
    }
  }
  EXPECT_GT(checked_tight, 100);
}

TEST(Recovery, RoundTripIdealGas) { round_trip(IdealGasEos{4.0 / 3.0}); }
TEST(Recovery, RoundTripIdealGasFiveThirds) { round_trip(IdealGasEos{5.0 / 3.0}); }
TEST(Recovery, RoundTripTaubMathews) { round_trip(TaubMathewsEos{}); }

TEST(Recovery, ColdLimitIsAcceptedWithinRoundOffAndRejectedBeyond) {
  const IdealGasEos eos{4.0 / 3.0};
  const double S = 5e4;
  const double cold = std::sqrt(1.0 + S * S);
  const Primitive at_limit = recover(eos, 1.0, S * S, cold, -1.0);
  EXPECT_EQ(at_limit.status, RecoveryStatus::ColdFloor);
  EXPECT_EQ(at_limit.P, 0.0);
  EXPECT_NEAR(at_limit.gamma, cold, 1e-9 * cold);
  const Primitive below = recover(eos, 1.0, S * S, cold * (1.0 - 1e-10), -1.0);
  EXPECT_EQ(below.status, RecoveryStatus::Failed);
}

TEST(Recovery, WarmStartConvergesInFewIterations) {
  const IdealGasEos eos{5.0 / 3.0};
  const Conserved c = conserved(eos, 2.0, 0.3, 3.0);
  const Primitive first = recover(eos, c.N, c.S * c.S, c.eps, -1.0);
  const Primitive again = recover(eos, c.N, c.S * c.S, c.eps, first.y);
  EXPECT_LE(again.iterations, 2);
  EXPECT_NEAR(again.u, 0.3, 1e-12);
}

}  // namespace
}  // namespace relsph::solver

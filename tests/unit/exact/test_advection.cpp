// The advection reference (exact/advection.hpp).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "relsph/exact/advection.hpp"
#include "relsph/exact/error.hpp"

namespace relsph::exact {
namespace {

TEST(Advection, ProfileMovesRigidlyAndPeriodically) {
  const Advection adv = Advection::sine(1.0, 0.5, 1.0, 0.997, 0.0, 1.0);
  const double period = 1.0 / 0.997;
  for (double x : {0.0, 0.13, 0.5, 0.91}) {
    EXPECT_NEAR(adv.at(x, period).rho, adv.at(x, 0.0).rho, 1e-12);
    EXPECT_NEAR(adv.at(x + 0.3, 0.3 / 0.997).rho, adv.at(x, 0.0).rho, 1e-12);
    EXPECT_NEAR(adv.at(x, 0.0).rho, 1.0 + 0.5 * std::sin(2 * std::numbers::pi * x), 1e-14);
  }
  EXPECT_NEAR(adv.at(0.2, 0.0).W, 1.0 / std::sqrt(1.0 - 0.997 * 0.997), 1e-10);
  EXPECT_NEAR(adv.at(0.2, 0.0).N(), adv.at(0.2, 0.0).W * adv.at(0.2, 0.0).rho, 1e-14);
}

TEST(Advection, CellAveragesAreExact) {
  const Advection sq = Advection::square(4.0, 1.0, 0.25, 0.75, 1.0, 0.5, 0.0, 1.0);
  // After t = 1 the square has moved by 0.5: it now covers [0.75, 1) and [0, 0.25).
  EXPECT_NEAR(sq.cell_average(0.7, 0.8, 1.0).rho, 0.5 * 1.0 + 0.5 * 4.0, 1e-12);
  EXPECT_NEAR(sq.cell_average(0.95, 1.05, 1.0).rho, 4.0, 1e-12);
  const Advection sine = Advection::sine(1.0, 0.5, 1.0, 0.0, 0.0, 1.0);
  const double a = 0.1;
  const double b = 0.3;
  const double k = 2 * std::numbers::pi;
  const double exact = 1.0 + 0.5 * (std::cos(k * a) - std::cos(k * b)) / (k * (b - a));
  EXPECT_NEAR(sine.cell_average(a, b, 0.0).rho, exact, 1e-13);
}

TEST(Advection, RejectsInvalidInput) {
  EXPECT_THROW(Advection::sine(1.0, 1.5, 1.0, 0.5, 0.0, 1.0), Error);
  EXPECT_THROW(Advection::sine(1.0, 0.5, 1.0, 1.0, 0.0, 1.0), Error);
  EXPECT_THROW(Advection::square(4.0, -1.0, 0.25, 0.75, 1.0, 0.5, 0.0, 1.0), Error);
}

}  // namespace
}  // namespace relsph::exact

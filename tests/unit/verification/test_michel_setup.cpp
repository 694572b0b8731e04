// The solver's Michel inflow (solver/radial_inflow.hpp, solved for the four-velocity) against the
// oracle (exact/michel.hpp, solved for the temperature), and the harness's accretion-rate check.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "relsph/exact/michel.hpp"
#include "relsph/solver/radial_inflow.hpp"
#include "relsph/solver/scene.hpp"
#include "relsph/verification/norms.hpp"
#include "relsph/verification/reference.hpp"

namespace relsph::verification {
namespace {

TEST(MichelSetUp, TheSolversFlowIsTheOraclesOnBothBranches) {
  for (const double gamma : {4.0 / 3.0, 5.0 / 3.0}) {
    const exact::MichelAccretion oracle(gamma, 8.0, 1.0, 1.0);
    const solver::MichelInflow flow(gamma, 1.0, 8.0, 1.0, 0.2, 40.0);
    EXPECT_NEAR(flow.accretion_rate() / oracle.accretion_rate(), 1.0, 1e-13);
    for (double r = 0.25; r < 40.0; r *= 1.037) {
      const exact::MichelState q = oracle.at(r);
      // Where the two roots merge (the sonic point) both solves lose half their digits.
      const double tol_solve = std::abs(r - 8.0) < 0.05 ? 1e-7 : 1e-11;
      const double tol_table = std::max(tol_solve, 1e-10);
      const solver::MichelInflow::Radial s = flow.solve(r);
      const solver::MichelInflow::Radial t = flow.at(r);
      for (const auto& [got, tol] : {std::pair{s, tol_solve}, std::pair{t, tol_table}}) {
        EXPECT_NEAR(got.n / q.n, 1.0, tol) << "Gamma " << gamma << ", r = " << r;
        EXPECT_NEAR(got.ur / q.ur, 1.0, tol) << "Gamma " << gamma << ", r = " << r;
        EXPECT_NEAR(got.ut / q.ut_ks, 1.0, tol) << "Gamma " << gamma << ", r = " << r;
        EXPECT_NEAR(got.P / q.P, 1.0, 2.0 * tol) << "Gamma " << gamma << ", r = " << r;
      }
    }
  }
}

TEST(MichelSetUp, TheAccretionRateCheckMeasuresTheRadialFlux) {
  const solver::Scene scene =
      solver::load_scene(std::string(RELSPH_SCENE_DIR) + "/michel_accretion_3d.toml");
  const std::unique_ptr<PointReference> ref = make_point_reference(scene);
  // The exact state on a few particles along a ray and off it; 1 % more inflow speed gives a
  // 1 % larger rate, and particles outside the region or frozen do not count.
  solver::ParticleTable t;
  t.dimension = 3;
  const double xs[4][3] = {{7.0, 0.0, 0.0}, {0.0, -9.0, 1.0}, {3.0, 4.0, 5.0}, {20.0, 0.0, 0.0}};
  for (int k = 0; k < 4; ++k) {
    const PointSample q = ref->at(xs[k], 3, 0.0);
    for (int d = 0; d < 3; ++d) {
      t.x.push_back(xs[k][d]);
      t.v.push_back(1.01 * q.v[static_cast<std::size_t>(d)]);
    }
    t.N.push_back(q.N());
    t.n.push_back(q.rho);
    t.P.push_back(q.p);
    t.nu.push_back(1e-3 * (k + 1));
    t.frozen.push_back(k == 2 ? 1 : 0);
  }
  t.count = 4;
  EXPECT_NEAR(plateau_deviation_at_points(t, 0.0, *ref, "mdot", 6.0, 12.0), 0.01, 1e-12);
  // The exact rate there is Mdot = 4 pi r^2 n |u^r| (the flux of N* v^r through the sphere).
  const exact::MichelAccretion oracle(4.0 / 3.0, 8.0, 1.0, 1.0);
  const PointSample q = ref->at(xs[0], 3, 0.0);
  EXPECT_NEAR(-4.0 * std::numbers::pi * 49.0 * q.N() * q.v[0] / oracle.accretion_rate(), 1.0,
              1e-12);
}

}  // namespace
}  // namespace relsph::verification

// The solver's Michel inflow (solver/radial_inflow.hpp, solved for the four-velocity) against the
// oracle (exact/michel.hpp, solved for the temperature), and the harness's accretion-rate check.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "relsph/exact/michel.hpp"
#include "relsph/solver/radial_inflow.hpp"
#include "relsph/solver/scene.hpp"
#include "relsph/solver/vector.hpp"
#include "relsph/verification/gate_checks.hpp"
#include "relsph/verification/norms.hpp"
#include "relsph/verification/reference.hpp"

namespace relsph::verification {
namespace {

TEST(MichelSetUp, TheSolversFlowIsTheOraclesOnBothBranches) {
  for (const double gamma : {4.0 / 3.0, 5.0 / 3.0}) {
    const exact::MichelAccretion oracle(gamma, 8.0, 1.0, 1.0);
    const solver::MichelInflow flow(gamma, 1.0, 8.0, 1.0, 0.2, 40.0);
    EXPECT_NEAR(flow.accretion_rate() / oracle.accretion_rate(), 1.0, 1e-13);
    std::vector<double> radii{2.0, 7.95, 7.99, 7.999, 8.0, 8.001, 8.01, 8.05};  // horizon, r_c
    for (double r = 0.25; r < 40.0; r *= 1.037) radii.push_back(r);
    for (const double r : radii) {
      const exact::MichelState q = oracle.at(r);
      // Where the two roots merge (the sonic point) both solves lose digits.
      const double tol_solve = std::abs(r - 8.0) < 0.05 ? 1e-9 : 1e-11;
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
  // Particles along a ray and off it, with N and v off the exact state by different amounts at
  // different radii (a dropped r^2, N or volume weight gives another number), one frozen and one
  // outside the region (neither counts), and one with a velocity across the radius as well.
  solver::ParticleTable t;
  t.dimension = 3;
  const double xs[5][3] = {
      {7.0, 0.0, 0.0}, {0.0, -9.0, 1.0}, {3.0, 4.0, 5.0}, {20.0, 0.0, 0.0}, {0.0, 0.0, 11.5}};
  const double dN[5] = {0.02, -0.01, 0.5, 0.5, 0.0};
  const double dv[5] = {0.0, 0.03, 0.5, 0.5, -0.02};
  double measured = 0.0;  // over the counted particles: sum of V r^2 N v^r, and the exact one
  double exact = 0.0;
  for (int k = 0; k < 5; ++k) {
    const PointSample q = ref->at(xs[k], 3, 0.0);
    const double r = std::sqrt(xs[k][0] * xs[k][0] + xs[k][1] * xs[k][1] + xs[k][2] * xs[k][2]);
    double vr = 0.0;
    for (int d = 0; d < 3; ++d) vr += q.v[static_cast<std::size_t>(d)] * xs[k][d] / r;
    for (int d = 0; d < 3; ++d) {
      t.x.push_back(xs[k][d]);
      // Particle 1 (at (0, -9, 1)) also moves along x, across its radius.
      const double across = k == 1 && d == 0 ? 0.05 : 0.0;
      t.v.push_back((1.0 + dv[k]) * q.v[static_cast<std::size_t>(d)] + across);
    }
    t.N.push_back((1.0 + dN[k]) * q.N());
    t.n.push_back(q.rho);
    t.P.push_back(q.p);
    t.nu.push_back(1e-3 * (k + 1));
    t.frozen.push_back(k == 2 ? 1 : 0);
    if (k == 2 || k == 3) continue;
    const double volume = t.nu.back() / t.N.back();
    measured += volume * r * r * t.N.back() * (1.0 + dv[k]) * vr;
    exact += volume * r * r * q.N() * vr;
  }
  t.count = 5;
  const double expected = measured / exact - 1.0;
  EXPECT_GT(std::abs(expected), 1e-3);  // the perturbations do not cancel
  PlateauCheck check;
  check.field = "mdot";
  check.region_min = 6.0;
  check.region_max = 12.0;
  EXPECT_NEAR(plateau_value(check, t, 0.0, ref.get(), nullptr), expected, 1e-12);
  // The exact rate there is Mdot = 4 pi r^2 n |u^r| (the flux of N* v^r through the sphere).
  const exact::MichelAccretion oracle(4.0 / 3.0, 8.0, 1.0, 1.0);
  const PointSample q = ref->at(xs[0], 3, 0.0);
  EXPECT_NEAR(-4.0 * std::numbers::pi * 49.0 * q.N() * q.v[0] / oracle.accretion_rate(), 1.0,
              1e-12);
}

// "ur", the radial four-velocity W v^r: a particle whose velocity is off radially by delta has
// |u^r - exact| = delta |u^r|; across the radius it has none (L1(v) sees both), and the region
// is measured on the rest-frame radius.
TEST(MichelSetUp, TheRadialFourVelocityIsMeasuredAlongTheRadius) {
  const solver::Scene scene =
      solver::load_scene(std::string(RELSPH_SCENE_DIR) + "/michel_accretion_3d.toml");
  const std::unique_ptr<PointReference> ref = make_point_reference(scene);
  ASSERT_TRUE(ref->radial());
  EXPECT_TRUE(is_radial_reference(scene.reference));  // what verify_spec reads "ur" by
  EXPECT_FALSE(is_radial_reference("vortex"));
  solver::ParticleTable t;
  t.dimension = 3;
  const double xs[4][3] = {{7.0, 0.0, 0.0}, {0.0, -9.0, 1.0}, {3.0, 4.0, 5.0}, {20.0, 0.0, 0.0}};
  const double delta[4] = {0.02, -0.05, 0.0, 0.5};
  double err = 0.0;
  double mag = 0.0;
  for (int k = 0; k < 4; ++k) {
    const PointSample q = ref->at(xs[k], 3, 0.0);
    const double r = std::sqrt(xs[k][0] * xs[k][0] + xs[k][1] * xs[k][1] + xs[k][2] * xs[k][2]);
    for (int d = 0; d < 3; ++d) {
      t.x.push_back(xs[k][d]);
      // Particle 2 moves across its radius (along (4, -3, 0)/5) as well: no radial error.
      const double across = k == 2 ? 0.01 * (d == 0 ? 0.8 : d == 1 ? -0.6 : 0.0) : 0.0;
      t.v.push_back((1.0 + delta[k]) * q.v[static_cast<std::size_t>(d)] + across);
    }
    t.N.push_back(q.N());
    t.n.push_back(q.rho);
    t.P.push_back(q.p);
    t.nu.push_back(1e-3 * (k + 1));
    t.frozen.push_back(0);
    if (r > 12.0) continue;  // outside the region
    double vr = 0.0;
    for (int d = 0; d < 3; ++d) vr += q.v[static_cast<std::size_t>(d)] * xs[k][d] / r;
    const double volume = t.nu.back() / t.N.back();
    err += volume * std::abs(delta[k] * q.W * vr);
    mag += volume * std::abs(q.W * vr);
  }
  t.count = 4;
  NormOptions options;
  options.region_min = 6.0;
  options.region_max = 12.0;
  options.dimension = 3;
  const ErrorNorms e = l1_errors_at_points(t, 0.0, *ref, options);
  ASSERT_TRUE(e.l1_relative.count("ur"));
  EXPECT_NEAR(e.l1_relative.at("ur"), err / mag, 1e-12);
  EXPECT_GT(e.l1_relative.at("v"), e.l1_relative.at("ur"));  // v sees the motion across too
  EXPECT_EQ(e.particles_measured, 3);
}

// About a moving hole (verification/stress/michel_boosted.toml) the harness's reference boosts
// the oracle's flow with its own Lorentz matrix, the solver its table's with lorentz_boost.hpp:
// the two agree at events all over the flow and at several times, on the rest-frame radius that
// the regions measure, and on the accretion rate through the hole's rest-frame spheres.
TEST(MichelSetUp, AboutAMovingHoleTheReferenceIsTheSolversBoostedFlow) {
  const solver::Scene scene =
      solver::load_scene(std::string(RELSPH_STRESS_SCENE_DIR) + "/michel_boosted.toml");
  const std::unique_ptr<PointReference> ref = make_point_reference(scene);
  const solver::DrivenState<3> flow = solver::michel_state<3>(scene);
  const exact::MichelAccretion oracle(4.0 / 3.0, 8.0, 1.0, 1.0);
  const double xs[6][3] = {{7.0, 0.0, 0.0},   {-9.0, 2.0, 0.0},   {3.0, 4.0, 5.0},
                           {15.0, -6.0, 2.0}, {-3.0, 0.5, -11.0}, {0.0, 0.0, 20.0}};
  for (const double t : {0.0, 4.0, 17.5}) {
    for (const auto& x0 : xs) {
      const double x[3] = {x0[0] + 0.5 * t, x0[1], x0[2]};  // about the moving hole
      const PointSample q = ref->at(x, 3, t);
      const solver::PointState<3> s = flow(t, solver::Vec<3>(x[0], x[1], x[2]));
      EXPECT_NEAR(s.N / s.W / q.rho, 1.0, 1e-10) << "t = " << t << ", x0 = " << x0[0];
      EXPECT_NEAR(s.P / q.p, 1.0, 2e-10);
      EXPECT_NEAR(s.W / q.W, 1.0, 1e-12);
      for (int d = 0; d < 3; ++d) EXPECT_NEAR(s.v[d], q.v[static_cast<std::size_t>(d)], 1e-10);
      const double r = ref->radius(x, 3, t);
      EXPECT_NEAR(r, scene.domain.zones.radius<3>(t, solver::Vec<3>(x[0], x[1], x[2])), 1e-12 * r);
      if (t > 0.0) {  // the hole has moved from the origin: |x| is not the radius
        EXPECT_GT(std::abs(r - std::sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2])), 1e-3);
      }
      const double flux = ref->radial_flux(x, 3, t, q.N(), q.rho, q.v.data());
      EXPECT_NEAR(-4.0 * std::numbers::pi * flux / oracle.accretion_rate(), 1.0, 1e-12);
    }
  }
}

}  // namespace
}  // namespace relsph::verification

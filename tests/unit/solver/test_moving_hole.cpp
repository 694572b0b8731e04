// Michel accretion about a moving hole (metric.type = boosted_kerr_schild; radial_inflow.hpp):
// the boosted state, the shells moved to the computing frame's first slice, the zones that move
// with the hole, and the scene's keys.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "relsph/solver/errors.hpp"
#include "relsph/solver/initial_conditions.hpp"
#include "relsph/solver/metric.hpp"
#include "relsph/solver/radial_inflow.hpp"
#include "relsph/solver/run.hpp"
#include "relsph/solver/scene.hpp"
#include "relsph/solver/scene_params.hpp"
#include "scene_errors.hpp"

namespace relsph::solver {
namespace {

const std::string kScene = std::string(RELSPH_STRESS_SCENE_DIR) + "/michel_boosted.toml";

std::string error_of(const std::vector<std::string>& overrides) {
  return testing::load_error(kScene, overrides);
}

TEST(MovingHole, TheStateIsTheRestFlowBoostedAndMovesWithTheHole) {
  const Scene scene = load_scene(kScene);
  const DrivenState<3> state = michel_state<3>(scene);
  const auto metric = make_metric<BoostedKerrSchild>(scene);
  const MichelInflow rest(scene.gamma, scene.initial.K, scene.initial.sonic_radius,
                          scene.metric.mass, 2.0, 30.0);
  const Vec<3> V(0.5, 0.0, 0.0);
  for (const Vec<3>& x : {Vec<3>(9.0, 0.0, 0.0), Vec<3>(-7.0, 3.0, 1.0), Vec<3>(2.0, -10.0, 4.0),
                          Vec<3>(0.5, 0.5, -6.0)}) {
    const PointState<3> q = state(0.0, x);
    // u = (W, W v) is a unit timelike vector of the boosted metric.
    const LocalMetric<3> m = metric_at<BoostedKerrSchild, 3>(metric, 0.0, x);
    Eigen::Vector4d u;
    u << q.W, q.W * q.v;
    Eigen::Matrix4d g = m.g;
    EXPECT_NEAR(u.dot(g * u), -1.0, 1e-12) << x.transpose();
    // N* / u^t is the rest-frame density of the flow at rest, at the rest-frame radius.
    const double r = scene.domain.zones.radius<3>(0.0, x);
    EXPECT_NEAR(q.N / q.W, rest.at(r).n, 1e-12 * rest.at(r).n);
    EXPECT_NEAR(q.P, rest.at(r).P, 1e-12 * rest.at(r).P);
    // The pattern moves with the hole: the state at (t, x + V t) is the state at (0, x).
    for (const double t : {3.0, 11.5}) {
      const PointState<3> later = state(t, x + V * t);
      EXPECT_NEAR(later.N, q.N, 1e-12 * q.N);
      EXPECT_NEAR(later.P, q.P, 1e-12 * q.P);
      EXPECT_NEAR((later.v - q.v).norm(), 0.0, 1e-12);
      EXPECT_NEAR(scene.domain.zones.radius<3>(t, Vec<3>(x + V * t)), r, 1e-12 * r);
    }
  }
}

// A particle of the rest-frame layout at r0 on the direction e starts, in the computing frame,
// where its stream line meets t = 0: at rest-frame time t' = -(V.e) r. Checked by integrating
// dr/dt' = v^r(r) from r0 over t' (classical Runge–Kutta, 4000 steps).
TEST(MovingHole, ShellParticlesStartWhereTheirStreamLinesMeetTheFirstSlice) {
  const Scene scene = load_scene(kScene);
  const MichelInflow flow(scene.gamma, scene.initial.K, scene.initial.sonic_radius,
                          scene.metric.mass, 1.0, 40.0);
  const LorentzBoost& boost = scene.domain.zones.motion;
  const std::vector<Vec<3>> layout{Vec<3>(20.0, 0.0, 0.0), Vec<3>(-20.0, 0.0, 0.0),
                                   Vec<3>(3.0, -4.0, 5.0), Vec<3>(-8.0, 0.0, 0.0),
                                   Vec<3>(0.0, 12.0, 0.0)};
  const std::vector<Vec<3>> placed = michel_on_first_slice(scene, layout);
  ASSERT_EQ(placed.size(), layout.size());
  for (std::size_t k = 0; k < layout.size(); ++k) {
    const std::array<double, 4> rest =
        boost.to_rest<double>({0.0, placed[k][0], placed[k][1], placed[k][2]});
    const Vec<3> x_rest(rest[1], rest[2], rest[3]);
    const double r0 = layout[k].norm();
    // On the particle's radial line.
    EXPECT_NEAR((x_rest / x_rest.norm() - layout[k] / r0).norm(), 0.0, 1e-12);
    const double t_rest = rest[0];
    const int steps = 4000;
    const double h = t_rest / steps;
    double r = r0;
    const auto v = [&](double rr) { return flow.at(rr).vr(); };
    for (int s = 0; s < steps; ++s) {
      const double k1 = v(r), k2 = v(r + 0.5 * h * k1), k3 = v(r + 0.5 * h * k2),
                   k4 = v(r + h * k3);
      r += h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
    }
    EXPECT_NEAR(x_rest.norm(), r, 1e-9 * r) << "layout point " << k;
  }
  // Ahead of the hole a particle starts further out (earlier on its stream line), behind it
  // further in; across the motion where it was.
  EXPECT_GT(scene.domain.zones.radius<3>(0.0, placed[0]), 20.0);
  EXPECT_LT(scene.domain.zones.radius<3>(0.0, placed[1]), 20.0);
  EXPECT_NEAR(scene.domain.zones.radius<3>(0.0, placed[4]), 12.0, 1e-12);
  // A particle close to the hole behind it falls inside the absorbing radius: left out (it
  // starts at 1.6 M; the scene absorbs inside 1.4 M).
  EXPECT_EQ(michel_on_first_slice(scene, {Vec<3>(-2.05, 0.0, 0.0)}).size(), 1u);
  const Scene wider = load_scene(kScene, {"domain.absorb_radius=1.8"});
  EXPECT_TRUE(michel_on_first_slice(wider, {Vec<3>(-2.05, 0.0, 0.0)}).empty());
}

// The shells are laid out in the hole's rest frame: the layout about a moving hole is the one
// about the hole at rest (the boost enters only when the particles are moved to t = 0).
TEST(MovingHole, TheShellsAreTheRestFramesLayout) {
  // (The flows' tables span different radii, so they agree to the interpolation's error.)
  const Scene moving = load_scene(kScene);
  const Scene at_rest = load_scene(std::string(RELSPH_SCENE_DIR) + "/michel_accretion_3d.toml",
                                   {"domain.absorb_radius=1.4"});
  const ShellLayout a = michel_shells(moving, 6);
  const ShellLayout b = michel_shells(at_rest, 6);
  EXPECT_NEAR(a.nu / b.nu, 1.0, 1e-9);
  EXPECT_EQ(a.per_shell, b.per_shell);
  ASSERT_EQ(a.radii.size(), b.radii.size());
  for (std::size_t k = 0; k < a.radii.size(); ++k) EXPECT_NEAR(a.radii[k], b.radii[k], 1e-8);
}

// Behind a moving hole the reservoir runs out first (the slice t = const is later there in the
// hole's time): with shells out to 20.5 M it does after 11.5 M, while ahead of the hole they
// still reach 21 M, beyond what a check of the outermost particle overall would need.
TEST(MovingHole, TheReservoirRunsOutBehindTheHoleFirst) {
  RunOptions o;
  o.particles = 6;
  std::string what;
  try {
    run_scene(load_scene(kScene, {"initial.r_max=20.5"}), o);
  } catch (const NumericalError& e) {
    what = e.what();
  }
  EXPECT_NE(what.find("outer driven layer has run out at t = 11."), std::string::npos) << what;
  EXPECT_NE(what.find("behind the hole"), std::string::npos) << what;
}

TEST(MovingHole, SceneKeysAreChecked) {
  EXPECT_NE(error_of({"metric.velocity=[0.8, 0.7, 0.0]"}).find("metric.velocity"),
            std::string::npos);
  EXPECT_NE(error_of({"metric.velocity=[0.8, 0.7, 0.0]"}).find("|V| must be < 1"),
            std::string::npos);
  EXPECT_NE(error_of({"metric.velocity=[0.5, 0.0]"}).find("needs 3 components"), std::string::npos);
  EXPECT_NE(error_of({"domain.xmax=30.0"}).find("domain.xmax"), std::string::npos);
  EXPECT_NE(error_of({"metric.spin=0.5"}).find("metric.spin"), std::string::npos);
  EXPECT_NE(error_of({"metric.amplitude=0.1"}).find("belongs to metric.type = 'gauge_wave'"),
            std::string::npos);
  EXPECT_EQ(error_of({}), "");
  // The velocity belongs to the boosted metric only.
  const std::string at_rest = error_of({"metric.type=\"kerr_schild\"", "domain.xmax=25.0"});
  EXPECT_NE(at_rest.find("metric.velocity"), std::string::npos) << at_rest;
  EXPECT_NE(at_rest.find("boosted_kerr_schild"), std::string::npos) << at_rest;
  // The attributes of the particle files: one per component.
  const auto attributes = metric_parameters(load_scene(kScene).metric);
  ASSERT_EQ(attributes.size(), 5u);
  EXPECT_EQ(attributes[2].first, "velocity_x");
  EXPECT_EQ(attributes[2].second, 0.5);
  EXPECT_EQ(attributes[4].first, "velocity_z");
}

}  // namespace
}  // namespace relsph::solver

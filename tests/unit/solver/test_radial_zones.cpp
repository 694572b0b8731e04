// The radial flow about a hole (radial_inflow.hpp, radial_zones.hpp, placement "shells"): the
// shells' layout, particle removal, the driven layers and their diagnoses, the scene's keys.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <set>
#include <string>
#include <vector>

#include "relsph/solver/errors.hpp"
#include "relsph/solver/initial_conditions.hpp"
#include "relsph/solver/particle_order.hpp"
#include "relsph/solver/radial_inflow.hpp"
#include "relsph/solver/run.hpp"
#include "relsph/solver/scene.hpp"
#include "scene_errors.hpp"

namespace relsph::solver {
namespace {

const std::string kScene = std::string(RELSPH_SCENE_DIR) + "/michel_accretion_3d.toml";
// The zones' mechanics are tested on short runs at resolution 6, with the M4 kernel at eta = 1.5
// (the scene's Wendland C4 at eta = 2.4 needs resolution 8 and an absorbing radius of 0.6).
const std::vector<std::string> kSmallSupports = {"physics.kernel=m4", "physics.eta=1.5",
                                                 "domain.absorb_radius=1.8"};

std::vector<std::string> with_small_supports(std::vector<std::string> overrides) {
  overrides.insert(overrides.begin(), kSmallSupports.begin(), kSmallSupports.end());
  return overrides;
}

std::string error_of(const std::vector<std::string>& overrides) {
  return testing::load_error(kScene, overrides);
}

// The baryons of the profile between radii a < b (composite Simpson, fine enough for 1e-9).
double baryons_between(const PointProfile<3>& state, double a, double b) {
  const int n = 2000;
  const double h = (b - a) / n;
  double sum = 0.0;
  for (int k = 0; k <= n; ++k) {
    const double r = a + k * h;
    const double w = (k == 0 || k == n) ? 1.0 : (k % 2 == 1 ? 4.0 : 2.0);
    sum += w * 4.0 * std::numbers::pi * r * r * state(Vec<3>(r, 0.0, 0.0)).N;
  }
  return sum * h / 3.0;
}

TEST(RadialZones, ShellsHoldEqualBaryonsAndAreIsotropicAtTheSonicRadius) {
  const Scene scene = load_scene(kScene);
  const long count = 6;
  const ParticleSet<3> p = place_particles<3>(scene, make_profile(scene, count), count);
  const PointProfile<3> state = michel_point_profile<3>(scene);
  // Group by radius: a shell's particles share it to round-off.
  std::map<long, std::vector<std::size_t>> shells;
  for (std::size_t i = 0; i < p.n_real; ++i) shells[std::lround(p.x[i].norm() * 1e6)].push_back(i);
  const auto m = static_cast<std::size_t>(std::lround(4.0 * std::numbers::pi * count * count));
  const double nu = p.nu[0];
  std::vector<double> radii;
  for (const auto& [key, members] : shells) {
    EXPECT_EQ(members.size(), m) << "shell at r = " << key * 1e-6;
    for (std::size_t i : members) {
      EXPECT_EQ(p.nu[i], nu);
      const double r = p.x[i].norm();
      // Driven outside the outer radius and inside the inner one.
      EXPECT_EQ(p.frozen[i] != 0, r < 5.5 || r > 13.0) << "r = " << r;
      EXPECT_NEAR(p.N[i] / state(p.x[i]).N, 1.0, 1e-14);
    }
    radii.push_back(p.x[members.front()].norm());
  }
  ASSERT_GT(radii.size(), 20u);
  EXPECT_GE(radii.front(), scene.initial.r_min);
  EXPECT_LE(radii.back(), scene.initial.r_max);
  // Consecutive shells enclose m nu baryons: the layout the stationary flow keeps.
  for (std::size_t k = 0; k + 1 < radii.size(); ++k)
    EXPECT_NEAR(baryons_between(state, radii[k], radii[k + 1]) / (m * nu), 1.0, 1e-8)
        << "between r = " << radii[k] << " and " << radii[k + 1];
  // Isotropic at the sonic radius: nu = N*(r_c) a^3 with a = r_c/count, so that a shell there is
  // m nu/(4 pi r_c^2 N*) = a thick, and a apart across (r_c sqrt(4 pi/m)) to m's rounding.
  const double a = 8.0 / count;
  EXPECT_NEAR(nu / (state(Vec<3>(8.0, 0.0, 0.0)).N * a * a * a), 1.0, 1e-14);
  EXPECT_NEAR(8.0 * std::sqrt(4.0 * std::numbers::pi / static_cast<double>(m)) / a, 1.0, 1e-3);
}

TEST(RadialZones, RemovalKeepsTheOrderAndEveryField) {
  ParticleSet<3> p;
  p.n_real = 6;
  p.resize(6, true, true);
  for (std::size_t i = 0; i < 6; ++i) {
    p.x[i] = Vec<3>(static_cast<double>(i), 0.0, 0.0);
    p.id[i] = static_cast<std::int64_t>(10 + i);
    p.eps[i] = 100.0 + static_cast<double>(i);
    p.source[i] = i;
  }
  std::vector<double> history{0.0, 1.0, 2.0, 3.0, 4.0, 5.0};
  std::vector<double> empty;  // a field that is off (size 0) stays as it is
  ParticleOrder<3> order;
  const std::vector<std::uint8_t> keep{1, 0, 1, 1, 0, 1};
  const std::size_t removed = order.remove(p, keep, [&](const auto& apply) {
    apply(history);
    apply(empty);
  });
  EXPECT_EQ(removed, 2u);
  ASSERT_EQ(p.n_real, 4u);
  EXPECT_EQ(p.x.size(), 4u);
  EXPECT_EQ(p.omega.size(), 4u);
  const std::vector<std::int64_t> ids(p.id.begin(), p.id.end());
  EXPECT_EQ(ids, (std::vector<std::int64_t>{10, 12, 13, 15}));
  EXPECT_EQ(history, (std::vector<double>{0.0, 2.0, 3.0, 5.0}));
  EXPECT_TRUE(empty.empty());
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_EQ(p.eps[i], 100.0 + static_cast<double>(p.id[i] - 10));
    EXPECT_EQ(p.x[i][0], static_cast<double>(p.id[i] - 10));
    EXPECT_EQ(p.source[i], i);
  }
}

TEST(RadialZones, DrivenParticlesCarryTheExactStateAndAbsorbedOnesAreCounted) {
  const Scene scene = load_scene(kScene, kSmallSupports);
  RunOptions o;
  o.particles = 6;
  o.step_limit = 10;
  o.threads = 2;
  const RunResult r = run_scene(scene, o);
  const ParticleTable& t = r.final_state;
  EXPECT_GT(r.counters.absorbed, 0);
  EXPECT_EQ(static_cast<long>(t.count), r.particles - r.counters.absorbed);
  EXPECT_EQ(r.summary["counters"]["absorbed"].get<long>(), r.counters.absorbed);
  const PointProfile<3> state = michel_point_profile<3>(scene);
  std::set<std::int64_t> ids;
  long driven = 0;
  for (std::size_t i = 0; i < t.count; ++i) {
    ids.insert(t.id[i]);
    if (!t.frozen[i]) continue;
    ++driven;
    const Vec<3> x(t.x[3 * i], t.x[3 * i + 1], t.x[3 * i + 2]);
    const PointState<3> q = state(x);
    EXPECT_NEAR(t.N[i] / q.N, 1.0, 1e-14);
    EXPECT_NEAR(t.P[i] / q.P, 1.0, 1e-12);
    for (int d = 0; d < 3; ++d) EXPECT_NEAR(t.v[3 * i + d], q.v[d], 1e-14);
  }
  EXPECT_GT(driven, 0);
  EXPECT_EQ(ids.size(), t.count);  // removal neither duplicates nor loses an id
  // Against the placement (ids in order): the reservoir far out has stayed driven and moved
  // inwards along its stream lines, and some of its particles have entered as SPH particles.
  const ParticleSet<3> start = place_particles<3>(scene, make_profile(scene, 6), 6);
  long entered = 0;
  long followed = 0;
  for (std::size_t i = 0; i < t.count; ++i) {
    const auto k = static_cast<std::size_t>(t.id[i]);
    const Vec<3> x(t.x[3 * i], t.x[3 * i + 1], t.x[3 * i + 2]);
    const double r0 = start.x[k].norm();
    if (r0 > 13.0 && !t.frozen[i]) ++entered;
    if (r0 > 16.0) {
      ++followed;
      EXPECT_TRUE(t.frozen[i]);
      EXPECT_LT((x / x.norm() - start.x[k] / r0).norm(), 1e-13) << "particle " << t.id[i];
      EXPECT_LT(x.norm(), r0);
    }
  }
  EXPECT_GT(entered, 0);
  EXPECT_GT(followed, 0);
}

TEST(RadialZones, LongStepsCarryDrivenParticlesPastTheAbsorbingRadiusHarmlessly) {
  // At C_cfl = 1.2 a step carries the innermost driven particles far inside the absorbing
  // radius, near the singularity: they are left as they were until the next step removes them.
  for (const char* absorb : {"domain.absorb_radius=1.8", "domain.absorb_radius=0.3"}) {
    const Scene scene = load_scene(kScene, with_small_supports({"time.cfl=1.2", absorb}));
    RunOptions o;
    o.particles = 6;
    o.step_limit = 6;
    o.threads = 2;
    const RunResult r = run_scene(scene, o);
    EXPECT_GT(r.counters.absorbed, 0) << absorb;
    EXPECT_EQ(r.steps, 6) << absorb;
  }
}

// The NumericalError of a short run of the scene with `overrides`, or "" if it ran.
std::string numerical_error_of(const std::vector<std::string>& overrides) {
  RunOptions o;
  o.particles = 6;
  o.step_limit = 2;
  try {
    run_scene(load_scene(kScene, with_small_supports(overrides)), o);
  } catch (const NumericalError& e) {
    return e.what();
  }
  return "";
}

TEST(RadialZones, AnExhaustedReservoirStopsTheRun) {
  const std::string what = numerical_error_of({"initial.r_max=14.0"});
  EXPECT_NE(what.find("outer driven layer has run out"), std::string::npos) << what;
  EXPECT_NE(what.find("initial.r_max"), std::string::npos) << what;
}

TEST(RadialZones, AnInnerLayerThinnerThanTheSupportStopsTheRun) {
  const std::string what = numerical_error_of({"domain.absorb_radius=5.0"});
  EXPECT_NE(what.find("domain.absorb_radius = 5"), std::string::npos) << what;
}

TEST(RadialZones, SceneKeysAreChecked) {
  EXPECT_NE(error_of({"metric.spin=0.5"}).find("metric.spin"), std::string::npos);
  EXPECT_NE(error_of({"initial.r_min=1.9"}).find("initial.r_min"), std::string::npos);
  EXPECT_NE(error_of({"initial.r_max=30.0"}).find("initial.r_max"), std::string::npos);
  EXPECT_NE(error_of({"initial.placement=\"uniform\""}).find("initial.placement"),
            std::string::npos);
  EXPECT_NE(error_of({"initial.jitter=0.1"}).find("initial.jitter"), std::string::npos);
  EXPECT_NE(error_of({"domain.absorb_radius=6.0"}).find("domain.absorb_radius"), std::string::npos);
  EXPECT_NE(error_of({"domain.outer_radius=5.0"}).find("domain.outer_radius"), std::string::npos);
  EXPECT_NE(error_of({"initial.sonic_radius=-1.0"}).find("initial.sonic_radius"),
            std::string::npos);
  // No transonic flow for a sonic radius inside (m + 3) M / 2 = 3 M (Gamma = 4/3).
  EXPECT_NE(error_of({"initial.sonic_radius=2.9"}).find("initial.sonic_radius"), std::string::npos);
  EXPECT_NE(error_of({"initial.sonic_radius=30.0"}).find("initial.sonic_radius"),
            std::string::npos);
  // The inflow's boundaries: an inner layer, an absorbing radius inside it, a reservoir.
  EXPECT_NE(error_of({"domain.inner_radius=0.0", "domain.absorb_radius=0.0"})
                .find("key 'domain.inner_radius' = 0"),
            std::string::npos);
  EXPECT_NE(error_of({"domain.absorb_radius=0.0"}).find("domain.absorb_radius"), std::string::npos);
  EXPECT_NE(error_of({"domain.absorb_radius=5.5"}).find("domain.absorb_radius"), std::string::npos);
  EXPECT_NE(error_of({"domain.outer_radius=24.0"}).find("domain.outer_radius"), std::string::npos);
  EXPECT_NE(error_of({"domain.top=\"frozen\""}).find("domain.top"), std::string::npos);
}

TEST(RadialZones, ZonesNeedARadialInflow) {
  const char* tube = R"(
[scene]
name = "t"
[physics]
dimension = 3
gamma = "5/3"
[time]
t_end = 0.1
[domain]
inner_radius = 0.2
[initial]
type = "noh"
particles = 8
placement = "uniform"
N = 1.0
P = 1e-6
v = 0.5
[verify]
reference = "noh"
)";
  try {
    parse_scene(tube, "t.toml");
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("domain.inner_radius"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace relsph::solver

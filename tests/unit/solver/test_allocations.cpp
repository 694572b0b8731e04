// Nothing is allocated inside the step loop once the arrays have reached their working size
// (DESIGN.md, performance habits): operator new is counted around a number of steps.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "relsph/solver/initial_conditions.hpp"
#include "relsph/solver/scene_params.hpp"
#include "relsph/solver/simulation.hpp"

namespace {
std::atomic<long> allocations{0};
}

void* operator new(std::size_t size) {
  ++allocations;
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

namespace relsph::solver {
namespace {

const char* kTube = R"(
[scene]
name = "alloc"
[physics]
eta = 1.0
[time]
t_end = 0.4
cfl = 0.6
[domain]
left = "frozen"
right = "wall"
[initial]
type = "riemann"
particles = 400
left = { N = 10.0, P = 13.333333333333334 }
right = { N = 1.0, P = 1e-6 }
[verify]
reference = "riemann"
full = [100, 200, 400, 800]
)";

template <class P>
long allocations_during_steps(const std::string& scheme, int threads,
                              std::vector<std::string> overrides = {}) {
  overrides.push_back("dissipation.scheme=" + scheme);
  const Scene scene = parse_scene(kTube, "alloc.toml", overrides);
  const SolverParams params = solver_params(scene, threads);
  Simulation<P> sim(typename P::Eos{scene.gamma}, params,
                    place_particles<1>(scene, make_profile(scene), 400));
  for (int k = 0; k < 30; ++k) sim.step(1.0);  // warm-up: buffers reach their working size
  const long before = allocations.load();
  for (int k = 0; k < 50; ++k) sim.step(1.0);
  return allocations.load() - before;
}

TEST(Allocations, NoneInsideTheStepLoop) {
  EXPECT_EQ(
      (allocations_during_steps<Physics<1, CubicSpline, IdealGasEos, SwitchedDissipation, true>>(
          "switch", 1)),
      0);
  EXPECT_EQ((allocations_during_steps<Physics<1, CubicSpline, IdealGasEos, NoDissipation, false>>(
                "none", 1)),
            0);
  EXPECT_EQ(
      (allocations_during_steps<Physics<1, WendlandC2, IdealGasEos, ConstantDissipation, true>>(
          "constant", 2)),
      0);
  // Periodic: particles wrap around and are re-sorted every few steps.
  EXPECT_EQ(
      (allocations_during_steps<Physics<1, CubicSpline, IdealGasEos, SwitchedDissipation, true>>(
          "switch", 1,
          {"domain.left=periodic", "domain.right=periodic", "initial.left.v=0.9",
           "initial.right.v=0.9", "initial.right.P=1.0"})),
      0);
}

}  // namespace
}  // namespace relsph::solver

// Throughput of the SR-SPH hot paths (Google Benchmark), reported as particle updates per second:
// the neighbour sort, the density/h iteration, the conservative-to-primitive recovery, the force
// loop, and whole steps, for 1e3 to 1e6 particles, M4 and Wendland C2, dissipation on and off;
// whole steps on the curved metrics against flat space, and one metric evaluation.
// The state is the mild shock tube (SPEC.md §5, uniform spacing) shortly after the start, so
// that the shock, contact and rarefaction are all present.
//
//   build/release/bench/relsph_bench --benchmark_filter=Step --benchmark_counters_tabular=true
//
// RELSPH_BENCH_MIN_TIME (seconds, default 1) sets the minimum time of the whole-step benchmarks;
// the bench.smallest_sizes test runs each family's smallest size with a short one, so that a
// benchmark whose set-up no longer runs fails a test.
#include <benchmark/benchmark.h>

#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

#include "relsph/solver/initial_conditions.hpp"
#include "relsph/solver/scene_params.hpp"
#include "relsph/solver/simulation.hpp"

namespace {

using namespace relsph::solver;

double g_min_time = 1.0;  ///< RELSPH_BENCH_MIN_TIME

// Whole steps from a developed state (make() returns a fresh one). Every kRestart steps the run
// starts again from a fresh state, timing paused, so that a long measurement never runs a scene
// (e.g. a shock tube without dissipation) into its late-time breakdown.
constexpr int kRestart = 200;
template <class Make, class Sim>
void time_steps(benchmark::State& state, const Make& make, std::unique_ptr<Sim>& sim) {
  int since = 0;
  for (auto _ : state) {
    if (++since > kRestart) {
      state.PauseTiming();
      sim = make();
      since = 1;
      state.ResumeTiming();
    }
    benchmark::DoNotOptimize(sim->step(1.0));
  }
}

const char* kScene = R"(
[scene]
name = "bench"
[physics]
gamma = "5/3"
eta = 1.0
[dissipation]
K_max = 1.2
[time]
t_end = 0.4
cfl = 0.6
[domain]
left = "frozen"
right = "frozen"
[initial]
type = "riemann"
particles = 1000
placement = "uniform"
left = { N = 10.0, P = 13.333333333333334 }
right = { N = 1.0, P = 1e-6 }
[verify]
reference = "riemann"
full = [100, 200, 400, 800]
)";

template <class P>
std::unique_ptr<Simulation<P>> make_simulation(long particles, int threads,
                                               const std::string& scheme) {
  const Scene scene = parse_scene(kScene, "bench", {"dissipation.scheme=" + scheme});
  const SolverParams params = solver_params(scene, threads);
  auto sim =
      std::make_unique<Simulation<P>>(typename P::Eos{scene.gamma}, params,
                                      place_particles<1>(scene, make_profile(scene), particles));
  // Develop the waves a little (about 20 sound crossings of a particle).
  for (int k = 0; k < 20; ++k) sim->step(1.0);
  return sim;
}

// 2-D and 3-D: whole steps of the mild shock tube on equal-nu lattices, from the scenes of
// verification/scenes (2-D: riemann_tangential_2d without its tangential velocity, i.e. Marti &
// Mueller problem 1 in a strip of 24 hexagonal rows; 3-D: shocktube_mild_3d), 20 steps in. The
// argument is the resolution (lattice rows per unit length); the rate counts real particles.
template <class P>
void BM_StepMultiD(benchmark::State& state, std::string scene_file,
                   std::vector<std::string> overrides) {
  const long resolution = state.range(0);
  const int threads = static_cast<int>(state.range(1));
  overrides.push_back("dissipation.scheme=" + std::string(P::Dissipation::name));
  const Scene scene = load_scene(std::string(RELSPH_SCENE_DIR) + "/" + scene_file, overrides);
  const auto make = [&] {
    auto sim = std::make_unique<Simulation<P>>(
        typename P::Eos{scene.gamma}, solver_params(scene, threads, resolution),
        place_particles<P::D>(scene, make_profile(scene), resolution));
    for (int k = 0; k < 20; ++k) sim->step(1.0);
    return sim;
  };
  auto sim = make();
  const long n = static_cast<long>(sim->particles().n_real);
  time_steps(state, make, sim);
  state.counters["particle_updates_per_second"] =
      benchmark::Counter(static_cast<double>(n), benchmark::Counter::kIsIterationInvariantRate);
  state.counters["particles"] = static_cast<double>(n);
  state.counters["threads"] = threads;
}

// 1-D on a fixed curved metric against flat space: whole steps of the same smooth advection
// (n = 1 + 0.5 sin, P = 1, V = 0.5, Gamma = 5/3, no dissipation) in Minkowski space, in the
// gauge wave (verification/scenes/gauge_wave_sine.toml) and, for the static lapse, its stationary
// flow: the GR overhead per particle update (metric at every particle and stage, the Eulerian
// recovery, the source pass).
template <class P>
void BM_StepMetric(benchmark::State& state, std::string scene_file,
                   std::vector<std::string> overrides) {
  const long n = state.range(0);
  const Scene scene = load_scene(std::string(RELSPH_SCENE_DIR) + "/" + scene_file, overrides);
  const auto make = [&] {
    auto sim = std::make_unique<Simulation<P>>(
        typename P::Eos{scene.gamma}, solver_params(scene, 1, n),
        place_particles<1>(scene, make_profile(scene), n), make_metric<typename P::Metric>(scene));
    for (int k = 0; k < 20; ++k) sim->step(1.0);
    return sim;
  };
  auto sim = make();
  time_steps(state, make, sim);
  state.counters["particle_updates_per_second"] =
      benchmark::Counter(static_cast<double>(n), benchmark::Counter::kIsIterationInvariantRate);
}

void rate(benchmark::State& state, long particles) {
  state.counters["particle_updates_per_second"] = benchmark::Counter(
      static_cast<double>(particles), benchmark::Counter::kIsIterationInvariantRate);
  state.SetItemsProcessed(state.iterations() * particles);
}

template <class P>
void BM_Step(benchmark::State& state, std::string scheme) {
  const long n = state.range(0);
  const int threads = static_cast<int>(state.range(1));
  const auto make = [&] { return make_simulation<P>(n, threads, scheme); };
  auto sim = make();
  time_steps(state, make, sim);
  rate(state, n);
  state.counters["threads"] = threads;
}

// The parts of a stage, on a copy of a developed state (ghosts included).
template <class P>
struct StageFixture {
  ParticleSet<1> p;
  Neighbours<1> nb;
  ForceFactors<1> factors;
  Derivatives<1> deriv;
  DissipationParams diss;
  std::vector<double> radius;
  explicit StageFixture(long n, const std::string& scheme) {
    auto sim = make_simulation<P>(n, 1, scheme);
    sim->synchronise();
    p = sim->particles();
    nb.build(p.x, p.size());
    radius.resize(p.size());
    for (std::size_t i = 0; i < p.size(); ++i) radius[i] = 2.0 * p.h[i];
    nb.build_symmetric(radius, p.n_real);
  }
};

template <class P>
void BM_Density(benchmark::State& state) {
  StageFixture<P> f(state.range(0), "switch");
  for (auto _ : state) {
    benchmark::DoNotOptimize(
        solve_density<typename P::Kernel, 1, P::grad_h>(f.p, f.nb, 1.0, 1, 0.0));
  }
  rate(state, state.range(0));
}

template <class P>
void BM_Forces(benchmark::State& state, std::string scheme) {
  StageFixture<P> f(state.range(0), scheme);
  f.diss.K = 0.5;
  for (auto _ : state) {
    compute_derivatives<P>(f.p, f.nb, f.diss, f.factors, f.deriv, 1);
    benchmark::DoNotOptimize(f.deriv.deps.data());
  }
  rate(state, state.range(0));
}

template <class P>
void BM_Recovery(benchmark::State& state) {
  StageFixture<P> f(state.range(0), "switch");
  const IdealGasEos eos{5.0 / 3.0};
  for (auto _ : state) {
    double sum = 0.0;
    for (std::size_t i = 0; i < f.p.n_real; ++i) {
      sum += recover(eos, f.p.N[i], f.p.S[i].squaredNorm(), f.p.eps[i], f.p.y[i]).y;
    }
    benchmark::DoNotOptimize(sum);
  }
  rate(state, state.range(0));
}

void BM_NeighbourSort(benchmark::State& state) {
  using P = Physics<1, CubicSpline, IdealGasEos, SwitchedDissipation, true>;
  StageFixture<P> f(state.range(0), "switch");
  for (auto _ : state) {
    f.nb.build(f.p.x, f.p.size());
    f.nb.build_symmetric(f.radius, f.p.n_real);
    benchmark::DoNotOptimize(f.nb.symmetric(0));
  }
  rate(state, state.range(0));
}

// One metric evaluation at a 1-D particle (metric_at), by the general split (block inversions)
// or read off the diagonal (FromDiagonal, what the solver takes for a diagonal metric).
template <class M, bool FromDiagonal>
void BM_MetricAt(benchmark::State& state) {
  const M metric{};
  const long points = state.range(0);
  for (auto _ : state) {
    for (long i = 0; i < points; ++i) {
      const Vec<1> x(1e-3 * static_cast<double>(i));
      benchmark::DoNotOptimize(metric_at<M, 1, FromDiagonal>(metric, 0.1, x));
    }
  }
  rate(state, points);
}

using M4Switch = Physics<1, CubicSpline, IdealGasEos, SwitchedDissipation, true>;
using M4Constant = Physics<1, CubicSpline, IdealGasEos, ConstantDissipation, true>;
using M4None = Physics<1, CubicSpline, IdealGasEos, NoDissipation, true>;
using M4SwitchNoGradH = Physics<1, CubicSpline, IdealGasEos, SwitchedDissipation, false>;
using WC2Switch = Physics<1, WendlandC2, IdealGasEos, SwitchedDissipation, true>;

void sizes(benchmark::internal::Benchmark* b) {
  for (long n : {1000L, 10000L, 100000L, 1000000L}) b->Args({n, 1});
  b->Args({100000L, 2});
  b->Args({1000000L, 2});
  b->Unit(benchmark::kMillisecond)->MinTime(g_min_time);
}
void small_sizes(benchmark::internal::Benchmark* b) {
  for (long n : {1000L, 10000L, 100000L}) b->Args({n});
  b->Unit(benchmark::kMillisecond)->MinTime(g_min_time);
}

void multi_d_sizes_2d(benchmark::internal::Benchmark* b) {
  for (long n : {256L, 1024L, 4096L}) b->Args({n, 1});
  b->Args({4096L, 2});
  b->Unit(benchmark::kMillisecond)->MinTime(g_min_time);
}
void multi_d_sizes_3d(benchmark::internal::Benchmark* b) {
  for (long n : {32L, 64L, 128L}) b->Args({n, 1});
  b->Args({128L, 2});
  b->Unit(benchmark::kMillisecond)->MinTime(g_min_time);
}

using M4NoneGaugeWave = Physics<1, CubicSpline, IdealGasEos, NoDissipation, true, GaugeWave>;
using M4NoneStaticLapse = Physics<1, CubicSpline, IdealGasEos, NoDissipation, true, StaticLapse>;
void metric_sizes(benchmark::internal::Benchmark* b) {
  for (long n : {1000L, 10000L, 100000L}) b->Args({n});
  b->Unit(benchmark::kMillisecond)->MinTime(g_min_time);
}

using M4Switch2D = Physics<2, CubicSpline, IdealGasEos, SwitchedDissipation, true>;
using M4None2D = Physics<2, CubicSpline, IdealGasEos, NoDissipation, true>;
using M4Switch3D = Physics<3, CubicSpline, IdealGasEos, SwitchedDissipation, true>;
using M4None3D = Physics<3, CubicSpline, IdealGasEos, NoDissipation, true>;

}  // namespace

int main(int argc, char** argv) {
  if (const char* t = std::getenv("RELSPH_BENCH_MIN_TIME")) {
    g_min_time = std::atof(t);
    if (!(g_min_time > 0.0)) {
      std::fprintf(stderr, "relsph_bench: RELSPH_BENCH_MIN_TIME='%s' must be a number > 0\n", t);
      return 2;
    }
  }
  const std::vector<std::string> tube_2d{"initial.left.vt=0.0", "initial.left.N=10.0"};
  benchmark::RegisterBenchmark("Step2D/m4_switch", BM_StepMultiD<M4Switch2D>,
                               std::string("riemann_tangential_2d.toml"), tube_2d)
      ->Apply(multi_d_sizes_2d);
  benchmark::RegisterBenchmark("Step2D/m4_none", BM_StepMultiD<M4None2D>,
                               std::string("riemann_tangential_2d.toml"), tube_2d)
      ->Apply(multi_d_sizes_2d);
  benchmark::RegisterBenchmark("Step3D/m4_switch", BM_StepMultiD<M4Switch3D>,
                               std::string("shocktube_mild_3d.toml"), std::vector<std::string>{})
      ->Apply(multi_d_sizes_3d);
  benchmark::RegisterBenchmark("Step3D/m4_none", BM_StepMultiD<M4None3D>,
                               std::string("shocktube_mild_3d.toml"), std::vector<std::string>{})
      ->Apply(multi_d_sizes_3d);
  // The same advection flat, in the gauge wave, and the stationary flow of the static lapse.
  const std::vector<std::string> flat_sine{"physics.gamma=\"5/3\"",
                                           "physics.gradient=\"kernel\"",
                                           "dissipation.scheme=\"none\"",
                                           "dissipation.reconstruction=\"none\"",
                                           "time.courant_speed=\"lab\"",
                                           "initial.v=0.5",
                                           "time.cfl=0.3"};
  benchmark::RegisterBenchmark("StepMetric/minkowski", BM_StepMetric<M4None>,
                               std::string("sine_advection.toml"), flat_sine)
      ->Apply(metric_sizes);
  benchmark::RegisterBenchmark("StepMetric/gauge_wave", BM_StepMetric<M4NoneGaugeWave>,
                               std::string("gauge_wave_sine.toml"), std::vector<std::string>{})
      ->Apply(metric_sizes);
  benchmark::RegisterBenchmark("StepMetric/static_lapse", BM_StepMetric<M4NoneStaticLapse>,
                               std::string("lapse_stationary_flow.toml"),
                               std::vector<std::string>{})
      ->Apply(metric_sizes);
  benchmark::RegisterBenchmark("Step/m4_switch", BM_Step<M4Switch>, std::string("switch"))
      ->Apply(sizes);
  benchmark::RegisterBenchmark("Step/m4_constant", BM_Step<M4Constant>, std::string("constant"))
      ->Apply(sizes);
  benchmark::RegisterBenchmark("Step/m4_none", BM_Step<M4None>, std::string("none"))->Apply(sizes);
  benchmark::RegisterBenchmark("Step/m4_switch_no_gradh", BM_Step<M4SwitchNoGradH>,
                               std::string("switch"))
      ->Apply(sizes);
  benchmark::RegisterBenchmark("Step/wendland_c2_switch", BM_Step<WC2Switch>, std::string("switch"))
      ->Apply(sizes);
  benchmark::RegisterBenchmark("Density/m4", BM_Density<M4Switch>)->Apply(small_sizes);
  benchmark::RegisterBenchmark("Density/wendland_c2", BM_Density<WC2Switch>)->Apply(small_sizes);
  benchmark::RegisterBenchmark("Forces/m4_switch", BM_Forces<M4Switch>, std::string("switch"))
      ->Apply(small_sizes);
  benchmark::RegisterBenchmark("Forces/m4_constant", BM_Forces<M4Constant>, std::string("constant"))
      ->Apply(small_sizes);
  benchmark::RegisterBenchmark("Forces/m4_none", BM_Forces<M4None>, std::string("none"))
      ->Apply(small_sizes);
  benchmark::RegisterBenchmark("Recovery/ideal", BM_Recovery<M4Switch>)->Apply(small_sizes);
  benchmark::RegisterBenchmark("NeighbourSort", BM_NeighbourSort)->Apply(small_sizes);
  benchmark::RegisterBenchmark("MetricAt/gauge_wave/general", BM_MetricAt<GaugeWave, false>)
      ->Arg(1000)
      ->MinTime(g_min_time);
  benchmark::RegisterBenchmark("MetricAt/gauge_wave/diagonal", BM_MetricAt<GaugeWave, true>)
      ->Arg(1000)
      ->MinTime(g_min_time);
  benchmark::RegisterBenchmark("MetricAt/static_lapse/general", BM_MetricAt<StaticLapse, false>)
      ->Arg(1000)
      ->MinTime(g_min_time);
  benchmark::RegisterBenchmark("MetricAt/static_lapse/diagonal", BM_MetricAt<StaticLapse, true>)
      ->Arg(1000)
      ->MinTime(g_min_time);
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}

// Cost against particle number (harness_internal.hpp).
#include <algorithm>
#include <iostream>

#include "harness_internal.hpp"
#include "relsph/verification/norms.hpp"

namespace relsph::verification::detail {

// Cost against particle number: one thread, runs alone, a fixed number of steps each, from
// about 1e3 (1-D) or 1e4 (2-D, 3-D) to 1e6 particles. The first scene's entry becomes
// metrics "scaling" (1-D), every entry is in "scaling_all".
json cost_against_particle_number(const HarnessOptions& opt, const std::vector<SceneEntry>& scenes,
                                  bool terminal) {
  json all_scaling = json::array();
  for (const std::string& name : opt.scaling_scenes) {
    const auto it = std::find_if(scenes.begin(), scenes.end(),
                                 [&](const SceneEntry& e) { return e.scene.name == name; });
    if (it == scenes.end()) continue;
    const int dim = it->scene.dimension;
    // (resolution, steps): 1-D particle numbers; 2-D/3-D lattice rows per unit length.
    const std::vector<std::pair<long, long>> ladder =
        dim == 1   ? std::vector<std::pair<long, long>>{{1000, 400},
                                                        {10000, 60},
                                                        {100000, 12},
                                                        {1000000, 4}}
        : dim == 2 ? std::vector<std::pair<long, long>>{{128, 8}, {362, 4}, {1024, 2}, {1448, 1}}
                   : std::vector<std::pair<long, long>>{{32, 6}, {128, 3}, {512, 2}, {2048, 1}};
    json points = json::array();
    std::vector<double> n_log;
    std::vector<double> t_log;
    for (const auto& [n, steps] : ladder) {
      if (terminal) std::cerr << "\rscaling: " << name << " at " << n << "..." << std::flush;
      solver::RunOptions ro;
      ro.particles = n;
      ro.threads = 1;
      ro.step_limit = steps;
      const solver::RunResult r = solver::run_scene(it->scene, ro);
      const double per_step = r.wall_seconds / static_cast<double>(r.steps);
      points.push_back({{"particles", r.particles},
                        {"resolution", n},
                        {"steps", r.steps},
                        {"wall_seconds", r.wall_seconds},
                        {"seconds_per_step", per_step},
                        {"particle_updates_per_second", r.particle_updates_per_second}});
      n_log.push_back(static_cast<double>(r.particles));
      t_log.push_back(per_step);
    }
    if (terminal) std::cerr << "\r\033[K";
    // Exponent p of seconds per step ∝ N^p (fitted_order returns minus the slope).
    const json entry{{"scene", name},
                     {"dimension", dim},
                     {"threads", 1},
                     {"points", points},
                     {"exponent", -fitted_order(n_log, t_log)}};
    all_scaling.push_back(entry);
  }
  return all_scaling;
}

}  // namespace relsph::verification::detail

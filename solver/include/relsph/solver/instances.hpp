#pragma once
// The explicitly instantiated physics configurations (see dispatch.cpp).
#include <string>
#include <vector>

#include "relsph/solver/physics.hpp"
#include "relsph/solver/run.hpp"

namespace relsph::solver::detail {

using Runner = RunResult (*)(const Scene&, const RunOptions&);
struct Configuration {
  std::string key;
  Runner run;
};

const std::vector<Configuration>& configuration_table();
std::vector<Configuration> configurations_1d_m4();
std::vector<Configuration> configurations_1d_wendland();
std::vector<Configuration> configurations_2d();
std::vector<Configuration> configurations_3d();
std::vector<Configuration> configurations_gr();

template <class P>
RunResult run_configuration(const Scene& scene, const RunOptions& options);

template <int D, template <int> class Kernel, class Eos, class Diss, bool GradH,
          class Metric = Minkowski>
Configuration configuration() {
  return {configuration_key(D, Kernel<D>::name, Eos::name, Diss::name, GradH, Metric::name),
          &run_configuration<Physics<D, Kernel, Eos, Diss, GradH, Metric>>};
}

}  // namespace relsph::solver::detail

// 2-D configurations, and the table of every configuration.
#include "relsph/solver/instances.hpp"
#include "relsph/solver/run_impl.hpp"

namespace relsph::solver::detail {

std::vector<Configuration> configurations_2d() {
  return {
      configuration<2, CubicSpline, IdealGasEos, SwitchedDissipation, true>(),
      configuration<2, CubicSpline, IdealGasEos, ConstantDissipation, true>(),
      configuration<2, CubicSpline, IdealGasEos, NoDissipation, true>(),
      configuration<2, WendlandC4, IdealGasEos, SwitchedDissipation, true>(),
  };
}

const std::vector<Configuration>& configuration_table() {
  static const std::vector<Configuration> table = [] {
    std::vector<Configuration> all = configurations_1d_m4();
    for (auto& c : configurations_1d_wendland()) all.push_back(c);
    for (auto& c : configurations_2d()) all.push_back(c);
    for (auto& c : configurations_3d()) all.push_back(c);
    for (auto& c : configurations_gr()) all.push_back(c);
    return all;
  }();
  return table;
}

}  // namespace relsph::solver::detail

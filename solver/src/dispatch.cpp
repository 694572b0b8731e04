// The runtime -> compile-time switch: the list of supported physics configurations.
#include <sstream>

#include "relsph/solver/errors.hpp"
#include "relsph/solver/instances.hpp"
#include "relsph/solver/run.hpp"

namespace relsph::solver {

namespace detail {
std::string configuration_key(int dimension, const std::string& kernel, const std::string& eos,
                              const std::string& dissipation, bool grad_h,
                              const std::string& metric) {
  std::ostringstream s;
  s << "D=" << dimension << " kernel=" << kernel << " eos=" << eos << " dissipation=" << dissipation
    << " grad_h=" << (grad_h ? "on" : "off");
  if (metric != Minkowski::name) s << " metric=" << metric;
  return s.str();
}
}  // namespace detail

std::vector<std::string> supported_configurations() {
  std::vector<std::string> out;
  for (const auto& e : detail::configuration_table()) out.push_back(e.key);
  return out;
}

RunResult run_scene(const Scene& scene, const RunOptions& options) {
  const std::string key = detail::configuration_key(
      scene.dimension, scene.kernel, scene.eos, scene.dissipation, scene.grad_h, scene.metric.type);
  for (const auto& e : detail::configuration_table()) {
    if (e.key == key) return e.run(scene, options);
  }
  std::string list;
  for (const auto& k : supported_configurations()) list += "\n  " + k;
  throw InputError(scene.file.string() + ": unsupported physics combination (" + key +
                   "); supported:" + list);
}

}  // namespace relsph::solver

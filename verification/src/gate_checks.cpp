#include "relsph/verification/gate_checks.hpp"

#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>

#include "relsph/verification/norms.hpp"

namespace relsph::verification {

nlohmann::json norms_json(const std::map<std::string, double>& norms) {
  nlohmann::json j = nlohmann::json::object();
  for (const auto& [k, v] : norms) j[k] = v;
  return j;
}

std::string plateau_gate_name(const PlateauCheck& c, long resolution, bool absolute) {
  if (c.field == "mdot")
    return "accretion rate 4 pi r^2 N* |v^r| / exact - 1 on r in [" +
           std::to_string(c.region_min).substr(0, 5) + ", " +
           std::to_string(c.region_max).substr(0, 5) + "] at N=" + std::to_string(resolution);
  return std::string(absolute ? "mean |" : "mean ") + c.field + "/exact - 1" +
         (absolute ? "|" : "") + " on [" + std::to_string(c.region_min).substr(0, 5) + ", " +
         std::to_string(c.region_max).substr(0, 5) + "] at N=" + std::to_string(resolution);
}

FrontVerdict check_front(const FrontCheck& c, const solver::ParticleTable& state, double time,
                         const Reference& reference, long resolution) {
  const FrontPosition f =
      front_position(state, time, reference, c.field, c.window_min, c.window_max);
  FrontVerdict v;
  v.offset =
      std::isnan(f.sph) ? std::numeric_limits<double>::infinity() : std::abs(f.sph - f.exact);
  v.entry = {{"name", c.name},
             {"field", c.field},
             {"x", std::isnan(f.sph) ? nlohmann::json(nullptr) : nlohmann::json(f.sph)},
             {"x_exact", f.exact},
             {"level", f.level},
             {"crossings", f.sph_crossings}};
  std::ostringstream level;
  level << std::setprecision(4) << f.level;
  v.gate_name = c.name + " position (" + c.field + " crosses " + level.str() +
                ") at N=" + std::to_string(resolution) + ", |x - x_exact|";
  return v;
}

}  // namespace relsph::verification

#include "relsph/verification/gate_checks.hpp"

#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>

#include "relsph/solver/errors.hpp"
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

namespace {
double accretion_rate_deviation(const solver::ParticleTable& state, double time,
                                const PointReference& reference, double r_min, double r_max) {
  const auto d = static_cast<std::size_t>(state.dimension);
  // The accretion rate -4 pi r^2 N* v^r (baryons crossing the sphere r per unit time; the
  // radial flux of the current N* v^i, sqrt(-g) = 1 in Kerr–Schild coordinates, in the hole's
  // rest frame: PointReference::radial_flux), averaged over the region's volume, against the
  // exact one over the same volumes: signed.
  double measured = 0.0;
  double exact = 0.0;
  for (std::size_t i = 0; i < state.count; ++i) {
    const double* x = &state.x[i * d];
    const double r = reference.radius(x, state.dimension, time);
    if (state.frozen[i] || r < r_min || r > r_max) continue;
    const PointSample ref = reference.at(x, state.dimension, time);
    const double volume = state.nu[i] / state.N[i];
    measured += volume * reference.radial_flux(x, state.dimension, time, state.N[i], state.n[i],
                                               &state.v[i * d]);
    exact +=
        volume * reference.radial_flux(x, state.dimension, time, ref.N(), ref.rho, ref.v.data());
  }
  if (exact == 0.0) throw solver::InputError("plateau check: no particles with |x| in the region");
  return measured / exact - 1.0;
}
}  // namespace

double plateau_value(const PlateauCheck& c, const solver::ParticleTable& state, double time,
                     const PointReference* point, const Reference* reference) {
  if (c.field == "mdot")
    return accretion_rate_deviation(state, time, *point, c.region_min, c.region_max);
  if (point)
    return plateau_deviation_at_points(state, time, *point, c.field, c.region_min, c.region_max);
  return plateau_deviation(state, time, *reference, c.field, c.region_min, c.region_max);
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

// [dissipation] of a scene: the scheme, the switch's parameters, the limiter (scene_internal.hpp).
#include "scene_internal.hpp"

namespace relsph::solver::scene_detail {

void read_dissipation(Scene& s, const Reader& r) {
  s.dissipation = r.choice("dissipation.scheme", "switch", {"none", "constant", "switch"});
  DissipationParams& d = s.dissipation_params;
  d.K = r.number("dissipation.K", d.K);
  d.K_min = r.number("dissipation.K_min", d.K_min);
  d.K_max = r.number("dissipation.K_max", d.K_max);
  d.decay = r.number("dissipation.decay", d.decay);
  d.A_shock = r.number("dissipation.A_shock", d.A_shock);
  d.A_noise = r.number("dissipation.A_noise", d.A_noise);
  d.noise_floor = r.number("dissipation.noise_floor", d.noise_floor);
  d.shock_floor = r.number("dissipation.shock_floor", d.shock_floor);
  d.noise_trigger = r.boolean("dissipation.noise_trigger", d.noise_trigger);
  d.shock_trigger = r.boolean("dissipation.shock_trigger", d.shock_trigger);
  d.entropy_trigger = r.boolean("dissipation.entropy_trigger", d.entropy_trigger);
  d.entropy_rate_low = r.number("dissipation.entropy_rate_low", d.entropy_rate_low);
  d.entropy_rate_high = r.number("dissipation.entropy_rate_high", d.entropy_rate_high);
  d.pressure_indicator =
      r.choice("dissipation.indicator", "density", {"density", "pressure"}) == "pressure";
  d.energy_all_pairs =
      r.choice("dissipation.energy", "approaching", {"all_pairs", "approaching"}) == "all_pairs";
  const std::string limiter =
      r.choice("dissipation.reconstruction", "none", {"none", "van_leer", "minmod"});
  d.reconstruction = limiter == "van_leer" ? SlopeLimiter::VanLeer
                     : limiter == "minmod" ? SlopeLimiter::Minmod
                                           : SlopeLimiter::None;
  d.reconstruction_mach = r.number("dissipation.reconstruction_mach", d.reconstruction_mach);
  s.K_initial = r.number("dissipation.K_initial", d.K_min);
  require(d.K >= 0.0, r, "dissipation.K", "must be >= 0");
  require(d.K_min >= 0.0 && d.K_min <= d.K_max, r, "dissipation.K_min",
          "needs 0 <= K_min <= K_max");
  require(d.decay > 0.0, r, "dissipation.decay", "must be > 0");
  require(d.A_shock > 0.0, r, "dissipation.A_shock", "must be > 0");
  require(d.A_noise > 0.0, r, "dissipation.A_noise", "must be > 0");
  require(s.K_initial >= 0.0, r, "dissipation.K_initial", "must be >= 0");
  require(d.entropy_rate_low > 0.0, r, "dissipation.entropy_rate_low", "must be > 0");
  require(d.entropy_rate_high > d.entropy_rate_low, r, "dissipation.entropy_rate_high",
          "must exceed dissipation.entropy_rate_low");
  require(d.reconstruction_mach >= 0.0, r, "dissipation.reconstruction_mach", "must be >= 0");
  require(d.reconstruction_mach == 0.0 || d.reconstruction != SlopeLimiter::None, r,
          "dissipation.reconstruction_mach",
          "sets a floor of the reconstruction limiter, so it needs dissipation.reconstruction");
  require(d.reconstruction == SlopeLimiter::None || s.dissipation != "none", r,
          "dissipation.reconstruction",
          "limits the dissipation, so it needs dissipation.scheme = \"constant\" or \"switch\"");
  // The floor compares line-of-sight velocities as special relativity composes them.
  require(s.dissipation_params.reconstruction_mach == 0.0 ||
              r.string("metric.type", "minkowski") == "minkowski",
          r, "dissipation.reconstruction_mach",
          "is defined for flat space (metric.type = \"minkowski\") only");
}

}  // namespace relsph::solver::scene_detail

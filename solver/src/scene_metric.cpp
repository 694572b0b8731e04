// [metric] of a scene: the metric type and its parameters (scene_internal.hpp).
#include <algorithm>
#include <cmath>
#include <map>

#include "scene_internal.hpp"

namespace relsph::solver {

namespace scene_detail {

// [metric]: each metric type takes its own keys; keys of another metric (or any metric key in a
// flat scene) are errors.
void read_metric(Scene& s, const Reader& r) {
  MetricParams& m = s.metric;
  m.type =
      r.choice("metric.type", "minkowski",
               {"minkowski", "gauge_wave", "static_lapse", "kerr_schild", "boosted_kerr_schild"});
  require(s.integrator != "leapfrog" || m.type == "minkowski", r, "time.integrator",
          "'leapfrog' is built for flat space only (metric.type = '" + m.type + "')");
  const std::vector<std::string>& own = metric_parameter_names(m.type);
  for (const std::string type :
       {"minkowski", "gauge_wave", "static_lapse", "kerr_schild", "boosted_kerr_schild"}) {
    if (type == m.type) continue;
    for (const auto& k : metric_parameter_names(type)) {
      if (std::find(own.begin(), own.end(), k) != own.end()) continue;
      const std::string path = "metric." + k;
      require(!r.find(path), r, path,
              "belongs to metric.type = '" + type + "', not '" + m.type + "'");
    }
  }
  m.amplitude = r.number("metric.amplitude", m.amplitude);
  m.wavelength = r.number("metric.wavelength", m.wavelength);
  m.lapse_amplitude = r.number("metric.lapse_amplitude", m.lapse_amplitude);
  m.radial_amplitude = r.number("metric.radial_amplitude", m.radial_amplitude);
  m.mass = r.number("metric.mass", m.mass);
  m.spin = r.number("metric.spin", m.spin);
  require(std::abs(m.amplitude) < 1.0, r, "metric.amplitude",
          "|A| must be < 1 (H = 1 - A sin > 0)");
  require(m.wavelength > 0.0 && std::isfinite(m.wavelength), r, "metric.wavelength",
          "must be finite and > 0");
  require(std::abs(m.lapse_amplitude) < 1.0, r, "metric.lapse_amplitude",
          "|a| must be < 1 (alpha > 0)");
  require(std::abs(m.radial_amplitude) < 1.0, r, "metric.radial_amplitude",
          "|b| must be < 1 (B > 0)");
  require(m.mass > 0.0 && std::isfinite(m.mass), r, "metric.mass", "must be finite and > 0");
  require(std::abs(m.spin) <= m.mass, r, "metric.spin", "|a| must not exceed the mass M");
  require(m.type != "kerr_schild" || s.dimension > 1 || m.spin == 0.0, r, "metric.spin",
          "a 1-D run on the x axis needs spin 0 (frame dragging moves it off the axis)");
  const InitialState& in = s.initial;
  if (m.type == "boosted_kerr_schild") {
    const std::vector<double> v = r.numbers("metric.velocity");
    require(v.size() == 3, r, "metric.velocity",
            "needs 3 components (the hole's velocity in the computing frame)");
    double v2 = 0.0;
    for (std::size_t k = 0; k < 3; ++k) {
      require(std::isfinite(v[k]), r, "metric.velocity", "components must be finite");
      m.velocity[k] = v[k];
      v2 += v[k] * v[k];
    }
    require(v2 < 1.0, r, "metric.velocity", "the hole's speed |V| must be < 1");
    s.domain.zones.motion.velocity = m.velocity;  // the radial zones move with the hole
    require(s.dimension == 3, r, "physics.dimension",
            "the boosted Kerr–Schild hole is set up for 3-D runs");
    require(in.type == "michel", r, "initial.type",
            "the boosted Kerr–Schild hole is set up for its Michel inflow ('michel') so far");
  }
  require(in.type != "stationary" || m.type == "static_lapse", r, "initial.type",
          "'stationary' is the equilibrium of metric.type = 'static_lapse'");
  if (m.type == "gauge_wave") {
    require(s.dimension == 1, r, "metric.type", "the gauge wave is set up for 1-D runs so far");
    require(in.type == "sine" || in.type == "riemann", r, "initial.type",
            "under the gauge wave, initial states are flat-space advection profiles ('sine'; "
            "amplitude 0 for a "
            "uniform gas) or a periodic Riemann problem ('riemann')");
    const Axis& x = s.domain.x();
    const double periods = x.length() / m.wavelength;
    require(x.periodic() && std::abs(periods - std::round(periods)) < 1e-12, r, "metric.wavelength",
            "must divide the periodic x extent (the metric must be periodic too)");
    if (in.type == "riemann") {
      // The t = 0 slice has Minkowski time T = (A d/4 pi)(1 - cos 2 pi x/d) >= 0: zero where x is a
      // multiple of d. Interfaces there start on the Minkowski slice T = 0, so the initial data are
      // the two states themselves (the fans have not reached the slice anywhere else).
      const auto on_slice_zero = [&](double xv) {
        const double q = xv / m.wavelength;
        return std::abs(q - std::round(q)) < 1e-12;
      };
      require(on_slice_zero(x.min), r, "domain.xmin",
              "must be a multiple of metric.wavelength (an interface of the periodic Riemann "
              "problem, at T = 0)");
      require(on_slice_zero(in.x0), r, "initial.x0",
              "must be a multiple of metric.wavelength (T = 0 on the initial slice there)");
      require(in.smoothing == 0.0, r, "initial.smoothing", "must be 0 under the gauge wave");
    }
  }
  if (m.type == "static_lapse") {
    require(s.dimension == 1, r, "metric.type", "the static lapse is set up for 1-D runs so far");
    require(in.type == "stationary", r, "initial.type",
            "under the static lapse, the initial state is 'stationary'");
    const Axis& x = s.domain.x();
    require(x.periodic() && std::abs(x.length() - std::round(x.length())) < 1e-12, r, "domain.xmax",
            "the static lapse has period 1: the x extent must be periodic and a whole number of "
            "periods");
  }
  const bool kerr_schild = m.type == "kerr_schild" || m.type == "boosted_kerr_schild";
  require(in.type != "michel" || (kerr_schild && m.spin == 0.0), r,
          in.type == "michel" && kerr_schild ? "metric.spin" : "metric.type",
          "a Michel inflow falls onto a Schwarzschild hole: metric.type = 'kerr_schild' (or "
          "'boosted_kerr_schild') with spin 0");
  if (in.type == "michel") {
    // Particles are placed outside the horizon, where the flow starts; inside it they fall on.
    require(in.r_min > 2.0 * m.mass, r, "initial.r_min",
            "must lie outside the horizon r = 2M = " + std::to_string(2.0 * m.mass));
    // A transonic solution needs T_c > 0: r_c > (n + 3) M / 2, n = 1/(Gamma - 1); the resolution
    // is set at r_c, among the shells.
    const double least = 0.5 * (1.0 / (s.gamma - 1.0) + 3.0) * m.mass;
    require(in.sonic_radius > least, r, "initial.sonic_radius",
            "has no transonic flow: it must exceed (1/(Gamma - 1) + 3) M / 2 = " +
                std::to_string(least));
    require(in.sonic_radius > in.r_min && in.sonic_radius < in.r_max, r, "initial.sonic_radius",
            "must lie between initial.r_min and initial.r_max (the resolution is set there)");
    // The boundaries of the inflow: an inner driven layer above an absorbing radius, and an
    // outer reservoir inside the shells.
    const RadialZones& z = s.domain.zones;
    require(z.inner > 0.0, r, "domain.inner_radius",
            "is required for a Michel inflow (the inner driven layer)");
    require(z.absorb > 0.0, r, "domain.absorb_radius",
            "is required for a Michel inflow: particles falling on must be removed");
    // The zones set every particle's frozen flag by its radius (radial_zones.hpp): the box's
    // faces stay open.
    const char* faces[3][2] = {{"domain.left", "domain.right"},
                               {"domain.bottom", "domain.top"},
                               {"domain.back", "domain.front"}};
    for (int d = 0; d < 3; ++d) {
      const Axis& ax = s.domain.axis[static_cast<std::size_t>(d)];
      require(ax.lower == BoundaryKind::Open, r, faces[d][0], "a Michel inflow's box is open");
      require(ax.upper == BoundaryKind::Open, r, faces[d][1], "a Michel inflow's box is open");
    }
    require(std::isfinite(z.outer) && z.outer < in.r_max, r, "domain.outer_radius",
            "is required for a Michel inflow and must lie inside initial.r_max (the shells "
            "beyond it are the reservoir)");
    // A moving hole: the shells out to r_max about it where it starts and where it ends the run
    // (a hole at rest: scene_initial.cpp checks the box against initial.r_max).
    const char* ends[3][2] = {{"domain.xmin", "domain.xmax"},
                              {"domain.ymin", "domain.ymax"},
                              {"domain.zmin", "domain.zmax"}};
    for (std::size_t d = 0; d < 3 && m.type == "boosted_kerr_schild"; ++d) {
      const Axis& ax = s.domain.axis[d];
      const double travel = m.velocity[d] * s.t_end;
      const std::string path = "(the hole moves to " + std::to_string(travel) + " along it)";
      require(ax.min <= std::min(0.0, travel) - in.r_max, r, ends[d][0],
              "the shells out to initial.r_max must stay in the box " + path);
      require(ax.max >= std::max(0.0, travel) + in.r_max, r, ends[d][1],
              "the shells out to initial.r_max must stay in the box " + path);
    }
  }
  if (in.type == "stationary") {
    require(s.eos == "ideal", r, "physics.eos",
            "the stationary state is set up for the ideal gas only");
  }
}

}  // namespace scene_detail

const std::vector<std::string>& metric_parameter_names(const std::string& type) {
  static const std::map<std::string, std::vector<std::string>> names{
      {"minkowski", {}},
      {"gauge_wave", {"amplitude", "wavelength"}},
      {"static_lapse", {"lapse_amplitude", "radial_amplitude"}},
      {"kerr_schild", {"mass", "spin"}},
      {"boosted_kerr_schild", {"mass", "spin", "velocity"}}};
  const auto it = names.find(type);
  if (it == names.end()) throw InputError("unknown metric type '" + type + "'");
  return it->second;
}

std::vector<std::pair<std::string, double>> metric_parameters(const MetricParams& m) {
  const std::map<std::string, double> values{{"amplitude", m.amplitude},
                                             {"wavelength", m.wavelength},
                                             {"lapse_amplitude", m.lapse_amplitude},
                                             {"radial_amplitude", m.radial_amplitude},
                                             {"mass", m.mass},
                                             {"spin", m.spin}};
  std::vector<std::pair<std::string, double>> out;
  for (const auto& key : metric_parameter_names(m.type)) {
    if (key == "velocity") {  // a vector: one attribute per component
      for (std::size_t d = 0; d < 3; ++d)
        out.emplace_back(std::string("velocity_") + "xyz"[d], m.velocity[d]);
    } else {
      out.emplace_back(key, values.at(key));
    }
  }
  return out;
}

}  // namespace relsph::solver
#include "relsph/verification/verify_spec.hpp"

#include <algorithm>
#include <tuple>

#include "relsph/solver/errors.hpp"
#include "relsph/verification/norms.hpp"
#include "relsph/verification/reference.hpp"

namespace relsph::verification {

namespace {
std::vector<long> integers(const toml::node* node) {
  std::vector<long> out;
  if (node) {
    for (const auto& e : *node->as_array())
      out.push_back(static_cast<long>(e.value<std::int64_t>().value()));
  }
  return out;
}
}  // namespace

VerifySpec read_verify_spec(const solver::Scene& scene) {
  const toml::table& root = scene.table();
  const std::string origin = scene.origin.empty() ? scene.name : scene.origin;
  const auto fail = [&](const std::string& key, const std::string& why) {
    throw solver::InputError(origin + ": key 'verify." + key + "': " + why);
  };
  const toml::table* v = root["verify"].as_table();
  if (!v) throw solver::InputError(origin + ": the scene has no [verify] block");
  solver::schema::validate(*v, verify_schema(), "verify", origin);
  VerifySpec s;
  s.reference = (*v)["reference"].value_or(std::string());
  const std::vector<std::string> refs{"riemann",        "advection", "wall_shock", "simple_wave",
                                      "self",           "vortex",    "noh",        "gauge_wave",
                                      "periodic_lapse", "geodesic",  "michel"};
  if (std::find(refs.begin(), refs.end(), s.reference) == refs.end()) {
    fail("reference",
         "'" + s.reference +
             "' is not one of riemann, advection, wall_shock, simple_wave, self, vortex, noh, "
             "gauge_wave, periodic_lapse, geodesic, michel");
  }
  if (const toml::array* f = (*v)["fields"].as_array()) {
    for (const auto& e : *f) s.fields.push_back(std::string(e.value<std::string>().value()));
  } else {
    s.fields = all_fields();
  }
  const bool trajectory = is_trajectory_reference(s.reference);
  if (trajectory && !(*v)["fields"].as_array()) s.fields = {"x", "r"};
  for (const auto& f : s.fields) {
    if (trajectory) {
      if (f != "x" && f != "r")
        fail("fields", "a trajectory reference measures 'x' (position) and 'r' (radius)");
      continue;
    }
    if (std::find(all_fields().begin(), all_fields().end(), f) == all_fields().end() &&
        !(f == "vt" && scene.dimension > 1 && !is_point_reference(s.reference)) &&
        !(f == "ur" && is_radial_reference(s.reference))) {
      fail("fields", "unknown field '" + f +
                         "' (known: N, n, v, P; vt in 2-D/3-D planar scenes; ur with michel)");
    }
  }
  s.average = (*v)["average"].value_or(std::string("auto"));
  if (s.average != "auto" && s.average != "point" && s.average != "cell") {
    fail("average", "'" + s.average + "' is not one of auto, point, cell");
  }
  if (const toml::array* r = (*v)["region"].as_array()) {
    if (r->size() != 2) fail("region", "needs [min, max]");
    s.region_min = r->at(0).value<double>().value();
    s.region_max = r->at(1).value<double>().value();
    if (!(s.region_max > s.region_min)) fail("region", "needs min < max");
  }
  s.quick = integers((*v)["quick"].node());
  s.full = integers((*v)["full"].node());
  if (s.quick.empty()) s.quick = {scene.initial.particles};
  if (s.full.empty()) fail("full", "the full tier needs a ladder of resolutions");
  for (const auto* ladder : {&s.quick, &s.full}) {
    for (std::size_t i = 0; i < ladder->size(); ++i) {
      if ((*ladder)[i] < 2) fail("quick/full", "resolutions must be >= 2");
      if (i > 0 && (*ladder)[i] <= (*ladder)[i - 1]) fail("quick/full", "ladders must increase");
    }
  }
  if (s.full.size() < 4) fail("full", "the full tier needs at least 4 resolutions");
  if (s.reference == "self" && s.full.size() < 4) fail("full", "self-convergence needs >= 4 runs");
  if (const toml::array* bounds = (*v)["max_L1"].as_array()) {
    for (const auto& e : *bounds) {
      const toml::table& t = *e.as_table();
      L1Bound b;
      b.particles = static_cast<long>(t["particles"].value_or<std::int64_t>(0));
      if (b.particles < 2) fail("max_L1", "each bound needs particles = <resolution>");
      for (const auto& [k, val] : t) {
        if (k.str() == "particles") continue;
        b.max[std::string(k.str())] = val.value<double>().value();
      }
      s.max_l1.push_back(b);
    }
  }
  if (const toml::table* t = (*v)["min_order"].as_table()) {
    for (const auto& [k, val] : *t) s.min_order[std::string(k.str())] = val.value<double>().value();
  }
  if (const toml::table* t = (*v)["time_to_error"].as_table()) {
    for (const auto& [k, val] : *t)
      s.time_to_error[std::string(k.str())] = val.value<double>().value();
  }
  // A bound, order or time to error on a field the harness does not measure would never be
  // checked (the schema admits every field name of every reference): refuse it here.
  std::vector<std::string> measured =
      trajectory ? std::vector<std::string>{"x", "r"} : all_fields();
  if (!trajectory && scene.dimension > 1 && !is_point_reference(s.reference))
    measured.push_back("vt");
  if (is_radial_reference(s.reference)) measured.push_back("ur");  // the radial four-velocity
  const auto check_measured = [&](const std::string& key, const std::string& field) {
    if (std::find(measured.begin(), measured.end(), field) != measured.end()) return;
    std::string known;
    for (const auto& f : measured) known += (known.empty() ? "" : ", ") + f;
    fail(key, "field '" + field + "' is not measured for reference = '" + s.reference + "' in " +
                  std::to_string(scene.dimension) + "-D (measured: " + known + ")");
  };
  for (const L1Bound& b : s.max_l1)
    for (const auto& [f, limit] : b.max) check_measured("max_L1." + f, f);
  for (const auto& [f, limit] : s.min_order) check_measured("min_order." + f, f);
  for (const auto& [f, target] : s.time_to_error) check_measured("time_to_error." + f, f);
  if (const toml::table* t = (*v)["max_drift"].as_table()) {
    for (const auto& [k, val] : *t) s.max_drift[std::string(k.str())] = val.value<double>().value();
    if (s.max_drift.contains("angular_momentum") &&
        (scene.initial.type != "vortex" || scene.dimension < 2 ||
         scene.metric.type != "minkowski")) {
      fail("max_drift.angular_momentum",
           "measured for the boosted vortex only (initial.type = \"vortex\", dimension 2 or 3, "
           "flat space); this scene has initial.type = \"" +
               scene.initial.type + "\", dimension " + std::to_string(scene.dimension) +
               ", metric \"" + scene.metric.type + "\"");
    }
  }
  // Shared by the plateau and front checks: a measured field and an interval [min, max].
  const auto field_of_check = [&](const toml::table& t, const std::string& check) {
    const std::string f = t["field"].value_or(std::string());
    if (std::find(all_fields().begin(), all_fields().end(), f) == all_fields().end()) {
      fail(check, "field '" + f + "' is not one of N, n, v, P");
    }
    return f;
  };
  const auto interval_of_check = [&](const toml::table& t, const std::string& check,
                                     const std::string& key) {
    const toml::array* r = t[key].as_array();
    if (!r || r->size() != 2) fail(check, "needs " + key + " = [min, max]");
    const std::pair<double, double> out{r->at(0).value<double>().value(),
                                        r->at(1).value<double>().value()};
    if (!(out.second > out.first)) fail(check, "needs " + key + " min < max");
    return out;
  };
  if (const toml::array* plateaus = (*v)["plateau"].as_array()) {
    for (const auto& e : *plateaus) {
      const toml::table& t = *e.as_table();
      PlateauCheck c;
      // "mdot": the accretion rate of a radial inflow (gate_checks.hpp, plateau_value).
      if (t["field"].value_or(std::string()) == "mdot") {
        if (s.reference != "michel")
          fail("plateau", "field 'mdot' (the accretion rate) needs reference = 'michel'");
        c.field = "mdot";
      } else {
        c.field = field_of_check(t, "plateau");
      }
      std::tie(c.region_min, c.region_max) = interval_of_check(t, "plateau", "region");
      c.max_relative = t["max_relative"].value_or(0.0);
      if (!(c.max_relative > 0.0)) fail("plateau", "needs max_relative > 0");
      c.at_particles = static_cast<long>(t["at_particles"].value_or<std::int64_t>(0));
      s.plateaus.push_back(c);
    }
  }
  if (const toml::array* fronts = (*v)["front"].as_array()) {
    for (const auto& e : *fronts) {
      const toml::table& t = *e.as_table();
      FrontCheck c;
      c.name = t["name"].value_or(std::string("front"));
      c.field = field_of_check(t, "front");
      std::tie(c.window_min, c.window_max) = interval_of_check(t, "front", "window");
      c.max_offset = t["max_offset"].value_or(0.0);
      if (!(c.max_offset > 0.0)) fail("front", "needs max_offset > 0");
      c.at_particles = static_cast<long>(t["at_particles"].value_or<std::int64_t>(0));
      s.fronts.push_back(c);
    }
  }
  // References evaluated at points measure N, n and P as scalars and v as the vector error, and
  // have no planar profile: a front, or a plateau of a velocity, would not be checked.
  if (is_point_reference(s.reference)) {
    if (!s.fronts.empty())
      fail("front", "front positions are found along a planar profile; reference = '" +
                        s.reference + "' is evaluated at points");
    for (const PlateauCheck& c : s.plateaus) {
      if (c.field == "v" || c.field == "vt")
        fail("plateau", "field '" + c.field + "': at points a plateau takes N, n or P" +
                            std::string(s.reference == "michel" ? " (or mdot)" : ""));
    }
  }
  if (const toml::table* t = (*v)["max_counters"].as_table()) {
    for (const auto& [k, val] : *t) {
      const std::string key(k.str());
      const auto limit = val.value<std::int64_t>();
      if (!limit || *limit < 0) fail("max_counters." + key, "needs an integer >= 0");
      s.max_counters[key] = static_cast<long>(*limit);
    }
  }
  s.expect_failure = (*v)["expect_failure"].value_or(std::string());
  if (!s.expect_failure.empty()) {
    // It must name a gate this scene declares: a bounded counter, or a kind of gate.
    bool declared = s.max_counters.count(s.expect_failure) > 0;
    for (const std::string prefix : {"L1(", "order(", "mean ", "drift of ", "accretion rate"}) {
      declared = declared || s.expect_failure.rfind(prefix, 0) == 0;
    }
    for (const FrontCheck& c : s.fronts)
      declared = declared || s.expect_failure.rfind(c.name, 0) == 0;
    if (!declared) {
      fail("expect_failure",
           "'" + s.expect_failure +
               "' names no gate of this scene (a counter of "
               "[verify.max_counters], a front name, or a prefix such as 'L1(', 'order(', "
               "'mean ', 'drift of ', 'accretion rate')");
    }
  }
  s.regression_tolerance = (*v)["regression_tolerance"].value_or(0.05);
  s.bit_stable = (*v)["bit_stable"].value_or(false);
  s.notes = (*v)["notes"].value_or(std::string());
  return s;
}

}  // namespace relsph::verification

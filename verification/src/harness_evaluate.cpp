// A scene's verdict from its runs: errors against the reference, orders, time to error, gates
// and the regression against the blessed baseline (harness_internal.hpp).
#include <algorithm>
#include <cmath>
#include <iostream>
#include <limits>
#include <map>
#include <sstream>

#include "harness_internal.hpp"
#include "relsph/verification/gate_checks.hpp"
#include "relsph/verification/norms.hpp"
#include "relsph/verification/profiles.hpp"
#include "relsph/verification/reference.hpp"

namespace relsph::verification::detail {

json evaluate_scene(const HarnessOptions& opt, const SceneEntry& entry,
                    const std::vector<Job*>& runs, const json& baseline, json& new_baseline,
                    std::vector<std::string>& failures) {
  const solver::Scene& scene = entry.scene;
  const VerifySpec& spec = entry.spec;
  json sj;
  sj["description"] = scene.description;
  sj["scene_hash"] = fnv1a_hex(scene.text);
  sj["source"] = scene.source;
  sj["tier"] = opt.tier;
  sj["fields"] = spec.fields;
  sj["notes"] = spec.notes;
  sj["domain"] = {scene.line.min, scene.line.max};
  sj["dimension"] = scene.dimension;
  if (const toml::array* z = scene.table()["verify"]["zoom"].as_array(); z && z->size() == 2) {
    sj["zoom"] = {z->at(0).value<double>().value(), z->at(1).value<double>().value()};
  }
  sj["resolutions"] = json::array();
  for (const Job* r : runs) sj["resolutions"].push_back(r->particles);
  json gates = json::array();
  // A scene beyond a stability limit declares which gates must fail (expect_failure): their
  // failure is the expected diagnosis, not a failure of the scene.
  bool expected_failure_seen = false;
  const auto gate = [&](const std::string& name, double value, double limit, bool pass) {
    json g{{"name", name}, {"value", value}, {"limit", limit}, {"pass", pass}};
    const bool expected = !spec.expect_failure.empty() && name.rfind(spec.expect_failure, 0) == 0;
    if (!pass && expected) {
      g["expected_failure"] = true;
      expected_failure_seen = true;
    } else if (!pass) {
      std::ostringstream f;
      f << scene.name << ": " << name << " = " << value << " (limit " << limit << ")";
      failures.push_back(f.str());
    }
    gates.push_back(g);
  };

  // Reference: exact, or the finest run (self-convergence).
  std::unique_ptr<Reference> reference;
  std::unique_ptr<PointReference> point;            // genuinely multi-D references (vortex, noh)
  std::unique_ptr<TrajectoryReference> trajectory;  // test particles (geodesic)
  std::vector<Job*> measured = runs;
  const bool self = spec.reference == "self";
  bool any_failed = false;
  for (const Job* r : runs) {
    if (r->failed) {
      any_failed = true;
      gates.push_back({{"name", "run N=" + std::to_string(r->particles) + " completes"},
                       {"value", r->error},
                       {"limit", "no failure"},
                       {"pass", false}});
      failures.push_back(scene.name + ": run with " + std::to_string(r->particles) +
                         " particles failed: " + r->error);
    }
  }
  if (self) {
    if (!runs.back()->failed) {
      reference = std::make_unique<SampledRunReference>(
          planar_view(runs.back()->result.final_state, scene.line));
    }
    measured.pop_back();
    sj["reference"] = "self-convergence against the finest run (" +
                      std::to_string(runs.back()->particles) + " particles)";
  } else if (is_trajectory_reference(spec.reference)) {
    trajectory = make_trajectory_reference(scene);
    sj["reference"] = trajectory->name();
    sj["trajectory_reference"] = true;
  } else if (is_point_reference(spec.reference)) {
    point = make_point_reference(scene);
    sj["reference"] = point->name();
    sj["point_reference"] = true;
  } else {
    reference = make_exact_reference(scene);
    sj["reference"] = reference->name();
  }
  NormOptions no;
  no.average = spec.average;
  no.region_min = spec.region_min;
  no.region_max = spec.region_max;
  no.dimension = scene.dimension;

  json runs_json = json::array();
  std::map<std::string, std::vector<double>> errors;
  std::vector<double> resolutions;
  std::vector<double> walls;
  fs::create_directories(opt.report_dir / "profiles");
  for (const Job* r : runs) {
    json rj{{"particles", r->particles}, {"cached", r->cached}};
    if (r->failed) {
      rj["error"] = r->error;
      runs_json.push_back(rj);
      continue;
    }
    const solver::RunResult& res = r->result;
    // Planar problems are measured along their normal (in 1-D the view is the state itself).
    std::vector<double> transverse;
    const solver::ParticleTable state = planar_view(res.final_state, scene.line, &transverse);
    rj["total_particles"] = static_cast<long>(res.final_state.count);
    rj["wall_seconds"] = res.wall_seconds;
    rj["steps"] = res.steps;
    rj["time"] = res.time;
    rj["particle_updates_per_second"] = res.particle_updates_per_second;
    rj["conservation"] = {{"baryons", res.drift_baryons},
                          {"momentum", res.drift_momentum},
                          {"energy", res.drift_energy}};
    if (std::isfinite(res.drift_angular_momentum))
      rj["conservation"]["angular_momentum"] = res.drift_angular_momentum;
    if (res.summary.contains("counters")) rj["counters"] = res.summary["counters"];
    const bool is_reference_run = self && r == runs.back();
    if ((reference || point || trajectory) && !is_reference_run) {
      const ErrorNorms e = trajectory ? trajectory_errors(res.final_state, res.time, *trajectory)
                           : point    ? l1_errors_at_points(res.final_state, res.time, *point, no)
                                      : l1_errors(state, res.time, *reference, no);
      rj["L1"] = norms_json(e.l1);
      rj["L1_relative"] = norms_json(e.l1_relative);
      rj["particles_measured"] = e.particles_measured;
      rj["particles_averaged"] = e.particles_averaged;
      if (std::find(measured.begin(), measured.end(), r) != measured.end()) {
        resolutions.push_back(static_cast<double>(r->particles));
        walls.push_back(std::max(res.wall_seconds, 1e-6));
        for (const auto& [f, v] : e.l1) errors[f].push_back(v);
      }
    }
    if (is_reference_run) rj["reference_run"] = true;
    const std::string stem = scene.name + "_" + std::to_string(r->particles);
    if (trajectory) {
      rj["dt"] = res.summary.value("dt", 0.0);  // no profile: one particle
      runs_json.push_back(rj);
      // The drift of E and L is gated at the finest step of the ladder.
      if (r != runs.back()) continue;
      for (const auto& [what, limit] : spec.max_drift) {
        const double value = what == "momentum" ? res.drift_momentum : res.drift_energy;
        gate("drift of " + std::string(what == "momentum" ? "L" : "E") + " at dt/" +
                 std::to_string(r->particles),
             value, limit, value <= limit);
      }
      continue;
    } else if (point) {
      write_point_profile(opt.report_dir / "profiles" / (stem + ".csv"), res.final_state, *point,
                          res.time);
    } else {
      write_profile(opt.report_dir / "profiles" / (stem + ".csv"), state, transverse,
                    is_reference_run ? nullptr : reference.get(), res.time);
    }
    rj["profile"] = "profiles/" + stem + ".csv";
    // Plateau gates (every run with an exact reference).
    if ((reference || point) && !self) {
      for (const PlateauCheck& c : spec.plateaus) {
        if (c.at_particles != 0 && r->particles != c.at_particles) continue;
        const double dev = plateau_value(c, point ? res.final_state : state, res.time, point.get(),
                                         reference.get());
        gate(plateau_gate_name(c, r->particles, point != nullptr), std::abs(dev), c.max_relative,
             std::abs(dev) <= c.max_relative);
      }
    }
    // Front positions (shock speeds): every run with an exact reference.
    if (reference && !self) {
      json fronts = json::array();
      for (const FrontCheck& c : spec.fronts) {
        if (c.at_particles != 0 && r->particles != c.at_particles) continue;
        const FrontVerdict f = check_front(c, state, res.time, *reference, r->particles);
        fronts.push_back(f.entry);
        gate(f.gate_name, f.offset, c.max_offset, f.offset <= c.max_offset);
      }
      if (!fronts.empty()) rj["fronts"] = fronts;
    }
    // Counters with a bound (floors touched, rejected steps, ...).
    for (const auto& [counter, limit] : spec.max_counters) {
      const long value =
          res.summary.contains("counters") && res.summary["counters"].contains(counter)
              ? res.summary["counters"][counter].get<long>()
              : 0;
      gate(counter + " at N=" + std::to_string(r->particles), static_cast<double>(value),
           static_cast<double>(limit), value <= limit);
    }
    // Conservation gates (every run).
    for (const auto& [what, limit] : spec.max_drift) {
      const double value = what == "baryons"            ? res.drift_baryons
                           : what == "momentum"         ? res.drift_momentum
                           : what == "angular_momentum" ? res.drift_angular_momentum
                                                        : res.drift_energy;
      // NaN (not measured) fails the gate.
      gate("drift of " + what + " at N=" + std::to_string(r->particles), value, limit,
           value <= limit);
    }
    runs_json.push_back(rj);
  }
  sj["runs"] = runs_json;
  if (reference && !self && !runs.empty() && !runs.back()->failed) {
    write_reference_profile(opt.report_dir / "profiles" / (scene.name + "_reference.csv"),
                            *reference, scene.line.min, scene.line.max, runs.back()->result.time);
    sj["reference_profile"] = "profiles/" + scene.name + "_reference.csv";
  }

  // Orders over the measured ladder.
  json order = json::object();
  json pairwise = json::object();
  if (resolutions.size() >= 2 && !any_failed) {
    for (const auto& [f, e] : errors) {
      order[f] = fitted_order(resolutions, e);
      pairwise[f] = pairwise_orders(resolutions, e);
    }
  }
  sj["order"] = order;
  sj["pairwise_order"] = pairwise;
  // Wall time to reach the scene's target errors (one core per run).
  sj["time_to_error"] = resolutions.size() >= 2 && !any_failed
                            ? times_to_error_json(spec.time_to_error, resolutions, walls, errors)
                            : json::object();

  // Verification gates: L1 bounds at named resolutions, minimum orders.
  for (const L1Bound& b : spec.max_l1) {
    const auto it = std::find_if(runs_json.begin(), runs_json.end(),
                                 [&](const json& rj) { return rj["particles"] == b.particles; });
    if (it == runs_json.end() || !it->contains("L1")) continue;  // resolution not in this tier
    for (const auto& [f, limit] : b.max) {
      const double value = (*it)["L1"][f].get<double>();
      gate("L1(" + f + ") at N=" + std::to_string(b.particles), value, limit, value <= limit);
    }
  }
  if (resolutions.size() >= 3 && !any_failed) {
    for (const auto& [f, limit] : spec.min_order) {
      const double value = order[f].get<double>();
      gate("order(" + f + ")", value, limit, value >= limit);
    }
  }

  // Regression against the blessed baseline.
  json regression = json::array();
  bool regression_pass = true;
  // Norms are blessed per tier: a self-convergence reference differs between ladders.
  const json* base = baseline.contains(scene.name) && baseline[scene.name].contains(opt.tier)
                         ? &baseline[scene.name][opt.tier]
                         : nullptr;
  for (const json& rj : runs_json) {
    if (!rj.contains("L1")) continue;
    const std::string n = std::to_string(rj["particles"].get<long>());
    if (opt.bless) new_baseline[scene.name][opt.tier][n] = rj["L1"];
    if (!base || !base->contains(n)) {
      regression.push_back({{"particles", rj["particles"]}, {"status", "no baseline"}});
      continue;
    }
    for (const auto& [f, old_value] : (*base)[n].items()) {
      if (!rj["L1"].contains(f)) continue;
      const double now = rj["L1"][f].get<double>();
      const double was = old_value.get<double>();
      const bool pass =
          spec.bit_stable ? now == was : now <= was * (1.0 + spec.regression_tolerance) + 1e-300;
      regression.push_back({{"particles", rj["particles"]},
                            {"field", f},
                            {"baseline", was},
                            {"value", now},
                            {"tolerance", spec.bit_stable ? 0.0 : spec.regression_tolerance},
                            {"pass", pass}});
      if (!pass && !opt.bless) {
        regression_pass = false;
        std::ostringstream msg;
        msg << scene.name << ": regression of L1(" << f << ") at N=" << n << ": " << now
            << " (baseline " << was << ", tolerance "
            << (spec.bit_stable ? 0.0 : spec.regression_tolerance) << ")";
        failures.push_back(msg.str());
      }
    }
  }
  sj["regression"] = regression;
  sj["regression_pass"] = regression_pass;
  bool verification_pass = !any_failed;
  for (const json& g : gates) {
    verification_pass =
        verification_pass && (g["pass"].get<bool>() || g.contains("expected_failure"));
  }
  if (!spec.expect_failure.empty()) {
    sj["expect_failure"] = spec.expect_failure;
    if (expected_failure_seen) {
      std::cerr << scene.name << ": fails as expected (gates '" << spec.expect_failure << "...')\n";
    } else {
      verification_pass = false;
      failures.push_back(scene.name + ": expected the gate '" + spec.expect_failure +
                         "' to fail (the scene lies beyond the stability limit), but it passed");
    }
  }
  sj["gates"] = gates;
  sj["verification_pass"] = verification_pass;
  sj["pass"] = verification_pass && regression_pass;
  return sj;
}

}  // namespace relsph::verification::detail

// relsph score (score.hpp): another code's 1-D output against a scene's reference and gates
// (the files are read by score_input.cpp).
#include "relsph/verification/score.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <limits>
#include <memory>
#include <nlohmann/json.hpp>
#include <numeric>
#include <set>
#include <sstream>
#include <thread>

#include "relsph/exact/eos.hpp"
#include "relsph/solver/errors.hpp"
#include "relsph/verification/gate_checks.hpp"
#include "relsph/verification/harness.hpp"
#include "relsph/verification/norms.hpp"
#include "relsph/verification/profiles.hpp"
#include "relsph/verification/reference.hpp"
#include "relsph/verification/verify_spec.hpp"
#include "score_internal.hpp"

namespace relsph::verification {

namespace fs = std::filesystem;
using nlohmann::json;
using score_detail::number_text;
using solver::InputError;

namespace {

std::string safe_name(const std::string& s) {
  std::string out;
  for (char c : s)
    out += (std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_') ? c : '_';
  return out.empty() ? "external" : out;
}

}  // namespace

int run_score(const ScoreOptions& o) {
  const auto t_start = std::chrono::steady_clock::now();
  const solver::Scene scene = solver::load_scene(o.scene_file);
  if (scene.dimension != 1) {
    throw InputError(scene.origin + ": key 'physics.dimension' = " +
                     std::to_string(scene.dimension) + ": relsph score takes 1-D scenes only");
  }
  const VerifySpec spec = read_verify_spec(scene);
  if (o.inputs.empty()) throw InputError("--input: no files given");
  for (std::size_t j = 0; j < o.inputs.size(); ++j) {
    for (std::size_t i = 0; i < j; ++i) {
      std::error_code e1, e2;
      const fs::path a = fs::weakly_canonical(o.inputs[i], e1);
      const fs::path b = fs::weakly_canonical(o.inputs[j], e2);
      if (o.inputs[i] == o.inputs[j] || (!e1 && !e2 && a == b)) {
        throw InputError(o.inputs[j].string() + ": given twice (--input)");
      }
    }
  }
  if (!o.wall_seconds.empty() && o.wall_seconds.size() != o.inputs.size()) {
    throw InputError("--wall-seconds: " + std::to_string(o.wall_seconds.size()) + " values for " +
                     std::to_string(o.inputs.size()) + " input files");
  }
  for (double w : o.wall_seconds) {
    if (!(w > 0.0)) throw InputError("--wall-seconds: " + number_text(w) + " must be > 0");
  }
  if (o.times.size() > 1 && o.times.size() != o.inputs.size()) {
    throw InputError("--time: " + std::to_string(o.times.size()) + " values for " +
                     std::to_string(o.inputs.size()) + " input files (give one, or one per file)");
  }
  for (double t : o.times) {
    if (!(t >= 0.0)) throw InputError("--time: " + number_text(t) + " must be >= 0");
  }
  const std::string average =
      o.average.empty() ? (o.read.kind == "grid" ? "cell" : spec.average) : o.average;
  if (average != "auto" && average != "point" && average != "cell") {
    throw InputError("--average: must be auto, point or cell, got '" + average + "'");
  }

  struct Input {
    ExternalData data;
    std::string given;
    double wall = 0.0;
    double time = 0.0;
  };
  std::vector<Input> inputs;
  for (std::size_t i = 0; i < o.inputs.size(); ++i) {
    Input in{read_external(o.inputs[i], scene, o.read), o.inputs[i].string(),
             o.wall_seconds.empty() ? 0.0 : o.wall_seconds[i],
             o.times.empty()       ? scene.t_end
             : o.times.size() == 1 ? o.times[0]
                                   : o.times[i]};
    inputs.push_back(std::move(in));
  }
  std::stable_sort(inputs.begin(), inputs.end(), [](const Input& a, const Input& b) {
    return a.data.resolution < b.data.resolution;
  });
  for (std::size_t i = 1; i < inputs.size(); ++i) {
    if (inputs[i].data.resolution == inputs[i - 1].data.resolution) {
      throw InputError(inputs[i].given + ": the same resolution (" +
                       std::to_string(inputs[i].data.resolution) + " rows) as " +
                       inputs[i - 1].given + "; give one file per resolution");
    }
  }
  const bool self = spec.reference == "self";
  if (self && inputs.size() < 2) {
    throw InputError(
        scene.origin +
        ": key 'verify.reference' = \"self\": self-convergence needs at least two input files");
  }
  std::unique_ptr<Reference> reference =
      self ? std::unique_ptr<Reference>(
                 std::make_unique<SampledRunReference>(inputs.back().data.state))
           : make_exact_reference(scene);

  // relsph's own ladder of the scene, from a relsph verify report.
  const json relsph_entry =
      o.relsph_report.empty() ? json() : score_detail::relsph_ladder(o.relsph_report, scene);

  // ---- evaluation (nothing is written before it completes) -----------------------------------
  NormOptions no;
  no.average = average;
  no.region_min = spec.region_min;
  no.region_max = spec.region_max;
  no.dimension = 1;
  json gates = json::array();
  std::vector<std::string> failures;
  bool expected_failure_seen = false;
  const auto gate = [&](const std::string& name, double value, double limit, bool pass) {
    json g{{"name", name}, {"value", value}, {"limit", limit}, {"pass", pass}};
    const bool expected = !spec.expect_failure.empty() && name.rfind(spec.expect_failure, 0) == 0;
    if (!pass && expected) {
      g["expected_failure"] = true;
      expected_failure_seen = true;
    } else if (!pass) {
      std::ostringstream f;
      f << o.label << " on " << scene.name << ": " << name << " = " << value << " (limit " << limit
        << ")";
      failures.push_back(f.str());
    }
    gates.push_back(g);
  };
  const std::string stem_base = safe_name(o.label) + "_" + scene.name + "_";
  json runs = json::array();
  std::vector<double> resolutions;
  std::vector<double> walls;
  std::map<std::string, std::vector<double>> errors;
  for (std::size_t k = 0; k < inputs.size(); ++k) {
    const Input& in = inputs[k];
    const solver::ParticleTable& state = in.data.state;
    json rj{{"resolution", in.data.resolution},
            {"particles", in.data.resolution},
            {"file", in.given},
            {"rows", in.data.resolution},
            {"time", in.time},
            {"profile", "profiles/" + stem_base + std::to_string(in.data.resolution) + ".csv"}};
    if (!o.wall_seconds.empty()) rj["wall_seconds"] = in.wall;
    const bool is_reference_run = self && k + 1 == inputs.size();
    if (is_reference_run) {
      rj["reference_run"] = true;
    } else {
      ErrorNorms e;
      try {
        e = l1_errors(state, in.data.weights, in.time, *reference, no);
      } catch (const InputError& err) {
        throw InputError(in.given + ": " + err.what());
      }
      rj["L1"] = norms_json(e.l1);
      rj["L1_relative"] = norms_json(e.l1_relative);
      rj["particles_measured"] = e.particles_measured;
      rj["particles_averaged"] = e.particles_averaged;
      resolutions.push_back(static_cast<double>(in.data.resolution));
      walls.push_back(std::max(in.wall, 1e-6));
      for (const auto& [f, v] : e.l1) errors[f].push_back(v);
    }
    if (o.gates && !self) {
      for (const PlateauCheck& c : spec.plateaus) {
        if (c.at_particles != 0 && in.data.resolution != c.at_particles) continue;
        const double dev = plateau_value(c, state, in.time, nullptr, reference.get());
        gate(plateau_gate_name(c, in.data.resolution), std::abs(dev), c.max_relative,
             std::abs(dev) <= c.max_relative);
      }
      json fronts = json::array();
      for (const FrontCheck& c : spec.fronts) {
        if (c.at_particles != 0 && in.data.resolution != c.at_particles) continue;
        const FrontVerdict f = check_front(c, state, in.time, *reference, in.data.resolution);
        fronts.push_back(f.entry);
        gate(f.gate_name, f.offset, c.max_offset, f.offset <= c.max_offset);
      }
      if (!fronts.empty()) rj["fronts"] = fronts;
    }
    runs.push_back(rj);
  }
  json order = json::object();
  json pairwise = json::object();
  if (resolutions.size() >= 2) {
    for (const auto& [f, e] : errors) {
      order[f] = fitted_order(resolutions, e);
      pairwise[f] = pairwise_orders(resolutions, e);
    }
  }
  const json tte = resolutions.size() >= 2 && !o.wall_seconds.empty()
                       ? times_to_error_json(spec.time_to_error, resolutions, walls, errors)
                       : json::object();
  json not_applicable = json::array();
  if (o.gates) {
    for (const L1Bound& b : spec.max_l1) {
      const auto it = std::find_if(runs.begin(), runs.end(),
                                   [&](const json& r) { return r["resolution"] == b.particles; });
      if (it == runs.end() || !it->contains("L1")) continue;  // no file at this resolution
      for (const auto& [f, limit] : b.max) {
        const double value = (*it)["L1"][f].get<double>();
        gate("L1(" + f + ") at N=" + std::to_string(b.particles), value, limit, value <= limit);
      }
    }
    if (resolutions.size() >= 3) {
      for (const auto& [f, limit] : spec.min_order) {
        const double value = order[f].get<double>();
        gate("order(" + f + ")", value, limit, value >= limit);
      }
    }
    // What files of another code cannot show: conservation and relsph's run counters.
    for (const auto& [what, limit] : spec.max_drift) not_applicable.push_back("drift of " + what);
    for (const auto& [counter, limit] : spec.max_counters) not_applicable.push_back(counter);
    if (!spec.expect_failure.empty() && !expected_failure_seen) {
      failures.push_back(o.label + " on " + scene.name + ": expected the gate '" +
                         spec.expect_failure +
                         "' to fail (the scene lies beyond a stability limit), but it passed");
    }
  }
  const bool pass = failures.empty();

  json ext;
  ext["label"] = o.label;
  ext["kind"] = o.read.kind;
  ext["scene"] = scene.name;
  ext["scene_file"] = scene.origin;
  ext["scene_hash"] = fnv1a_hex(scene.text);
  ext["description"] = scene.description;
  ext["source"] = scene.source;
  ext["notes"] = spec.notes;
  ext["reference"] = self ? "self-convergence against the finest file (" +
                                std::to_string(inputs.back().data.resolution) + " rows)"
                          : reference->name();
  ext["fields"] = spec.fields;
  ext["domain"] = {scene.line.min, scene.line.max};
  ext["dimension"] = 1;
  if (const toml::array* z = scene.table()["verify"]["zoom"].as_array(); z && z->size() == 2) {
    ext["zoom"] = {z->at(0).value<double>().value(), z->at(1).value<double>().value()};
  }
  ext["average"] = average;
  ext["columns"] = o.read.columns;
  ext["x_shift"] = o.read.x_shift;
  ext["x_scale"] = o.read.x_scale;
  ext["resolutions"] = json::array();
  for (const Input& in : inputs) ext["resolutions"].push_back(in.data.resolution);
  ext["runs"] = runs;
  ext["order"] = order;
  ext["pairwise_order"] = pairwise;
  ext["time_to_error"] = tte;
  ext["gates_applied"] = o.gates;
  ext["gates"] = gates;
  ext["gates_not_applicable"] = not_applicable;
  if (!self) ext["reference_profile"] = "profiles/" + stem_base + "reference.csv";
  if (!relsph_entry.is_null()) ext["relsph"] = relsph_entry;
  ext["verification_pass"] = pass;
  ext["pass"] = pass;

  json metrics;
  metrics["tool"] = "relsph score";
  metrics["tier"] = "score";
#ifdef RELSPH_BUILD_TYPE
  metrics["build_type"] = RELSPH_BUILD_TYPE;
#else
  metrics["build_type"] = "unknown";
#endif
  metrics["binary"] = binary_hash();
  metrics["cores"] = std::thread::hardware_concurrency();
  metrics["jobs"] = 1;
  metrics["scenes"] = json::object();
  metrics["external"] = ext;
  metrics["pass"] = pass;
  metrics["failures"] = failures;

  // ---- output -------------------------------------------------------------------------------
  for (const Input& in : inputs) {
    const bool is_reference_run = self && &in == &inputs.back();
    write_profile(
        o.report_dir / "profiles" / (stem_base + std::to_string(in.data.resolution) + ".csv"),
        in.data.state, {}, is_reference_run ? nullptr : reference.get(), in.time);
  }
  if (!self) {
    write_reference_profile(o.report_dir / "profiles" / (stem_base + "reference.csv"), *reference,
                            scene.line.min, scene.line.max, inputs.back().time);
  }
  metrics["wall_seconds"] =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();
  write_text_atomically(o.report_dir / "metrics.json", metrics.dump(2) + "\n");

  // A summary on stdout: the scored ladder, and relsph's beside it.
  std::cout << "relsph score: " << o.label << " on " << scene.name << " (" << o.read.kind << ", "
            << average << " reference averages; " << ext["reference"].get<std::string>() << ")\n";
  std::cout << "  resolution          L1(N)          L1(n)          L1(v)          L1(P)  file\n";
  for (const json& r : runs) {
    std::cout << "  " << std::setw(10) << r["resolution"].get<long>();
    for (const auto& f : all_fields()) {
      std::ostringstream cell;
      if (r.contains("L1"))
        cell << std::setprecision(6) << r["L1"][f].get<double>();
      else
        cell << "(reference)";
      std::cout << std::setw(15) << cell.str();
    }
    std::cout << "  " << r["file"].get<std::string>() << '\n';
  }
  if (!order.empty()) {
    std::cout << "  order     ";
    for (const auto& f : all_fields()) {
      std::ostringstream cell;
      cell << std::fixed << std::setprecision(3) << order[f].get<double>();
      std::cout << std::setw(15) << cell.str();
    }
    std::cout << '\n';
  }
  if (!relsph_entry.is_null()) {
    std::cout << "  relsph (" << o.relsph_report.string() << "):\n";
    for (const json& r : relsph_entry["runs"]) {
      std::cout << "  " << std::setw(10) << r["particles"].get<long>();
      for (const auto& f : all_fields()) {
        std::ostringstream cell;
        cell << std::setprecision(6) << r["L1"].value(f, std::nan(""));
        std::cout << std::setw(15) << cell.str();
      }
      std::cout << '\n';
    }
  }

  if (o.report && !o.report_script.empty()) {
    const std::string cmd = "'" + o.python.string() + "' '" + o.report_script.string() + "' '" +
                            o.report_dir.string() + "'";
    if (std::system(cmd.c_str()) != 0) {
      std::cerr << "relsph score: the report script failed: " << cmd << '\n';
      return 1;
    }
  }
  for (const auto& f : failures) std::cerr << "FAILED " << f << '\n';
  std::cerr << "relsph score: " << inputs.size() << " file(s) of " << o.label << " on "
            << scene.name << ", "
            << (o.gates ? (pass ? "all gates passed"
                                : std::to_string(failures.size()) + " gate(s) failed")
                        : "gates not applied (--gates)")
            << "; report in " << o.report_dir.string() << '\n';
  return o.gates && !pass ? 1 : 0;
}

}  // namespace relsph::verification

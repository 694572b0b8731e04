// relsph score (score.hpp): another code's 1-D output against a scene's reference and gates.
#include "relsph/verification/score.hpp"

#include <hdf5.h>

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

namespace relsph::verification {

namespace fs = std::filesystem;
using nlohmann::json;
using solver::InputError;

const std::vector<std::string>& score_column_names() {
  static const std::vector<std::string> names{"x", "rho", "p",      "vx",   "vt",
                                              "W", "N",   "volume", "mass", "frozen"};
  return names;
}

namespace {

std::string trim(const std::string& s) {
  const auto a = s.find_first_not_of(" \t\r\"");
  if (a == std::string::npos) return "";
  const auto b = s.find_last_not_of(" \t\r\"");
  return s.substr(a, b - a + 1);
}

std::string number_text(double x) {
  std::ostringstream s;
  s << std::setprecision(17) << x;
  return s.str();
}

// The mapped columns of a file, one value per row, and where each row came from.
struct RawTable {
  std::map<std::string, std::vector<double>> values;  // relsph name -> values
  std::vector<std::string> where;                     // "FILE:LINE" or "FILE: row i"
};

// One value; `where` and `what` name the row and the column in the message.
double parse_value(const std::string& token, const std::string& where, const std::string& what) {
  const std::string t = trim(token);
  char* end = nullptr;
  const double v = std::strtod(t.c_str(), &end);
  if (t.empty() || end != t.c_str() + t.size()) {
    throw InputError(where + ": " + what + " = '" + t + "' is not a number");
  }
  return v;
}

RawTable read_csv(const fs::path& file, const std::map<std::string, std::string>& columns) {
  std::ifstream in(file);
  if (!in) throw InputError(file.string() + ": cannot read the file");
  RawTable t;
  std::vector<std::string> header;
  std::map<std::string, std::size_t> index;  // relsph name -> column index
  std::string line;
  long line_number = 0;
  while (std::getline(in, line)) {
    ++line_number;
    const std::string stripped = trim(line);
    if (stripped.empty() || stripped[0] == '#') continue;
    std::vector<std::string> tokens;
    std::stringstream ss(line);
    for (std::string item; std::getline(ss, item, ',');) tokens.push_back(item);
    if (!line.empty() && line.back() == ',') tokens.emplace_back();
    if (header.empty()) {
      for (const auto& tok : tokens) header.push_back(trim(tok));
      std::string known;
      for (const auto& h : header) known += (known.empty() ? "" : ", ") + h;
      for (const auto& [name, column] : columns) {
        const long count = std::count(header.begin(), header.end(), column);
        if (count == 0) {
          throw InputError(file.string() + ": no column '" + column + "' (--columns " + name + "=" +
                           column + "); the header has: " + known);
        }
        if (count > 1) {
          throw InputError(file.string() + ": column '" + column + "' (--columns " + name + "=" +
                           column + ") appears " + std::to_string(count) + " times in the header");
        }
        index[name] = static_cast<std::size_t>(std::find(header.begin(), header.end(), column) -
                                               header.begin());
      }
      continue;
    }
    const std::string where = file.string() + ":" + std::to_string(line_number);
    if (tokens.size() != header.size()) {
      throw InputError(where + ": " + std::to_string(tokens.size()) + " values, the header has " +
                       std::to_string(header.size()) + " columns");
    }
    for (const auto& [name, k] : index) {
      t.values[name].push_back(
          parse_value(tokens[k], where, "column '" + header[k] + "' (" + name + ")"));
    }
    t.where.push_back(where);
  }
  if (header.empty()) throw InputError(file.string() + ": no header line (a CSV file needs one)");
  return t;
}

struct H5Handle {
  hid_t id;
  herr_t (*close)(hid_t);
  ~H5Handle() {
    if (id >= 0) close(id);
  }
};

RawTable read_hdf5(const fs::path& file, const std::map<std::string, std::string>& columns) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  H5Handle f{H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose};
  if (f.id < 0) throw InputError(file.string() + ": cannot open the HDF5 file");
  RawTable t;
  std::size_t rows = 0;
  std::string first;
  for (const auto& [name, path] : columns) {
    const std::string what = "dataset '" + path + "' (--columns " + name + "=" + path + ")";
    H5Handle set{H5Dopen2(f.id, path.c_str(), H5P_DEFAULT), H5Dclose};
    if (set.id < 0) throw InputError(file.string() + ": no " + what);
    H5Handle space{H5Dget_space(set.id), H5Sclose};
    const int rank = H5Sget_simple_extent_ndims(space.id);
    hsize_t dims[2] = {0, 0};
    if (rank < 1 || rank > 2)
      throw InputError(file.string() + ": " + what + " has rank " + std::to_string(rank) +
                       ", not 1");
    H5Sget_simple_extent_dims(space.id, dims, nullptr);
    if (rank == 2 && dims[1] != 1) {
      throw InputError(file.string() + ": " + what + " has shape " + std::to_string(dims[0]) +
                       " x " + std::to_string(dims[1]) +
                       ": relsph score reads one value per row (1-D scenes)");
    }
    std::vector<double> v(dims[0]);
    if (dims[0] > 0 &&
        H5Dread(set.id, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()) < 0) {
      throw InputError(file.string() + ": cannot read " + what + " as numbers");
    }
    if (first.empty()) {
      rows = v.size();
      first = what;
    } else if (v.size() != rows) {
      throw InputError(file.string() + ": " + what + " has " + std::to_string(v.size()) +
                       " rows, " + first + " " + std::to_string(rows));
    }
    t.values[name] = std::move(v);
  }
  for (std::size_t i = 0; i < rows; ++i)
    t.where.push_back(file.string() + ": row " + std::to_string(i));
  return t;
}

bool is_hdf5(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  char sig[8] = {};
  in.read(sig, 8);
  return in.gcount() == 8 && std::string(sig, 8) == std::string("\x89HDF\r\n\x1a\n", 8);
}

std::string safe_name(const std::string& s) {
  std::string out;
  for (char c : s)
    out += (std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_') ? c : '_';
  return out.empty() ? "external" : out;
}

std::string read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream buf;
  buf << in.rdbuf();
  return buf.str();
}

}  // namespace

std::map<std::string, std::string> parse_columns(const std::string& text) {
  std::map<std::string, std::string> out;
  std::stringstream ss(text);
  for (std::string item; std::getline(ss, item, ',');) {
    const auto eq = item.find('=');
    const std::string name = trim(item.substr(0, eq));
    const std::string column = eq == std::string::npos ? "" : trim(item.substr(eq + 1));
    if (eq == std::string::npos || name.empty() || column.empty()) {
      throw InputError("--columns: '" + item + "' is not NAME=COLUMN");
    }
    const auto& names = score_column_names();
    if (std::find(names.begin(), names.end(), name) == names.end()) {
      std::string known;
      for (const auto& n : names) known += (known.empty() ? "" : ", ") + n;
      throw InputError("--columns: unknown name '" + name + "' (known: " + known + ")");
    }
    if (out.count(name))
      throw InputError("--columns: '" + name + "' is mapped twice ('" + out[name] + "', '" +
                       column + "')");
    out[name] = column;
  }
  for (const char* required : {"x", "rho", "p", "vx"}) {
    if (!out.count(required)) {
      throw InputError(std::string("--columns: '") + required +
                       "' is required (x, rho, p, vx; optional vt, W, N, volume, mass, frozen)");
    }
  }
  return out;
}

ExternalData read_external(const fs::path& file, const solver::Scene& scene,
                           const ExternalReadOptions& o) {
  if (o.kind != "grid" && o.kind != "particles") {
    throw InputError("--kind: must be grid or particles, got '" + o.kind + "'");
  }
  if (!(o.x_scale > 0.0) || !std::isfinite(o.x_scale)) {
    throw InputError("--x-scale: must be a finite number > 0, got " + number_text(o.x_scale));
  }
  if (!std::isfinite(o.x_shift)) throw InputError("--x-shift: must be finite");
  if (o.kind == "grid" && o.columns.count("mass")) {
    throw InputError(
        "--columns mass=...: a mass column needs --kind particles (grid weights are cell widths)");
  }
  if (o.kind == "particles" && !o.columns.count("volume") && !o.columns.count("mass")) {
    throw InputError(
        "--kind particles: map a volume column or a mass column (--columns ...,volume=COL or "
        "mass=COL)");
  }
  if (!fs::is_regular_file(file)) throw InputError(file.string() + ": no such file");
  RawTable raw = is_hdf5(file) ? read_hdf5(file, o.columns) : read_csv(file, o.columns);
  const std::size_t n = raw.where.size();
  if (n < 2)
    throw InputError(file.string() + ": " + std::to_string(n) + " rows; at least 2 are needed");
  // NaN rows (and infinite values) first: every other check assumes numbers.
  for (std::size_t i = 0; i < n; ++i) {
    for (const auto& [name, v] : raw.values) {
      if (std::isnan(v[i])) throw InputError(raw.where[i] + ": " + name + " is NaN (a NaN row)");
      if (!std::isfinite(v[i])) throw InputError(raw.where[i] + ": " + name + " is infinite");
    }
  }
  const auto col = [&](const std::string& name) -> const std::vector<double>* {
    const auto it = raw.values.find(name);
    return it == raw.values.end() ? nullptr : &it->second;
  };
  const std::vector<double>& x_file = raw.values.at("x");
  const std::vector<double>* vt_col = col("vt");
  const std::vector<double>* w_col = col("W");
  const std::vector<double>* n_col = col("N");
  const std::vector<double>* frozen_col = col("frozen");
  const std::vector<double>* volume_col = col("volume");
  const double lo = scene.line.min;
  const double hi = scene.line.max;
  const double slack = 1e-12 * (hi - lo);
  std::vector<double> x(n);
  for (std::size_t i = 0; i < n; ++i) {
    x[i] = o.x_scale * x_file[i] + o.x_shift;
    if (x[i] < lo - slack || x[i] > hi + slack) {
      throw InputError(raw.where[i] + ": x = " + number_text(x_file[i]) + " lies at " +
                       number_text(x[i]) + " in the scene, outside its domain [" + number_text(lo) +
                       ", " + number_text(hi) + "] (x_scene = " + number_text(o.x_scale) + " x + " +
                       number_text(o.x_shift) + "; --x-scale, --x-shift)");
    }
    if (o.kind == "grid" && i > 0 && !(x[i] > x[i - 1])) {
      throw InputError(raw.where[i] + ": x = " + number_text(x_file[i]) +
                       " does not increase (the row before: " + number_text(x_file[i - 1]) +
                       "): grid positions must increase");
    }
  }
  ExternalData out;
  out.file = file;
  out.resolution = static_cast<long>(n);
  solver::ParticleTable& t = out.state;
  t.dimension = 1;
  t.count = n;
  t.x = x;
  t.v = raw.values.at("vx");
  t.n = raw.values.at("rho");
  t.P = raw.values.at("p");
  t.S.assign(n, 0.0);
  t.eps.assign(n, 0.0);
  t.N.resize(n);
  t.u.resize(n);
  t.frozen.assign(n, 0);
  t.id.resize(n);
  const auto eos = exact::make_eos(scene.eos, scene.gamma);
  for (std::size_t i = 0; i < n; ++i) {
    const double vx = t.v[i];
    const double vt = vt_col ? (*vt_col)[i] : 0.0;
    double w = 0.0;
    if (w_col) {
      w = (*w_col)[i];
      if (!(w >= 1.0)) throw InputError(raw.where[i] + ": W = " + number_text(w) + " is below 1");
    } else {
      const double s = (1.0 - vx) * (1.0 + vx) - vt * vt;
      if (!(s > 0.0)) {
        throw InputError(raw.where[i] + ": speed |v| >= 1 (vx = " + number_text(vx) +
                         ", vt = " + number_text(vt) + ")");
      }
      w = 1.0 / std::sqrt(s);
    }
    t.N[i] = n_col ? (*n_col)[i] : w * t.n[i];
    t.u[i] = t.n[i] > 0.0 ? eos->internal_energy(t.n[i], t.P[i]) : 0.0;
    if (frozen_col) t.frozen[i] = (*frozen_col)[i] != 0.0 ? 1 : 0;
    t.id[i] = static_cast<std::int64_t>(i);
  }
  // Weights.
  std::vector<double>& vol = out.weights.volume;
  vol.resize(n);
  if (volume_col) {
    vol = *volume_col;
  } else if (o.kind == "grid") {
    // Cell edges halfway between neighbouring centres; the outer edges mirrored about the end
    // centres and clipped to the domain (exact for a uniform grid over the domain).
    std::vector<double> edge(n + 1);
    for (std::size_t i = 1; i < n; ++i) edge[i] = 0.5 * (x[i - 1] + x[i]);
    edge[0] = std::max(lo, x[0] - (edge[1] - x[0]));
    edge[n] = std::min(hi, x[n - 1] + (x[n - 1] - edge[n - 1]));
    for (std::size_t i = 0; i < n; ++i) vol[i] = edge[i + 1] - edge[i];
    out.weights.lo.assign(edge.begin(), edge.end() - 1);
    out.weights.hi.assign(edge.begin() + 1, edge.end());
  } else {
    const std::vector<double>& mass = raw.values.at("mass");
    for (std::size_t i = 0; i < n; ++i) {
      if (!(t.N[i] > 0.0)) {
        throw InputError(raw.where[i] + ": the computing-frame density N = " + number_text(t.N[i]) +
                         " must be > 0 for the volume mass/N");
      }
      vol[i] = mass[i] / t.N[i];
    }
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (!(vol[i] > 0.0)) {
      throw InputError(raw.where[i] + ": weight (volume) " + number_text(vol[i]) + " must be > 0");
    }
  }
  t.h = vol;
  t.nu.resize(n);
  for (std::size_t i = 0; i < n; ++i) t.nu[i] = vol[i] * t.N[i];
  if (o.kind == "particles") {
    // Particles come in any order; the front and self-convergence measures want them by x.
    std::vector<std::size_t> order(n);
    std::iota(order.begin(), order.end(), std::size_t{0});
    std::stable_sort(order.begin(), order.end(),
                     [&](std::size_t a, std::size_t b) { return t.x[a] < t.x[b]; });
    const auto permute = [&](auto& v) {
      auto copy = v;
      for (std::size_t i = 0; i < n; ++i) v[i] = copy[order[i]];
    };
    permute(t.x);
    permute(t.v);
    permute(t.n);
    permute(t.P);
    permute(t.N);
    permute(t.u);
    permute(t.frozen);
    permute(t.id);
    permute(t.h);
    permute(t.nu);
    permute(vol);
  }
  return out;
}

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
  json relsph_entry;
  if (!o.relsph_report.empty()) {
    const fs::path mfile = o.relsph_report / "metrics.json";
    if (!fs::is_regular_file(mfile))
      throw InputError("--relsph-report: " + mfile.string() + ": no such file");
    json m;
    try {
      m = json::parse(read_text(mfile));
    } catch (const json::exception& e) {
      throw InputError(mfile.string() + ": not JSON (" + e.what() + ")");
    }
    if (!m.contains("scenes") || !m["scenes"].contains(scene.name)) {
      throw InputError(mfile.string() + ": key 'scenes': no scene '" + scene.name +
                       "' (run relsph verify --scenes " + scene.name + ")");
    }
    const json& sj = m["scenes"][scene.name];
    const std::string hash = fnv1a_hex(scene.text);
    if (sj.contains("scene_hash") && sj["scene_hash"].get<std::string>() != hash) {
      throw InputError(mfile.string() + ": key 'scenes." + scene.name + ".scene_hash' = " +
                       sj["scene_hash"].dump() + ": relsph verified another version of " +
                       scene.origin + " (hash " + hash + ")");
    }
    json runs = json::array();
    for (const json& r : sj.value("runs", json::array())) {
      if (!r.contains("L1")) continue;
      runs.push_back({{"particles", r["particles"]},
                      {"L1", r["L1"]},
                      {"wall_seconds", r.value("wall_seconds", 0.0)}});
    }
    relsph_entry = {{"report", o.relsph_report.string()},
                    {"tier", sj.value("tier", m.value("tier", ""))},
                    {"scene_hash_checked", sj.contains("scene_hash")},
                    {"runs", runs},
                    {"order", sj.value("order", json::object())},
                    {"pairwise_order", sj.value("pairwise_order", json::object())},
                    {"time_to_error", sj.value("time_to_error", json::object())}};
  }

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
        const double dev =
            plateau_deviation(state, in.time, *reference, c.field, c.region_min, c.region_max);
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

// relsph score (score.hpp), its input: the --columns map and another code's CSV or HDF5 file
// in the scene's coordinates, every bad value refused naming the file, row and column.
#include <hdf5.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <numeric>
#include <sstream>

#include "relsph/exact/eos.hpp"
#include "relsph/solver/errors.hpp"
#include "relsph/verification/norms.hpp"
#include "relsph/verification/score.hpp"
#include "score_internal.hpp"

namespace relsph::verification {

namespace fs = std::filesystem;
using score_detail::number_text;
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

}  // namespace relsph::verification

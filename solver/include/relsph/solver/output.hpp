#pragma once
// Run output: HDF5 particle files (one dataset per field under /particles, provenance in the
// root attributes) and the JSON run summary.
#include <cstdint>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace relsph::solver {

/// The real particles of a 1-D, 2-D or 3-D state, flattened for output (vectors are N x D,
/// row-major).
struct ParticleTable {
  int dimension = 1;
  std::size_t count = 0;
  std::vector<double> x, v, S;  // count * dimension
  std::vector<double> nu, h, N, n, P, u, eps, K;
  std::vector<std::uint8_t> frozen;
  std::vector<std::int64_t> id;
  /// Planar views only (verification): the velocity across the normal; not in the files.
  std::vector<double> vt;

  /// Calls f(name, column, is_vector) for every column, in file order (the HDF5 reader and
  /// writer and the tabulation of a ParticleSet loop over this list).
  template <class Self, class F>
  static void visit_columns(Self& t, F&& f) {
    f("x", t.x, true);
    f("v", t.v, true);
    f("S", t.S, true);
    f("nu", t.nu, false);
    f("h", t.h, false);
    f("N", t.N, false);
    f("n", t.n, false);
    f("P", t.P, false);
    f("u", t.u, false);
    f("eps", t.eps, false);
    f("K", t.K, false);
    f("frozen", t.frozen, false);
    f("id", t.id, false);
  }
  template <class F>
  void for_each_column(F&& f) {
    visit_columns(*this, f);
  }
  template <class F>
  void for_each_column(F&& f) const {
    visit_columns(*this, f);
  }
};

struct SnapshotAttributes {
  double time = 0.0;
  long steps = 0;
  std::string scene;  ///< the resolved scene TOML
  std::string scene_name;
  /// The background metric (root attribute "metric") and its parameters (root attributes
  /// "metric.<key>", e.g. "metric.spin"); flat runs have "minkowski" and none.
  std::string metric = "minkowski";
  std::vector<std::pair<std::string, double>> metric_parameters;
};

/// Writes the table to `path`; the file appears only when complete.
void write_particles_hdf5(const std::filesystem::path& path, const ParticleTable& table,
                          const SnapshotAttributes& attributes);

/// Reads a file written by write_particles_hdf5 (for tests and the harness).
ParticleTable read_particles_hdf5(const std::filesystem::path& path,
                                  SnapshotAttributes* attributes = nullptr);

}  // namespace relsph::solver

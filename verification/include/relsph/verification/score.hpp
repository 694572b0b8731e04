#pragma once
// relsph score: the harness applied to another code's output. A 1-D scene supplies the
// reference, the measured region and the gates; one file per resolution supplies the other
// code's solution at the scene's time.t_end, as cell-centred grid data or as particles. The
// errors are SPEC.md §6's volume-weighted L1 with the file's own weights:
//   grid:      V_i = the cell width: from a `volume` column (cell i is [x_i - V_i/2, x_i + V_i/2]),
//              else from the centres, with edges halfway between neighbouring centres and the
//              outer edges mirrored about the end centres, clipped to the domain (exact for a
//              uniform grid; a non-uniform grid should give its widths); the reference is
//              averaged over each cell (--average cell, the grid default);
//   particles: V_i = a `volume` column, or mass_i / N_i with N the computing-frame density
//              (an `N` column, else W rho): SPEC.md's V = nu/N for an SR-SPH code.
// Positions are mapped into the scene as x_scene = A x_file + S (A > 0).
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "relsph/solver/output.hpp"
#include "relsph/solver/scene.hpp"
#include "relsph/verification/norms.hpp"

namespace relsph::verification {

/// The names --columns maps: required x, rho (rest-frame density), p, vx; optional vt (enters
/// the Lorentz factor only), W (the Lorentz factor, exact where v is close to 1), N (the
/// computing-frame density, else W rho), volume, mass (particles: V = mass/N), frozen (non-zero:
/// declared boundary rows, not measured).
const std::vector<std::string>& score_column_names();

/// Parses "x=COL,rho=COL,..." (throws solver::InputError naming --columns and the entry).
std::map<std::string, std::string> parse_columns(const std::string& text);

struct ExternalReadOptions {
  std::map<std::string, std::string> columns;  ///< relsph name -> CSV column or HDF5 dataset path
  double x_shift = 0.0;                        ///< S
  double x_scale = 1.0;                        ///< A
  std::string kind = "grid";                   ///< grid | particles
};

/// One file of another code, in the scene's coordinates.
struct ExternalData {
  std::filesystem::path file;
  solver::ParticleTable
      state;            ///< 1-D rows sorted by x: x, v, N, n, P, u, frozen (nu = V N, h = V)
  Weights weights;      ///< V_i, and the cells [lo_i, hi_i] of a grid without widths
  long resolution = 0;  ///< rows (cells or particles)
};

/// Reads a CSV file (a header line; lines starting with '#' skipped) or an HDF5 file (each
/// column a dataset path; N or N x 1). Throws solver::InputError naming the file (and line or
/// row) for a missing or duplicated column, a value that is not a number, a NaN or infinite
/// value, a position outside the scene's domain, grid positions that do not increase, a
/// speed >= 1, or a weight <= 0.
ExternalData read_external(const std::filesystem::path& file, const solver::Scene& scene,
                           const ExternalReadOptions& options);

struct ScoreOptions {
  std::filesystem::path scene_file;
  std::vector<std::filesystem::path> inputs;  ///< one per resolution
  ExternalReadOptions read;
  std::string label = "external";       ///< the scored code's name in the report
  std::vector<double> wall_seconds;     ///< empty, or one per input
  std::vector<double> times;            ///< empty (the scene's time.t_end), one, or one per input
  std::string average;                  ///< empty: cell for grid, the scene's for particles
  bool gates = false;                   ///< apply the scene's gates; exit status 1 if one fails
  std::filesystem::path relsph_report;  ///< a relsph verify report directory: its ladder beside
  std::filesystem::path report_dir = "report_score";
  std::filesystem::path python;
  std::filesystem::path report_script;  ///< reports/make_report.py
  bool report = true;
};

/// Scores the files; writes report_dir/metrics.json ("external": the scored runs, orders,
/// gates; "external"."relsph": relsph's ladder of the same scene), the profiles and the report.
/// Returns 0, or 1 when gates were asked for and one failed. Bad input throws
/// solver::InputError before anything is written.
int run_score(const ScoreOptions& options);

}  // namespace relsph::verification

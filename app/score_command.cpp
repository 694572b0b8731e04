// relsph score SCENE.toml --input FILE [--input FILE ...] --columns
// x=COL,rho=COL,p=COL,vx=COL[,...]
//              [--x-shift S] [--x-scale A] [--kind grid|particles] [--label NAME]
//              [--wall-seconds T,...] [--time T,...] [--average auto|point|cell] [--gates]
//              [--relsph-report DIR] --report DIR [--no-report]
// The verification harness applied to another code's output (verification/score.hpp).
#include "score_command.hpp"

#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "cli_support.hpp"
#include "data_dir.hpp"
#include "relsph/solver/errors.hpp"
#include "relsph/verification/score.hpp"

namespace relsph::app {

void register_score_command(CLI::App& parent, int& exit_status) {
  auto o = std::make_shared<verification::ScoreOptions>();
  o->python = RELSPH_PYTHON;
  auto scene = std::make_shared<std::string>();
  auto inputs = std::make_shared<std::vector<std::string>>();
  auto columns = std::make_shared<std::string>();
  auto shift = std::make_shared<std::string>("0");
  auto scale = std::make_shared<std::string>("1");
  auto walls = std::make_shared<std::string>();
  auto times = std::make_shared<std::string>();
  auto relsph_report = std::make_shared<std::string>();
  auto report = std::make_shared<std::string>();
  CLI::App* cmd = parent.add_subcommand("score",
                                        "score another code's output (1-D scenes): L1 errors, "
                                        "orders, gates and the report of relsph verify, "
                                        "one file per resolution");
  cmd->footer(
      R"(Files: CSV with a header line (lines starting with # skipped), or HDF5 (--columns then
names dataset paths, each N or N x 1). --columns maps relsph's names to the file's columns: x,
rho (rest-frame density), p, vx are required; vt (enters W only), W (Lorentz factor), N
(computing-frame density, else W rho), volume, mass (particles: volume = mass/N) and frozen
(non-zero: not measured) are optional. Positions: x_scene = A x_file + S. --kind grid:
cell-centred values, weights = cell widths (a volume column, else edges halfway between the
centres: exact for uniform grids), the reference averaged over each cell, resolution = number
of cells; --kind particles: weights = volume, or mass/N. The time is the scene's time.t_end
unless --time is given. 1-D scenes only: multi-dimensional scenes are refused.)");
  cmd->add_option("scene", *scene, "the scene (reference, region, gates): a 1-D scene file")
      ->required();
  cmd->add_option("--input", *inputs, "one file per resolution (repeatable)")->required();
  cmd->add_option(
         "--columns", *columns,
         "x=COL,rho=COL,p=COL,vx=COL[,vt=COL][,W=COL][,N=COL][,volume=COL][,mass=COL][,frozen=COL]")
      ->required();
  cmd->add_option("--x-shift", *shift, "S in x_scene = A x_file + S")->capture_default_str();
  cmd->add_option("--x-scale", *scale, "A in x_scene = A x_file + S (> 0)")->capture_default_str();
  cmd->add_option("--kind", o->read.kind, "grid (cell-centred) or particles")
      ->check(CLI::IsMember({"grid", "particles"}))
      ->capture_default_str();
  cmd->add_option("--label", o->label, "the scored code's name in the report")
      ->capture_default_str();
  cmd->add_option("--wall-seconds", *walls,
                  "T,...: the wall time of each file's run, in --input order");
  cmd->add_option("--time", *times,
                  "T or T,... (one per file): the files' time (default: the scene's time.t_end)");
  cmd->add_option("--average", o->average,
                  "auto, point or cell: the reference at each row (default: cell for grid, the "
                  "scene's for particles)")
      ->check(CLI::IsMember({"auto", "point", "cell"}));
  cmd->add_flag(
      "--gates", o->gates,
      "apply the scene's gates (L1 bounds, orders, plateaus, fronts): exit 1 if one fails");
  cmd->add_option(
      "--relsph-report", *relsph_report,
      "a relsph verify report directory with this scene: relsph's ladder beside the scored one");
  cmd->add_option("--report", *report,
                  "output directory (metrics.json, report.md, report.html, figures/)")
      ->required();
  cmd->add_flag("!--no-report", o->report, "skip the figures and report pages");
  cmd->callback(
      [o, scene, inputs, columns, shift, scale, walls, times, relsph_report, report, &exit_status] {
        verification::ScoreOptions options = *o;
        if (options.report) options.report_script = find_data_dir() / "reports/make_report.py";
        options.scene_file = *scene;
        for (const auto& f : *inputs) options.inputs.emplace_back(f);
        options.read.x_shift = parse_number(*shift, "--x-shift");
        options.read.x_scale = parse_number(*scale, "--x-scale");
        if (!walls->empty()) options.wall_seconds = parse_number_list(*walls, "--wall-seconds");
        if (!times->empty()) options.times = parse_number_list(*times, "--time");
        options.relsph_report = *relsph_report;
        options.report_dir = *report;
        try {
          options.read.columns = verification::parse_columns(*columns);
          exit_status = verification::run_score(options);
        } catch (const solver::InputError& e) {
          throw UsageError(e.what());
        }
      });
}

}  // namespace relsph::app

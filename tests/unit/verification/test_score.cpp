// relsph score (verification/score.hpp) on files made here: exact cell averages of a scene's
// reference with perturbations whose L1 is known in closed form, relsph's own runs exported to
// CSV and read from their HDF5 files (the same L1 as relsph verify's, to the last bit), the gates,
// and the refusals (the message names the file; the command exits with status 2).
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iomanip>
#include <nlohmann/json.hpp>
#include <numbers>
#include <regex>
#include <sstream>

#include "relsph/solver/errors.hpp"
#include "relsph/solver/output.hpp"
#include "relsph/solver/scene.hpp"
#include "relsph/verification/harness.hpp"
#include "relsph/verification/reference.hpp"
#include "relsph/verification/score.hpp"

namespace relsph::verification {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

std::string read(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

fs::path scratch(const std::string& tag) {
  const fs::path dir =
      fs::temp_directory_path() / ("relsph_score_" + tag + "_" + std::to_string(getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

fs::path scene_file(const std::string& name) {
  return fs::path(RELSPH_SCENE_DIR) / (name + ".toml");
}

// A grid of `cells` over the scene's domain holding the reference's exact cell averages plus
// the perturbations drho(i, x), dp(i, x), dv(i, x) at cell i with centre x; also writes W (the
// reference's average Lorentz factor) so that N = W rho is the reference's N plus W drho.
void write_grid(const fs::path& file, const solver::Scene& scene, long cells,
                const std::function<double(long, double)>& drho,
                const std::function<double(long, double)>& dp,
                const std::function<double(long, double)>& dv,
                const std::string& header = "x,rho,p,vx,W") {
  const auto ref = make_exact_reference(scene);
  const double lo = scene.line.min;
  const double dx = scene.line.length() / static_cast<double>(cells);
  std::ofstream out(file);
  out << "# cell averages of " << scene.name << "\n" << header << "\n" << std::setprecision(17);
  for (long i = 0; i < cells; ++i) {
    const double xl = lo + i * dx;
    const double xr = lo + (i + 1) * dx;
    const double x = lo + (i + 0.5) * dx;
    const SampledState s = ref->average(xl, xr, scene.t_end);
    out << x << ',' << s.rho + drho(i, x) << ',' << s.p + dp(i, x) << ',' << s.vx + dv(i, x) << ','
        << s.W << '\n';
  }
}

ScoreOptions grid_options(const std::string& scene, const std::vector<fs::path>& inputs,
                          const fs::path& report) {
  ScoreOptions o;
  o.scene_file = scene_file(scene);
  o.inputs = inputs;
  o.read.columns = parse_columns("x=x,rho=rho,p=p,vx=vx,W=W");
  o.read.kind = "grid";
  o.report_dir = report;
  o.report = false;
  return o;
}

json external_runs(const fs::path& report) {
  return json::parse(read(report / "metrics.json"))["external"]["runs"];
}

double sign(long i) { return i % 2 == 0 ? 1.0 : -1.0; }
double zero(long, double) { return 0.0; }

// (1/M) sum_i |sin(2 pi k x_i)| over M cell centres x_i = (i + 1/2)/M of [0, 1), M divisible by
// 2k: each half period holds m = M/(2k) centres at angles (2j - 1) pi/(2m), and
// sum_{j=1..m} sin((2j - 1) theta) = sin^2(m theta)/sin(theta) with theta = pi/(2m) gives
// 1/sin(pi k/M) per half period, so the mean is 2k/(M sin(pi k/M)) (-> 2/pi).
double mean_abs_sine(long cells, int k) {
  return 2.0 * k /
         (static_cast<double>(cells) * std::sin(std::numbers::pi * k / static_cast<double>(cells)));
}

TEST(Score, SinusoidalAndSignPerturbationsOfTheExactCellAverages) {
  // Sine advection: smooth, N = W n with one W everywhere. The perturbations are large enough
  // that the round-off of the exact cell averages (an antiderivative's difference over the cell
  // width, ~1e-16/dx) stays below 1e-12 of them.
  const solver::Scene scene = solver::load_scene(scene_file("sine_advection"));
  const fs::path dir = scratch("closed_form");
  const double d_rho = 0.05;
  const double d_p = 0.1;
  const double d_v = 1e-3;
  std::vector<fs::path> files;
  for (long cells : {300, 600, 1200}) {
    files.push_back(dir / ("grid_" + std::to_string(cells) + ".csv"));
    write_grid(
        files.back(), scene, cells, [&](long i, double) { return d_rho * sign(i); },
        [&](long, double x) { return d_p * std::sin(2.0 * std::numbers::pi * 3.0 * x); },
        [&](long i, double) { return d_v * sign(i / 2); });
  }
  ASSERT_EQ(run_score(grid_options("sine_advection", files, dir / "report")), 0);
  const json runs = external_runs(dir / "report");
  ASSERT_EQ(runs.size(), 3u);
  const double w = 1.0 / std::sqrt((1.0 - 0.997) * (1.0 + 0.997));
  for (const json& r : runs) {
    const long cells = r["resolution"].get<long>();
    EXPECT_NEAR(r["L1"]["n"].get<double>(), d_rho, 1e-12 * d_rho) << cells;
    EXPECT_NEAR(r["L1"]["N"].get<double>(), w * d_rho, 1e-12 * w * d_rho) << cells;
    EXPECT_NEAR(r["L1"]["P"].get<double>(), d_p * mean_abs_sine(cells, 3), 1e-12 * d_p) << cells;
    EXPECT_NEAR(r["L1"]["v"].get<double>(), d_v, 1e-12 * d_v) << cells;
  }
  // The continuous limit of the sine's mean: 2/pi, approached as (pi k/M)^2/6.
  EXPECT_NEAR(mean_abs_sine(1200, 3), 2.0 / std::numbers::pi, 2.0 / std::numbers::pi * 1.1e-5);
  fs::remove_all(dir);
}

TEST(Score, CellsContainingShocksAreComparedWithTheCellAverage) {
  // The mild shock tube: a rarefaction, a contact and a shock inside cells. The file holds the
  // exact cell averages + delta (+-1): L1(n) = delta only if the score averages the reference
  // over each cell (point values would add the jumps' share).
  const solver::Scene scene = solver::load_scene(scene_file("shocktube_mild"));
  const fs::path dir = scratch("shock");
  const double d_rho = 1e-4;
  const double d_p = 1e-4;
  const fs::path file = dir / "cells_400.csv";
  write_grid(
      file, scene, 400, [&](long i, double) { return d_rho * sign(i); },
      [&](long i, double) { return d_p * sign(i / 3); }, zero);
  ASSERT_EQ(run_score(grid_options("shocktube_mild", {file}, dir / "report")), 0);
  const json r = external_runs(dir / "report")[0];
  EXPECT_NEAR(r["L1"]["n"].get<double>(), d_rho, 1e-12);
  EXPECT_NEAR(r["L1"]["P"].get<double>(), d_p, 1e-12);
  EXPECT_NEAR(r["L1"]["v"].get<double>(), 0.0, 1e-15);
  EXPECT_EQ(r["particles_measured"].get<long>(), 400);
  EXPECT_EQ(r["particles_averaged"].get<long>(), 400);
  // The same file with point values of the reference: the cells at the jumps now count.
  ScoreOptions point = grid_options("shocktube_mild", {file}, dir / "report_point");
  point.average = "point";
  ASSERT_EQ(run_score(point), 0);
  EXPECT_GT(external_runs(dir / "report_point")[0]["L1"]["n"].get<double>(), 10.0 * d_rho);
  fs::remove_all(dir);
}

TEST(Score, NonUniformGridWeightsAreTheCellWidths) {
  // Cells of width 1/300 on [0, 0.5] and 1/100 on [0.5, 1], given by their centres only. The
  // score puts the edges halfway between neighbouring centres: exact except at the change of
  // width, where the edge falls at (0.5 - 1/600 + 0.5 + 1/200)/2 = 0.5 + 1/600. The file holds
  // the reference averaged over those cells plus delta on the fine and 2 delta on the coarse
  // side, so L1(n) = delta (0.5 + 1/600) + 2 delta (0.5 - 1/600).
  const solver::Scene scene = solver::load_scene(scene_file("sine_advection"));
  const auto ref = make_exact_reference(scene);
  const fs::path dir = scratch("nonuniform");
  std::vector<double> edges;
  for (int i = 0; i <= 150; ++i) edges.push_back(i / 300.0);
  for (int i = 1; i <= 50; ++i) edges.push_back(0.5 + i / 100.0);
  std::vector<double> centres;
  for (std::size_t i = 0; i + 1 < edges.size(); ++i)
    centres.push_back(0.5 * (edges[i] + edges[i + 1]));
  // The widths relsph score derives: halfway between centres, ends mirrored.
  const std::size_t m = centres.size();
  std::vector<double> e(m + 1);
  for (std::size_t i = 1; i < m; ++i) e[i] = 0.5 * (centres[i - 1] + centres[i]);
  e[0] = std::max(0.0, centres[0] - (e[1] - centres[0]));
  e[m] = std::min(1.0, centres[m - 1] + (centres[m - 1] - e[m - 1]));
  const double delta = 1e-3;
  double weighted = 0.0;
  {
    std::ofstream out(dir / "grid.csv");
    out << "x,rho,p,vx,W\n" << std::setprecision(17);
    for (std::size_t i = 0; i < m; ++i) {
      const double d = centres[i] < 0.5 ? delta : 2.0 * delta;
      // The reference over the cell the score assumes, so that only the perturbation remains.
      const SampledState s = ref->average(e[i], e[i + 1], scene.t_end);
      out << centres[i] << ',' << s.rho + d << ',' << s.p << ',' << s.vx << ',' << s.W << '\n';
      weighted += (e[i + 1] - e[i]) * d;
    }
  }
  ASSERT_EQ(run_score(grid_options("sine_advection", {dir / "grid.csv"}, dir / "report")), 0);
  const double l1 = external_runs(dir / "report")[0]["L1"]["n"].get<double>();
  EXPECT_NEAR(l1, weighted, 1e-13);
  // Closed form of those widths: the fine cells up to the last fine centre's edge, which lies
  // halfway between the centres 0.5 - 1/600 and 0.5 + 1/200, i.e. at 0.5 + 1/600.
  const double split = 0.5 + 1.0 / 600.0;
  EXPECT_NEAR(l1, delta * split + 2.0 * delta * (1.0 - split), 1e-13);
  // With the widths given (volume=dx), the cells are the true ones: the file holds the true
  // cell averages plus the perturbation, and L1(n) = delta/2 + 2 delta/2 = 1.5 delta.
  {
    std::ofstream out(dir / "widths.csv");
    out << "x,rho,p,vx,W,dx\n" << std::setprecision(17);
    for (std::size_t i = 0; i < m; ++i) {
      const double d = centres[i] < 0.5 ? delta : 2.0 * delta;
      const SampledState s = ref->average(edges[i], edges[i + 1], scene.t_end);
      out << centres[i] << ',' << s.rho + d << ',' << s.p << ',' << s.vx << ',' << s.W << ','
          << edges[i + 1] - edges[i] << '\n';
    }
  }
  ScoreOptions widths = grid_options("sine_advection", {dir / "widths.csv"}, dir / "report_widths");
  widths.read.columns = parse_columns("x=x,rho=rho,p=p,vx=vx,W=W,volume=dx");
  ASSERT_EQ(run_score(widths), 0);
  EXPECT_NEAR(external_runs(dir / "report_widths")[0]["L1"]["n"].get<double>(), 1.5 * delta, 1e-13);
  fs::remove_all(dir);
}

// relsph verify on copies of two scenes with a one-run quick ladder; returns the report dir.
fs::path verify_one_run(const fs::path& dir,
                        const std::vector<std::pair<std::string, long>>& scenes) {
  fs::create_directories(dir / "scenes");
  for (const auto& [name, n] : scenes) {
    const std::string text =
        std::regex_replace(read(scene_file(name)), std::regex("quick = \\[[0-9, ]*\\]"),
                           "quick = [" + std::to_string(n) + "]");
    std::ofstream(dir / "scenes" / (name + ".toml")) << text;
  }
  HarnessOptions h;
  h.tier = "quick";
  h.scene_dir = dir / "scenes";
  h.report_dir = dir / "verify";
  h.report = false;
  h.progress = false;
  h.jobs = 2;
  EXPECT_EQ(run_harness(h), 0);
  return h.report_dir;
}

void expect_refused(const ScoreOptions& o, const std::vector<std::string>& parts);

TEST(Score, RelsphsOwnRunsScoreAsRelsphVerifyMeasuredThem) {
  // The mild shock tube (frozen ends, averaged cells at the jumps, graded nu) and the sine
  // advection: each run exported to CSV (17 digits: doubles round-trip) and scored as particles
  // with volumes nu/N, and its final.h5 scored directly; both give relsph verify's L1 exactly.
  const fs::path dir = scratch("own");
  const fs::path verify = verify_one_run(dir, {{"shocktube_mild", 200}, {"sine_advection", 200}});
  const json metrics = json::parse(read(verify / "metrics.json"));
  for (const std::string name : {"shocktube_mild", "sine_advection"}) {
    const json& run = metrics["scenes"][name]["runs"][0];
    const fs::path h5 = verify / "runs" / name / "200" / "final.h5";
    solver::SnapshotAttributes attrs;
    const solver::ParticleTable t = solver::read_particles_hdf5(h5, &attrs);
    const fs::path csv = dir / (name + ".csv");
    {
      std::ofstream out(csv);
      out << "# relsph run of " << name << "\nx,n,P,v,nu,N,frozen\n" << std::setprecision(17);
      for (std::size_t i = 0; i < t.count; ++i) {
        out << t.x[i] << ',' << t.n[i] << ',' << t.P[i] << ',' << t.v[i] << ',' << t.nu[i] << ','
            << t.N[i] << ',' << int(t.frozen[i]) << '\n';
      }
    }
    for (const auto& [input, columns] :
         {std::pair<fs::path, std::string>{csv, "x=x,rho=n,p=P,vx=v,mass=nu,N=N,frozen=frozen"},
          {h5,
           "x=/particles/x,rho=/particles/n,p=/particles/P,vx=/particles/v,mass=/particles/nu,N=/"
           "particles/N,"
           "frozen=/particles/frozen"}}) {
      ScoreOptions o;
      o.scene_file = dir / "scenes" / (name + ".toml");
      o.inputs = {input};
      o.read.columns = parse_columns(columns);
      o.read.kind = "particles";
      o.times = {attrs.time};
      o.report_dir = dir / ("score_" + name + "_" + input.extension().string().substr(1));
      o.report = false;
      ASSERT_EQ(run_score(o), 0);
      const json scored = external_runs(o.report_dir)[0];
      EXPECT_EQ(scored["resolution"].get<long>(), run["particles"].get<long>()) << input;
      EXPECT_EQ(scored["particles_measured"], run["particles_measured"]) << input;
      EXPECT_EQ(scored["particles_averaged"], run["particles_averaged"]) << input;
      for (const std::string f : {"N", "n", "v", "P"}) {
        EXPECT_EQ(scored["L1"][f].get<double>(), run["L1"][f].get<double>())
            << name << " " << input << " L1(" << f << ")";
      }
    }
    // --relsph-report puts relsph's own ladder beside the scored one, as verify measured it; a
    // report without the scene is refused, naming the file.
    ScoreOptions beside;
    beside.scene_file = dir / "scenes" / (name + ".toml");
    beside.inputs = {h5};
    beside.read.columns = parse_columns(
        "x=/particles/x,rho=/particles/n,p=/particles/P,vx=/particles/v,mass=/particles/nu,"
        "N=/particles/N,frozen=/particles/frozen");
    beside.read.kind = "particles";
    beside.times = {attrs.time};
    beside.report_dir = dir / ("beside_" + name);
    beside.report = false;
    beside.relsph_report = verify;
    ASSERT_EQ(run_score(beside), 0);
    const json relsph = json::parse(read(beside.report_dir / "metrics.json"))["external"]["relsph"];
    ASSERT_EQ(relsph["runs"].size(), 1u);
    EXPECT_EQ(relsph["runs"][0]["particles"], run["particles"]);
    EXPECT_EQ(relsph["runs"][0]["L1"], run["L1"]);
    EXPECT_EQ(relsph["scene_hash_checked"], true);
    ScoreOptions elsewhere = beside;
    elsewhere.report_dir = dir / ("elsewhere_" + name);
    elsewhere.relsph_report = dir / "no_report";
    expect_refused(elsewhere, {"--relsph-report", "metrics.json", "no such file"});
  }
  fs::remove_all(dir);
}

TEST(Score, GatesFailWhereTheScenesBoundsAreMissed) {
  // sine_advection bounds L1(n) <= 2.6e-5 at 400: delta = 1e-3 fails, 1e-6 passes.
  const solver::Scene scene = solver::load_scene(scene_file("sine_advection"));
  const fs::path dir = scratch("gates");
  for (const double delta : {1e-3, 1e-6}) {
    const fs::path file = dir / "grid_400.csv";
    write_grid(
        file, scene, 400, [&](long i, double) { return delta * sign(i); }, zero, zero);
    ScoreOptions o = grid_options("sine_advection", {file}, dir / "report");
    o.gates = true;
    const int status = run_score(o);
    const json m = json::parse(read(dir / "report" / "metrics.json"));
    bool named = false;
    for (const json& g : m["external"]["gates"]) {
      if (g["name"] == "L1(n) at N=400") {
        named = true;
        EXPECT_EQ(g["pass"].get<bool>(), delta < 1e-5);
        EXPECT_DOUBLE_EQ(g["limit"].get<double>(), 2.6e-5);
      }
    }
    EXPECT_TRUE(named);
    EXPECT_EQ(status, delta < 1e-5 ? 0 : 1);
    EXPECT_EQ(m["pass"].get<bool>(), delta < 1e-5);
    // Conservation cannot be read from another code's files: listed, not gated.
    EXPECT_EQ(m["external"]["gates_not_applicable"].size(), 2u);
  }
  fs::remove_all(dir);
}

// Expects run_score to refuse with a message containing every `parts`, writing nothing.
void expect_refused(const ScoreOptions& o, const std::vector<std::string>& parts) {
  try {
    run_score(o);
    ADD_FAILURE() << "not refused; expected: " << parts.front();
  } catch (const solver::InputError& e) {
    for (const auto& p : parts)
      EXPECT_NE(std::string(e.what()).find(p), std::string::npos) << e.what() << " / " << p;
  }
  EXPECT_FALSE(fs::exists(o.report_dir)) << "output written despite the refusal";
}

TEST(Score, BadFilesAreRefusedNamingTheFile) {
  const solver::Scene scene = solver::load_scene(scene_file("shocktube_mild"));
  const fs::path dir = scratch("refusals");
  const fs::path good = dir / "good.csv";
  write_grid(good, scene, 100, zero, zero, zero);
  const fs::path good2 = dir / "good2.csv";
  write_grid(good2, scene, 200, zero, zero, zero);
  const auto with = [&](const std::vector<fs::path>& inputs) {
    return grid_options("shocktube_mild", inputs, dir / "out");
  };
  // Positions that the shift moves out of the domain [0, 1].
  ScoreOptions shifted = with({good});
  shifted.read.x_shift = 0.01;
  expect_refused(shifted, {good.string() + ":", "outside its domain"});
  // A missing column, a duplicated column.
  ScoreOptions missing = with({good});
  missing.read.columns = parse_columns("x=x,rho=density,p=p,vx=vx");
  expect_refused(missing, {good.string(), "no column 'density'"});
  const fs::path dup = dir / "dup.csv";
  write_grid(dup, scene, 100, zero, zero, zero, "x,rho,p,rho,W");
  expect_refused(with({dup}), {dup.string(), "'rho'", "appears 2 times"});
  // Non-monotone grid positions: two rows swapped.
  std::string text = read(good);
  std::vector<std::string> lines;
  std::stringstream ss(text);
  for (std::string l; std::getline(ss, l);) lines.push_back(l);
  std::swap(lines[10], lines[11]);
  const fs::path swapped = dir / "swapped.csv";
  {
    std::ofstream out(swapped);
    for (const auto& l : lines) out << l << '\n';
  }
  expect_refused(with({swapped}), {swapped.string() + ":12", "does not increase"});
  // A NaN row.
  lines = {};
  std::stringstream ss2(text);
  for (std::string l; std::getline(ss2, l);) lines.push_back(l);
  lines[20] = std::regex_replace(lines[20], std::regex(",[^,]*,"), ",nan,",
                                 std::regex_constants::format_first_only);
  const fs::path nan_file = dir / "nan.csv";
  {
    std::ofstream out(nan_file);
    for (const auto& l : lines) out << l << '\n';
  }
  expect_refused(with({nan_file}), {nan_file.string() + ":21", "rho is NaN"});
  // One file given twice (also under another spelling of its path), two files of one resolution.
  expect_refused(with({good, good2, good}), {good.string(), "given twice"});
  expect_refused(with({good, dir / "." / "good.csv"}), {"good.csv", "given twice"});
  const fs::path copy = dir / "copy.csv";
  fs::copy_file(good, copy);
  expect_refused(with({good, copy}), {copy.string(), "same resolution (100 rows)", good.string()});
  // A 2-D scene.
  ScoreOptions multi = with({good});
  multi.scene_file = scene_file("sine_advection_2d");
  expect_refused(multi, {"sine_advection_2d.toml", "1-D scenes only"});
  // Columns: a required name missing, a name mapped twice, particles without weights.
  EXPECT_THROW(parse_columns("x=x,rho=rho,p=p"), solver::InputError);
  EXPECT_THROW(parse_columns("x=x,rho=rho,p=p,vx=vx,x=y"), solver::InputError);
  EXPECT_THROW(parse_columns("x=x,rho=rho,p=p,vx=vx,speed=s"), solver::InputError);
  ScoreOptions weightless = with({good});
  weightless.read.kind = "particles";
  expect_refused(weightless, {"volume", "mass"});
  fs::remove_all(dir);
}

// The command line: bad input exits with status 2 and names the file on stderr.
TEST(Score, CommandExitsWithStatusTwoOnBadInput) {
  const solver::Scene scene = solver::load_scene(scene_file("shocktube_mild"));
  const fs::path dir = scratch("cli");
  const fs::path good = dir / "cells.csv";
  write_grid(good, scene, 100, zero, zero, zero);
  const auto run = [&](const std::string& args) {
    const std::string cmd =
        std::string("'") + RELSPH_BINARY + "' score " + scene_file("shocktube_mild").string() +
        " --columns x=x,rho=rho,p=p,vx=vx --report '" + (dir / "out").string() + "' --no-report " +
        args + " > '" + (dir / "stderr.txt").string() + "' 2>&1";
    const int status = std::system(cmd.c_str());
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  };
  EXPECT_EQ(run("--input '" + good.string() + "' --input '" + good.string() + "'"), 2);
  EXPECT_NE(read(dir / "stderr.txt").find(good.string() + ": given twice"), std::string::npos)
      << read(dir / "stderr.txt");
  EXPECT_EQ(run("--input '" + good.string() + "' --x-shift -0.5"), 2);
  EXPECT_NE(read(dir / "stderr.txt").find(good.string() + ":3: x = "), std::string::npos)
      << read(dir / "stderr.txt");
  EXPECT_FALSE(fs::exists(dir / "out"));
  EXPECT_EQ(run("--input '" + good.string() + "'"), 0) << read(dir / "stderr.txt");
  EXPECT_TRUE(fs::exists(dir / "out" / "metrics.json"));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace relsph::verification

// relsph exact riemann|star|simple-wave|wall-shock|advection|problems
#include "exact_command.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "cli_support.hpp"
#include "data_dir.hpp"
#include "relsph/exact/advection.hpp"
#include "relsph/exact/error.hpp"
#include "relsph/exact/simple_wave.hpp"
#include "relsph/exact/sr_riemann.hpp"
#include "relsph/exact/wall_shock.hpp"

namespace relsph::app {

namespace ex = relsph::exact;
using nlohmann::json;

namespace {

// ---- shared option parsing -------------------------------------------------------------------

/// "RHO,P,VX[,VT]"; VX may be written "W=5e4" or "-W=5e4" for an exact Lorentz factor.
ex::FlowState parse_state(const std::string& text, const std::string& flag) {
  std::vector<std::string> parts;
  std::stringstream ss(text);
  for (std::string item; std::getline(ss, item, ',');) parts.push_back(item);
  if (parts.size() < 3 || parts.size() > 4) {
    throw UsageError(flag + ": expected RHO,P,VX[,VT], got '" + text + "'");
  }
  const double rho = parse_number(parts[0], flag + " RHO");
  const double p = parse_number(parts[1], flag + " P");
  const double vt = parts.size() == 4 ? parse_number(parts[3], flag + " VT") : 0.0;
  if (!(rho > 0.0)) throw UsageError(flag + ": density RHO must be > 0, got " + parts[0]);
  if (!(p >= 0.0)) throw UsageError(flag + ": pressure P must be >= 0, got " + parts[1]);
  std::string vx_text = parts[2];
  int sign = +1;
  if (!vx_text.empty() && vx_text[0] == '-' && vx_text.rfind("-W=", 0) == 0) {
    sign = -1;
    vx_text = vx_text.substr(1);
  }
  if (vx_text.rfind("W=", 0) == 0) {
    const double w = parse_number(vx_text.substr(2), flag + " Lorentz factor");
    if (!(w >= 1.0)) throw UsageError(flag + ": Lorentz factor must be >= 1, got " + vx_text);
    if (vt != 0.0) throw UsageError(flag + ": W= form takes no tangential velocity");
    return ex::FlowState::with_lorentz_factor(rho, p, w, sign);
  }
  const double vx = parse_number(vx_text, flag + " VX");
  if (!(vx * vx + vt * vt < 1.0)) {
    std::ostringstream msg;
    msg << flag << ": |v| must be < 1, got VX = " << parts[2] << ", VT = " << vt;
    throw UsageError(msg.str());
  }
  return ex::FlowState::from_primitive({rho, p, vx, vt});
}

std::shared_ptr<const ex::Eos> make_eos_checked(const std::string& name, const std::string& gamma) {
  const double g = name == "ideal" ? parse_number(gamma, "--gamma") : 5.0 / 3.0;
  if (name == "ideal" && !(g > 1.0 && g <= 2.0)) {
    throw UsageError("--gamma: must satisfy 1 < Gamma <= 2, got " + gamma);
  }
  try {
    return ex::make_eos(name, g);
  } catch (const ex::Error& e) {
    throw UsageError(std::string("--eos: ") + e.what());
  }
}

struct Grid {
  double xmin = 0.0;
  double xmax = 1.0;
  int points = 1000;
  bool cell_average = false;
  void add_options(CLI::App* cmd) {
    cmd->add_option("--xmin", xmin, "left end of the sampled interval")->capture_default_str();
    cmd->add_option("--xmax", xmax, "right end of the sampled interval")->capture_default_str();
    cmd->add_option("--points", points, "number of points (cell centres)")->capture_default_str();
    cmd->add_flag("--cell-average", cell_average,
                  "exact averages over each cell instead of "
                  "point values at the centres");
  }
  void validate() const {
    if (!(xmax > xmin)) throw UsageError("--xmax must exceed --xmin");
    if (points < 1) throw UsageError("--points must be >= 1, got " + std::to_string(points));
  }
  double centre(int i) const { return xmin + (i + 0.5) * (xmax - xmin) / points; }
  double width() const { return (xmax - xmin) / points; }
};

void parse_time(const std::string& text, double& t) {
  t = parse_number(text, "--t");
  if (!(t >= 0.0)) throw UsageError("--t: time must be >= 0, got " + text);
}

/// Writes rows "x,rho,p,vx,vt,W,N" to `out_path` (atomically) or to stdout.
void write_profile(const std::string& out_path, const Grid& grid,
                   const std::function<ex::SampledState(int)>& row) {
  std::vector<ex::SampledState> rows(static_cast<std::size_t>(grid.points));
  for (int i = 0; i < grid.points; ++i) rows[static_cast<std::size_t>(i)] = row(i);
  const auto emit = [&](std::ostream& out) {
    out << "x,rho,p,vx,vt,W,N\n" << std::setprecision(17);
    for (int i = 0; i < grid.points; ++i) {
      const ex::SampledState& s = rows[static_cast<std::size_t>(i)];
      out << grid.centre(i) << ',' << s.rho << ',' << s.p << ',' << s.vx << ',' << s.vt << ','
          << s.W << ',' << s.N() << '\n';
    }
  };
  if (out_path.empty()) {
    emit(std::cout);
  } else {
    write_file_atomically(out_path, emit);
  }
}

void write_json(const std::string& out_path, const json& j) {
  if (out_path.empty()) {
    std::cout << j.dump(2) << '\n';
  } else {
    write_file_atomically(out_path, [&](std::ostream& out) { out << j.dump(2) << '\n'; });
  }
}

json wave_json(const ex::Wave& w, const char* family) {
  json j{{"family", family}};
  if (w.kind == ex::WaveKind::Shock) {
    j["kind"] = "shock";
    j["speed"] = w.speed;
  } else {
    j["kind"] = "rarefaction";
    j["head"] = w.head;
    j["tail"] = w.tail;
  }
  return j;
}

json star_json(const ex::RiemannSolver& rs) {
  const ex::StarRegion& s = rs.star();
  json j{{"pattern", rs.pattern()},
         {"vacuum", rs.vacuum()},
         {"p_star", s.p},
         {"v_star", rs.vacuum() ? json(nullptr) : json(s.vx)},
         {"rho_left_star", s.rho_left},
         {"rho_right_star", s.rho_right},
         {"vt_left_star", s.vt_left},
         {"vt_right_star", s.vt_right},
         {"W_left_star", s.W_left},
         {"W_right_star", s.W_right},
         {"eos", rs.eos().name()},
         {"waves",
          json::array({wave_json(rs.left_wave(), "left"), wave_json(rs.right_wave(), "right")})}};
  if (rs.vacuum()) {
    j["vacuum_edges"] = {rs.vacuum_left_edge(), rs.vacuum_right_edge()};
  } else {
    j["contact_speed"] = s.vx;
  }
  return j;
}

// ---- riemann / star ---------------------------------------------------------------------------

struct RiemannOptions {
  std::string left;
  std::string right;
  std::string gamma = "5/3";
  std::string eos = "ideal";
  std::string t = "0.4";
  double x0 = 0.5;
  Grid grid;
  std::string out;
};

ex::RiemannSolver make_riemann(const RiemannOptions& o) {
  const auto eos = make_eos_checked(o.eos, o.gamma);
  try {
    return ex::RiemannSolver(eos, parse_state(o.left, "--left"), parse_state(o.right, "--right"));
  } catch (const ex::Error& e) {
    throw UsageError(e.what());
  }
}

void add_state_options(CLI::App* cmd, RiemannOptions& o) {
  cmd->add_option("--left", o.left, "left state RHO,P,VX[,VT] (VX may be W=<Lorentz factor>)")
      ->required();
  cmd->add_option("--right", o.right, "right state RHO,P,VX[,VT]")->required();
  cmd->add_option("--gamma", o.gamma, "adiabatic index (ideal gas), e.g. 5/3")
      ->capture_default_str();
  cmd->add_option("--eos", o.eos, "equation of state")
      ->check(CLI::IsMember({"ideal", "taub-mathews"}))
      ->capture_default_str();
}

void run_riemann(const RiemannOptions& o) {
  o.grid.validate();
  double t = 0.0;
  parse_time(o.t, t);
  const ex::RiemannSolver rs = make_riemann(o);
  write_profile(o.out, o.grid, [&](int i) {
    const double x = o.grid.centre(i);
    if (o.grid.cell_average) {
      const auto a = rs.cell_average(x - 0.5 * o.grid.width(), x + 0.5 * o.grid.width(), t, o.x0);
      ex::SampledState s{a.rho, a.p, a.vx, a.vt, a.W};
      return s;
    }
    if (t == 0.0) return ex::SampledState::from_flow(x < o.x0 ? rs.left_state() : rs.right_state());
    return rs.sample((x - o.x0) / t);
  });
}

// ---- simple wave ------------------------------------------------------------------------------

struct SimpleWaveOptions {
  std::string profile = "bump";
  std::string gamma = "4/3";
  double rho_ref = 1.0;
  double p_ref = 1.0;
  double v_max = 0.5;
  std::string t = "0";
  double t_fraction = -1.0;
  bool info = false;
  Grid grid;
  std::string out;
};

ex::SimpleWave make_simple_wave(const SimpleWaveOptions& o) {
  const double g = parse_number(o.gamma, "--gamma");
  try {
    if (o.profile == "pulse") return ex::SimpleWave::isentropic_pulse(g, ex::IsentropicPulse{});
    return ex::SimpleWave::periodic_velocity_bump(g, o.rho_ref, o.p_ref, o.v_max, 0.0, 1.0);
  } catch (const ex::Error& e) {
    throw UsageError(e.what());
  }
}

void run_simple_wave(const SimpleWaveOptions& o) {
  o.grid.validate();
  const ex::SimpleWave w = make_simple_wave(o);
  double t = 0.0;
  parse_time(o.t, t);
  if (o.t_fraction >= 0.0) t = o.t_fraction * w.breaking_time();
  if (o.info) {
    write_json(o.out, json{{"j_minus", w.j_minus()},
                           {"breaking_time", w.breaking_time()},
                           {"profile", o.profile}});
    return;
  }
  if (t >= w.breaking_time()) {
    std::ostringstream msg;
    msg << "--t: " << t << " is at or after the breaking time " << w.breaking_time();
    throw UsageError(msg.str());
  }
  write_profile(o.out, o.grid, [&](int i) {
    const double x = o.grid.centre(i);
    if (o.grid.cell_average) {
      return w.cell_average(x - 0.5 * o.grid.width(), x + 0.5 * o.grid.width(), t);
    }
    return w.at(x, t);
  });
}

// ---- wall shock -------------------------------------------------------------------------------

struct WallShockOptions {
  std::string gamma = "4/3";
  double lorentz = 5e4;
  double lab_density = 1.0;
  double p1 = 0.0;
  double x_wall = 1.0;
  std::string t = "0.5";
  bool info = false;
  Grid grid;
  std::string out;
};

void run_wall_shock(const WallShockOptions& o) {
  o.grid.validate();
  double t = 0.0;
  parse_time(o.t, t);
  const double g = parse_number(o.gamma, "--gamma");
  if (!(o.lorentz > 1.0)) throw UsageError("--lorentz: must be > 1");
  if (!(o.lab_density > 0.0)) throw UsageError("--N1: must be > 0");
  if (!(o.p1 >= 0.0)) throw UsageError("--p1: must be >= 0");
  const double n1 = o.lab_density / o.lorentz;
  ex::WallShock ws = [&] {
    try {
      if (o.p1 == 0.0) return ex::WallShock::cold(g, n1, o.lorentz, o.x_wall);
      return ex::WallShock::from_riemann(
          std::make_shared<ex::IdealGas>(g),
          ex::FlowState::with_lorentz_factor(n1, o.p1, o.lorentz, +1), o.x_wall);
    } catch (const ex::Error& e) {
      throw UsageError(e.what());
    }
  }();
  if (o.info) {
    write_json(o.out, json{{"shock_speed", ws.shock_speed()},
                           {"n2", ws.n2()},
                           {"p2", ws.p2()},
                           {"u2", ws.u2()},
                           {"lab_compression", ws.lab_compression()}});
    return;
  }
  write_profile(o.out, o.grid, [&](int i) { return ws.sample(o.grid.centre(i), t); });
}

// ---- advection --------------------------------------------------------------------------------

struct AdvectionOptions {
  std::string profile = "sine";
  double v = 0.997;
  double p = 1.0;
  std::string t = "0";
  Grid grid;
  std::string out;
};

void run_advection(const AdvectionOptions& o) {
  o.grid.validate();
  double t = 0.0;
  parse_time(o.t, t);
  if (!(std::abs(o.v) < 1.0)) throw UsageError("--v: |v| must be < 1");
  const ex::Advection adv = o.profile == "square"
                                ? ex::Advection::square(4.0, 1.0, 0.25, 0.75, o.p, o.v, 0.0, 1.0)
                                : ex::Advection::sine(1.0, 0.5, o.p, o.v, 0.0, 1.0);
  write_profile(o.out, o.grid, [&](int i) {
    const double x = o.grid.centre(i);
    if (o.grid.cell_average) {
      return adv.cell_average(x - 0.5 * o.grid.width(), x + 0.5 * o.grid.width(), t);
    }
    return adv.at(x, t);
  });
}

// ---- the standard problems -------------------------------------------------------------------

struct ProblemsOptions {
  std::string out = "exact_solutions";
  int points = 2000;
  bool plot = true;
};

/// Writes every standard problem's profile (CSV) and, for Riemann problems, its star state
/// (JSON) into one directory, then plots them with reports/plot_exact.py.
void run_problems(const ProblemsOptions& o) {
  namespace fs = std::filesystem;
  if (o.points < 2) throw UsageError("--points must be >= 2");
  struct RiemannProblem {
    const char* name;
    double gamma;
    ex::PrimitiveState left, right;
    double t;
  };
  const std::vector<RiemannProblem> riemann = {
      {"shocktube_mild", 5.0 / 3.0, {10, 40.0 / 3.0, 0}, {1, 1e-6, 0}, 0.4},
      {"blast_strong", 5.0 / 3.0, {1, 1000, 0}, {1, 0.01, 0}, 0.4},
      {"sod_gamma53", 5.0 / 3.0, {1, 1, 0}, {0.125, 0.1, 0}, 0.4},
      {"sod_gamma14", 1.4, {1, 1, 0}, {0.125, 0.1, 0}, 0.4},
      {"mignone_bodo_1", 4.0 / 3.0, {1, 1, 0.9}, {1, 10, 0}, 0.4},
      {"mignone_bodo_2", 5.0 / 3.0, {1, 10, -0.6}, {10, 20, 0.5}, 0.4},
      {"blast_tangential_0_099", 5.0 / 3.0, {1, 1000, 0, 0}, {1, 0.01, 0, 0.99}, 0.4},
      {"blast_tangential_09_09", 5.0 / 3.0, {1, 1000, 0, 0.9}, {1, 0.01, 0, 0.9}, 0.4},
  };
  Grid grid;
  grid.points = o.points;
  json index = json::array();
  for (const RiemannProblem& pr : riemann) {
    const ex::RiemannSolver rs(std::make_shared<ex::IdealGas>(pr.gamma), pr.left, pr.right);
    const fs::path csv = fs::path(o.out) / (std::string(pr.name) + ".csv");
    write_profile(csv.string(), grid,
                  [&](int i) { return rs.sample((grid.centre(i) - 0.5) / pr.t); });
    json star = star_json(rs);
    star["left"] = {pr.left.rho, pr.left.p, pr.left.vx, pr.left.vt};
    star["right"] = {pr.right.rho, pr.right.p, pr.right.vx, pr.right.vt};
    star["gamma"] = pr.gamma;
    star["t"] = pr.t;
    write_json((fs::path(o.out) / (std::string(pr.name) + ".json")).string(), star);
    index.push_back({{"name", pr.name}, {"kind", "riemann"}, {"t", pr.t}});
  }
  {
    const ex::WallShock ws = ex::WallShock::cold(4.0 / 3.0, 1.0 / 5e4, 5e4, 1.0);
    write_profile((fs::path(o.out) / "wall_shock.csv").string(), grid,
                  [&](int i) { return ws.sample(grid.centre(i), 0.5); });
    index.push_back({{"name", "wall_shock"}, {"kind", "wall_shock"}, {"t", 0.5}});
  }
  {
    const ex::SimpleWave w = ex::SimpleWave::periodic_velocity_bump(4.0 / 3.0, 1.0, 1.0, 0.5, 0, 1);
    const double t = 0.8 * w.breaking_time();
    write_profile((fs::path(o.out) / "simple_wave.csv").string(), grid,
                  [&](int i) { return w.at(grid.centre(i), t); });
    index.push_back({{"name", "simple_wave"}, {"kind", "simple_wave"}, {"t", t}});
  }
  {
    const ex::SimpleWave w = ex::SimpleWave::isentropic_pulse(5.0 / 3.0, ex::IsentropicPulse{});
    Grid g = grid;
    g.xmin = -0.35;
    write_profile((fs::path(o.out) / "isentropic_pulse.csv").string(), g,
                  [&](int i) { return w.at(g.centre(i), 0.8); });
    index.push_back({{"name", "isentropic_pulse"}, {"kind", "simple_wave"}, {"t", 0.8}});
  }
  for (const char* profile : {"sine", "square"}) {
    const ex::Advection adv = std::string(profile) == "sine"
                                  ? ex::Advection::sine(1.0, 0.5, 1.0, 0.997, 0.0, 1.0)
                                  : ex::Advection::square(4.0, 1.0, 0.25, 0.75, 1.0, 0.997, 0, 1);
    const std::string name = std::string(profile) + "_advection";
    write_profile((fs::path(o.out) / (name + ".csv")).string(), grid,
                  [&](int i) { return adv.at(grid.centre(i), 1.0 / 0.997); });
    index.push_back({{"name", name}, {"kind", "advection"}, {"t", 1.0 / 0.997}});
  }
  write_json((fs::path(o.out) / "index.json").string(), index);
  std::cout << "relsph: wrote " << index.size() << " exact solutions to " << o.out << std::endl;
  if (o.plot) {
    const std::string cmd = std::string("\"") + RELSPH_PYTHON + "\" \"" +
                            (find_data_dir() / "reports/plot_exact.py").string() + "\" \"" + o.out +
                            "\"";
    if (std::system(cmd.c_str()) != 0) throw UsageError("plotting failed: " + cmd);
  }
}

}  // namespace

void register_exact_command(CLI::App& parent) {
  CLI::App* exact = parent.add_subcommand("exact", "exact reference solutions (CSV and JSON)");
  exact->require_subcommand(1);

  auto riemann = std::make_shared<RiemannOptions>();
  CLI::App* r = exact->add_subcommand("riemann", "sampled exact SR Riemann solution (CSV)");
  add_state_options(r, *riemann);
  r->add_option("--t", riemann->t, "time (>= 0)")->capture_default_str();
  r->add_option("--x0", riemann->x0, "initial discontinuity position")->capture_default_str();
  riemann->grid.add_options(r);
  r->add_option("--out", riemann->out, "output CSV file (default: standard output)");
  r->callback([riemann] { run_riemann(*riemann); });

  auto star = std::make_shared<RiemannOptions>();
  CLI::App* s = exact->add_subcommand("star", "star states and wave speeds (JSON)");
  add_state_options(s, *star);
  s->add_option("--out", star->out, "output JSON file (default: standard output)");
  s->callback([star] { write_json(star->out, star_json(make_riemann(*star))); });

  auto sw = std::make_shared<SimpleWaveOptions>();
  CLI::App* w = exact->add_subcommand("simple-wave", "relativistic simple wave (CSV)");
  w->add_option("--profile", sw->profile,
                "bump: periodic sin^2 velocity bump; pulse: Zhang & "
                "MacFadyen isentropic pulse")
      ->check(CLI::IsMember({"bump", "pulse"}))
      ->capture_default_str();
  w->add_option("--gamma", sw->gamma, "adiabatic index")->capture_default_str();
  w->add_option("--rho-ref", sw->rho_ref, "bump: density where v = 0")->capture_default_str();
  w->add_option("--p-ref", sw->p_ref, "bump: pressure where v = 0")->capture_default_str();
  w->add_option("--v-max", sw->v_max, "bump: peak velocity")->capture_default_str();
  w->add_option("--t", sw->t, "time (>= 0, before breaking)")->capture_default_str();
  w->add_option("--t-fraction", sw->t_fraction, "time as a fraction of the breaking time");
  w->add_flag("--info", sw->info, "print J- and the breaking time as JSON instead");
  sw->grid.add_options(w);
  w->add_option("--out", sw->out, "output file (default: standard output)");
  w->callback([sw] { run_simple_wave(*sw); });

  auto ws = std::make_shared<WallShockOptions>();
  CLI::App* k = exact->add_subcommand("wall-shock", "inflow against a reflecting wall (CSV)");
  k->add_option("--gamma", ws->gamma, "adiabatic index")->capture_default_str();
  k->add_option("--lorentz", ws->lorentz, "inflow Lorentz factor W")->capture_default_str();
  k->add_option("--N1", ws->lab_density, "inflow computing-frame density")->capture_default_str();
  k->add_option("--p1", ws->p1, "inflow pressure (0: cold closed form)")->capture_default_str();
  k->add_option("--x-wall", ws->x_wall, "wall position")->capture_default_str();
  k->add_option("--t", ws->t, "time")->capture_default_str();
  k->add_flag("--info", ws->info, "print the shocked state and shock speed as JSON instead");
  ws->grid.add_options(k);
  k->add_option("--out", ws->out, "output file (default: standard output)");
  k->callback([ws] { run_wall_shock(*ws); });

  auto adv = std::make_shared<AdvectionOptions>();
  CLI::App* a = exact->add_subcommand("advection", "advected sine or square wave (CSV)");
  a->add_option("--profile", adv->profile,
                "sine: n = 1 + 0.5 sin 2 pi x; square: n = 4 on "
                "[0.25, 0.75), 1 elsewhere")
      ->check(CLI::IsMember({"sine", "square"}))
      ->capture_default_str();
  a->add_option("--v", adv->v, "advection velocity")->capture_default_str();
  a->add_option("--p", adv->p, "uniform pressure")->capture_default_str();
  a->add_option("--t", adv->t, "time")->capture_default_str();
  adv->grid.add_options(a);
  a->add_option("--out", adv->out, "output file (default: standard output)");
  a->callback([adv] { run_advection(*adv); });

  auto pr = std::make_shared<ProblemsOptions>();
  CLI::App* p = exact->add_subcommand("problems", "write and plot every standard problem");
  p->add_option("--out", pr->out, "output directory")->capture_default_str();
  p->add_option("--points", pr->points, "points per profile")->capture_default_str();
  p->add_flag("!--no-plot", pr->plot, "skip the matplotlib figures");
  p->callback([pr] { run_problems(*pr); });
}

}  // namespace relsph::app

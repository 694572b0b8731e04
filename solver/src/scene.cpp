#include "relsph/solver/scene.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <map>
#include <numbers>
#include <sstream>
#include <system_error>

#include "relsph/solver/errors.hpp"
#include "scene_internal.hpp"

namespace relsph::solver {

namespace {

using namespace scene_detail;

SideState read_side(const Reader& r, const std::string& prefix) {
  SideState s;
  s.N = r.required_number(prefix + ".N");
  s.P = r.required_number(prefix + ".P");
  s.v = r.number(prefix + ".v", 0.0);
  s.vt = r.number(prefix + ".vt", 0.0);
  s.perturbation_amplitude = r.number(prefix + ".perturbation_amplitude", 0.0);
  s.perturbation_wavenumber = r.number(prefix + ".perturbation_wavenumber", 0.0);
  require(s.N > 0.0, r, prefix + ".N", "density must be > 0");
  require(s.P >= 0.0, r, prefix + ".P", "pressure must be >= 0");
  require(std::abs(s.v) < 1.0, r, prefix + ".v", "|v| must be < 1");
  require((1.0 - s.v) * (1.0 + s.v) - s.vt * s.vt > 0.0, r, prefix + ".vt",
          "the speed sqrt(v^2 + vt^2) must be < 1");
  require(std::abs(s.perturbation_amplitude) < s.N, r, prefix + ".perturbation_amplitude",
          "the perturbation must keep N > 0");
  return s;
}

// The line of the 1-D profile (scene.hpp, ProfileLine). 1-D and planar set-ups along x: the
// x axis. Periodic profiles in 2-D/3-D (initial.waves = m): k_d = 2 pi m_d / L_d, the normal is
// k/|k| and the profile repeats after 2 pi/|k| along it, which fits the box exactly. A Riemann
// profile with waves is the Riemann problem made periodic: two interfaces per period.
ProfileLine profile_line(const Scene& s, const Reader& r) {
  ProfileLine line;
  const Axis& x = s.domain.x();
  for (int d = 0; d < 3; ++d)
    line.corner[static_cast<std::size_t>(d)] = s.domain.axis[static_cast<std::size_t>(d)].min;
  line.min = x.min;
  line.max = x.max;
  line.periodic = x.periodic();
  const InitialState& in = s.initial;
  if (in.waves.empty()) {
    if (s.dimension > 1 && (in.type == "sine" || in.type == "square" || in.type == "simple_wave")) {
      r.fail("initial.waves",
             "is required for a periodic profile in 2-D/3-D (wavelengths along each axis)");
    }
    return line;
  }
  require(
      in.type == "sine" || in.type == "square" || in.type == "simple_wave" || in.type == "riemann",
      r, "initial.waves", "applies to periodic profiles (sine, square, simple_wave, riemann)");
  // A Riemann problem on a periodic line has two interfaces per period (initial_conditions.cpp):
  // its lattice is the one "uniform" lattice; the equal-nu lattices need a single interface
  // normal to x.
  require(in.type != "riemann" || in.placement == "uniform", r, "initial.placement",
          "a periodic Riemann problem (initial.waves) needs placement = 'uniform'");
  require(in.type != "riemann" || in.rows.empty(), r, "initial.rows",
          "fixes the box across to a number of rows; the waves of a periodic profile need the box "
          "as given");
  double k2 = 0.0;
  std::array<double, 3> k{};
  for (int d = 0; d < s.dimension; ++d) {
    const Axis& ax = s.domain.axis[static_cast<std::size_t>(d)];
    const long m = in.waves[static_cast<std::size_t>(d)];
    require(m == 0 || ax.periodic(), r, "initial.waves",
            "a wave along an axis needs that axis periodic");
    k[static_cast<std::size_t>(d)] = 2.0 * std::numbers::pi * static_cast<double>(m) / ax.length();
    k2 += k[static_cast<std::size_t>(d)] * k[static_cast<std::size_t>(d)];
  }
  require(k2 > 0.0, r, "initial.waves", "needs at least one non-zero entry");
  const double kn = std::sqrt(k2);
  for (int d = 0; d < 3; ++d)
    line.normal[static_cast<std::size_t>(d)] = k[static_cast<std::size_t>(d)] / kn;
  line.min = 0.0;
  line.max = 2.0 * std::numbers::pi / kn;
  line.periodic = true;
  return line;
}

// [initial]: each set-up type reads its own keys (build_scene); a key of another type would be
// silently ignored, so it is an error naming the key, the type it belongs to and this one. The
// placement keys serve every SPH set-up; test particles take none of them.
void check_initial_keys(const Reader& r, const std::string& type) {
  static const std::vector<std::string> placement{"type",  "particles", "placement",   "lattice",
                                                  "waves", "rows",      "nu_exponent", "jitter",
                                                  "seed",  "thermal"};
  static const std::vector<std::pair<std::string, std::vector<std::string>>> own{
      {"riemann", {"x0", "left", "right", "smoothing"}},
      {"sine", {"density", "P", "v", "mean", "amplitude"}},
      {"square", {"density", "P", "v", "inside", "outside", "x_lo", "x_hi"}},
      {"wall_inflow", {"N", "P", "lorentz"}},
      {"simple_wave", {"rho_ref", "p_ref", "v_max"}},
      {"pulse", {"rho_ref", "K", "alpha", "L"}},
      {"vortex", {"rho_ref", "K", "strength", "boost", "centre"}},
      {"noh", {"N", "P", "v", "geometry"}},
      {"stationary", {"rho_ref", "K", "ux"}},
      {"test_particle", {"type", "particles", "position", "velocity"}}};
  const auto contains = [](const std::vector<std::string>& names, const std::string& k) {
    return std::ranges::find(names, k) != names.end();
  };
  const toml::table* initial = r.find("initial") ? r.find("initial")->as_table() : nullptr;
  if (!initial) return;
  for (const auto& [k_view, node] : *initial) {
    const std::string k(k_view.str());
    bool allowed = type != "test_particle" && contains(placement, k);
    std::string owners;
    for (const auto& [t, names] : own) {
      if (!contains(names, k)) continue;
      if (t == type) allowed = true;
      owners += (owners.empty() ? "'" : ", '") + t + "'";
    }
    if (allowed) continue;
    if (owners.empty()) {
      r.fail("initial." + k,
             "is not a key of initial.type = '" + type +
                 "' (it places SPH particles; a test particle takes initial.position, "
                 "initial.velocity and initial.particles only)");
    }
    r.fail("initial." + k, "is not a key of initial.type = '" + type +
                               "' (it belongs to initial.type = " + owners + ")");
  }
}

Scene build_scene(toml::table root, const std::string& origin,
                  const std::vector<std::string>& overrides) {
  for (const auto& o : overrides) apply_override(root, o, origin, scene_schema());
  validate(root, scene_schema(), "", origin);
  const Reader r(root, origin);
  Scene s;
  s.origin = origin;
  s.name = r.string("scene.name", "");
  require(!s.name.empty(), r, "scene.name", "is required");
  s.description = r.string("scene.description", "");
  s.source = r.string("provenance.source", "");

  s.dimension = static_cast<int>(r.integer("physics.dimension", 1));
  require(s.dimension >= 1 && s.dimension <= 3, r, "physics.dimension", "must be 1, 2 or 3");
  s.eos = r.choice("physics.eos", "ideal", {"ideal", "taub-mathews"});
  s.gamma = r.fraction("physics.gamma", 5.0 / 3.0);
  require(s.gamma > 1.0 && s.gamma <= 2.0, r, "physics.gamma", "must satisfy 1 < Gamma <= 2");
  s.kernel = r.choice("physics.kernel", "m4", {"m4", "wendland-c2", "wendland-c4"});
  s.eta = r.number("physics.eta", 1.5);
  require(s.eta >= 1.0 && s.eta <= 3.0, r, "physics.eta", "must lie in [1, 3]");
  s.grad_h = r.boolean("physics.grad_h", true);

  s.dissipation = r.choice("dissipation.scheme", "switch", {"none", "constant", "switch"});
  DissipationParams& d = s.dissipation_params;
  d.K = r.number("dissipation.K", d.K);
  d.K_min = r.number("dissipation.K_min", d.K_min);
  d.K_max = r.number("dissipation.K_max", d.K_max);
  d.decay = r.number("dissipation.decay", d.decay);
  d.A_shock = r.number("dissipation.A_shock", d.A_shock);
  d.A_noise = r.number("dissipation.A_noise", d.A_noise);
  d.noise_floor = r.number("dissipation.noise_floor", d.noise_floor);
  d.shock_floor = r.number("dissipation.shock_floor", d.shock_floor);
  d.noise_trigger = r.boolean("dissipation.noise_trigger", d.noise_trigger);
  d.shock_trigger = r.boolean("dissipation.shock_trigger", d.shock_trigger);
  d.entropy_trigger = r.boolean("dissipation.entropy_trigger", d.entropy_trigger);
  d.entropy_rate_low = r.number("dissipation.entropy_rate_low", d.entropy_rate_low);
  d.entropy_rate_high = r.number("dissipation.entropy_rate_high", d.entropy_rate_high);
  d.pressure_indicator =
      r.choice("dissipation.indicator", "density", {"density", "pressure"}) == "pressure";
  d.energy_all_pairs =
      r.choice("dissipation.energy", "approaching", {"all_pairs", "approaching"}) == "all_pairs";
  const std::string limiter =
      r.choice("dissipation.reconstruction", "none", {"none", "van_leer", "minmod"});
  d.reconstruction = limiter == "van_leer" ? SlopeLimiter::VanLeer
                     : limiter == "minmod" ? SlopeLimiter::Minmod
                                           : SlopeLimiter::None;
  d.reconstruction_mach = r.number("dissipation.reconstruction_mach", d.reconstruction_mach);
  s.K_initial = r.number("dissipation.K_initial", d.K_min);
  require(d.K >= 0.0, r, "dissipation.K", "must be >= 0");
  require(d.K_min >= 0.0 && d.K_min <= d.K_max, r, "dissipation.K_min",
          "needs 0 <= K_min <= K_max");
  require(d.decay > 0.0, r, "dissipation.decay", "must be > 0");
  require(d.A_shock > 0.0, r, "dissipation.A_shock", "must be > 0");
  require(d.A_noise > 0.0, r, "dissipation.A_noise", "must be > 0");
  require(s.K_initial >= 0.0, r, "dissipation.K_initial", "must be >= 0");
  require(d.entropy_rate_low > 0.0, r, "dissipation.entropy_rate_low", "must be > 0");
  require(d.entropy_rate_high > d.entropy_rate_low, r, "dissipation.entropy_rate_high",
          "must exceed dissipation.entropy_rate_low");
  require(d.reconstruction_mach >= 0.0, r, "dissipation.reconstruction_mach", "must be >= 0");
  require(d.reconstruction_mach == 0.0 || d.reconstruction != SlopeLimiter::None, r,
          "dissipation.reconstruction_mach",
          "sets a floor of the reconstruction limiter, so it needs dissipation.reconstruction");
  require(d.reconstruction == SlopeLimiter::None || s.dissipation != "none", r,
          "dissipation.reconstruction",
          "limits the dissipation, so it needs dissipation.scheme = \"constant\" or \"switch\"");

  s.integrator = r.choice("time.integrator", "rk3", {"euler", "rk2", "rk3"});
  s.courant_speed = r.choice("time.courant_speed", "lab", {"lab", "flow"});
  s.cfl = r.number("time.cfl", 0.3);
  require(s.cfl > 0.0 && s.cfl <= 4.0, r, "time.cfl", "must lie in (0, 4]");
  s.t_end = r.required_number("time.t_end");
  require(s.t_end > 0.0 && std::isfinite(s.t_end), r, "time.t_end", "must be finite and > 0");
  s.snapshots = r.numbers("time.snapshots");
  for (double t : s.snapshots) {
    require(t > 0.0 && t < s.t_end, r, "time.snapshots", "times must lie in (0, t_end)");
  }
  s.max_steps = r.integer("time.max_steps", s.max_steps);
  require(s.max_steps > 0, r, "time.max_steps", "must be > 0");

  // Axes beyond the dimension must not be given; each axis has [min, max] and its two faces.
  const std::vector<std::string> boundaries{"open", "periodic", "wall", "frozen"};
  const char* axis_names[3][4] = {{"xmin", "xmax", "left", "right"},
                                  {"ymin", "ymax", "bottom", "top"},
                                  {"zmin", "zmax", "back", "front"}};
  for (int k_axis = 0; k_axis < 3; ++k_axis) {
    const auto key = [&](int k) { return std::string("domain.") + axis_names[k_axis][k]; };
    Axis& ax = s.domain.axis[static_cast<std::size_t>(k_axis)];
    if (k_axis >= s.dimension) {
      for (int k = 0; k < 4; ++k)
        require(!r.find(key(k)), r, key(k),
                "is given, but physics.dimension = " + std::to_string(s.dimension));
      continue;
    }
    ax.min = r.number(key(0), 0.0);
    ax.max = r.number(key(1), 1.0);
    require(std::isfinite(ax.min), r, key(0), "must be finite");
    require(std::isfinite(ax.max) && ax.max > ax.min, r, key(1),
            std::string("must be finite and exceed domain.") + axis_names[k_axis][0]);
    ax.lower = parse_boundary(r.choice(key(2), "open", boundaries));
    ax.upper = parse_boundary(r.choice(key(3), "open", boundaries));
    require((ax.lower == BoundaryKind::Periodic) == (ax.upper == BoundaryKind::Periodic), r, key(3),
            std::string("periodic boundaries come in pairs (") + axis_names[k_axis][2] + " and " +
                axis_names[k_axis][3] + ")");
  }
  s.frozen_supports = r.number("domain.frozen_supports", 2.0);
  require(s.frozen_supports > 0.0, r, "domain.frozen_supports", "must be > 0");

  InitialState& in = s.initial;
  in.type = r.choice("initial.type", "",
                     {"riemann", "sine", "square", "wall_inflow", "simple_wave", "pulse", "vortex",
                      "noh", "stationary", "test_particle"});
  require(s.dimension > 1 || (in.type != "vortex" && in.type != "noh"), r, "initial.type",
          "is a 2-D/3-D set-up (physics.dimension = 1)");
  check_initial_keys(r, in.type);
  in.particles = r.integer("initial.particles", 0);
  // Test particles: the resolution divides time.dt (one particle, no SPH sums).
  if (in.type == "test_particle") {
    require(in.particles >= 1, r, "initial.particles",
            "is the divisor of time.dt for test particles: must be >= 1");
  } else {
    require(in.particles >= 2, r, "initial.particles", "must be >= 2");
  }
  in.placement = r.choice("initial.placement", "equal_nu", {"equal_nu", "uniform", "graded"});
  if (s.dimension > 1) {
    in.lattice = r.choice("initial.lattice", "cubic", {"cubic", "hexagonal", "close_packed"});
    require(in.lattice != "hexagonal" || s.dimension == 2, r, "initial.lattice",
            "hexagonal lattices are 2-D");
    require(in.lattice != "close_packed" || s.dimension == 3, r, "initial.lattice",
            "close-packed lattices are 3-D");
    require(in.placement != "graded", r, "initial.placement",
            "graded placement is 1-D only so far");
  } else {
    for (const char* k : {"initial.lattice", "initial.waves", "initial.rows"}) {
      require(!r.find(k), r, k, "is for 2-D/3-D scenes (physics.dimension = 1)");
    }
  }
  const auto read_integers = [&](const std::string& key, std::vector<long>& out, long lo) {
    const toml::node* n = r.find(key);
    if (!n) return;
    for (const auto& e : *n->as_array())
      out.push_back(static_cast<long>(e.value<std::int64_t>().value()));
    require(out.size() ==
                static_cast<std::size_t>(key == "initial.waves" ? s.dimension : s.dimension - 1),
            r, key,
            key == "initial.waves" ? "needs one entry per axis"
                                   : "needs one entry per transverse axis (y, z)");
    for (long v : out) require(v >= lo, r, key, "entries must be >= " + std::to_string(lo));
  };
  read_integers("initial.waves", in.waves, 0);
  read_integers("initial.rows", in.rows, 1);
  in.nu_exponent = r.number("initial.nu_exponent", 0.5);
  require(in.nu_exponent >= 0.0 && in.nu_exponent <= 1.0, r, "initial.nu_exponent",
          "must lie in [0, 1] (0: equal nu, 1: uniform spacing)");
  in.thermal = r.choice("initial.thermal", "pressure", {"pressure", "entropy"});
  in.jitter = r.number("initial.jitter", 0.0);
  require(in.jitter >= 0.0 && in.jitter < 0.5, r, "initial.jitter",
          "must lie in [0, 0.5) (a fraction of the local particle spacing)");
  in.seed = r.integer("initial.seed", 1);
  if (in.type == "riemann") {
    // With initial.waves the interface lies on the periodic profile line [0, period) and x0 is
    // read once that line is known (below).
    if (in.waves.empty()) {
      in.x0 = r.number("initial.x0", 0.5 * (s.domain.x().min + s.domain.x().max));
      require(in.x0 > s.domain.x().min && in.x0 < s.domain.x().max, r, "initial.x0",
              "must lie inside the domain");
    }
    in.left = read_side(r, "initial.left");
    in.right = read_side(r, "initial.right");
    for (const char* side : {"initial.left.vt", "initial.right.vt"}) {
      require(s.dimension > 1 || !r.find(side), r, side,
              "a tangential velocity needs physics.dimension >= 2");
    }
    in.smoothing = r.number("initial.smoothing", 0.0);
    require(in.smoothing >= 0.0, r, "initial.smoothing", "must be >= 0");
  } else if (in.type == "sine" || in.type == "square") {
    in.density_frame = r.choice("initial.density", "rest", {"rest", "lab"});
    in.P = r.required_number("initial.P");
    in.v = r.number("initial.v", 0.0);
    require(in.P >= 0.0, r, "initial.P", "pressure must be >= 0");
    require(std::abs(in.v) < 1.0, r, "initial.v", "|v| must be < 1");
    if (in.type == "sine") {
      in.mean = r.required_number("initial.mean");
      in.amplitude = r.required_number("initial.amplitude");
      require(in.mean > 0.0, r, "initial.mean", "the mean density must be > 0");
      require(std::abs(in.amplitude) < in.mean, r, "initial.amplitude",
              "must be smaller than initial.mean");
    } else {
      in.inside = r.required_number("initial.inside");
      in.outside = r.required_number("initial.outside");
      in.x_lo = r.required_number("initial.x_lo");
      in.x_hi = r.required_number("initial.x_hi");
      require(in.inside > 0.0, r, "initial.inside", "density must be > 0");
      require(in.outside > 0.0, r, "initial.outside", "density must be > 0");
      require(in.x_lo < in.x_hi, r, "initial.x_hi", "must exceed initial.x_lo");
    }
  } else if (in.type == "wall_inflow") {
    in.N = r.required_number("initial.N");
    in.P = r.required_number("initial.P");
    in.lorentz = r.required_number("initial.lorentz");
    require(in.N > 0.0, r, "initial.N", "density must be > 0");
    require(in.P >= 0.0, r, "initial.P", "pressure must be >= 0");
    require(in.lorentz > 1.0, r, "initial.lorentz", "the inflow Lorentz factor must be > 1");
  } else if (in.type == "simple_wave") {
    in.rho_ref = r.required_number("initial.rho_ref");
    in.p_ref = r.required_number("initial.p_ref");
    in.v_max = r.required_number("initial.v_max");
    require(in.rho_ref > 0.0, r, "initial.rho_ref", "must be > 0");
    require(in.p_ref > 0.0, r, "initial.p_ref", "must be > 0");
    require(std::abs(in.v_max) < 1.0, r, "initial.v_max", "|v_max| must be < 1");
  } else if (in.type == "stationary") {
    in.rho_ref = r.required_number("initial.rho_ref");
    in.K = r.required_number("initial.K");
    in.ux = r.number("initial.ux", 0.0);
    require(in.rho_ref > 0.0, r, "initial.rho_ref", "must be > 0");
    require(in.K > 0.0, r, "initial.K", "must be > 0");
    require(std::isfinite(in.ux), r, "initial.ux", "must be finite");
  } else if (in.type == "pulse") {
    in.rho_ref = r.required_number("initial.rho_ref");
    in.K = r.required_number("initial.K");
    in.alpha = r.required_number("initial.alpha");
    in.L = r.required_number("initial.L");
    require(in.rho_ref > 0.0, r, "initial.rho_ref", "must be > 0");
    require(in.K > 0.0, r, "initial.K", "must be > 0");
    require(in.alpha > -1.0, r, "initial.alpha", "must be > -1");
    require(in.L > 0.0, r, "initial.L", "must be > 0");
  }
  const auto vector_key = [&](const std::string& key, std::array<double, 3>& out) {
    const std::vector<double> v = r.numbers(key);
    require(static_cast<int>(v.size()) == s.dimension, r, key,
            "needs " + std::to_string(s.dimension) + " components (physics.dimension)");
    for (std::size_t k = 0; k < v.size(); ++k) {
      require(std::isfinite(v[k]), r, key, "components must be finite");
      out[k] = v[k];
    }
  };
  if (in.type == "vortex") {
    // Boosted isentropic vortex (multid_gr_tests.md §A3, V1): ideal gas on P = K n^Gamma.
    in.rho_ref = r.required_number("initial.rho_ref");
    in.K = r.required_number("initial.K");
    in.strength = r.required_number("initial.strength");
    require(in.rho_ref > 0.0, r, "initial.rho_ref", "must be > 0");
    require(in.K > 0.0, r, "initial.K", "must be > 0");
    require(in.strength >= 0.0, r, "initial.strength", "must be >= 0");
    if (r.find("initial.boost")) vector_key("initial.boost", in.boost);
    if (r.find("initial.centre")) vector_key("initial.centre", in.centre);
    double v2 = 0.0;
    for (double b : in.boost) v2 += b * b;
    require(v2 < 1.0, r, "initial.boost", "the boost speed |V| must be < 1");
    require(s.eos == "ideal", r, "physics.eos", "the vortex is set up for the ideal gas only");
  } else if (in.type == "test_particle") {
    vector_key("initial.position", in.position);
    vector_key("initial.velocity", in.velocity);
    for (double c : in.velocity)
      require(std::abs(c) < 1.0, r, "initial.velocity", "components must lie in (-1, 1)");
    s.dt = r.required_number("time.dt");
    require(s.dt > 0.0 && std::isfinite(s.dt) && s.dt <= s.t_end, r, "time.dt",
            "must lie in (0, time.t_end]");
  } else if (in.type == "noh") {
    // Relativistic Noh problem (multid_gr_tests.md §A4): cold gas converging on the origin.
    in.N = r.required_number("initial.N");
    in.P = r.required_number("initial.P");
    in.v = r.required_number("initial.v");
    in.geometry = r.choice("initial.geometry", s.dimension == 2 ? "cylindrical" : "spherical",
                           {"cylindrical", "spherical"});
    require(in.N > 0.0, r, "initial.N", "density must be > 0");
    require(in.P >= 0.0, r, "initial.P", "pressure must be >= 0");
    require(in.v > 0.0 && in.v < 1.0, r, "initial.v", "the inflow speed must lie in (0, 1)");
    require(in.geometry == (s.dimension == 2 ? "cylindrical" : "spherical"), r, "initial.geometry",
            "must be cylindrical in 2-D and spherical in 3-D");
  }
  if (in.type == "simple_wave" || in.type == "pulse") {
    require(s.eos == "ideal", r, "physics.eos", "simple waves are set up for the ideal gas only");
  }
  require(in.type == "test_particle" || !r.find("time.dt"), r, "time.dt",
          "sets the fixed step of test particles; SPH runs take the Courant step");
  // The floor compares line-of-sight velocities as special relativity composes them.
  require(s.dissipation_params.reconstruction_mach == 0.0 ||
              r.string("metric.type", "minkowski") == "minkowski",
          r, "dissipation.reconstruction_mach",
          "is defined for flat space (metric.type = \"minkowski\") only");
  read_metric(s, r);
  s.line = profile_line(s, r);
  if (in.type == "riemann" && !in.waves.empty()) {
    // Left state on [0, x0), right state on [x0, period): interfaces at s = x0 and s = 0.
    in.x0 = r.number("initial.x0", 0.5 * (s.line.min + s.line.max));
    require(in.x0 > s.line.min && in.x0 < s.line.max, r, "initial.x0",
            "must lie inside the profile line [0, period) of initial.waves");
  }
  s.reference = r.string("verify.reference", "");

  std::ostringstream text;
  text << root;
  s.text = text.str();
  s.table_ = std::make_shared<const toml::table>(std::move(root));
  return s;
}

}  // namespace

Scene parse_scene(const std::string& text, const std::string& origin,
                  const std::vector<std::string>& overrides) {
  toml::table root;
  try {
    root = toml::parse(text, origin);
  } catch (const toml::parse_error& e) {
    std::ostringstream msg;
    msg << origin << ":" << e.source().begin.line << ":" << e.source().begin.column << ": "
        << e.description();
    // The offending line itself, which names the key and the value.
    std::istringstream lines(text);
    std::string line;
    for (std::size_t k = 0; k < e.source().begin.line && std::getline(lines, line); ++k) {
    }
    if (e.source().begin.line > 0 && !line.empty()) msg << " (in: " << line << ")";
    throw InputError(msg.str());
  }
  return build_scene(std::move(root), origin, overrides);
}

Scene load_scene(const std::filesystem::path& file, const std::vector<std::string>& overrides) {
  std::ifstream in(file);
  if (!in) throw InputError("cannot read scene file '" + file.string() + "'");
  std::stringstream buf;
  buf << in.rdbuf();
  Scene s = parse_scene(buf.str(), file.string(), overrides);
  s.file = file;
  return s;
}

}  // namespace relsph::solver

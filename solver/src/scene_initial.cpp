// [initial] of a scene: the set-up type, its states and the placement (scene_internal.hpp).
#include <array>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "scene_internal.hpp"

namespace relsph::solver::scene_detail {

namespace {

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

// A test particle is cold dust on a geodesic, moved at the fixed step time.dt: no kernel sums, no
// pressure, no dissipation, no Courant step. A key that would shape those is refused rather than
// read and ignored.
void refuse_sph_keys(const Reader& r) {
  constexpr std::array kSphOnly = {"physics.eos",   "physics.gamma",      "physics.kernel",
                                   "physics.eta",   "physics.grad_h",     "physics.gradient",
                                   "time.cfl",      "time.courant_speed", "time.block_levels",
                                   "time.block_cfl"};
  for (const char* key : kSphOnly) {
    if (r.find(key))
      r.fail(key, "shapes the SPH method; a test particle (cold, no SPH sums) takes none");
  }
  if (const toml::node* d = r.find("dissipation")) {
    for (const auto& [k, node] : *d->as_table()) {
      const std::string key = "dissipation." + std::string(k.str());
      if (key == "dissipation.scheme" && node.value<std::string>() == "none") continue;
      r.fail(
          key,
          "a test particle carries no dissipation (only dissipation.scheme = \"none\" may be set)");
    }
  }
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
      {"michel", {"K", "sonic_radius", "r_min", "r_max"}},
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

}  // namespace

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

void read_initial(Scene& s, const Reader& r) {
  InitialState& in = s.initial;
  in.type = r.choice("initial.type", "",
                     {"riemann", "sine", "square", "wall_inflow", "simple_wave", "pulse", "vortex",
                      "noh", "stationary", "michel", "test_particle"});
  require(s.dimension > 1 || (in.type != "vortex" && in.type != "noh"), r, "initial.type",
          "is a 2-D/3-D set-up (physics.dimension = 1)");
  require(s.dimension == 3 || in.type != "michel", r, "initial.type",
          "'michel' is a 3-D set-up (spherical inflow; physics.dimension = " +
              std::to_string(s.dimension) + ")");
  check_initial_keys(r, in.type);
  in.particles = r.integer("initial.particles", 0);
  // Test particles: the resolution divides time.dt (one particle, no SPH sums).
  if (in.type == "test_particle") {
    require(in.particles >= 1, r, "initial.particles",
            "is the divisor of time.dt for test particles: must be >= 1");
    require(s.integrator != "leapfrog", r, "time.integrator",
            "'leapfrog' needs SPH particles; test particles take euler, rk2 or rk3");
    refuse_sph_keys(r);
  } else {
    require(in.particles >= 2, r, "initial.particles", "must be >= 2");
  }
  in.placement = r.choice("initial.placement", in.type == "michel" ? "shells" : "equal_nu",
                          {"equal_nu", "uniform", "graded", "shells"});
  require((in.placement == "shells") == (in.type == "michel"), r, "initial.placement",
          in.type == "michel" ? "a Michel inflow is placed on spherical shells ('shells')"
                              : "'shells' places the spherical shells of a Michel inflow only");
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
  require(in.jitter == 0.0 || in.placement != "shells", r, "initial.jitter",
          "does not apply to spherical shells (each shell is turned at random instead)");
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
  } else if (in.type == "michel") {
    // Michel accretion (radial_inflow.hpp): the metric (kerr_schild, spin 0) is checked with
    // [metric] (scene_metric.cpp).
    in.K = r.required_number("initial.K");
    in.sonic_radius = r.required_number("initial.sonic_radius");
    in.r_min = r.required_number("initial.r_min");
    in.r_max = r.required_number("initial.r_max");
    require(in.K > 0.0 && std::isfinite(in.K), r, "initial.K", "must be finite and > 0");
    require(in.sonic_radius > 0.0 && std::isfinite(in.sonic_radius), r, "initial.sonic_radius",
            "must be finite and > 0");
    require(in.r_min > 0.0, r, "initial.r_min", "must be > 0");
    require(in.r_max > in.r_min && std::isfinite(in.r_max), r, "initial.r_max",
            "must be finite and exceed initial.r_min");
    require(s.eos == "ideal", r, "physics.eos", "the Michel inflow is set up for the ideal gas");
    for (int d = 0; d < 3; ++d) {
      const Axis& ax = s.domain.axis[static_cast<std::size_t>(d)];
      require(ax.min <= -in.r_max && ax.max >= in.r_max, r, "initial.r_max",
              "the shells out to r_max must fit in the box");
    }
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
}

}  // namespace relsph::solver::scene_detail

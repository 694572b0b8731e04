#pragma once
// Scenes are data (DESIGN.md): one TOML file per scene, validated against a schema (unknown
// sections and keys are errors), with `section.key=value` overrides from the command line. The
// resolved scene (file plus overrides) is kept as TOML text for every output's provenance.
#include <toml++/toml.h>

#include <array>
#include <cmath>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "relsph/solver/dissipation.hpp"
#include "relsph/solver/geometry.hpp"
#include "relsph/solver/vector.hpp"

namespace relsph::solver {

/// One side of a Riemann problem: computing-frame density N, pressure P, velocity v (or an exact
/// Lorentz factor), and an optional sinusoidal perturbation of N: N + A sin(k x).
struct SideState {
  double N = 1.0;
  double P = 1.0;
  double v = 0.0;   ///< along the normal
  double vt = 0.0;  ///< tangential (2-D/3-D: along ProfileLine::tangent(); +y for the normal x)
  double perturbation_amplitude = 0.0;
  double perturbation_wavenumber = 0.0;
};

/// Planar set-ups: the 1-D profile of initial.type lives on a line s in [min, max] along the unit
/// `normal`; a point x of the box maps to s = min + (x - corner) . normal, wrapped into
/// [min, max) when the profile is periodic. In 1-D, s = x.
struct ProfileLine {
  std::array<double, 3> normal{1.0, 0.0, 0.0};
  std::array<double, 3> corner{0.0, 0.0, 0.0};  ///< the box's lower corner
  double min = 0.0;
  double max = 1.0;
  bool periodic = false;
  double length() const { return max - min; }
  /// The unit tangent across the normal in the x-y plane (-n_y, n_x, 0)/|.|; x for a normal
  /// along z. Tangential velocities (SideState::vt) point along it.
  std::array<double, 3> tangent() const {
    const double len = std::hypot(normal[0], normal[1]);
    if (len == 0.0) return {1.0, 0.0, 0.0};
    return {-normal[1] / len, normal[0] / len, 0.0};
  }
  template <int D>
  double coordinate(const Vec<D>& x) const {
    if constexpr (D == 1) {
      return x[0];
    } else {
      double s = 0.0;
      for (int d = 0; d < D; ++d)
        s += (x[d] - corner[static_cast<std::size_t>(d)]) * normal[static_cast<std::size_t>(d)];
      if (periodic) {
        s = std::fmod(s, length());
        if (s < 0.0) s += length();
      }
      return min + s;
    }
  }
  /// The same for a point given as D coordinates.
  double coordinate(const double* x, int dimension) const {
    if (dimension == 1) return x[0];
    Vec<3> v = Vec<3>::Zero();
    for (int d = 0; d < dimension; ++d) v[d] = x[d];
    if (dimension == 2) return coordinate<2>(Vec<2>(v[0], v[1]));
    return coordinate<3>(v);
  }
};

/// The initial state of a scene; `type` selects which fields are used.
struct InitialState {
  std::string type;  ///< riemann | sine | square | wall_inflow | simple_wave | pulse | vortex | noh
                     ///< | stationary | michel | test_particle
  /// Default resolution: 1-D the particle number; 2-D/3-D the lattice count per unit length along
  /// x in the first (left, or mean) state.
  long particles = 0;
  std::string placement;  ///< equal_nu | uniform | graded | shells (michel)
  std::string lattice =
      "cubic";  ///< 2-D/3-D: cubic (square in 2-D) | hexagonal (2-D) | close_packed (3-D)
  std::vector<long> waves;   ///< 2-D/3-D periodic profiles: wavelengths along each axis of the box
  std::vector<long> rows;    ///< 2-D/3-D Riemann: lattice rows of the first state across y (and z)
  double nu_exponent = 0.5;  ///< graded: nu ∝ N^nu_exponent
  double jitter = 0.0;       ///< random displacement, as a fraction of the local spacing
  long seed = 1;             ///< of the jitter (deterministic)
  // riemann
  double x0 = 0.5;
  SideState left;
  SideState right;
  double smoothing = 0.0;  ///< Fermi width of the jump, in mean particle spacings (0: sharp)
  std::string thermal =
      "pressure";  ///< u from P and the summed N ("pressure") or the profile N ("entropy")
  // sine | square: rest-frame ("rest") or computing-frame ("lab") density profile
  std::string density_frame = "rest";
  double mean = 1.0;
  double amplitude = 0.5;
  double inside = 4.0;
  double outside = 1.0;
  double x_lo = 0.25;
  double x_hi = 0.75;
  double P = 1.0;
  double v = 0.0;
  // wall_inflow: N, P and the exact Lorentz factor of the inflow (towards +x)
  double N = 1.0;
  double lorentz = 1.0;
  // simple_wave (periodic sin^2 velocity bump) and pulse (Zhang & MacFadyen 2006)
  double rho_ref = 1.0;
  double p_ref = 1.0;
  double v_max = 0.5;
  double K = 100.0;
  double alpha = 1.0;
  double L = 0.3;
  // vortex (rho_ref = n far out, K): strength epsilon, boost velocity, centre at t = 0
  double strength = 5.0;
  std::array<double, 3> boost{0.0, 0.0, 0.0};
  std::array<double, 3> centre{0.0, 0.0, 0.0};
  // noh: N (rest density of the inflow at t = 0), P, inflow speed v towards the origin
  std::string geometry;  ///< cylindrical (2-D) | spherical (3-D)
  // stationary (static_lapse metric): rest density rho_ref and u^x = ux at x = 0, P = K n^Gamma
  double ux = 0.0;
  // michel (3-D, kerr_schild with spin 0): the transonic inflow of P = K n^Gamma through the
  // sonic radius, on equal-nu spherical shells (placement = "shells") from r_min to r_max
  double sonic_radius = 8.0;
  double r_min = 2.0;
  double r_max = 20.0;
  // test_particle: one cold particle (P = 0, no SPH sums) at `position` with coordinate velocity
  // dx/dt = `velocity` (D components each)
  std::array<double, 3> position{0.0, 0.0, 0.0};
  std::array<double, 3> velocity{0.0, 0.0, 0.0};
};

/// The fixed background metric ([metric]; metric.hpp has the line elements). G = c = M = 1.
struct MetricParams {
  /// minkowski | gauge_wave | static_lapse | kerr_schild | boosted_kerr_schild (which takes the
  /// keys of kerr_schild and velocity)
  std::string type = "minkowski";
  double amplitude = 0.1;         ///< gauge_wave: A in H = 1 - A sin(2 pi (x - t)/d)
  double wavelength = 1.0;        ///< gauge_wave: d
  double lapse_amplitude = 0.1;   ///< static_lapse: a in alpha = 1 + a sin(2 pi x)
  double radial_amplitude = 0.2;  ///< static_lapse: b in B = 1 + b cos(2 pi x)
  double mass = 1.0;              ///< kerr_schild: M
  double spin = 0.0;              ///< kerr_schild: a = J/M, |a| <= M
  std::array<double, 3> velocity{0.0, 0.0, 0.0};  ///< boosted_kerr_schild: the hole's, |V| < 1
  bool flat() const { return type == "minkowski"; }
};

/// The keys of [metric] that each metric type takes (read by the scene parser; written as the
/// "metric.<key>" attributes of the particle files).
const std::vector<std::string>& metric_parameter_names(const std::string& type);
/// The active metric's parameters, (key, value) in metric_parameter_names order (a vector key,
/// `velocity`, as one entry per component: velocity_x, velocity_y, velocity_z).
std::vector<std::pair<std::string, double>> metric_parameters(const MetricParams& metric);

struct Scene {
  std::filesystem::path file;
  std::string
      origin;        ///< what messages call the scene: its file, or the origin given to parse_scene
  std::string text;  ///< the resolved TOML (file + overrides)

  std::string name;
  std::string description;
  std::string source;  ///< provenance: the reference paper(s)

  int dimension = 1;
  std::string eos = "ideal";
  double gamma = 5.0 / 3.0;
  std::string kernel = "m4";
  double eta = 1.5;
  bool grad_h = true;
  /// The gradient of the pressure terms: "kernel" (R10) or "integral" (integral_gradients.hpp).
  std::string gradient = "kernel";

  std::string dissipation = "switch";  ///< none | constant | switch
  DissipationParams dissipation_params;
  double K_initial = 0.0;

  std::string integrator = "rk3";
  /// The leapfrog's individual time steps (SolverParams::block_levels; -1: absent, one step).
  int block_levels = -1;
  double block_cfl = 0.0;  ///< SolverParams::block_cfl (0: time.cfl)
  /// The signal speed of the Courant limit: "lab" (R10) or "flow" (time_step.hpp).
  std::string courant_speed = "lab";
  double cfl = 0.3;
  double t_end = 0.0;
  double dt = 0.0;  ///< test particles: the fixed step at resolution 1 (resolution R: dt / R)
  std::vector<double> snapshots;
  long max_steps = 10'000'000;

  Domain domain;
  double frozen_supports = 2.0;  ///< frozen zone width at a frozen end, in kernel supports
  ProfileLine line;              ///< where the 1-D profile lives (planar set-ups)

  InitialState initial;
  MetricParams metric;

  std::string reference;  ///< [verify] reference type, read by the harness

  /// The resolved table, for components that read further sections ([verify]).
  const toml::table& table() const { return *table_; }
  std::shared_ptr<const toml::table> table_;
};

/// Loads and validates a scene; `overrides` are "section.key=value" strings. Throws InputError
/// naming the file, key and value on any problem.
Scene load_scene(const std::filesystem::path& file, const std::vector<std::string>& overrides = {});

/// The same from TOML text (`origin` names it in messages).
Scene parse_scene(const std::string& text, const std::string& origin,
                  const std::vector<std::string>& overrides = {});

}  // namespace relsph::solver

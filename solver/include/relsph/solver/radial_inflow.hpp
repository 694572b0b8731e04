#pragma once
// Michel (relativistic Bondi) accretion as the solver sets it up: the stationary, transonic,
// adiabatic inflow of P = K n^Gamma onto a Schwarzschild hole of mass M, in Kerr–Schild
// coordinates (metric.hpp, KerrSchild with spin 0). Computed here independently of the oracle
// (exact/michel.cpp solves the Bernoulli function for the temperature; this file solves it for the
// four-velocity).
//
// With the polytropic index m = 1/(Gamma - 1), T = P/n = K n^(1/m), h = 1 + (m + 1) T and
// u = |u^r|:
//   sonic point   u_c^2 = M/(2 r_c), T_c = (m/(m + 1)) u_c^2 / (1 - (m + 3) u_c^2)
//                 (c_s^2 = u_c^2 / (1 - 3 u_c^2) there),
//   baryon flux   n u r^2 = F = n_c u_c r_c^2,
//   Bernoulli     h^2 (1 - 2M/r + u^2) = B = h_c^2 (1 - 3M/(2 r_c)),
// so at each r, u is a root of G(u) = h(n = F/(u r^2))^2 (1 - 2M/r + u^2) - B. G -> +inf for
// u -> 0 and u -> inf, with one minimum between: the small root is subsonic (taken outside r_c),
// the large one supersonic (inside). Kerr–Schild time: g_tt = -(1 - 2M/r), g_tr = 2M/r,
// g_rr = 1 + 2M/r, so that u^t solves -f (u^t)^2 + (4M/r) u^r u^t + (1 + 2M/r)(u^r)^2 = -1,
// f = 1 - 2M/r; its regular root is u^t = (1 + (1 + 2M/r) u^2) / (sqrt(f + u^2) + (2M/r) u)
// for u^r = -u. The computing-frame density is N* = sqrt(-g) u^t n = u^t n (sqrt(-g) = 1), and
// the coordinate velocity dr/dt = u^r/u^t, radial.
#include <vector>

#include "relsph/solver/point_state.hpp"

namespace relsph::solver {

struct Scene;

class MichelInflow {
 public:
  /// The flow on [r_min, r_max] (0 < r_min < sonic_radius < r_max: the fall time is counted from
  /// it), tabulated in ln r and interpolated (cubic, relative error below 1e-10). Throws
  /// InputError for parameters without a transonic flow.
  MichelInflow(double gamma, double K, double sonic_radius, double mass, double r_min,
               double r_max);

  struct Radial {
    double n = 0.0;                        ///< rest-frame density
    double P = 0.0;                        ///< pressure K n^Gamma
    double ur = 0.0;                       ///< u^r < 0
    double ut = 0.0;                       ///< Kerr–Schild u^t
    double N() const { return ut * n; }    ///< computing-frame density N*
    double vr() const { return ur / ut; }  ///< dr/dt
  };
  /// The flow at r in [r_min, r_max] (outside: InputError).
  Radial at(double r) const;
  /// The same by root finding (no table): the table's source, and a check of it.
  Radial solve(double r) const;
  /// The rest mass crossing any sphere per unit time, 4 pi n |u^r| r^2.
  double accretion_rate() const;
  /// The Kerr–Schild time a fluid element takes to fall from the sonic radius to r in
  /// [r_min, r_max]: the integral of dr/v^r from r_c to r (negative outside r_c), integrated on
  /// the table (fourth order in its step) and interpolated as the flow is.
  double fall_time(double r) const;
  double sonic_radius() const { return r_c_; }

 private:
  double bernoulli_excess(double r, double u) const;  // G(u)
  Radial state(double r, double u) const;

  double gamma_ = 4.0 / 3.0;
  double K_ = 1.0;
  double r_c_ = 8.0;
  double mass_ = 1.0;
  double flux_ = 0.0;       // F = n u r^2
  double bernoulli_ = 0.0;  // B
  double interpolate(const std::vector<double>& table, double r) const;

  double log_r_min_ = 0.0;
  double dlog_r_ = 0.0;
  std::vector<double> log_u_;      // ln u on the grid of ln r
  std::vector<double> fall_time_;  // fall_time on the same grid
};

/// The Michel flow of the scene (initial.type = michel) at events of its D-dimensional box: N*,
/// P, u^t (as W) and the coordinate velocity, radial about the hole. About a moving hole
/// (metric.type = boosted_kerr_schild) the stationary flow of its rest frame is boosted
/// (lorentz_boost.hpp): n and P are the rest-frame flow's at the rest-frame radius, u^mu is its
/// u'^mu boosted, and N* = u^t n (sqrt(-g) = 1 in both frames).
template <int D>
DrivenState<D> michel_state(const Scene& scene);
/// The same at t = 0, for the placement.
template <int D>
PointProfile<D> michel_point_profile(const Scene& scene);

/// The shells of a Michel scene at resolution `count` (initial.placement = shells), laid out as
/// the stationary flow keeps them: every shell holds `per_shell` particles of baryon number
/// `nu`, and consecutive shells enclose the same baryon number per_shell nu, so that a shell
/// moves in time per_shell nu / Mdot to where the next one inside was and the pattern is
/// stationary (the reservoir feeds the inflow without injection). The shells cannot be isotropic
/// everywhere: their thickness over their spacing across varies as 1/(r^3 N*) (r^-3/2 inside the
/// sonic radius). They are isotropic at the sonic radius r_c with spacing a = r_c/count there
/// (count particles across it): nu = N*(r_c) a^3, per_shell = 4 pi count^2. (Shells isotropic at
/// every radius are stretched radially by the inflow until the kernel finds no neighbours across
/// them, which an SPH density sum overestimates: +20 % at 4 M after 10 M in a first test.)
struct ShellLayout {
  double nu = 0.0;
  long per_shell = 0;
  std::vector<double> radii;  ///< increasing, each at the middle of its shell's baryons
  double particles() const {
    return static_cast<double>(per_shell * static_cast<long>(radii.size()));
  }
};
ShellLayout michel_shells(const Scene& scene, long count);

/// The particles of the layout: each shell a Fibonacci lattice turned by a uniformly random
/// rotation (drawn from `seed`), so that the shells do not line up.
std::vector<Vec<3>> shell_points(const ShellLayout& layout, long seed);

/// About a moving hole, the shells' particles where their world lines cross the computing
/// frame's slice t = 0. The layout holds at rest-frame time t' = 0; the slice t = 0 is the
/// rest-frame slice t' = -V.x', so a particle at r0 on the direction e is moved along its stream
/// line to the radius r where the fall time from r0 equals -(V.e) r (one root: the fall time
/// falls faster than 1/|v^r| > 1 while (V.e) r changes by less), and boosted to the computing
/// frame. Particles that reach the absorbing radius are left out (the first step would remove
/// them). About a hole at rest: the points as they are.
std::vector<Vec<3>> michel_on_first_slice(const Scene& scene, const std::vector<Vec<3>>& points);

}  // namespace relsph::solver

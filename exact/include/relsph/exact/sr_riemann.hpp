#pragma once
// Exact solution of the 1-D special-relativistic Riemann problem with tangential velocities
// (Marti & Mueller 1994, J. Fluid Mech. 258, 317; Pons, Marti & Mueller 2000, J. Fluid Mech.
// 422, 125) for any Eos.
//
// Formulation. Each wave is computed in the frame that moves with the unperturbed state along
// x (its "x-rest frame"), where the normal velocity vanishes, and boosted back by adding
// rapidities; h*ut (ut = W vt) is invariant across both kinds of wave. This keeps every step
// exact for Lorentz factors of 10^6 and more:
//  * shock (p > p_a): Taub adiabat for h_b; with ut = 0 the relative Lorentz factor is
//    W_rel^2 = (e_a + p_b)(e_b + p_a) / ((e_a + p_a)(e_b + p_b)), e = rho h - p (no cancellation);
//    with ut != 0 the relative velocity follows from the mass flux j^2 = [p]/(h_a/rho_a -
//    h_b/rho_b) and the shock speed V = ±|j| / sqrt(j^2 + rho_a^2 W_a^2) as v = [p] / (V (rho_a h_a
//    W_a^2 + [p]));
//  * rarefaction (p < p_a): isentropic, with
//      d phi/d p = ∓ sqrt(h^2 + A^2 (1 - c_s^2)) / (rho c_s (h^2 + A^2)),  A = h ut,
//    which for A = 0 integrates to the Riemann invariant phi ± I(rho, p).
// The star pressure is the root of phi_L*(p) - phi_R*(p), bracketed and solved with Brent's
// method (GSL); vacuum is detected from the p -> 0 limit before any root finding.
#include <memory>
#include <string>
#include <vector>

#include "relsph/exact/eos.hpp"
#include "relsph/exact/state.hpp"

namespace relsph::exact {

enum class WaveKind { Shock, Rarefaction };

/// One of the two non-linear waves. Speeds are lab-frame velocities; the rapidities
/// (artanh of the speed) are kept as well because they stay exact near |speed| = 1.
struct Wave {
  WaveKind kind = WaveKind::Shock;
  double speed = 0.0;  ///< shock speed (shocks only)
  double head = 0.0;   ///< rarefaction head speed: the edge facing the unperturbed state
  double tail = 0.0;   ///< rarefaction tail speed: the edge facing the contact
  double speed_rapidity = 0.0;
  double head_rapidity = 0.0;
  double tail_rapidity = 0.0;
};

/// The two star states between the waves (vacuum: p = 0, zero densities).
struct StarRegion {
  double p = 0.0;
  double vx = 0.0;  ///< contact speed
  double rapidity = 0.0;
  double rho_left = 0.0;
  double rho_right = 0.0;
  double vt_left = 0.0;
  double vt_right = 0.0;
  double W_left = 1.0;
  double W_right = 1.0;
};

class RiemannSolver {
 public:
  RiemannSolver(std::shared_ptr<const Eos> eos, const PrimitiveState& left,
                const PrimitiveState& right);
  RiemannSolver(std::shared_ptr<const Eos> eos, const FlowState& left, const FlowState& right);

  const StarRegion& star() const { return star_; }
  const Wave& left_wave() const { return waves_[0]; }
  const Wave& right_wave() const { return waves_[1]; }
  bool vacuum() const { return vacuum_; }
  /// Two letters, left wave then right: "SS", "SR", "RS", "RR"; "RVR" when vacuum forms.
  std::string pattern() const;
  /// Velocities bounding the vacuum region (only when vacuum()).
  double vacuum_left_edge() const { return vacuum_edges_[0]; }
  double vacuum_right_edge() const { return vacuum_edges_[1]; }

  /// The solution at the similarity coordinate xi = (x - x0)/t.
  SampledState sample(double xi) const;
  /// Exact averages of rho, p, vx, vt, W and N over [x_l, x_r] at time t > 0 (discontinuities
  /// at the wave positions are split out; fans are integrated with GSL quadrature).
  /// The returned W is the average Lorentz factor and N the average of W rho.
  struct CellAverage {
    double rho, p, vx, vt, W, N;
  };
  CellAverage cell_average(double x_l, double x_r, double t, double x0) const;

  /// Similarity coordinates of every edge in the solution, increasing: shock, fan head/tail,
  /// contact, vacuum edges.
  std::vector<double> discontinuities() const;

  const Eos& eos() const { return *eos_; }
  const FlowState& left_state() const { return sides_[0].state; }
  const FlowState& right_state() const { return sides_[1].state; }

  /// Post-wave state on the wave curve of side (0 = left, 1 = right) at pressure p; exposed
  /// for tests of the jump conditions.
  FlowState wave_curve(int side, double p) const;

 private:
  struct Side {
    FlowState state;
    double h = 1.0;
    double cs = 0.0;
    double A = 0.0;  // h * ut, invariant across the wave
    int sign = -1;   // -1: left wave (moves towards -x), +1: right wave
  };
  double rapidity_gain(const Side& s, double p) const;  // phi_b = phi_a + sign * gain
  double rarefaction_integral(const Side& s, double p) const;
  double shock_rapidity(const Side& s, double p, double h_b, double rho_b) const;
  double shock_frame_speed(const Side& s, double p, double h_b, double rho_b) const;
  double characteristic_rapidity(const Side& s, double rho, double p, double rapidity) const;
  FlowState fan_state(const Side& s, double xi_rapidity) const;
  FlowState post_wave(const Side& s, double p) const;
  void solve();

  std::shared_ptr<const Eos> eos_;
  Side sides_[2];
  StarRegion star_;
  Wave waves_[2];
  FlowState star_states_[2];
  bool vacuum_ = false;
  double vacuum_edges_[2] = {0.0, 0.0};
  double vacuum_edge_rapidities_[2] = {0.0, 0.0};
};

}  // namespace relsph::exact

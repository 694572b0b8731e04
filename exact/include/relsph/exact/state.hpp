#pragma once
// Hydrodynamic states of the 1-D exact solutions, and the kinematic variables they are solved in.
#include <cmath>

namespace relsph::exact {

/// A 1-D flow state as users give it: rest-frame density rho, pressure p, normal velocity vx
/// and tangential velocity vt (|v|^2 = vx^2 + vt^2 < 1).
struct PrimitiveState {
  double rho = 1.0;
  double p = 1.0;
  double vx = 0.0;
  double vt = 0.0;
};

/// The same state in the variables the solvers work in, which stay exact for Lorentz factors
/// far beyond what a velocity near 1 can represent: the rapidity of the normal motion
/// phi = artanh(vx), and the tangential four-velocity ut = W vt.
/// Then W = cosh(phi) sqrt(1 + ut^2), vx = tanh(phi), vt = ut / W.
struct FlowState {
  double rho = 1.0;
  double p = 1.0;
  double rapidity = 0.0;
  double ut = 0.0;

  double lorentz_factor() const { return std::cosh(rapidity) * std::sqrt(1.0 + ut * ut); }
  double vx() const { return std::tanh(rapidity); }
  double vt() const { return ut / lorentz_factor(); }
  /// Computing-frame (lab) baryon density N = W rho.
  double lab_density() const { return lorentz_factor() * rho; }

  static FlowState from_primitive(const PrimitiveState& s) {
    const double one_minus_v2 = (1.0 - s.vx) * (1.0 + s.vx) - s.vt * s.vt;
    const double w = 1.0 / std::sqrt(one_minus_v2);
    return {s.rho, s.p, std::atanh(s.vx), w * s.vt};
  }
  /// Normal motion towards +x (sign = +1) or -x (sign = -1) with Lorentz factor W, no
  /// tangential velocity; exact for any W >= 1.
  static FlowState with_lorentz_factor(double rho, double p, double w, int sign) {
    return {rho, p, sign * std::acosh(w), 0.0};
  }
  PrimitiveState primitive() const { return {rho, p, vx(), vt()}; }
};

/// A solution value at one point.
struct SampledState {
  double rho = 0.0;                     ///< rest-frame density
  double p = 0.0;                       ///< pressure
  double vx = 0.0;                      ///< normal velocity
  double vt = 0.0;                      ///< tangential velocity
  double W = 1.0;                       ///< Lorentz factor
  double N() const { return W * rho; }  ///< computing-frame density

  static SampledState from_flow(const FlowState& f) {
    return {f.rho, f.p, f.vx(), f.vt(), f.lorentz_factor()};
  }
};

}  // namespace relsph::exact

#pragma once
// Independent physics checks of exact Riemann solutions: conserved variables and fluxes of
// 1-D special-relativistic hydrodynamics, written out here rather than taken from the solver.
#include <array>
#include <cmath>

#include "relsph/exact/eos.hpp"
#include "relsph/exact/state.hpp"

namespace relsph::exact::testing {

using Vec4 = std::array<double, 4>;

/// U = (D, S_x, S_t, tau + D) = (rho W, rho h W^2 vx, rho h W^2 vt, rho h W^2 - p).
inline Vec4 conserved(const Eos& eos, const FlowState& s) {
  const double w = s.lorentz_factor();
  const double h = s.p > 0.0 ? eos.enthalpy(s.rho, s.p) : 1.0;
  const double rhw2 = s.rho * h * w * w;
  return {s.rho * w, rhw2 * s.vx(), rhw2 * s.vt(), rhw2 - s.p};
}

/// F = (D vx, S_x vx + p, S_t vx, S_x).
inline Vec4 flux(const Eos& eos, const FlowState& s) {
  const Vec4 u = conserved(eos, s);
  const double vx = s.vx();
  return {u[0] * vx, u[1] * vx + s.p, u[2] * vx, u[1]};
}

/// Largest relative Rankine–Hugoniot residual |[F] - V [U]| over the four laws, each scaled by
/// the size of the terms that enter it.
inline double rankine_hugoniot_residual(const Eos& eos, const FlowState& a, const FlowState& b,
                                        double speed) {
  const Vec4 ua = conserved(eos, a);
  const Vec4 ub = conserved(eos, b);
  const Vec4 fa = flux(eos, a);
  const Vec4 fb = flux(eos, b);
  double worst = 0.0;
  for (int k = 0; k < 4; ++k) {
    const double r = (fb[k] - fa[k]) - speed * (ub[k] - ua[k]);
    const double scale =
        std::abs(fa[k]) + std::abs(fb[k]) + std::abs(speed) * (std::abs(ua[k]) + std::abs(ub[k]));
    if (scale > 0.0) worst = std::max(worst, std::abs(r) / scale);
  }
  return worst;
}

inline FlowState mirrored(const FlowState& s) { return {s.rho, s.p, -s.rapidity, s.ut}; }

}  // namespace relsph::exact::testing

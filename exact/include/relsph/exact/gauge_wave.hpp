#pragma once
// Minkowski solutions in gauge-wave coordinates, 1-D planar (multid_gr_tests.md §B4; the
// "Apples-with-Apples" gauge wave, Alcubierre et al. 2004). The metric
//   ds^2 = H (-dt^2 + dx^2) + dy^2 + dz^2,  H = 1 - A sin(2 pi (x - t) / d),  sqrt(-g) = H,
// is flat spacetime in wavy coordinates: with u = t - x and
//   F(u) = u - (A d / 2 pi) (cos(2 pi u / d) - 1),  dF/du = H,
// the Minkowski coordinates are
//   T = (F(t - x) + t + x) / 2,  X = (t + x - F(t - x)) / 2,
// so that T - X = F(t - x), T + X = t + x and -dT^2 + dX^2 = H (-dt^2 + dx^2). Any special-
// relativistic solution at (T, X) is therefore an exact solution at (t, x): the rest-frame n
// and P are scalars, and the four-velocity transforms as
//   u^t - u^x = (u^T - u^X) / H,  u^t + u^x = u^T + u^X  (u^y, u^z unchanged).
// F(u + d) = F(u) + d: a solution of period d in X stays periodic in x. At t = 0,
// T = -(A d / 4 pi)(cos(2 pi x / d) - 1) lies in [0, A d / 2 pi], so self-similar solutions
// (Riemann problems) are defined on the initial slice. d_x H = -(2 pi A / d) cos(2 pi (x - t)/d)
// and d_t H = -d_x H: the metric depends on time, so this tests the d_t g energy source.
// SPH variables: v^x = u^x / u^t, Theta = u^t, N* = H u^t n, S_x = h H u^x,
// eps-hat = h H u^t - P / (n u^t).
#include <functional>
#include <memory>

#include "relsph/exact/eos.hpp"
#include "relsph/exact/state.hpp"

namespace relsph::exact {

class GaugeWave {
 public:
  /// Amplitude |A| < 1 and wavelength d > 0 (§B4: A = 0.1, d = 1).
  explicit GaugeWave(double amplitude = 0.1, double wavelength = 1.0);

  double amplitude() const { return amplitude_; }
  double wavelength() const { return wavelength_; }
  double H(double t, double x) const;
  double dH_dx(double t, double x) const;
  double dH_dt(double t, double x) const { return -dH_dx(t, x); }

  /// F(u) and its inverse (F is strictly increasing; Brent's method on a bracket of width
  /// A d / pi around U).
  double F(double u) const;
  double F_inverse(double U) const;

  struct Event {
    double t = 0.0;  ///< time coordinate (T for a Minkowski event)
    double x = 0.0;  ///< space coordinate (X for a Minkowski event)
  };
  /// (t, x) -> (T, X).
  Event to_minkowski(double t, double x) const;
  /// (T, X) -> (t, x).
  Event from_minkowski(double T, double X) const;

  /// Time and space components of a vector.
  struct Vector {
    double time = 1.0;
    double space = 0.0;
  };
  /// (u^T, u^X) -> (u^t, u^x) at the gauge-wave event (t, x), from the null combinations
  /// u^T - u^X and u^T + u^X (which keep ultra-relativistic flow exact).
  Vector velocity_from_minkowski(double t, double x, double uT_minus_uX, double uT_plus_uX) const;
  /// (u^t, u^x) at (t, x) -> (u^T, u^X).
  Vector velocity_to_minkowski(double t, double x, double ut, double ux) const;

 private:
  double amplitude_;
  double wavelength_;
};

/// A special-relativistic solution, the state at Minkowski (T, X); e.g.
/// [&](double T, double X) { return advection.at(X, T); }.
using FlatSolution = std::function<SampledState(double T, double X)>;

/// A mapped state at one gauge-wave event.
struct GaugeWaveState {
  double t = 0.0;
  double x = 0.0;
  double T = 0.0;  ///< Minkowski event it came from
  double X = 0.0;
  double n = 0.0;  ///< rest-frame density
  double P = 0.0;  ///< pressure
  double h = 1.0;  ///< specific enthalpy
  double H = 1.0;  ///< metric function, = sqrt(-g)
  double ut = 1.0;
  double ux = 0.0;
  double uy = 0.0;  ///< transverse four-velocity (the flat solution's W v_t)

  double vx() const { return ux / ut; }  ///< coordinate velocity dx/dt
  double vy() const { return uy / ut; }  ///< dy/dt
  double N_star() const { return H * ut * n; }
  double Sx() const { return h * H * ux; }  ///< S_x = h u_x
  double Sy() const { return h * uy; }      ///< S_y = h u_y
  double canonical_energy() const { return h * H * ut - P / (n * ut); }
};

class GaugeWaveSolution {
 public:
  GaugeWaveSolution(const GaugeWave& wave, FlatSolution flat, std::shared_ptr<const Eos> eos);

  /// The sine case of issue 9: n = n_mean + amplitude sin(2 pi (X - V T)), P uniform, speed V,
  /// periodic on [0, 1) in X (exact::Advection::sine), ideal gas Gamma;
  /// defaults n = 1 + 0.5 sin 2 pi (X - 0.5 T), P = 1, V = 0.5, Gamma = 5/3, A = 0.1, d = 1.
  static GaugeWaveSolution sine(const GaugeWave& wave = GaugeWave(), double n_mean = 1.0,
                                double n_amplitude = 0.5, double P = 1.0, double V = 0.5,
                                double gamma = 5.0 / 3.0);

  const GaugeWave& wave() const { return wave_; }
  const Eos& eos() const { return *eos_; }
  /// The flat solution evaluated at the Minkowski event of (t, x), in gauge-wave variables.
  GaugeWaveState at(double t, double x) const;
  /// The flat solution's own state at Minkowski (T, X).
  SampledState flat(double T, double X) const { return flat_(T, X); }

 private:
  GaugeWave wave_;
  FlatSolution flat_;
  std::shared_ptr<const Eos> eos_;
};

}  // namespace relsph::exact

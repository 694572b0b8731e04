// Configurations on a fixed curved background (metric.hpp): 1-D planar metrics and Kerr–Schild
// (test particles in 1-D and 2-D, SPH in 3-D about a hole at rest or moving).
#include "relsph/solver/instances.hpp"
#include "relsph/solver/run_impl.hpp"

namespace relsph::solver::detail {

std::vector<Configuration> configurations_gr() {
  return {
      configuration<1, CubicSpline, IdealGasEos, SwitchedDissipation, true, GaugeWave>(),
      configuration<1, CubicSpline, IdealGasEos, NoDissipation, true, GaugeWave>(),
      configuration<1, CubicSpline, IdealGasEos, SwitchedDissipation, true, StaticLapse>(),
      configuration<1, CubicSpline, IdealGasEos, NoDissipation, true, StaticLapse>(),
      // Test particles (no SPH sums) through the horizon and on orbits in the equatorial plane.
      configuration<1, CubicSpline, IdealGasEos, NoDissipation, true, KerrSchild>(),
      configuration<2, CubicSpline, IdealGasEos, NoDissipation, true, KerrSchild>(),
      // SPH about a Schwarzschild hole in 3-D (Michel accretion; its scenes take Wendland C4,
      // whose density sum over the stretched shells errs less at a large eta, README).
      configuration<3, CubicSpline, IdealGasEos, SwitchedDissipation, true, KerrSchild>(),
      configuration<3, CubicSpline, IdealGasEos, NoDissipation, true, KerrSchild>(),
      configuration<3, WendlandC4, IdealGasEos, NoDissipation, true, KerrSchild>(),
      // The same about a moving hole (the boosted Michel inflow of the stress suite).
      configuration<3, CubicSpline, IdealGasEos, NoDissipation, true, BoostedKerrSchild>(),
  };
}

}  // namespace relsph::solver::detail

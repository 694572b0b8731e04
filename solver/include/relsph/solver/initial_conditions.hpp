#pragma once
// Initial conditions (SPEC.md §2, "Initial conditions"): the profiles N(s), P(s), v(s) of each
// scene type along the scene's line (scene.hpp, ProfileLine; in 1-D s = x), and particle
// placement. 1-D: equal baryon numbers (particle a sits where ∫ N dx = (a + 1/2) nu), uniform
// spacing with nu_a = ∫_cell N dx, or graded. 2-D/3-D (placement_multi_d.cpp): a square,
// hexagonal, cubic or close-packed lattice over the box with nu from the profile's cell average,
// or, for Riemann problems, one equal-nu lattice per state with a fixed number of transverse
// rows; the velocity v(s) points along the normal.
//
// The simple-wave profiles are computed here independently of exact/ (the oracle must not be
// the solver's own code): J- = artanh v - I(c_s), I = (2/sqrt(Gamma-1)) artanh(c_s/sqrt(Gamma-1)).
#include <functional>
#include <vector>

#include "relsph/solver/particles.hpp"
#include "relsph/solver/scene.hpp"

namespace relsph::solver {

struct InitialProfile {
  std::function<double(double)> lab_density;  ///< N(x)
  std::function<double(double)> pressure;     ///< P(x)
  std::function<double(double)> velocity;     ///< v(x), along the normal
  std::function<double(double)> tangential = [](double) { return 0.0; };  ///< v_t(x) (2-D/3-D)
  std::function<double(double)> lorentz;  ///< W(x), exact even where v is near 1
  std::vector<double> breaks;             ///< discontinuities of the profile
};

/// The profile of the scene at resolution `count` (0: initial.particles), which sets the width
/// of a smoothed Riemann jump (initial.smoothing, in particle spacings at that resolution).
InitialProfile make_profile(const Scene& scene, long count = 0);

/// In a curved metric ([metric], metric_profiles.cpp): the scene's profile as the metric's
/// coordinates see it: N(x) the computing-frame density N* = sqrt(-g) u^t n, v(x) the coordinate
/// velocity dx/dt, P(x) the pressure (the flat profile mapped through the gauge wave, or the
/// static lapse's stationary state).
InitialProfile make_metric_profile(const Scene& scene, const InitialProfile& flat);

/// Places the particles of the scene at resolution `count` (1-D: the particle number; 2-D/3-D:
/// the lattice count per unit length along x in the first state) and fills x, nu, the h guess,
/// v, gamma, P, the frozen flags (with their exact N and h), ids and the initial K.
template <int D>
ParticleSet<D> place_particles(const Scene& scene, const InitialProfile& profile, long count);

/// The box of a run at resolution `count`: as the scene gives it, except for Riemann lattices
/// with a fixed number of transverse rows (initial.rows), whose box across is that many rows.
Domain domain_at_resolution(const Scene& scene, long count);

/// About how many real particles the scene has at resolution `count` (before placing them).
double estimated_particles(const Scene& scene, long count);

/// Refuses (InputError) a resolution whose memory estimate exceeds the machine's memory:
/// estimated_particles times the bytes a particle needs in this dimension (fields, ghosts,
/// neighbour lists), checked before anything is allocated.
void check_memory(const Scene& scene, long count);

ParticleSet<1> place_particles_1d(const Scene& scene, const InitialProfile& profile, long count);
template <int D>
ParticleSet<D> place_particles_multi_d(const Scene& scene, const InitialProfile& profile,
                                       long count);

/// The cumulative baryon number ∫_xmin^x N dx on a fine table (exposed for tests).
class BaryonCumulative {
 public:
  BaryonCumulative(const std::function<double(double)>& density, double xmin, double xmax,
                   const std::vector<double>& breaks, long cells);
  double total() const { return cumulative_.back(); }
  /// The x with ∫_xmin^x N dx = target.
  double invert(double target) const;
  double integral(double a, double b) const;

 private:
  std::function<double(double)> density_;
  std::vector<double> edges_;
  std::vector<double> cumulative_;
};

}  // namespace relsph::solver

#pragma once
// Error measures of SPEC.md §6: volume-weighted L1 over particles,
//   L1(q) = sum_a V_a |q_a - q_ref(x_a)| / sum_a V_a,  V_a = nu_a / N_a (a D-volume),
// the relative L1 = L1(q) / mean|q_ref|, and convergence orders from a resolution ladder.
// Planar problems in 2-D/3-D are measured on their planar view (planar_view): each particle at
// its coordinate s along the scene's normal, with the velocity component along the normal, so
// the 1-D references and every function below apply unchanged.
#include <array>
#include <limits>
#include <map>
#include <nlohmann/json_fwd.hpp>
#include <string>
#include <vector>

#include "relsph/solver/output.hpp"
#include "relsph/verification/reference.hpp"

namespace relsph::verification {

/// The measured fields (N computing-frame density, n rest-frame density, v velocity, P pressure).
inline const std::vector<std::string>& all_fields() {
  static const std::vector<std::string> f{"N", "n", "v", "P"};
  return f;
}

struct NormOptions {
  bool exclude_frozen = true;  ///< frozen boundary particles are declared, not measured
  double region_min = -1e300;  ///< measure only particles inside [region_min, region_max]
  double region_max = 1e300;
  /// "auto": the reference is averaged over a particle's volume where a discontinuity of the
  /// reference lies inside it, else sampled at the particle; "point" or "cell" everywhere.
  std::string average = "auto";
  /// The dimension of the run: a particle's extent along the normal is V_a^(1/D).
  int dimension = 1;
};

/// The particles of a 2-D/3-D run projected on the scene's line: x = s (the coordinate along the
/// normal), v and S = their components along the normal; `dimension` becomes 1. Also returns the
/// distance of each particle from the line through the box corner along the normal (the
/// transverse position) in `transverse` when given. A 1-D table is returned as it is.
solver::ParticleTable planar_view(const solver::ParticleTable& state,
                                  const solver::ProfileLine& line,
                                  std::vector<double>* transverse = nullptr);

struct ErrorNorms {
  std::map<std::string, double> l1;
  std::map<std::string, double> l1_relative;
  long particles_measured = 0;
  long particles_averaged = 0;  ///< particles whose reference was a volume average
};

ErrorNorms l1_errors(const solver::ParticleTable& state, double time, const Reference& reference,
                     const NormOptions& options);
/// Explicit weights (another code's cells or particles, score.hpp): V_i, and optionally the
/// interval [lo_i, hi_i] over which the reference is averaged (empty: centred on x_i, of length
/// V_i^(1/D), as for particles).
struct Weights {
  std::vector<double> volume;
  std::vector<double> lo;
  std::vector<double> hi;
};
/// The same with the weights given; l1_errors above is this function with V_i = nu_i / N_i.
ErrorNorms l1_errors(const solver::ParticleTable& state, const Weights& weights, double time,
                     const Reference& reference, const NormOptions& options);

/// Test particles: l1["x"] the mean position error |x - x_exact| and l1["r"] the mean radius
/// error at `time` (trajectory_reference.cpp).
ErrorNorms trajectory_errors(const solver::ParticleTable& state, double time,
                             const TrajectoryReference& reference);

/// The same against a point reference (2-D/3-D), with point values: N, n, P, and v as the
/// norm of the vector difference |v_a - v_ref(x_a)|. The region [region_min, region_max] applies
/// to the distance |x_a| from the origin.
ErrorNorms l1_errors_at_points(const solver::ParticleTable& state, double time,
                               const PointReference& reference, const NormOptions& options);
/// Mean of |q/q_ref - 1| over the unfrozen particles with |x| in [r_min, r_max] (absolute, so
/// that an overshoot and an undershoot do not cancel).
double plateau_deviation_at_points(const solver::ParticleTable& state, double time,
                                   const PointReference& reference, const std::string& field,
                                   double r_min, double r_max);

/// Mean of q/q_ref - 1 over the unfrozen particles inside [x_min, x_max] (point values).
double plateau_deviation(const solver::ParticleTable& state, double time,
                         const Reference& reference, const std::string& field, double x_min,
                         double x_max);

/// Where `field` first crosses the level halfway between the reference's values at the window
/// ends, scanning [x_min, x_max] from left to right (linear interpolation between neighbours).
/// `sph` is the position measured on the particles, `exact` the same construction on the
/// reference sampled at 20 000 points; a shock's speed error is their difference over t. Throws
/// as check_front_window does.
struct FrontPosition {
  double sph = 0.0;
  double exact = 0.0;
  double level = 0.0;
  int sph_crossings = 0;  ///< how often the particles cross the level (noise shows as > 1)
};
/// Throws (solver::InputError) unless the reference has a jump across [x_min, x_max] at `time`
/// and crosses the halfway level exactly once there: a window that can serve a front check.
void check_front_window(const Reference& reference, double time, const std::string& field,
                        double x_min, double x_max);
FrontPosition front_position(const solver::ParticleTable& state, double time,
                             const Reference& reference, const std::string& field, double x_min,
                             double x_max);

/// The wall time at which the ladder reaches L1 = target, by log-log interpolation between the
/// two runs that bracket it (extrapolated from the nearest two when none do).
/// The wall time (and resolution) at which a ladder reaches a target error, log-log between the
/// two runs that bracket it. Beyond the ladder it extrapolates along the end pair by at most one
/// doubling of the resolution; further out, or when the end pair's errors do not fall, it is
/// not reached (wall_seconds and particles NaN, `note` says why).
struct TimeToError {
  double wall_seconds = std::numeric_limits<double>::quiet_NaN();
  double particles = std::numeric_limits<double>::quiet_NaN();
  bool extrapolated = false;
  bool reached = false;
  std::string note;
};
TimeToError time_to_error(const std::vector<double>& resolution, const std::vector<double>& wall,
                          const std::vector<double>& error, double target);
/// The metrics.json entry of each field's target (field -> {target, wall_seconds, particles,
/// extrapolated, reached[, note]}; null times when not reached), shared by verify and score.
nlohmann::json times_to_error_json(const std::map<std::string, double>& targets,
                                   const std::vector<double>& resolution,
                                   const std::vector<double>& wall,
                                   const std::map<std::string, std::vector<double>>& errors);

/// Least-squares slope p of log L1 = c - p log(resolution) (so p > 0 means convergence).
double fitted_order(const std::vector<double>& resolution, const std::vector<double>& error);
/// p between each pair of neighbouring resolutions.
std::vector<double> pairwise_orders(const std::vector<double>& resolution,
                                    const std::vector<double>& error);

}  // namespace relsph::verification

#pragma once
// The pieces of a run's verdict that the harness (relsph verify) and relsph score share, so
// that a gate is named and measured the same way for relsph's runs and another code's.
#include <map>
#include <nlohmann/json.hpp>
#include <string>

#include "relsph/solver/output.hpp"
#include "relsph/verification/reference.hpp"
#include "relsph/verification/verify_spec.hpp"

namespace relsph::verification {

/// A map of error norms as a JSON object.
nlohmann::json norms_json(const std::map<std::string, double>& norms);

/// The name of a plateau gate at a resolution, as metrics.json and the baselines spell it;
/// `absolute`: the mean |q/exact - 1| of a genuinely multi-D reference.
std::string plateau_gate_name(const PlateauCheck& check, long resolution, bool absolute = false);

/// A plateau check's value (signed; the gate takes its magnitude): the mean deviation of its field
/// (norms.hpp), against a point reference when `point` is given, else along the profile; and for
/// field "mdot" (Michel accretion, at points) the accretion rate -4 pi r^2 N* v^r averaged over
/// the volume of the unfrozen particles with |x| in the region, over the exact one's, minus 1
/// (the radial flux of N* v^i, sqrt(-g) = 1 in Kerr–Schild coordinates).
double plateau_value(const PlateauCheck& check, const solver::ParticleTable& state, double time,
                     const PointReference* point, const Reference* reference);

/// A front position checked against the exact one: the metrics entry, the gate's name and its
/// value |x - x_exact| (infinite when the front is not found in its window).
struct FrontVerdict {
  nlohmann::json entry;
  std::string gate_name;
  double offset = 0.0;
};
FrontVerdict check_front(const FrontCheck& check, const solver::ParticleTable& state, double time,
                         const Reference& reference, long resolution);

}  // namespace relsph::verification

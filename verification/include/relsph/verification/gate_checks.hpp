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

#pragma once
// The [verify] block of a scene: reference, measured fields, resolution ladders and gates.
#include <map>
#include <string>
#include <vector>

#include "relsph/solver/scene.hpp"
#include "relsph/solver/toml_schema.hpp"

namespace relsph::verification {

struct L1Bound {
  long particles = 0;
  std::map<std::string, double> max;  ///< field -> largest allowed L1
};

/// The mean of q/q_ref - 1 over the particles inside `region` must stay below max_relative
/// (e.g. the compression ratio on the wall-shock plateau).
struct PlateauCheck {
  std::string field;
  double region_min = 0.0;
  double region_max = 0.0;
  double max_relative = 0.0;
  long at_particles =
      0;  ///< checked only at this resolution (where the bound was measured); 0: all
};

/// The position of a front (a shock, a contact, a rarefaction's edge) must lie within
/// max_offset of the exact one: it crosses the level halfway between the reference's values at
/// the window ends (see front_position).
struct FrontCheck {
  std::string name;
  std::string field;
  double window_min = 0.0;
  double window_max = 0.0;
  double max_offset = 0.0;
  long at_particles = 0;  ///< checked only at this resolution; 0: all
};

struct VerifySpec {
  std::string reference;            ///< riemann | advection | wall_shock | simple_wave | self
  std::vector<std::string> fields;  ///< fields gated and reported first
  std::string average = "auto";
  double region_min = -1e300;
  double region_max = 1e300;
  std::vector<long> quick;  ///< ladder of the quick tier (CI)
  std::vector<long> full;   ///< ladder of the full tier (>= 4 resolutions)
  std::vector<L1Bound> max_l1;
  std::map<std::string, double> min_order;
  std::map<std::string, double> time_to_error;  ///< field -> target L1 whose wall time is reported
  std::map<std::string, double> max_drift;      ///< baryons | momentum | energy
  std::vector<PlateauCheck> plateaus;
  std::vector<FrontCheck> fronts;
  /// Run counters (summary.json "counters") with an upper bound, e.g. cold_floor = 0.
  std::map<std::string, long> max_counters;
  /// Non-empty: the scene lies beyond a stability limit and passes only when the gates whose
  /// names start with this text fail (e.g. "rejected_steps") while all others pass.
  std::string expect_failure;
  double regression_tolerance = 0.05;  ///< relative growth of L1 that fails the regression check
  bool bit_stable = false;             ///< norms must equal the baseline exactly
  std::string notes;

  const std::vector<long>& ladder(const std::string& tier) const {
    return tier == "quick" ? quick : full;
  }
};

/// Reads and checks the [verify] block against verify_schema() and the scene (errors name the
/// scene file and key).
VerifySpec read_verify_spec(const solver::Scene& scene);

/// Every key a [verify] block may hold (verify_schema.cpp).
const solver::schema::Schema& verify_schema();

}  // namespace relsph::verification

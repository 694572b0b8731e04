#pragma once
// What the parts of relsph score share (score_input.cpp reads the files, score_relsph_ladder.cpp
// relsph's own ladder, score.cpp scores them and writes the report).
#include <filesystem>
#include <iomanip>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "relsph/solver/scene.hpp"

namespace relsph::verification::score_detail {

/// A number with all its digits, for messages and the report.
inline std::string number_text(double x) {
  std::ostringstream s;
  s << std::setprecision(17) << x;
  return s.str();
}

/// relsph's ladder of `scene` from the metrics.json of a relsph verify report (its runs' L1 and
/// wall times, orders and times to error); an InputError naming the file if the report lacks the
/// scene or verified another version of it (the scene hash).
nlohmann::json relsph_ladder(const std::filesystem::path& report, const solver::Scene& scene);

}  // namespace relsph::verification::score_detail

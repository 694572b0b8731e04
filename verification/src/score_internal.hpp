#pragma once
// What the two halves of relsph score share (score_input.cpp reads the files, score.cpp scores
// them and writes the report).
#include <iomanip>
#include <sstream>
#include <string>

namespace relsph::verification::score_detail {

/// A number with all its digits, for messages and the report.
inline std::string number_text(double x) {
  std::ostringstream s;
  s << std::setprecision(17) << x;
  return s.str();
}

}  // namespace relsph::verification::score_detail

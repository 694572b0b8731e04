// relsph score's --relsph-report: relsph's own ladder of the scene from a relsph verify report,
// for the report to show beside the scored code's (score_internal.hpp).
#include <fstream>
#include <sstream>

#include "relsph/solver/errors.hpp"
#include "relsph/verification/harness.hpp"
#include "score_internal.hpp"

namespace relsph::verification::score_detail {

namespace fs = std::filesystem;
using nlohmann::json;
using solver::InputError;

namespace {

std::string read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream buf;
  buf << in.rdbuf();
  return buf.str();
}

}  // namespace

json relsph_ladder(const fs::path& report, const solver::Scene& scene) {
  const fs::path mfile = report / "metrics.json";
  if (!fs::is_regular_file(mfile))
    throw InputError("--relsph-report: " + mfile.string() + ": no such file");
  json m;
  try {
    m = json::parse(read_text(mfile));
  } catch (const json::exception& e) {
    throw InputError(mfile.string() + ": not JSON (" + e.what() + ")");
  }
  if (!m.contains("scenes") || !m["scenes"].contains(scene.name)) {
    throw InputError(mfile.string() + ": key 'scenes': no scene '" + scene.name +
                     "' (run relsph verify --scenes " + scene.name + ")");
  }
  const json& sj = m["scenes"][scene.name];
  const std::string hash = fnv1a_hex(scene.text);
  if (sj.contains("scene_hash") && sj["scene_hash"].get<std::string>() != hash) {
    throw InputError(mfile.string() + ": key 'scenes." + scene.name + ".scene_hash' = " +
                     sj["scene_hash"].dump() + ": relsph verified another version of " +
                     scene.origin + " (hash " + hash + ")");
  }
  json runs = json::array();
  for (const json& r : sj.value("runs", json::array())) {
    if (!r.contains("L1")) continue;
    runs.push_back({{"particles", r["particles"]},
                    {"L1", r["L1"]},
                    {"wall_seconds", r.value("wall_seconds", 0.0)}});
  }
  return {{"report", report.string()},
          {"tier", sj.value("tier", m.value("tier", ""))},
          {"scene_hash_checked", sj.contains("scene_hash")},
          {"runs", runs},
          {"order", sj.value("order", json::object())},
          {"pairwise_order", sj.value("pairwise_order", json::object())},
          {"time_to_error", sj.value("time_to_error", json::object())}};
}

}  // namespace relsph::verification::score_detail

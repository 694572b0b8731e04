// The scenes a verify run selects (harness_internal.hpp).
#include <algorithm>
#include <memory>

#include "harness_internal.hpp"
#include "relsph/solver/errors.hpp"
#include "relsph/verification/norms.hpp"
#include "relsph/verification/profiles.hpp"
#include "relsph/verification/reference.hpp"

namespace relsph::verification::detail {

std::vector<SceneEntry> load_scene_entries(const HarnessOptions& opt) {
  std::vector<fs::path> files;
  if (!fs::is_directory(opt.scene_dir)) {
    throw solver::InputError("scene directory '" + opt.scene_dir.string() + "' does not exist");
  }
  for (const auto& e : fs::directory_iterator(opt.scene_dir)) {
    if (e.path().extension() == ".toml") files.push_back(e.path());
  }
  std::sort(files.begin(), files.end());
  std::vector<SceneEntry> scenes;
  for (const auto& f : files) {
    solver::Scene s = solver::load_scene(f);
    if (!opt.scenes.empty() &&
        std::find(opt.scenes.begin(), opt.scenes.end(), s.name) == opt.scenes.end()) {
      continue;
    }
    if (!opt.overrides.empty()) s = solver::load_scene(f, opt.overrides);
    VerifySpec spec = read_verify_spec(s);
    // Front windows are checked against the exact reference now, not after the runs.
    if (!spec.fronts.empty() && is_point_reference(spec.reference)) {
      throw solver::InputError(s.origin +
                               ": key 'verify.front': front checks need a planar reference");
    }
    if (spec.fronts.empty() && spec.reference != "self" && !is_point_reference(spec.reference)) {
      // The exact reference is built now too, so that a scene it refuses (e.g. a periodic
      // Riemann problem whose interfaces' waves meet before time.t_end) fails before the runs.
      if (is_trajectory_reference(spec.reference)) {
        (void)make_trajectory_reference(s);
      } else {
        (void)make_exact_reference(s);
      }
    }
    if (!spec.fronts.empty() && spec.reference != "self") {
      const std::unique_ptr<Reference> reference = make_exact_reference(s);
      for (const FrontCheck& c : spec.fronts) {
        try {
          check_front_window(*reference, s.t_end, c.field, c.window_min, c.window_max);
        } catch (const solver::InputError& e) {
          throw solver::InputError(s.origin + ": key 'verify.front' (" + c.name + "): " + e.what());
        }
      }
    }
    scenes.push_back({std::move(s), std::move(spec)});
  }
  for (const auto& name : opt.scenes) {
    if (std::none_of(scenes.begin(), scenes.end(),
                     [&](const SceneEntry& e) { return e.scene.name == name; })) {
      throw solver::InputError("--scenes: no scene named '" + name + "' in " +
                               opt.scene_dir.string());
    }
  }
  if (scenes.empty()) throw solver::InputError("no scenes to verify in " + opt.scene_dir.string());
  return scenes;
}

}  // namespace relsph::verification::detail

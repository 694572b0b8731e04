#include "data_dir.hpp"

#include <system_error>

#include "cli_support.hpp"

namespace relsph::app {

namespace fs = std::filesystem;

fs::path find_data_dir(const std::string& option) {
  if (!option.empty()) {
    if (!fs::is_directory(option)) {
      throw UsageError("--data-dir: '" + option + "' is not a directory");
    }
    return option;
  }
  std::error_code ec;
  const fs::path exe = fs::canonical("/proc/self/exe", ec);
  if (ec) throw UsageError("cannot locate the relsph executable (/proc/self/exe); pass --data-dir");
  const fs::path exe_dir = exe.parent_path();
  if (fs::equivalent(exe_dir, RELSPH_BUILD_DIR, ec)) return RELSPH_SOURCE_DIR;
  const fs::path installed = (exe_dir / RELSPH_INSTALLED_DATA_DIR).lexically_normal();
  if (!fs::is_directory(installed)) {
    throw UsageError("no relsph data directory (scenes, baselines, report scripts) at '" +
                     installed.string() + "' (for the executable " + exe.string() + ")" +
                     "; install relsph with `cmake --install` or pass --data-dir DIR");
  }
  return installed;
}

}  // namespace relsph::app

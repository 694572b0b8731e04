#pragma once
// Where the relsph executable finds its data: the scene files, the regression baselines and the
// report scripts, laid out as in the source tree (verification/scenes, verification/baseline.json,
// verification/stress, reports). In order:
//  1. the directory given on the command line (`relsph verify --data-dir DIR`);
//  2. for the executable of a build tree (it sits at the top of the build directory): the
//     source tree it was built from;
//  3. otherwise the installed share directory, found relative to the executable
//     (<prefix>/bin/relsph -> <prefix>/share/relsph, CMAKE_INSTALL_DATADIR/relsph).
// An installed executable never falls back to a source tree.
#include <filesystem>
#include <string>

namespace relsph::app {

/// The data directory; `option` is the --data-dir value (empty: not given). Throws UsageError
/// when the directory does not exist, naming where it was looked for.
std::filesystem::path find_data_dir(const std::string& option = "");

}  // namespace relsph::app

#pragma once
#include <CLI/CLI.hpp>

namespace relsph::app {

/// `relsph report --merge DIR... --report OUT`: one report from the shards of a verification.
void register_report_command(CLI::App& parent, int& exit_status);

}  // namespace relsph::app

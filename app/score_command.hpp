#pragma once
#include <CLI/CLI.hpp>

namespace relsph::app {

/// `relsph score`: another code's 1-D output scored against a scene's reference and gates.
void register_score_command(CLI::App& parent, int& exit_status);

}  // namespace relsph::app

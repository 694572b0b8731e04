#pragma once
// What loading or parsing a scene throws (the InputError's message), or "" when it loads: how the
// scene tests check that bad input names its file, key and value.
#include <string>
#include <vector>

#include "relsph/solver/errors.hpp"
#include "relsph/solver/scene.hpp"

namespace relsph::solver::testing {

inline std::string load_error(const std::string& file,
                              const std::vector<std::string>& overrides = {}) {
  try {
    load_scene(file, overrides);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

inline std::string parse_error(const std::string& text,
                               const std::vector<std::string>& overrides = {}) {
  try {
    parse_scene(text, "scene.toml", overrides);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace relsph::solver::testing

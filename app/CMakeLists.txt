add_executable(relsph
  cli_support.cpp
  exact_command.cpp
  main.cpp
  report_command.cpp
  run_command.cpp
  score_command.cpp
  verify_command.cpp)
target_link_libraries(relsph PRIVATE relsph::exact relsph::solver relsph::verification CLI11::CLI11 nlohmann_json::nlohmann_json
                                     relsph_warnings)
# The executable sits at the top of the build tree: build/release/relsph.
set_target_properties(relsph PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
target_compile_definitions(relsph PRIVATE RELSPH_PYTHON="${Python3_EXECUTABLE}"
                                          RELSPH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

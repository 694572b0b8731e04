add_executable(relsph
  cli_support.cpp
  data_dir.cpp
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
# Where the data are (data_dir.hpp): the source tree for this build-tree binary, else the share
# directory relative to the installed executable (an absolute one if either directory is).
if(IS_ABSOLUTE "${CMAKE_INSTALL_BINDIR}" OR IS_ABSOLUTE "${RELSPH_INSTALL_DATADIR}")
  set(relsph_installed_data "${CMAKE_INSTALL_FULL_DATADIR}/relsph")
else()
  file(RELATIVE_PATH relsph_installed_data "/${CMAKE_INSTALL_BINDIR}" "/${RELSPH_INSTALL_DATADIR}")
endif()
target_compile_definitions(relsph PRIVATE RELSPH_PYTHON="${Python3_EXECUTABLE}"
                                          RELSPH_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                          RELSPH_BUILD_DIR="${PROJECT_BINARY_DIR}"
                                          RELSPH_INSTALLED_DATA_DIR="${relsph_installed_data}")

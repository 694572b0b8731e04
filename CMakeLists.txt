cmake_minimum_required(VERSION 3.25)
project(relsph VERSION 0.1.0 DESCRIPTION "Special-relativistic SPH with a verification harness"
        LANGUAGES C CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

option(RELSPH_BUILD_TESTS "Build the GoogleTest unit tests and register ctest suites" ON)
option(RELSPH_BUILD_BENCHMARKS "Build the Google Benchmark executable" ON)
option(RELSPH_WITH_OPENMP "Parallelise particle loops with OpenMP" ON)
option(RELSPH_SANITIZE "Build with address and undefined-behaviour sanitizers" OFF)
option(RELSPH_WERROR "Treat compiler warnings as errors (on in the presets: CI builds with it)" OFF)

# Installation directories (CMAKE_INSTALL_INCLUDEDIR, ...) before any target uses them.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
# Scenes, baselines and report scripts of an installed relsph (app/data_dir.hpp).
set(RELSPH_INSTALL_DATADIR ${CMAKE_INSTALL_DATADIR}/relsph)

# The tree is kept warning-free with these flags; the presets (and so CI) make them errors.
add_library(relsph_warnings INTERFACE)
target_compile_options(relsph_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow
                                                 -Wnon-virtual-dtor -Wcast-align -Wnull-dereference)
if(RELSPH_WERROR)
  target_compile_options(relsph_warnings INTERFACE -Werror)
endif()
# (The asan preset leaves RELSPH_WERROR off: with -fsanitize, GCC 12 reports false
# -Wmaybe-uninitialized warnings inside <regex>; the release build is the warnings gate.)
if(RELSPH_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(GSL REQUIRED)
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(tomlplusplus REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
if(RELSPH_WITH_OPENMP)
  find_package(OpenMP REQUIRED COMPONENTS CXX)
endif()

# The report scripts need Debian's interpreter (with matplotlib, numpy, h5py), not whatever
# python3 is first on PATH; the Python module (python/) is built for the same interpreter.
set(Python3_ROOT_DIR /usr)
set(Python3_FIND_STRATEGY LOCATION)
set(Python3_FIND_VIRTUALENV STANDARD)
find_package(Python3 REQUIRED COMPONENTS Interpreter OPTIONAL_COMPONENTS Development.Module)
execute_process(COMMAND ${Python3_EXECUTABLE} -c "import matplotlib, numpy, h5py"
                RESULT_VARIABLE relsph_python_ok OUTPUT_QUIET ERROR_QUIET)
if(NOT relsph_python_ok EQUAL 0)
  message(FATAL_ERROR "${Python3_EXECUTABLE} cannot import matplotlib, numpy and h5py; "
                      "run tools/setup.sh (it installs python3-matplotlib python3-numpy python3-h5py)")
endif()
message(STATUS "relsph: report interpreter ${Python3_EXECUTABLE}")

add_subdirectory(exact)
add_subdirectory(solver)
add_subdirectory(verification)
add_subdirectory(app)
add_subdirectory(python)

if(RELSPH_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
if(RELSPH_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()

# Installation: other codes can use the exact solutions with find_package(relsph) (only
# relsph::exact is exported; the warning flags stay private to this build).
install(TARGETS relsph_exact EXPORT relsphTargets
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY exact/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
# The relsph executable with what `relsph verify` and the reports read, laid out as in the
# source tree under <prefix>/share/relsph.
install(TARGETS relsph RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY verification/scenes verification/stress DESTINATION ${RELSPH_INSTALL_DATADIR}/verification)
install(FILES verification/baseline.json DESTINATION ${RELSPH_INSTALL_DATADIR}/verification)
install(PROGRAMS reports/make_report.py reports/plot_exact.py DESTINATION ${RELSPH_INSTALL_DATADIR}/reports)
# The modules make_report.py imports: what its parts share, its figures, and the score report.
install(FILES reports/report_common.py reports/report_figures.py reports/score_report.py
        DESTINATION ${RELSPH_INSTALL_DATADIR}/reports)
# Other codes' ladders drawn in the work-precision figure (make_report.py finds them here).
install(FILES verification/external/athena/athena_ladders.json
        DESTINATION ${RELSPH_INSTALL_DATADIR}/verification/external/athena)
install(EXPORT relsphTargets NAMESPACE relsph:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/relsph)
configure_package_config_file(cmake/relsphConfig.cmake.in
                              ${CMAKE_CURRENT_BINARY_DIR}/relsphConfig.cmake
                              INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/relsph)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/relsphConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/relsphConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/relsphConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/relsph)

include(GoogleTest)

# Unit tests (label `unit`, seconds): one executable per library, one file per header tested.
add_executable(relsph_exact_tests
  unit/exact/test_advection.cpp
  unit/exact/test_bound_orbit.cpp
  unit/exact/test_circular_orbit.cpp
  unit/exact/test_eos.cpp
  unit/exact/test_gauge_wave.cpp
  unit/exact/test_geodesic.cpp
  unit/exact/test_kerr_schild.cpp
  unit/exact/test_michel.cpp
  unit/exact/test_noh.cpp
  unit/exact/test_periodic_lapse.cpp
  unit/exact/test_radial_infall.cpp
  unit/exact/test_oracle.cpp
  unit/exact/test_simple_wave.cpp
  unit/exact/test_sr_riemann.cpp
  unit/exact/test_vortex.cpp
  unit/exact/test_wall_shock.cpp)
target_link_libraries(relsph_exact_tests PRIVATE relsph::exact GTest::gtest_main
                                                 nlohmann_json::nlohmann_json relsph_warnings)
target_compile_definitions(relsph_exact_tests PRIVATE
  RELSPH_ORACLE_JSON="${CMAKE_CURRENT_SOURCE_DIR}/oracle/riemann_oracle.json")
gtest_discover_tests(relsph_exact_tests PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)

add_executable(relsph_solver_tests
  unit/solver/test_dissipation_switch.cpp
  unit/solver/test_kernels.cpp
  unit/solver/test_metric.cpp
  unit/solver/test_boosted_metric.cpp
  unit/solver/test_moving_hole.cpp
  unit/solver/test_neighbours.cpp
  unit/solver/test_pair_sums.cpp
  unit/solver/test_radial_zones.cpp
  unit/solver/test_integral_gradients.cpp
  unit/solver/test_reconstruction.cpp
  unit/solver/test_recovery.cpp
  unit/solver/test_run.cpp
  unit/solver/test_scene.cpp
  unit/solver/test_simulation.cpp
  unit/solver/test_density_iteration.cpp
  unit/solver/test_leapfrog.cpp
  unit/solver/test_block_steps.cpp
  unit/solver/test_time_step.cpp)
target_link_libraries(relsph_solver_tests PRIVATE relsph::solver GTest::gtest_main relsph_warnings)
target_compile_definitions(relsph_solver_tests PRIVATE
  RELSPH_SCENE_DIR="${PROJECT_SOURCE_DIR}/verification/scenes"
  RELSPH_STRESS_SCENE_DIR="${PROJECT_SOURCE_DIR}/verification/stress")
gtest_discover_tests(relsph_solver_tests PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)
# Its own executable: it replaces the global operator new to count allocations.
add_executable(relsph_allocation_tests unit/solver/test_allocations.cpp)
target_link_libraries(relsph_allocation_tests PRIVATE relsph::solver GTest::gtest_main relsph_warnings)
# GCC 12 misreads the replaced operator new/delete pair as mismatched.
target_compile_options(relsph_allocation_tests PRIVATE -Wno-mismatched-new-delete)
gtest_discover_tests(relsph_allocation_tests PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)

# A curved metric without its components must not compile (metric.hpp, MetricPolicy): the file is
# compiled as it is (the static_assert must fire) and, as a control, with a complete metric.
get_target_property(relsph_eigen_include Eigen3::Eigen INTERFACE_INCLUDE_DIRECTORIES)
set(relsph_compile_fail_command ${CMAKE_CXX_COMPILER} -std=c++20 -fsyntax-only
    -I${PROJECT_SOURCE_DIR}/solver/include -I${relsph_eigen_include}
    ${CMAKE_CURRENT_SOURCE_DIR}/compile_fail/incomplete_metric.cpp)
add_test(NAME compile_fail.incomplete_metric COMMAND ${relsph_compile_fail_command})
set_tests_properties(compile_fail.incomplete_metric PROPERTIES LABELS unit
  PASS_REGULAR_EXPRESSION "curved but does not provide its components")
add_test(NAME compile_fail.complete_metric_control COMMAND ${relsph_compile_fail_command} -DRELSPH_CONTROL)
set_tests_properties(compile_fail.complete_metric_control PROPERTIES LABELS unit)

# Harness tests: norms and orders on synthetic data, gates that must fail.
add_executable(relsph_verification_tests unit/verification/test_michel_setup.cpp
                                         unit/verification/test_norms.cpp
                                         unit/verification/test_verify_spec.cpp)
target_link_libraries(relsph_verification_tests PRIVATE relsph::verification GTest::gtest_main
                                                       relsph_warnings)
target_compile_definitions(relsph_verification_tests PRIVATE
  RELSPH_SCENE_DIR="${PROJECT_SOURCE_DIR}/verification/scenes"
  RELSPH_STRESS_SCENE_DIR="${PROJECT_SOURCE_DIR}/verification/stress")
gtest_discover_tests(relsph_verification_tests PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)
# relsph score and sharded verification: files and shards made by the tests, a few runs of at
# most 400 particles (seconds), and the command's exit status on bad input.
add_executable(relsph_score_tests unit/verification/test_score.cpp unit/verification/test_shard.cpp)
target_link_libraries(relsph_score_tests PRIVATE relsph::verification GTest::gtest_main relsph_warnings)
target_compile_definitions(relsph_score_tests PRIVATE
  RELSPH_SCENE_DIR="${PROJECT_SOURCE_DIR}/verification/scenes" RELSPH_BINARY="$<TARGET_FILE:relsph>")
add_dependencies(relsph_score_tests relsph)
gtest_discover_tests(relsph_score_tests PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)
# Another code's ladders as data (verification/external/athena): relsph score on the committed
# Athena++ CSV files must give the L1 values and orders of athena_ladders.json to 1e-9 relative,
# and so must the independent Python L1 (relsph_exact) when the module is built (seconds).
set(relsph_athena_env "PYTHONDONTWRITEBYTECODE=1")
set(relsph_athena_args "")
if(TARGET relsph_exact_python)
  set(relsph_athena_env "PYTHONPATH=${PROJECT_BINARY_DIR}/python;PYTHONDONTWRITEBYTECODE=1")
  set(relsph_athena_args --require-python)
endif()
add_test(NAME external.athena_ladders
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/external/test_athena_ladders.py
                 --relsph $<TARGET_FILE:relsph> --work ${PROJECT_BINARY_DIR}/tests/external_athena
                 ${relsph_athena_args})
set_tests_properties(external.athena_ladders PROPERTIES LABELS unit TIMEOUT 120
                     ENVIRONMENT "${relsph_athena_env}")
# The report script on broken metrics (failed runs, NaN and null values, no orders, a time to
# error not reached) from a real quick ladder of one scene, and the Athena++ points (seconds).
add_test(NAME report.broken_metrics
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/report/test_report_robust.py
                 --relsph $<TARGET_FILE:relsph> --work ${PROJECT_BINARY_DIR}/tests/report_robust
                 --external ${PROJECT_SOURCE_DIR}/verification/external/athena/athena_ladders.json)
set_tests_properties(report.broken_metrics PROPERTIES LABELS unit TIMEOUT 300
                     ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1")
# Gate tests run real ladders (tens of seconds): label `verification`.
add_executable(relsph_gate_tests unit/verification/test_gates.cpp)
target_link_libraries(relsph_gate_tests PRIVATE relsph::verification GTest::gtest_main relsph_warnings)
target_compile_definitions(relsph_gate_tests PRIVATE
  RELSPH_SCENE_DIR="${PROJECT_SOURCE_DIR}/verification/scenes")
gtest_discover_tests(relsph_gate_tests PROPERTIES LABELS verification DISCOVERY_TIMEOUT 60)

# Verification: every scene's quick ladder is a ctest test (label `verification`, CI); the full
# ladders have label `long`. Each gates on the scene's [verify] block and the blessed baseline.
file(GLOB relsph_scene_files CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/verification/scenes/*.toml)
foreach(scene_file ${relsph_scene_files})
  get_filename_component(scene ${scene_file} NAME_WE)
  add_test(NAME verify.quick.${scene}
           COMMAND relsph verify --suite standard --tier quick --scenes ${scene} --jobs 1 --no-progress --no-report
                   --report ${PROJECT_BINARY_DIR}/verification/quick/${scene})
  set_tests_properties(verify.quick.${scene} PROPERTIES LABELS verification TIMEOUT 1200)
  add_test(NAME verify.full.${scene}
           COMMAND relsph verify --suite standard --tier full --scenes ${scene} --jobs 2 --no-progress --no-report
                   --report ${PROJECT_BINARY_DIR}/verification/full/${scene})
  set_tests_properties(verify.full.${scene} PROPERTIES LABELS long TIMEOUT 7200)
endforeach()
# Stress suite (label `stress`): each case of verification/stress at its quick resolution.
file(GLOB relsph_stress_files CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/verification/stress/*.toml)
foreach(scene_file ${relsph_stress_files})
  get_filename_component(scene ${scene_file} NAME_WE)
  add_test(NAME stress.${scene}
           COMMAND relsph verify --suite stress --tier quick --scenes ${scene} --jobs 1 --no-progress
                   --no-report --report ${PROJECT_BINARY_DIR}/verification/stress/${scene})
  set_tests_properties(stress.${scene} PROPERTIES LABELS stress TIMEOUT 1200)
  if(scene MATCHES "^blast_ratio_1e[468]$|^sine_100_crossings$")
    set_tests_properties(stress.${scene} PROPERTIES COST 40)  # start the long cases first
  endif()
endforeach()
# The report pipeline itself (matplotlib figures, Markdown and HTML) on one cheap scene.
add_test(NAME verify.report
         COMMAND relsph verify --suite standard --tier quick --scenes simple_wave --jobs 2 --no-progress
                 --report ${PROJECT_BINARY_DIR}/verification/report_check)
set_tests_properties(verify.report PROPERTIES LABELS verification TIMEOUT 600)

# Fuzz test of the scene parser and the command line (issue 11): several hundred scene files and
# flag sets made with a fixed seed from verification/scenes, each refused with exit status 2, a
# message naming file, key and value, and no output (tests/fuzz; pytest, about 16 s on 2 cores in
# the release build and 231 s under ASan, where each of its ~730 runs of relsph starts slowly).
execute_process(COMMAND ${Python3_EXECUTABLE} -c "import pytest"
                RESULT_VARIABLE relsph_fuzz_pytest_missing OUTPUT_QUIET ERROR_QUIET)
if(relsph_fuzz_pytest_missing)
  message(STATUS "relsph: ${Python3_EXECUTABLE} has no pytest: fuzz.bad_input is not registered "
                 "(apt-get install python3-pytest)")
else()
  add_test(NAME fuzz.bad_input
           COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/fuzz)
  set_tests_properties(fuzz.bad_input PROPERTIES LABELS unit TIMEOUT 900 ENVIRONMENT
    "RELSPH_CLI=$<TARGET_FILE:relsph>;RELSPH_SCENE_DIR=${PROJECT_SOURCE_DIR}/verification/scenes;PYTHONDONTWRITEBYTECODE=1")
endif()

# Installation (label unit, seconds): `cmake --install` of this build tree into a temporary
# prefix (fixture install.setup, removed by install.cleanup), then from outside the source tree
# a project using find_package(relsph) (tests/consumer), the installed `relsph verify` and its
# report, and the installed Python module.
string(MD5 relsph_tree_hash "${PROJECT_BINARY_DIR}")
string(SUBSTRING "${relsph_tree_hash}" 0 12 relsph_tree_hash)
if(DEFINED ENV{TMPDIR} AND IS_DIRECTORY "$ENV{TMPDIR}")
  set(relsph_install_root "$ENV{TMPDIR}/relsph-install-test-${relsph_tree_hash}")
else()
  set(relsph_install_root "/tmp/relsph-install-test-${relsph_tree_hash}")
endif()
add_test(NAME install.setup
         COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DROOT=${relsph_install_root}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/install/setup.cmake)
add_test(NAME install.cleanup COMMAND ${CMAKE_COMMAND} -E rm -rf ${relsph_install_root})
set_tests_properties(install.setup PROPERTIES FIXTURES_SETUP relsph_install LABELS unit TIMEOUT 300)
set_tests_properties(install.cleanup PROPERTIES FIXTURES_CLEANUP relsph_install LABELS unit)
add_test(NAME install.consumer
         COMMAND ${CMAKE_COMMAND} -DROOT=${relsph_install_root} -DSOURCE=${CMAKE_CURRENT_SOURCE_DIR}/consumer
                 "-DGENERATOR=${CMAKE_GENERATOR}" -DCXX=${CMAKE_CXX_COMPILER}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/install/consumer.cmake)
add_test(NAME install.verify
         COMMAND ${CMAKE_COMMAND} -DROOT=${relsph_install_root} -DBINDIR=${CMAKE_INSTALL_BINDIR}
                 -DDATADIR=${RELSPH_INSTALL_DATADIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/install/verify.cmake)
set_tests_properties(install.consumer install.verify PROPERTIES
                     FIXTURES_REQUIRED relsph_install LABELS unit TIMEOUT 300)

# The Python module relsph_exact (python/): pytest against the CLI and closed forms, with the
# module of this build tree; and the installed module from the prefix's site-packages.
if(TARGET relsph_exact_python)
  execute_process(COMMAND ${Python3_EXECUTABLE} -c "import pytest"
                  RESULT_VARIABLE relsph_pytest_missing OUTPUT_QUIET ERROR_QUIET)
  if(relsph_pytest_missing)
    message(STATUS "relsph: ${Python3_EXECUTABLE} has no pytest: the Python tests are not "
                   "registered (apt-get install python3-pytest, as tools/setup.sh does)")
  else()
    add_test(NAME python.relsph_exact
             COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/python)
    set_tests_properties(python.relsph_exact PROPERTIES LABELS unit TIMEOUT 300 ENVIRONMENT
      "PYTHONPATH=${PROJECT_BINARY_DIR}/python;RELSPH_CLI=$<TARGET_FILE:relsph>;PYTHONDONTWRITEBYTECODE=1")
  endif()
  if(IS_ABSOLUTE "${RELSPH_PYTHON_INSTALL_DIR}")
    set(relsph_installed_site "${RELSPH_PYTHON_INSTALL_DIR}")
  else()
    set(relsph_installed_site "${relsph_install_root}/prefix/${RELSPH_PYTHON_INSTALL_DIR}")
  endif()
  add_test(NAME install.python
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/install/python_installed.py
                   ${relsph_installed_site})
  set_tests_properties(install.python PROPERTIES FIXTURES_REQUIRED relsph_install LABELS unit
                       TIMEOUT 60 ENVIRONMENT PYTHONDONTWRITEBYTECODE=1)
endif()

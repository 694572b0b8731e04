# relsph_verification: references from scenes, error norms, the multi-resolution harness.
add_library(relsph_verification
  src/gate_checks.cpp
  src/harness.cpp
  src/harness_evaluate.cpp
  src/harness_jobs.cpp
  src/harness_scaling.cpp
  src/harness_scenes.cpp
  src/norms.cpp
  src/profiles.cpp
  src/metric_reference.cpp
  src/point_reference.cpp
  src/trajectory_reference.cpp
  src/reference.cpp
  src/score.cpp
  src/score_input.cpp
  src/score_relsph_ladder.cpp
  src/shard.cpp
  src/verify_schema.cpp
  src/verify_spec.cpp)
add_library(relsph::verification ALIAS relsph_verification)
target_include_directories(relsph_verification PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(relsph_verification PUBLIC relsph::exact relsph::solver PRIVATE relsph_warnings)
target_compile_definitions(relsph_verification PRIVATE RELSPH_BUILD_TYPE="${CMAKE_BUILD_TYPE}")
find_package(Threads REQUIRED)
target_link_libraries(relsph_verification PRIVATE Threads::Threads)
# relsph score reads other codes' HDF5 files.
target_link_libraries(relsph_verification PRIVATE hdf5::hdf5)

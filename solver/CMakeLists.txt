# relsph_solver: the SR-SPH library. It never includes exact/ (the oracle stays independent).
add_library(relsph_solver
  src/dispatch.cpp
  src/initial_conditions.cpp
  src/instances_1d_m4.cpp
  src/instances_1d_wendland.cpp
  src/instances_2d.cpp
  src/instances_3d.cpp
  src/instances_gr.cpp
  src/memory_estimate.cpp
  src/metric_profiles.cpp
  src/placement_multi_d.cpp
  src/radial_inflow.cpp
  src/output.cpp
  src/scene.cpp
  src/scene_dissipation.cpp
  src/scene_initial.cpp
  src/scene_metric.cpp
  src/scene_schema.cpp
  src/scene_toml.cpp)
add_library(relsph::solver ALIAS relsph_solver)
target_include_directories(relsph_solver PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(relsph_solver
  PUBLIC Eigen3::Eigen tomlplusplus::tomlplusplus nlohmann_json::nlohmann_json
  PRIVATE hdf5::hdf5 relsph_warnings)
if(RELSPH_WITH_OPENMP)
  target_link_libraries(relsph_solver PUBLIC OpenMP::OpenMP_CXX)
else()
  target_compile_options(relsph_solver PUBLIC -Wno-unknown-pragmas)
endif()

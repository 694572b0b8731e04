# relsph_exact: exact reference solutions. Depends on GSL only; never on the solver.
add_library(relsph_exact
  src/advection.cpp
  src/bound_orbit.cpp
  src/circular_orbit.cpp
  src/eos.cpp
  src/gauge_wave.cpp
  src/geodesic.cpp
  src/gsl_tools.cpp
  src/kerr_schild.cpp
  src/michel.cpp
  src/noh.cpp
  src/periodic_lapse.cpp
  src/radial_infall.cpp
  src/simple_wave.cpp
  src/sr_riemann.cpp
  src/vortex.cpp
  src/wall_shock.cpp)
add_library(relsph::exact ALIAS relsph_exact)
target_include_directories(relsph_exact PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
# The headers need C++17 (std::optional); the library itself is built as C++20.
target_compile_features(relsph_exact PUBLIC cxx_std_17)
# The warning flags as compile options only, so that the exported target carries no trace of them.
target_compile_options(relsph_exact PRIVATE $<TARGET_PROPERTY:relsph_warnings,INTERFACE_COMPILE_OPTIONS>)
target_link_libraries(relsph_exact PUBLIC GSL::gsl)
set_target_properties(relsph_exact PROPERTIES EXPORT_NAME exact)

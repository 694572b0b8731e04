# relsph_exact: the exact solutions as a Python module (pybind11), built into <build>/python/ for
# the interpreter the top level found (Debian's /usr/bin/python3) and installed under the
# prefix's site-packages. Optional: without pybind11 or Python's headers the rest still builds.
find_package(pybind11 2.6 CONFIG QUIET)
if(NOT pybind11_FOUND OR NOT Python3_Development.Module_FOUND)
  message(STATUS "relsph: Python module relsph_exact NOT built (needs pybind11 and the headers of "
                 "${Python3_EXECUTABLE}: apt-get install pybind11-dev python3-pybind11 python3-dev, "
                 "as tools/setup.sh does)")
  return()
endif()

# Installed under <prefix>/lib/python3.X/site-packages (override for another layout).
set(RELSPH_PYTHON_INSTALL_DIR
    "${CMAKE_INSTALL_LIBDIR}/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/site-packages"
    CACHE STRING "Where cmake --install puts the relsph_exact module (relative: under the prefix)")

# NO_EXTRAS: built with the project's flags only (no pybind11 link-time optimisation or strip step).
pybind11_add_module(relsph_exact_python MODULE NO_EXTRAS relsph_exact.cpp bind_gr.cpp)
target_link_libraries(relsph_exact_python PRIVATE relsph::exact relsph_warnings)
target_compile_definitions(relsph_exact_python PRIVATE RELSPH_VERSION="${PROJECT_VERSION}")
set_target_properties(relsph_exact_python PROPERTIES
  OUTPUT_NAME relsph_exact
  LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python)
install(TARGETS relsph_exact_python LIBRARY DESTINATION ${RELSPH_PYTHON_INSTALL_DIR})
message(STATUS "relsph: Python module relsph_exact for ${Python3_EXECUTABLE} "
               "(${PROJECT_BINARY_DIR}/python, installed to ${RELSPH_PYTHON_INSTALL_DIR})")

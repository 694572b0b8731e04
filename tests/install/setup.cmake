# ctest fixture install.setup: a fresh `cmake --install` of the build tree BUILD_DIR into
# ROOT/prefix (ROOT is removed first).
#   cmake -DBUILD_DIR=... -DROOT=... -P setup.cmake
file(REMOVE_RECURSE "${ROOT}")
execute_process(COMMAND "${CMAKE_COMMAND}" --install "${BUILD_DIR}" --prefix "${ROOT}/prefix"
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "cmake --install ${BUILD_DIR} --prefix ${ROOT}/prefix failed (${rc}):\n${out}${err}")
endif()
message(STATUS "installed ${BUILD_DIR} into ${ROOT}/prefix")

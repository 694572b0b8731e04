# A project outside relsph that uses the installed exact solutions, as another code would:
# configured and built by the ctest test install.consumer against a fresh `cmake --install`.
cmake_minimum_required(VERSION 3.25)
project(relsph_consumer LANGUAGES CXX)

find_package(relsph 0.1 REQUIRED)
add_executable(consumer consumer.cpp)
target_link_libraries(consumer PRIVATE relsph::exact)

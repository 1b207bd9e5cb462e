# The simulator application of generated code (MIT, like the rest of runtime/):
# the command line, sweep orchestration and threads, CSV/JSON/summary writing and
# statistics, as the static library nhgen_simulator. A generated main.cpp
# implements nhgen::CompiledModel (runtime/nhgen/simulator.hpp: the model's
# closed loop, compiled in its own translation unit) and calls nhgen::sim_main,
# defined here. Standard C++17 and threads only.
#
# Used twice: by nhgen's build (add_subdirectory(runtime/simulator); nhgen
# links generated code against the archive, generator/build/install_layout.h),
# and by a generated simulator's standalone CMakeLists.txt (add_subdirectory of
# this folder from NHGEN_RUNTIME_DIR).
cmake_minimum_required(VERSION 3.15)
if(NOT DEFINED PROJECT_NAME)
  project(nhgen_simulator LANGUAGES CXX)
endif()
find_package(Threads REQUIRED)
# the runtime headers (nhgen/): the parent folder in the source tree, given by an
# installed package's standalone build
if(NOT DEFINED NHGEN_SIMULATOR_RUNTIME_DIR)
  get_filename_component(NHGEN_SIMULATOR_RUNTIME_DIR "${CMAKE_CURRENT_LIST_DIR}/.." ABSOLUTE)
endif()
add_library(nhgen_simulator STATIC
  ${CMAKE_CURRENT_LIST_DIR}/src/cli.cpp
  ${CMAKE_CURRENT_LIST_DIR}/src/sweep.cpp)
target_compile_features(nhgen_simulator PUBLIC cxx_std_17)
set_target_properties(nhgen_simulator PROPERTIES CXX_EXTENSIONS OFF POSITION_INDEPENDENT_CODE ON)
# nhgen/ (what emitted code includes) and nhgen_sim/ (this library's own headers)
# (nhgen_sim/ is not installed: only the library's sources and its tests read it)
target_include_directories(nhgen_simulator PUBLIC
  "$<BUILD_INTERFACE:${NHGEN_SIMULATOR_RUNTIME_DIR}>" "$<BUILD_INTERFACE:${CMAKE_CURRENT_LIST_DIR}>"
  "$<INSTALL_INTERFACE:include>")
target_link_libraries(nhgen_simulator PUBLIC Threads::Threads)

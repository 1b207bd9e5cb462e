# The simulator application of generated code (MIT, like the rest of runtime/):
# the command line, sweep orchestration and threads, CSV/JSON/summary writing and
# statistics, as the static library nhgen_simulator (and, where MPI is installed,
# nhgen_simulator_mpi: the same over an MPI job's ranks). A generated main.cpp
# implements nhgen::CompiledModel (runtime/nhgen/simulator.hpp: the model's
# closed loop, compiled in its own translation unit) and calls nhgen::sim_main,
# defined here. Standard C++17 and threads only (and MPI for nhgen_simulator_mpi).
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
# the application without its process group, shared by both libraries below
set(NHGEN_SIMULATOR_SOURCES
  ${CMAKE_CURRENT_LIST_DIR}/src/cli.cpp
  ${CMAKE_CURRENT_LIST_DIR}/src/sweep.cpp
  ${CMAKE_CURRENT_LIST_DIR}/src/sweep_journal.cpp)
function(nhgen_simulator_library name group_source)
  add_library(${name} STATIC ${NHGEN_SIMULATOR_SOURCES} ${group_source})
  target_compile_features(${name} PUBLIC cxx_std_17)
  set_target_properties(${name} PROPERTIES CXX_EXTENSIONS OFF POSITION_INDEPENDENT_CODE ON)
  # nhgen/ (what emitted code includes) and nhgen_sim/ (this library's own headers)
  # (nhgen_sim/ is not installed: only the library's sources and its tests read it)
  target_include_directories(${name} PUBLIC
    "$<BUILD_INTERFACE:${NHGEN_SIMULATOR_RUNTIME_DIR}>" "$<BUILD_INTERFACE:${CMAKE_CURRENT_LIST_DIR}>"
    "$<INSTALL_INTERFACE:include>")
  target_link_libraries(${name} PUBLIC Threads::Threads)
endfunction()
# one process
nhgen_simulator_library(nhgen_simulator ${CMAKE_CURRENT_LIST_DIR}/src/process_group_single.cpp)
# the ranks of an MPI job (mpirun, srun), when MPI is installed (Debian: libopenmpi-dev);
# NHGEN_WITH_MPI=OFF leaves it out
option(NHGEN_WITH_MPI "build nhgen_simulator_mpi, the simulator application over MPI ranks" ON)
if(NHGEN_WITH_MPI)
  set(MPI_CXX_SKIP_MPICXX ON)  # MPI's C interface only: no C++ bindings library
  find_package(MPI COMPONENTS CXX QUIET)
endif()
if(NHGEN_WITH_MPI AND MPI_CXX_FOUND)
  nhgen_simulator_library(nhgen_simulator_mpi ${CMAKE_CURRENT_LIST_DIR}/src/process_group_mpi.cpp)
  target_link_libraries(nhgen_simulator_mpi PUBLIC MPI::MPI_CXX)
  set(NHGEN_SIMULATOR_MPI ON PARENT_SCOPE)
  set(NHGEN_MPI_LIBRARIES "${MPI_CXX_LIBRARIES}" PARENT_SCOPE)  # what a program linking the archive adds
else()
  set(NHGEN_SIMULATOR_MPI OFF PARENT_SCOPE)
endif()

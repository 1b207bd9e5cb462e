cmake_minimum_required(VERSION 3.22)  # gtest_discover_tests(TEST_FILTER) in tests/
project(nhgen VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

find_package(PkgConfig REQUIRED)
pkg_check_modules(GINAC REQUIRED IMPORTED_TARGET ginac)
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(fmt REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED)

# Reliability builds (docs/reliability.md); both are off by default.
#  NHGEN_FUZZ=ON: only the libFuzzer target over the spec front end (fuzz/), clang only.
#  NHGEN_SANITIZE=ON: everything built with AddressSanitizer + UBSan (the CI sanitizer tier).
option(NHGEN_FUZZ "Build only the libFuzzer target fuzz/nhgen_fuzz_spec (clang)" OFF)
option(NHGEN_SANITIZE "Build with -fsanitize=address,undefined" OFF)

if(NHGEN_FUZZ)
  add_subdirectory(fuzz)
  return()
endif()

if(NHGEN_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined)
endif()

# kainjow mustache (header only, Debian: libkainjow-mustache-dev) is required:
# the emitter renders templates/ with it, and the template golden tests in
# tests/runtime_test.cpp compare its rendering with checked-in files. Missing,
# it is a configure error (those tests once vanished silently without it).
find_path(NHGEN_MUSTACHE_INCLUDE_DIR kainjow/mustache.hpp
          DOC "directory holding kainjow/mustache.hpp")
if(NOT NHGEN_MUSTACHE_INCLUDE_DIR)
  message(FATAL_ERROR "kainjow/mustache.hpp not found: install libkainjow-mustache-dev "
                      "or set NHGEN_MUSTACHE_INCLUDE_DIR")
endif()

# The simulator application of generated code (runtime/simulator/): a static
# library that `nhgen run` links each spec's main.cpp against, so a spec's
# compile compiles only what was emitted for it. Written where install_layout
# finds it beside the executable (build/lib/nhgen/, as <prefix>/lib/nhgen/ in an
# install). Built with its own flags only (no sanitizer: generated code that
# links it is compiled without one).
add_subdirectory(runtime/simulator)
set_target_properties(nhgen_simulator PROPERTIES
  ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib/nhgen
  COMPILE_OPTIONS "-Wall;-Wextra;-pedantic")
# `nhgen sweep --ranks N` links the same main.cpp against nhgen_simulator_mpi and
# MPI's libraries instead, and starts it with mpirun (when MPI was found)
if(NHGEN_SIMULATOR_MPI)
  set_target_properties(nhgen_simulator_mpi PROPERTIES
    ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib/nhgen
    COMPILE_OPTIONS "-Wall;-Wextra;-pedantic")
  message(STATUS "MPI found: nhgen sweep --ranks N (mpirun: ${MPIEXEC_EXECUTABLE})")
else()
  message(STATUS "MPI not found: nhgen sweep --ranks is refused (Debian: libopenmpi-dev openmpi-bin)")
endif()

# The report's plotting library: uPlot (MIT, ~50 kB) from npm, pinned with its
# integrity hash in web/package-lock.json, installed by `npm ci` at build time
# and copied to build/report/, where nhgen finds it (and, installed, in
# share/nhgen/report/); report.html inlines it. The same install brings
# playwright-core for the browser test (tests/report/). An offline build (a
# distribution's package) sets NHGEN_UPLOT_DIR to a folder holding uPlot's
# dist/ files and LICENSE (node_modules/uplot of an earlier install): no npm
# then, and the browser test is skipped.
set(NHGEN_UPLOT_DIR "" CACHE PATH "folder with uPlot.iife.min.js, uPlot.min.css and LICENSE (empty: npm ci)")
set(NHGEN_WEB_DIR ${CMAKE_BINARY_DIR}/web)
set(NHGEN_REPORT_ASSETS ${CMAKE_BINARY_DIR}/report/uPlot.iife.min.js ${CMAKE_BINARY_DIR}/report/uPlot.min.css
                        ${CMAKE_BINARY_DIR}/report/LICENSE.uPlot)
file(MAKE_DIRECTORY ${NHGEN_WEB_DIR} ${CMAKE_BINARY_DIR}/report)
if(NHGEN_UPLOT_DIR)
  foreach(f uPlot.iife.min.js uPlot.min.css LICENSE)
    if(NOT EXISTS ${NHGEN_UPLOT_DIR}/${f})
      message(FATAL_ERROR "NHGEN_UPLOT_DIR=${NHGEN_UPLOT_DIR} has no ${f}")
    endif()
  endforeach()
  add_custom_command(OUTPUT ${NHGEN_REPORT_ASSETS}
    COMMAND ${CMAKE_COMMAND} -E copy ${NHGEN_UPLOT_DIR}/uPlot.iife.min.js ${NHGEN_UPLOT_DIR}/uPlot.min.css
            ${CMAKE_BINARY_DIR}/report
    COMMAND ${CMAKE_COMMAND} -E copy ${NHGEN_UPLOT_DIR}/LICENSE ${CMAKE_BINARY_DIR}/report/LICENSE.uPlot
    DEPENDS ${NHGEN_UPLOT_DIR}/uPlot.iife.min.js
    COMMENT "Copying uPlot from ${NHGEN_UPLOT_DIR}")
else()
  find_program(NHGEN_NPM npm DOC "npm, to install web/package-lock.json")
  if(NOT NHGEN_NPM)
    message(FATAL_ERROR "npm not found: the HTML report inlines uPlot from npm (web/package-lock.json); "
                        "install Node.js and npm (Debian: apt-get install npm), or set NHGEN_UPLOT_DIR")
  endif()
  add_custom_command(OUTPUT ${NHGEN_REPORT_ASSETS} ${NHGEN_WEB_DIR}/node_modules/.package-lock.json
    COMMAND ${CMAKE_COMMAND} -E copy_if_different ${PROJECT_SOURCE_DIR}/web/package.json
            ${PROJECT_SOURCE_DIR}/web/package-lock.json ${NHGEN_WEB_DIR}
    COMMAND ${NHGEN_NPM} ci --no-audit --no-fund --loglevel=error
    COMMAND ${CMAKE_COMMAND} -E copy node_modules/uplot/dist/uPlot.iife.min.js node_modules/uplot/dist/uPlot.min.css
            ${CMAKE_BINARY_DIR}/report
    COMMAND ${CMAKE_COMMAND} -E copy node_modules/uplot/LICENSE ${CMAKE_BINARY_DIR}/report/LICENSE.uPlot
    WORKING_DIRECTORY ${NHGEN_WEB_DIR}
    DEPENDS ${PROJECT_SOURCE_DIR}/web/package.json ${PROJECT_SOURCE_DIR}/web/package-lock.json
    COMMENT "Installing the report's npm packages (web/package-lock.json)")
endif()
add_custom_target(nhgen_report_assets ALL DEPENDS ${NHGEN_REPORT_ASSETS})

add_subdirectory(generator)
add_dependencies(nhgen nhgen_simulator nhgen_report_assets)

# The standard headers of emitted code (runtime/pch/nhgen_std.hpp) precompiled
# for `nhgen run`'s compiles (GCC only): a spec's compile then parses only the
# model and runtime/nhgen/. NHGEN_PCH_FLAGS are simulator_flags() of
# generator/build/simulator_build.cpp without -DNHGEN_NO_ODEINT; compiler.txt
# records them and the compiler, and nhgen uses the header only when its own
# compile matches both (generator/build/install_layout.h); its third line holds
# link flags for that compiler (recorded_link_flags in simulator_build.h).
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  set(NHGEN_PCH_DIR ${CMAKE_BINARY_DIR}/lib/nhgen/pch)
  set(NHGEN_PCH_FLAGS -std=c++17 -O1 -DNDEBUG -pthread)
  file(REAL_PATH ${CMAKE_CXX_COMPILER} NHGEN_PCH_COMPILER)
  list(JOIN NHGEN_PCH_FLAGS " " NHGEN_PCH_FLAGS_TEXT)
  # gold links a spec's simulator in about a third of ld's time (docs/performance.md);
  # recorded as compiler.txt's third line only where a test link with it works
  include(CheckLinkerFlag)
  check_linker_flag(CXX "-fuse-ld=gold" NHGEN_GOLD_LINKS)
  set(NHGEN_SIM_LINK_FLAGS "")
  if(NHGEN_GOLD_LINKS)
    set(NHGEN_SIM_LINK_FLAGS "-fuse-ld=gold")
  endif()
  file(WRITE ${NHGEN_PCH_DIR}/compiler.txt "${NHGEN_PCH_COMPILER}\n${NHGEN_PCH_FLAGS_TEXT}\n${NHGEN_SIM_LINK_FLAGS}\n")
  add_custom_command(OUTPUT ${NHGEN_PCH_DIR}/nhgen_std.hpp.gch
    COMMAND ${CMAKE_COMMAND} -E copy ${PROJECT_SOURCE_DIR}/runtime/pch/nhgen_std.hpp ${NHGEN_PCH_DIR}/nhgen_std.hpp
    COMMAND ${CMAKE_CXX_COMPILER} ${NHGEN_PCH_FLAGS} -x c++-header ${NHGEN_PCH_DIR}/nhgen_std.hpp
            -o ${NHGEN_PCH_DIR}/nhgen_std.hpp.gch
    DEPENDS ${PROJECT_SOURCE_DIR}/runtime/pch/nhgen_std.hpp
    COMMENT "Precompiling the standard headers of emitted code")
  add_custom_target(nhgen_pch ALL DEPENDS ${NHGEN_PCH_DIR}/nhgen_std.hpp.gch)
  add_dependencies(nhgen nhgen_pch)
  install(DIRECTORY ${NHGEN_PCH_DIR}/ DESTINATION lib/nhgen/pch)
endif()
target_compile_definitions(nhgen_build PRIVATE NHGEN_SIMULATOR_LIBRARY="$<TARGET_FILE:nhgen_simulator>")
if(NHGEN_SIMULATOR_MPI)
  add_dependencies(nhgen nhgen_simulator_mpi)
  list(JOIN NHGEN_MPI_LIBRARIES "|" NHGEN_MPI_LINK)  # ";" would end the definition
  target_compile_definitions(nhgen_build PRIVATE
    NHGEN_SIMULATOR_MPI_LIBRARY="$<TARGET_FILE:nhgen_simulator_mpi>"
    NHGEN_MPI_LINK="${NHGEN_MPI_LINK}" NHGEN_MPIEXEC="${MPIEXEC_EXECUTABLE}")
endif()
target_include_directories(nhgen_emit SYSTEM PUBLIC ${NHGEN_MUSTACHE_INCLUDE_DIR})
# SLEEF's vector math (Debian: libsleef-dev): a sweep's simulator steps its
# samples in SIMD lanes with it (runtime/nhgen/simulate_lanes.hpp, GCC on
# x86-64). Without it sweeps run one sample at a time.
find_library(NHGEN_SLEEF_LIBRARY sleef)
if(NHGEN_SLEEF_LIBRARY AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
  target_compile_definitions(nhgen_build PRIVATE NHGEN_SLEEF_LIBRARY="${NHGEN_SLEEF_LIBRARY}")
  message(STATUS "SLEEF found: sweeps step their samples in SIMD lanes (${NHGEN_SLEEF_LIBRARY})")
else()
  message(STATUS "SLEEF not found: sweeps run one sample at a time (Debian: libsleef-dev)")
endif()

# The runtime headers generated code includes, as a target (nhgen::runtime in the package).
add_library(nhgen_runtime INTERFACE)
target_include_directories(nhgen_runtime INTERFACE "$<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/runtime>"
                                                   "$<INSTALL_INTERFACE:include>")
target_compile_features(nhgen_runtime INTERFACE cxx_std_17)
set_target_properties(nhgen_runtime PROPERTIES EXPORT_NAME runtime)
set_target_properties(nhgen_simulator PROPERTIES EXPORT_NAME simulator)

# The install (docs/packaging.md): a Debian-style layout that nhgen finds
# relative to its executable (generator/build/install_layout.h):
#   bin/nhgen, include/nhgen/ + include/nhgen_odeint/ (runtime headers, MIT),
#   lib/nhgen/libnhgen_simulator.a, lib/cmake/nhgen/ (the CMake package),
#   share/nhgen/templates/, share/nhgen/simulator/ (the simulator application's
#   sources, for generated standalone CMakeLists.txt), share/doc/nhgen/ (licences).
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
install(TARGETS nhgen EXPORT nhgenTargets RUNTIME DESTINATION bin)
install(TARGETS nhgen_simulator EXPORT nhgenTargets ARCHIVE DESTINATION lib/nhgen)
if(NHGEN_SIMULATOR_MPI)
  install(TARGETS nhgen_simulator_mpi ARCHIVE DESTINATION lib/nhgen)
endif()
install(TARGETS nhgen_runtime EXPORT nhgenTargets)
install(DIRECTORY runtime/nhgen runtime/nhgen_odeint DESTINATION include)
install(DIRECTORY runtime/simulator/ DESTINATION share/nhgen/simulator)
install(DIRECTORY templates/ DESTINATION share/nhgen/templates)
install(FILES ${NHGEN_REPORT_ASSETS} DESTINATION share/nhgen/report)
install(FILES LICENSE DESTINATION share/doc/nhgen RENAME LICENSE)
install(FILES runtime/LICENSE DESTINATION share/doc/nhgen RENAME LICENSE.runtime-MIT)
install(EXPORT nhgenTargets NAMESPACE nhgen:: DESTINATION lib/cmake/nhgen)
configure_package_config_file(cmake/nhgenConfig.cmake.in ${CMAKE_BINARY_DIR}/cmake/nhgenConfig.cmake
                              INSTALL_DESTINATION lib/cmake/nhgen)
write_basic_package_version_file(${CMAKE_BINARY_DIR}/cmake/nhgenConfigVersion.cmake
                                 VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/cmake/nhgenConfig.cmake ${CMAKE_BINARY_DIR}/cmake/nhgenConfigVersion.cmake
              cmake/nhgenGenerate.cmake
        DESTINATION lib/cmake/nhgen)

include(CTest)
if(BUILD_TESTING)
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()

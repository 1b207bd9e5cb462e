# The generator links GiNaC and is GPL-2.0-or-later (see LICENSE).
#
# One static library per stage, each linking only to the stages below it
# (docs/architecture.md draws the order). Every source includes headers as
# "<stage>/<file>.h" from this folder; nhgen_check_layering()
# (cmake/check_layering.cmake) refuses, at configure time and again on every
# build, a source that includes a header of a stage above its own, so an
# upward include fails the build instead of growing a cycle.
set(NHGEN_STAGES algebra eval spec analysis transform synthesis sim emit build report cli)

include(${PROJECT_SOURCE_DIR}/cmake/check_layering.cmake)
nhgen_check_layering(${CMAKE_CURRENT_SOURCE_DIR} ${NHGEN_STAGES})
# and on every build (an include edited since the configure step): every stage
# library depends on this check, which reads the sources' include lines only
string(REPLACE ";" "," NHGEN_STAGE_LIST "${NHGEN_STAGES}")
add_custom_target(nhgen_layering
  COMMAND ${CMAKE_COMMAND} -DGENERATOR_DIR=${CMAKE_CURRENT_SOURCE_DIR} -DSTAGES=${NHGEN_STAGE_LIST}
          -P ${PROJECT_SOURCE_DIR}/cmake/check_layering.cmake
  COMMENT "Checking that every stage includes only the stages below it")

# nhgen_stage(<stage> <stages below it that it links> ... [PACKAGES <libraries>])
function(nhgen_stage stage)
  cmake_parse_arguments(ARG "" "" "LINKS;PACKAGES" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${stage}/*.cpp)
  add_library(nhgen_${stage} STATIC ${sources})
  add_dependencies(nhgen_${stage} nhgen_layering)
  target_include_directories(nhgen_${stage} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_options(nhgen_${stage} PRIVATE -Wall -Wextra)
  foreach(below IN LISTS ARG_LINKS)
    target_link_libraries(nhgen_${stage} PUBLIC nhgen_${below})
  endforeach()
  target_link_libraries(nhgen_${stage} PUBLIC ${ARG_PACKAGES})
endfunction()

nhgen_stage(algebra PACKAGES PkgConfig::GINAC fmt::fmt)
nhgen_stage(eval LINKS algebra)
nhgen_stage(spec LINKS algebra eval PACKAGES yaml-cpp)
nhgen_stage(analysis LINKS spec eval PACKAGES Eigen3::Eigen)
nhgen_stage(transform LINKS analysis)
nhgen_stage(synthesis LINKS transform)
nhgen_stage(sim LINKS synthesis)
# the reference simulator runs the same run-time planners as generated code, and
# `run --no-compile` writes its outputs with the simulator application's library
target_include_directories(nhgen_sim PUBLIC ${PROJECT_SOURCE_DIR}/runtime)
target_link_libraries(nhgen_sim PUBLIC nhgen_simulator)
nhgen_stage(emit LINKS synthesis)
nhgen_stage(build LINKS emit)
nhgen_stage(report LINKS sim build PACKAGES nlohmann_json::nlohmann_json)
target_compile_definitions(nhgen_emit PRIVATE NHGEN_VERSION="${PROJECT_VERSION}")
target_compile_definitions(nhgen_report PRIVATE NHGEN_VERSION="${PROJECT_VERSION}")
target_compile_definitions(nhgen_build PRIVATE NHGEN_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                               NHGEN_REPORT_ASSETS_DIR="${CMAKE_BINARY_DIR}/report")

# Every stage, for the tests: what the command line links, without the command line.
add_library(nhgen_core INTERFACE)
target_link_libraries(nhgen_core INTERFACE nhgen_report)
target_compile_definitions(nhgen_core INTERFACE NHGEN_VERSION="${PROJECT_VERSION}" NHGEN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# cli/: argument parsing and wiring only, compiled into the executable alone.
file(GLOB NHGEN_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
add_executable(nhgen ${NHGEN_CLI_SOURCES})
target_link_libraries(nhgen PRIVATE nhgen_report CLI11::CLI11)
target_compile_definitions(nhgen PRIVATE NHGEN_VERSION="${PROJECT_VERSION}")
target_compile_options(nhgen PRIVATE -Wall -Wextra)
set_target_properties(nhgen PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

# The generator links GiNaC and is GPL-2.0-or-later (see LICENSE).
#
# One static library per stage, each linking only to the stages below it
# (docs/architecture.md draws the order). Every source includes headers as
# "<stage>/<file>.h" from this folder; nhgen_check_layering() below refuses,
# at configure time, a source that includes a header of a stage above its own,
# so an upward include fails the build instead of growing a cycle.
set(NHGEN_STAGES algebra eval spec analysis transform synthesis sim emit build report cli)

function(nhgen_check_layering)
  list(LENGTH NHGEN_STAGES count)
  foreach(stage IN LISTS NHGEN_STAGES)
    list(FIND NHGEN_STAGES ${stage} own)
    file(GLOB files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${stage}/*.h ${CMAKE_CURRENT_SOURCE_DIR}/${stage}/*.cpp)
    foreach(file IN LISTS files)
      file(STRINGS ${file} includes REGEX "^#include \"[a-z_]+/")
      foreach(line IN LISTS includes)
        string(REGEX REPLACE "^#include \"([a-z_]+)/.*" "\\1" used "${line}")
        list(FIND NHGEN_STAGES ${used} index)
        if(index GREATER own)
          file(RELATIVE_PATH shown ${CMAKE_CURRENT_SOURCE_DIR} ${file})
          message(FATAL_ERROR "generator/${shown}: includes ${used}/, a stage above ${stage}/ "
                              "(the order is ${NHGEN_STAGES}; docs/architecture.md)")
        endif()
      endforeach()
    endforeach()
  endforeach()
endfunction()
nhgen_check_layering()

# nhgen_stage(<stage> <stages below it that it links> ... [PACKAGES <libraries>])
function(nhgen_stage stage)
  cmake_parse_arguments(ARG "" "" "LINKS;PACKAGES" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${stage}/*.cpp)
  add_library(nhgen_${stage} STATIC ${sources})
  target_include_directories(nhgen_${stage} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_options(nhgen_${stage} PRIVATE -Wall -Wextra)
  foreach(below IN LISTS ARG_LINKS)
    target_link_libraries(nhgen_${stage} PUBLIC nhgen_${below})
  endforeach()
  target_link_libraries(nhgen_${stage} PUBLIC ${ARG_PACKAGES})
endfunction()

nhgen_stage(algebra PACKAGES PkgConfig::GINAC fmt::fmt)
nhgen_stage(eval LINKS algebra)
nhgen_stage(spec LINKS algebra PACKAGES yaml-cpp)
nhgen_stage(analysis LINKS spec eval PACKAGES Eigen3::Eigen)
nhgen_stage(transform LINKS analysis)
nhgen_stage(synthesis LINKS transform)
nhgen_stage(sim LINKS synthesis)
nhgen_stage(emit LINKS synthesis)
nhgen_stage(build LINKS emit)
nhgen_stage(report LINKS sim build PACKAGES nlohmann_json::nlohmann_json)
target_compile_definitions(nhgen_emit PRIVATE NHGEN_VERSION="${PROJECT_VERSION}")
target_compile_definitions(nhgen_build PRIVATE NHGEN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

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

# nhgen_check_layering(<generator dir> <stage>...): stops with FATAL_ERROR when a
# source of a stage includes "<later stage>/..." (docs/architecture.md). Used
# by generator/CMakeLists.txt at configure time, and as a script by the test
# Layering.UpwardIncludeIsRefused (cmake -DGENERATOR_DIR=... -DSTAGES=... -P).
function(nhgen_check_layering dir)
  set(stages ${ARGN})
  foreach(stage IN LISTS stages)
    list(FIND stages ${stage} own)
    file(GLOB files ${dir}/${stage}/*.h ${dir}/${stage}/*.cpp)
    foreach(file IN LISTS files)
      file(STRINGS ${file} includes REGEX "^#include \"[a-z_]+/")
      foreach(line IN LISTS includes)
        string(REGEX REPLACE "^#include \"([a-z_]+)/.*" "\\1" used "${line}")
        list(FIND stages ${used} index)
        if(index GREATER own)
          file(RELATIVE_PATH shown ${dir} ${file})
          message(FATAL_ERROR "generator/${shown}: includes ${used}/, a stage above ${stage}/ "
                              "(the order is ${stages}; docs/architecture.md)")
        endif()
      endforeach()
    endforeach()
  endforeach()
endfunction()

if(CMAKE_SCRIPT_MODE_FILE AND GENERATOR_DIR)
  string(REPLACE "," ";" stage_list "${STAGES}")
  nhgen_check_layering(${GENERATOR_DIR} ${stage_list})
endif()

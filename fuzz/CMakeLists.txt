# libFuzzer target over the spec front end (configured by -DNHGEN_FUZZ=ON, clang only).
# Builds only what parse_system needs: the algebra, eval (the operation table
# the expression parser reads) and spec stages.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "NHGEN_FUZZ=ON needs clang (-DCMAKE_CXX_COMPILER=clang++-14)")
endif()
file(GLOB NHGEN_FUZZ_SPEC_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/generator/algebra/*.cpp
     ${PROJECT_SOURCE_DIR}/generator/eval/*.cpp ${PROJECT_SOURCE_DIR}/generator/spec/*.cpp)
set(NHGEN_FUZZ_FLAGS -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined
    -fno-omit-frame-pointer -g)
set(NHGEN_FUZZ_OBJ_FLAGS -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined
    -fno-omit-frame-pointer -g)

add_library(nhgen_fuzz_spec_lib STATIC
  ${NHGEN_FUZZ_SPEC_SOURCES})
target_include_directories(nhgen_fuzz_spec_lib PUBLIC ${PROJECT_SOURCE_DIR}/generator)
target_compile_definitions(nhgen_fuzz_spec_lib PUBLIC NHGEN_VERSION="${PROJECT_VERSION}"
                           NHGEN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_compile_options(nhgen_fuzz_spec_lib PRIVATE ${NHGEN_FUZZ_OBJ_FLAGS})
target_link_libraries(nhgen_fuzz_spec_lib PUBLIC PkgConfig::GINAC fmt::fmt yaml-cpp)

add_executable(nhgen_fuzz_spec spec_fuzzer.cpp)
target_compile_options(nhgen_fuzz_spec PRIVATE ${NHGEN_FUZZ_FLAGS})
target_link_options(nhgen_fuzz_spec PRIVATE ${NHGEN_FUZZ_FLAGS})
target_link_libraries(nhgen_fuzz_spec PRIVATE nhgen_fuzz_spec_lib)
set_target_properties(nhgen_fuzz_spec PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

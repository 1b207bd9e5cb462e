add_executable(nhgen_tests
  test_support.cpp
  algebra_test.cpp
  lie_bracket_test.cpp
  larc_test.cpp
  constraints_test.cpp
  spec_errors_test.cpp
  cli_test.cpp
  chained_form_test.cpp
)
target_include_directories(nhgen_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(nhgen_tests PRIVATE nhgen_core GTest::gtest_main)
target_compile_definitions(nhgen_tests PRIVATE
  NHGEN_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  NHGEN_BINARY="$<TARGET_FILE:nhgen>")
add_dependencies(nhgen_tests nhgen)
include(GoogleTest)
gtest_discover_tests(nhgen_tests DISCOVERY_TIMEOUT 60)

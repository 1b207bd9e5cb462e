add_executable(nhgen_tests
  test_main.cpp
)
target_link_libraries(nhgen_tests PRIVATE nhgen_core GTest::gtest_main)
target_compile_definitions(nhgen_tests PRIVATE
  NHGEN_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  NHGEN_BINARY="$<TARGET_FILE:nhgen>")
include(GoogleTest)
gtest_discover_tests(nhgen_tests DISCOVERY_TIMEOUT 60)

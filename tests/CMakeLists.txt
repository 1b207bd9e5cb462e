add_executable(nhgen_tests
  test_support.cpp
  algebra_test.cpp
  lie_bracket_test.cpp
  larc_test.cpp
  verdict_test.cpp
  constraints_test.cpp
  spec_errors_test.cpp
  cli_test.cpp
  chained_form_test.cpp
  emit_test.cpp
  emit_names_test.cpp
  thesis_methods_test.cpp
  synthesis_test.cpp
  generated_code_test.cpp
  generated_files_test.cpp
  determinism_test.cpp
  simulation_test.cpp
  synthesis_errors_test.cpp
  fuzz_regression_test.cpp
  interrupt_test.cpp
  work_limits_test.cpp
)
target_include_directories(nhgen_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(nhgen_tests PRIVATE nhgen_core GTest::gtest_main)
target_compile_definitions(nhgen_tests PRIVATE
  NHGEN_BINARY="$<TARGET_FILE:nhgen>")
add_dependencies(nhgen_tests nhgen)
include(GoogleTest)
gtest_discover_tests(nhgen_tests DISCOVERY_TIMEOUT 60)

# The header-only runtime, tested on a hand-written model (std + Boost.Odeint only).
find_package(Threads REQUIRED)
find_package(Boost REQUIRED)  # headers only: Boost.Odeint
add_executable(runtime_tests runtime_test.cpp)
target_include_directories(runtime_tests PRIVATE ${PROJECT_SOURCE_DIR}/runtime ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(runtime_tests PRIVATE Boost::headers GTest::gtest_main Threads::Threads)
gtest_discover_tests(runtime_tests DISCOVERY_TIMEOUT 60)

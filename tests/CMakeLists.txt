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
  numeric_test.cpp
  runtime_split_test.cpp
  ls_steering_test.cpp
  surface_vessel_test.cpp
  input_limits_test.cpp
  chained_target_test.cpp
  tracking_test.cpp
  report_test.cpp
  sweep_cli_test.cpp
  no_compile_test.cpp
  pre_phase_plan_test.cpp
  operations_test.cpp
)
target_include_directories(nhgen_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(nhgen_tests PRIVATE nhgen_core GTest::gtest_main)
target_compile_definitions(nhgen_tests PRIVATE
  NHGEN_BINARY="$<TARGET_FILE:nhgen>")
add_dependencies(nhgen_tests nhgen)

# ---------------------------------------------------------------- tiers
# Every test has exactly one label (README.md, "Test tiers"):
#   unit         in-process: no nhgen subprocess, no compiler; each well under a few seconds
#   integration  runs the nhgen binary or compiles generated code
#   slow         over about 10 s (Release, 2 cores), whatever it runs
# The lists below name the integration and slow tests (gtest patterns); every
# other test is unit. The tiers partition the tests by construction: each is
# discovered with a gtest filter, unit = all - integration - slow, integration
# = integration - slow. A test that runs nhgen or a compiler under the unit
# label fails (NHGEN_TEST_TIER, checked in test_support.cpp), so a missing
# entry here cannot go unnoticed, and Tiers.<target>PatternsNameTests fails
# when a pattern matches no test (check_tiers.cmake). A hang fails at the tier's TIMEOUT instead of
# blocking CI; NHGEN_TEST_TIMEOUT_SCALE multiplies them (the sanitizer build).
if(CMAKE_VERSION VERSION_LESS 3.22)
  message(FATAL_ERROR "the test tiers need gtest_discover_tests(TEST_FILTER), CMake >= 3.22 (have ${CMAKE_VERSION})")
endif()
set(NHGEN_TEST_TIMEOUT_SCALE 1 CACHE STRING "Multiplies every test's TIMEOUT (e.g. 4 for sanitizer builds)")

set(NHGEN_INTEGRATION_TESTS
  Cli.*
  ReportCli.*
  SweepCli.*
  NoCompile.*
  SpecErrorsCli.*
  Cases/SpecErrors.*
  Cases/SynthesisErrors.*
  Verdict.CliSaysUndecidedWithHoldsNullAndExitZero
  Verdict.FieldsThatOverflowAtEverySampleAreNoEvidence
  Verdict.VesselEquilibriumNeedsDepthFour
  WorkLimits.TimeLimitEndsNestedFunctionsWithStatusFour
  WorkLimits.SizeLimitNamesTheStep
  EmitCompiled.*
  EmitNames.*
  GeneratedCode.*
  GeneratedFiles.*
  Simulator.*
  Interrupt.*
  Examples/Determinism.*
  LsSteeringRun.*
  RuntimeSplit.HeadersIncludeOnlyTheStandardLibraryAndEachCompilesAlone
  RuntimeSplit.EmittedCodeCompilesOnlyItselfAndRuntimeNhgen
  RuntimeSplit.StandaloneCMakeProjectBuildsTheSimulator
)
# measured with ctest -j1 (Release, 2 shared cores, load about 6): 24, 23, 13, 11 s;
# next below: Interrupt.ConcurrentRunsCompileOnce 9 s, Interrupt.LongRunsGetAThinnedCsv 9 s;
# RuntimeSplit.StandaloneCMakeProjectBuildsTheSimulator (cmake + build of an emitted folder): 14 s unloaded
set(NHGEN_SLOW_TESTS
  Interrupt.SignalsMidRunLeaveNoPartialOutput
  EmitNames.AnySpecNameCompilesAndKeepsTheNumbers
  Simulator.ThesisMethodsTrueOutcome
  Interrupt.SigintStopsASweep
  RuntimeSplit.StandaloneCMakeProjectBuildsTheSimulator
  ReportCli.RunAllWritesOneFolderPerMethodAndComparesThem
  NoCompile.WritesWhatTheCompiledRunWrites
)
set(RUNTIME_SLOW_TESTS
)

# nhgen_add_tiers(TARGET INTEGRATION_PATTERNS SLOW_PATTERNS): discovers TARGET's
# tests three times, once per tier, with the tier's label, timeout and
# NHGEN_TEST_TIER. Discovery runs after TARGET links, so TARGET relinks when
# this file (the lists) changes.
function(nhgen_add_tiers target integration slow)
  set_property(TARGET ${target} APPEND PROPERTY LINK_DEPENDS ${CMAKE_CURRENT_LIST_FILE})
  list(JOIN integration ":" int)
  list(JOIN slow ":" slw)
  math(EXPR unit_timeout "60 * ${NHGEN_TEST_TIMEOUT_SCALE}")
  math(EXPR integration_timeout "300 * ${NHGEN_TEST_TIMEOUT_SCALE}")
  math(EXPR slow_timeout "900 * ${NHGEN_TEST_TIMEOUT_SCALE}")
  set(excluded "${int}")
  if(slw)
    string(APPEND excluded ":${slw}")
  endif()
  set(unit_filter "*")
  if(excluded)
    set(unit_filter "-${excluded}")
  endif()
  gtest_discover_tests(${target} DISCOVERY_TIMEOUT 60 TEST_FILTER "${unit_filter}"
    PROPERTIES LABELS unit TIMEOUT ${unit_timeout} ENVIRONMENT NHGEN_TEST_TIER=unit)
  if(int)
    set(integration_filter "${int}")
    if(slw)
      string(APPEND integration_filter "-${slw}")
    endif()
    gtest_discover_tests(${target} DISCOVERY_TIMEOUT 60 TEST_FILTER "${integration_filter}"
      PROPERTIES LABELS integration TIMEOUT ${integration_timeout} ENVIRONMENT NHGEN_TEST_TIER=integration)
  endif()
  if(slw)
    gtest_discover_tests(${target} DISCOVERY_TIMEOUT 60 TEST_FILTER "${slw}"
      PROPERTIES LABELS slow TIMEOUT ${slow_timeout} ENVIRONMENT NHGEN_TEST_TIER=slow)
  endif()
  # every pattern of the lists names at least one test (a renamed test must not change tier silently)
  set(patterns "${int}")
  if(slw)
    if(patterns)
      string(APPEND patterns ":")
    endif()
    string(APPEND patterns "${slw}")
  endif()
  if(patterns)
    add_test(NAME Tiers.${target}PatternsNameTests
             COMMAND ${CMAKE_COMMAND} -DTEST_BINARY=$<TARGET_FILE:${target}> -DPATTERNS=${patterns}
                     -P ${CMAKE_CURRENT_SOURCE_DIR}/check_tiers.cmake)
    set_tests_properties(Tiers.${target}PatternsNameTests PROPERTIES LABELS unit TIMEOUT ${unit_timeout})
  endif()
endfunction()

# The one-way house (docs/architecture.md): the real generator passes the
# layering check, and a tree whose algebra/ includes spec/ fails it, naming
# the file.
add_test(NAME Layering.GeneratorIsOneWay
         COMMAND ${CMAKE_COMMAND} -DGENERATOR_DIR=${PROJECT_SOURCE_DIR}/generator
                 -DSTAGES=algebra,eval,spec,analysis,transform,synthesis,sim,emit,build,report,cli
                 -P ${PROJECT_SOURCE_DIR}/cmake/check_layering.cmake)
add_test(NAME Layering.UpwardIncludeIsRefused
         COMMAND ${CMAKE_COMMAND} -DGENERATOR_DIR=${CMAKE_CURRENT_SOURCE_DIR}/layering/upward
                 -DSTAGES=algebra,spec -P ${PROJECT_SOURCE_DIR}/cmake/check_layering.cmake)
set_tests_properties(Layering.GeneratorIsOneWay PROPERTIES LABELS unit TIMEOUT 60)
set_tests_properties(Layering.UpwardIncludeIsRefused PROPERTIES LABELS unit TIMEOUT 60
  PASS_REGULAR_EXPRESSION "generator/algebra/reaches_up.h: includes spec/, a stage above algebra/")

include(GoogleTest)
nhgen_add_tiers(nhgen_tests "${NHGEN_INTEGRATION_TESTS}" "${NHGEN_SLOW_TESTS}")

# The runtime, tested on a hand-written model: the headers emitted code includes
# (runtime/nhgen, std only), the adaptive integrator (runtime/nhgen_odeint,
# Boost.Odeint) and the simulator application library (runtime/simulator).
find_package(Threads REQUIRED)
find_package(Boost REQUIRED)  # headers only: Boost.Odeint
add_executable(runtime_tests runtime_test.cpp)
target_include_directories(runtime_tests PRIVATE ${PROJECT_SOURCE_DIR}/runtime ${CMAKE_CURRENT_SOURCE_DIR})
target_include_directories(runtime_tests SYSTEM PRIVATE ${NHGEN_MUSTACHE_INCLUDE_DIR})  # the template golden tests
target_link_libraries(runtime_tests PRIVATE nhgen_simulator Boost::headers GTest::gtest_main Threads::Threads)
# in-process only: no integration tests
nhgen_add_tiers(runtime_tests "" "${RUNTIME_SLOW_TESTS}")

# The package (docs/packaging.md): install, move the prefix, build
# examples/consumer against it (C++, C and Python), compare the Python
# module's simulate() with `nhgen run`, and refusals in a user's build
# (tests/package/install_and_consume.sh). The Python is Debian's, where
# python3-numpy installs numpy (another python3 may come first on PATH).
find_program(NHGEN_TEST_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH DOC "a Python 3 with numpy and its headers")
if(NOT NHGEN_TEST_PYTHON)
  set(NHGEN_TEST_PYTHON python3)
endif()
math(EXPR package_timeout "900 * ${NHGEN_TEST_TIMEOUT_SCALE}")
add_test(NAME Package.InstallAndConsume
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/package/install_and_consume.sh ${CMAKE_BINARY_DIR}
                 ${PROJECT_SOURCE_DIR} ${NHGEN_TEST_PYTHON})
set_tests_properties(Package.InstallAndConsume PROPERTIES LABELS slow TIMEOUT ${package_timeout})
# The C ABI of every bundled example: c_api.h compiles as C99 (strict, warnings
# as errors) and c_api.cpp as C++17, so the size bound of the opaque struct
# (a static_assert) holds for every kind of law; and the statuses on the car.
find_program(NHGEN_TEST_CC NAMES cc gcc clang DOC "a C compiler for the C ABI test")
math(EXPR capi_timeout "300 * ${NHGEN_TEST_TIMEOUT_SCALE}")
add_test(NAME Package.CApiOfEveryExampleCompiles
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/package/c_api_every_example.sh ${PROJECT_SOURCE_DIR}
                 ${CMAKE_CXX_COMPILER} ${NHGEN_TEST_CC} $<TARGET_FILE:nhgen>)
set_tests_properties(Package.CApiOfEveryExampleCompiles PROPERTIES LABELS integration TIMEOUT ${capi_timeout})

# The HTML report in a real browser (docs/report.md): headless Chromium
# (Debian's chromium, installed by .ci/run) driven by playwright-core (from
# web/package-lock.json, installed by the build). Skipped (77) without Chromium.
find_program(NODE_EXECUTABLE node DOC "Node.js, for the report's browser test")
math(EXPR browser_timeout "900 * ${NHGEN_TEST_TIMEOUT_SCALE}")
add_test(NAME Report.BrowserShowsEveryPlotAndEquation
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/report/browser_test.sh $<TARGET_FILE:nhgen> ${PROJECT_SOURCE_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/report ${CMAKE_BINARY_DIR}/web/node_modules/playwright-core)
set_tests_properties(Report.BrowserShowsEveryPlotAndEquation PROPERTIES LABELS slow TIMEOUT ${browser_timeout}
                     SKIP_RETURN_CODE 77)

# The sweep's parts in-process (runtime/simulator: exact sums, the quantile
# sketch, tallies, rows, draws, the journal), against the simulator library.
add_executable(sweep_tests sweep_test.cpp)
target_include_directories(sweep_tests PRIVATE ${PROJECT_SOURCE_DIR}/runtime ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(sweep_tests PRIVATE nhgen_simulator GTest::gtest_main Threads::Threads)
nhgen_add_tiers(sweep_tests "" "")

# The SIMD lanes' math (runtime/nhgen/lanes.hpp) against the scalar runtime's,
# where nhgen found SLEEF (its sweeps then use the lanes).
if(NHGEN_SLEEF_LIBRARY AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
  add_executable(lanes_tests lanes_test.cpp)
  target_include_directories(lanes_tests PRIVATE ${PROJECT_SOURCE_DIR}/runtime)
  target_link_libraries(lanes_tests PRIVATE ${NHGEN_SLEEF_LIBRARY} GTest::gtest_main)
  nhgen_add_tiers(lanes_tests "" "")
endif()

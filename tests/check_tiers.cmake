# cmake -DTEST_BINARY=<gtest executable> -DPATTERNS=<p1:p2:...> -P check_tiers.cmake
# Fails when a pattern of the tier lists (tests/CMakeLists.txt) matches no test of
# the binary: a renamed test would otherwise fall silently into another tier.
string(REPLACE ":" ";" patterns "${PATTERNS}")
set(unmatched "")
foreach(p IN LISTS patterns)
  execute_process(COMMAND "${TEST_BINARY}" --gtest_list_tests "--gtest_filter=${p}"
                  OUTPUT_VARIABLE out RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${TEST_BINARY} --gtest_list_tests failed (${rc})")
  endif()
  # test names are the lines indented by two spaces, under their suite's line
  if(NOT out MATCHES "\n  [^ \n]")
    list(APPEND unmatched "${p}")
  endif()
endforeach()
if(unmatched)
  message(FATAL_ERROR "tier patterns in tests/CMakeLists.txt that match no test: ${unmatched}")
endif()
list(LENGTH patterns n)
message(STATUS "${n} tier patterns, each matching at least one test")

// One input of the spec front-end fuzz target (fuzz/spec_fuzzer.cpp), shared
// with its regression test (tests/fuzz_regression_test.cpp) so that both read
// an input the same way.
//
//   input starting with '=': the rest is one expression, read by
//                            nhgen::parse_expression over a fixed name table;
//   any other input:         a whole spec, read by nhgen::parse_system.
//
// Acceptable outcomes: run_one returns, or throws nhgen::SpecError or
// nhgen::WorkLimitError. Any other exception, a crash, a sanitizer report, a
// run past the timeout or the memory limit is a finding.
#pragma once
#include <ginac/ginac.h>

#include <string>

#include "algebra/work_limits.h"
#include "spec/expression_parser.h"
#include "spec/spec_loader.h"

namespace nhgen::fuzz {

inline const NameTable& expression_names() {
  static const NameTable table = [] {
    NameTable t;
    for (const char* n : {"x", "y", "theta", "phi", "u1", "u2", "l", "x_dot", "t"})
      t.names[n] = GiNaC::symbol(n);
    t.description = "x, y, theta, phi, u1, u2, l, x_dot or t";
    return t;
  }();
  return table;
}

// The work limits the fuzz target runs under: no time budget (a run that does
// not end is caught by libFuzzer's -timeout, not by nhgen's watchdog, which
// would _exit the fuzzer without a report), the CLI's default node limit.
inline void set_fuzz_work_limits() {
  WorkLimits limits;
  limits.seconds = 0;
  set_work_limits(limits);
}

inline void run_one(const std::string& input) {
  if (!input.empty() && input[0] == '=') {
    SourceLocation start{"fuzz.expr", 1, 2};
    parse_expression(input.substr(1), expression_names(), start, "expr");
  } else {
    parse_system(input, "fuzz.yaml");
  }
}

}  // namespace nhgen::fuzz

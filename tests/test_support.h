// Shared helpers for the tests: paths, running the nhgen binary, numeric fields.
#pragma once
#include <ginac/ginac.h>

#include <string>
#include <vector>

#include "spec/spec.h"
#include "synthesis/analysed_system.h"

namespace nhgen::test {

std::string source_path(const std::string& relative);  // under the repository root
std::string example(const std::string& name);          // examples/<name>.yaml
// A spec written by a test, analysed as nhgen reads a file (through a temporary
// file named `file_name`, removed again: errors name it).
AnalysedSystem analyse_text(const std::string& yaml, const std::string& file_name = "spec.yaml");

// Fails the running test when it is in the unit tier (ctest sets
// NHGEN_TEST_TIER from the test's label, tests/CMakeLists.txt): a unit test
// runs no nhgen subprocess and no compiler. `what` names what it tried to run.
// Outside ctest (the variable unset) it checks nothing.
void forbid_in_unit_tier(const std::string& what);

struct CommandResult {
  int status = -1;
  std::string out, err;
};
// Runs build/nhgen with the arguments (shell-quoted by the caller); not in the unit tier.
CommandResult run_nhgen(const std::string& args);
// The same in address layout number `layout` (0, 1, ...): each has its own
// environment size and libraries preloaded (GiNaC's own dependencies, in a
// different order), so libginac and its type names lie at other addresses
// even where address randomization is off; randomization is turned back on
// for the child where the test process runs without it. Layout 0 is run_nhgen.
CommandResult run_nhgen_in_layout(int layout, const std::string& args);
constexpr int kLayouts = 4;

// Every field of the system (drift first when present), as compiled doubles.
std::vector<VectorField> generator_fields(const Spec& sys);
std::vector<double> evaluate(const VectorField& f, const Spec& sys, const std::vector<double>& x);
// [f, g] at x by central differences of the original fields: an independent
// check of the symbolic brackets.
std::vector<double> bracket_by_differences(const VectorField& f, const VectorField& g, const Spec& sys,
                                           const std::vector<double>& x);
std::vector<double> random_point_in_domain(const Spec& sys, unsigned seed);

}  // namespace nhgen::test

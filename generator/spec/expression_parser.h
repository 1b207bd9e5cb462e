// Expressions of a spec: infix strings read by nhgen's own recursive-descent
// parser into GiNaC expressions. Every error points at its own column. Decimal
// literals become exact rationals (0.5 -> 1/2) so that the analysis stays
// exact. Input is bounded before any library sees it: text length, nesting
// depth, number magnitudes (the double range) and exponents, so that no input
// can exhaust the stack or start an unbounded exact computation.
#pragma once
#include <ginac/ginac.h>

#include <map>
#include <string>
#include <vector>

#include "spec/spec_error.h"

namespace nhgen {

// The names an expression may use, each bound to its GiNaC value.
struct NameTable {
  std::map<std::string, GiNaC::ex> names;
  std::string description;  // what is allowed, for error messages
};

// Documented input limits (docs/spec-format.md, "Limits").
constexpr size_t kMaxExpressionLength = 20000;  // characters of one expression
constexpr int kMaxNesting = 100;                // parentheses and function calls
constexpr size_t kMaxNameLength = 128;          // characters of one name
constexpr long kMaxSymbolicExponent = 1000;     // |k| in x^k for a non-constant x
constexpr double kMaxExactBits = 100000;        // size of an exact power of numbers (10^30000)

// The functions every expression may call, with their arity.
const std::vector<std::pair<std::string, int>>& supported_functions();

// Parses `text`. `start` is the location of the text's first character.
GiNaC::ex parse_expression(const std::string& text, const NameTable& table,
                           const SourceLocation& start, const std::string& key);

// Exact value of a decimal or integer literal ("1e-3" -> 1/1000). Throws
// std::out_of_range when the literal is outside the range of a double.
GiNaC::numeric exact_number(const std::string& literal);

}  // namespace nhgen

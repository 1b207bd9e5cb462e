// C++ text of straight-line code: literals, one flat operation, whole
// function bodies. Never prints a tree: every operand is an atom.
//
// Conventions of the printed code: literals are always floating (2.0, never 2);
// integer powers are products (x*x, 1.0/(x*x)), x^(1/2) is std::sqrt(x), other
// powers std::pow(x, e); constants such as Pi are literals; math calls are
// qualified (std::sin, std::fabs for abs, std::atan2, ...), nonsmooth ones call
// the runtime (nhgen::sgn, nhgen::sat, nhgen::max2, nhgen::min2), so a unit
// includes <cmath> and "nhgen/math.hpp".
#pragma once
#include <ginac/ginac.h>

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

namespace nhgen {

// The double nearest to v as a floating literal that reads back exactly:
// integers "2.0", dyadic rationals and reals the shortest round-trip decimal
// ("0.5", "3.141592653589793", "1e+20"), other rationals "(1.0/3.0)" (one
// correctly rounded division). Negative values come parenthesized, "(-2.0)", so
// that the text is safe after any operator. Throws std::invalid_argument for a
// complex or non-finite value.
std::string cpp_literal(const GiNaC::numeric& v);

// The right-hand side of one Assignment (see emit/straightline.h), symbols
// printed through name_of; operands are ordered by their printed names, so
// the text does not depend on GiNaC's run-dependent operand order. Throws
// std::invalid_argument for an operand that is not an atom or a function the
// emitter does not know.
std::string cpp_operation(const GiNaC::ex& value, const std::function<std::string(const GiNaC::symbol&)>& name_of);

struct EmitBinding {
  GiNaC::symbol symbol;
  std::string cpp;  // how the body reads it, e.g. "x[0]"
};
struct EmitOutput {
  std::string lhs;  // e.g. "dx[2]"
  GiNaC::ex value;
};

// A function body, each line prefixed by indent:
//   const double theta = x[2];          each input used, in the order given
//   const double t0 = std::cos(theta);  temps <temp_prefix>0, 1, ... (eliminate_common)
//   dx[0] = t3;                          outputs in the order given
// Input locals are the symbol names made identifiers ([A-Za-z0-9_], no
// leading digit or underscore, no "__"), renamed name_2, name_3, ... when they
// would be a C++ keyword, std, nhgen, a temp name or an identifier of a binding
// or an lhs. Inputs no output uses are not loaded, so the body is clean under
// -Wall -Wextra -Werror. Throws std::invalid_argument for a symbol without a
// binding, a symbol bound twice, or a temp_prefix that clashes with an
// identifier of a binding or lhs.
std::string emit_body(const std::vector<EmitBinding>& inputs, const std::vector<EmitOutput>& outputs,
                      const std::string& indent = "  ", const std::string& temp_prefix = "t");

// Sizes of the code emit_body prints for the same arguments (for benches and
// tests); operations as counted by emit/straightline.h, before (every output a
// tree) and after elimination.
struct EmitStats {
  std::size_t temps = 0;
  std::size_t operations = 0;
  std::size_t tree_operations = 0;
};
EmitStats emit_stats(const std::vector<EmitBinding>& inputs, const std::vector<EmitOutput>& outputs);

}  // namespace nhgen

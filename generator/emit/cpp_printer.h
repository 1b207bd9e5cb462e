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

#include "eval/straightline.h"

namespace nhgen {

// The double nearest to v as a floating literal that reads back exactly:
// integers "2.0", dyadic rationals and reals the shortest round-trip decimal
// ("0.5", "3.141592653589793", "1e+20"), other rationals "(1.0/3.0)" (one
// correctly rounded division). Negative values come parenthesized, "(-2.0)", so
// that the text is safe after any operator. Throws std::invalid_argument for a
// complex or non-finite value.
std::string cpp_literal(const GiNaC::numeric& v);

// The right-hand side of one instruction of the IR (eval/straightline.h), its
// inputs and temps printed through name_of (numbers as literals), and the
// operations the text writes: its operators and calls, which is what the
// operation count counts. A product's factors and a sum's terms come in the
// IR's order (inputs by position, then temps), which compiled_expr.h computes
// in the same order: the in-process evaluator rounds as this text does.
struct PrintedOperation {
  std::string text;
  std::size_t operations = 0;
};
PrintedOperation cpp_instruction(const Instruction& in, const std::function<std::string(const Operand&)>& name_of);

// Identifiers of emitted code live in namespaces of their own, so that no
// name a spec accepts can collide with a C++ keyword, a standard or runtime
// name, a macro, a local of the templates or a temp:
//   s_<name>   a name the spec declares (states, inputs, parameters) or the
//              spec's time t: `s_theta`, `s_l`, `s_t`, `s_int`
//   g_<name>   a name nhgen made (the law's definitions, internal and latched
//              values, the chained inputs v1..vm): `g_t0`, `g_xi1_2`, `g_v1`
//   tmp<N>     temps of the common-subexpression pass: `tmp0`, `tmp1`, ...
// Everything else the emitter and the templates write (x, u, dx, t, z, v, r,
// g, m, f, k, hop, nl_, M0, b0, members ending in '_', nhgen::, std::) has
// none of these shapes. The names the user reads as text (meta.hpp's name
// tables, CSV headers, JSON keys) stay the spec's names.
// Both throw std::invalid_argument for a name that is not [A-Za-z0-9_]+.
std::string spec_identifier(const std::string& name);
std::string generated_identifier(const std::string& name);

// C++ keywords (C++20, so the emitted code stays valid in later modes),
// alternative tokens (and, or, not, ...), the namespaces emitted code names
// (std, nhgen, nhgen_gen) and the lower-case macros of the standard headers and
// of GNU modes (errno, stdin, linux, unix, ...): what no emitted identifier may be.
bool is_reserved_identifier(const std::string& name);

struct EmitBinding {
  GiNaC::symbol symbol;
  std::string cpp;    // how the body reads it, e.g. "x[0]" or "plant::s_l"
  std::string local;  // the local it is loaded into, e.g. "s_theta"; empty: the body reads `cpp` in place
};
struct EmitOutput {
  std::string lhs;  // e.g. "dx[2]"
  GiNaC::ex value;
};

// A function body, each line prefixed by indent:
//   const double s_theta = x[2];          each input used that has a local, in the order given
//   const double tmp0 = std::cos(s_theta); temps tmp0, tmp1, ... (eliminate_common)
//   dx[0] = tmp3;                          outputs in the order given
// Inputs no output uses are not loaded, so the body is clean under
// -Wall -Wextra -Wshadow -Wconversion -Werror -pedantic. Throws
// std::invalid_argument for a symbol without a binding, a symbol bound twice,
// a local that is not an identifier, is reserved (is_reserved_identifier), has
// the shape of a temp, is given twice or names an identifier of a binding's
// cpp or an lhs, and for a binding or lhs whose text names a temp.
std::string emit_body(const std::vector<EmitBinding>& inputs, const std::vector<EmitOutput>& outputs,
                      const std::string& indent = "  ");
// The same, with definitions the outputs read as symbols (eval/straightline.h):
// they are not loaded; what they share with the outputs is computed once.
std::string emit_body(const std::vector<EmitBinding>& inputs, const std::vector<NamedValue>& definitions,
                      const std::vector<EmitOutput>& outputs, const std::string& indent);

// Sizes of the code emit_body prints for the same arguments (for benches and
// tests); operations as counted by eval/straightline.h, before (every output a
// tree) and after elimination.
struct EmitStats {
  std::size_t temps = 0;
  std::size_t operations = 0;
  std::size_t tree_operations = 0;
};
EmitStats emit_stats(const std::vector<EmitBinding>& inputs, const std::vector<EmitOutput>& outputs);

}  // namespace nhgen

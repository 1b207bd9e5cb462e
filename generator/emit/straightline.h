// Common-subexpression elimination over all outputs of a unit: the expression
// DAG becomes single assignments, each one flat operation on atoms, so that a
// printer never sees a tree (GiNaC has no CSE of its own).
#pragma once
#include <ginac/ginac.h>

#include <cstddef>
#include <vector>

namespace nhgen {

// An atom is an input symbol, a temp symbol of the same Straightline or a real
// numeric. `value` is one flat operation on atoms, one of
//   add    sum of c*a, c/a and a constant (c numeric, a atom)
//   mul    c * a1^e1 * ... with distinct atoms, e = +-1 (a division for -1)
//   power  a^2 (printed a*a), a^(1/2) (sqrt), a^(1/3) (nhgen::cube_root), a^e for any other exponent atom e
//   function of atoms (sin, ..., nhgen::sgn, ...; the printer decides which it knows)
struct Assignment {
  GiNaC::symbol symbol;
  GiNaC::ex value;
};

struct Straightline {
  std::vector<Assignment> temps;   // in evaluation order; temps[i].symbol is named "t<i>"
  std::vector<GiNaC::ex> outputs;  // one atom per output, in the order given
};

// Integer powers up to this magnitude become products by repeated squaring
// (x^5 = (x^2)^2 * x); beyond it they stay one pow (error growth ~ k ulp).
constexpr long kMaxExpandedPower = 16;

// Value numbering over every output at once: structurally equal subtrees (and
// equal flat operations) get one temp. Then products that share two factors on
// the same side of the fraction bar, and sums that share two terms, get the
// pair as one temp (greedily, most shared first; no division is added).
// Integer, half-integer and third-integer powers become products of squares,
// sqrt and cube roots;
// sub-expressions without symbols fold to one numeric (evaluated with 40
// digits), constants (Pi, ...) likewise. Deterministic: operands are visited in
// an order that depends on names and structure only (not on GiNaC's hashes,
// which change between runs), and temps are numbered in evaluation order, each
// just before its first use, outputs in order.
// Throws std::invalid_argument for a symbol not in `inputs`, a complex number
// (also one a symbol-free subexpression evaluates to, e.g. log(-2)) or a node
// that is not add, mul, power, function, symbol, numeric or constant.
Straightline eliminate_common(const std::vector<GiNaC::ex>& outputs, const std::vector<GiNaC::symbol>& inputs);

// A named value the outputs (and later definitions) read as a symbol: it is
// lowered in the same pass, so what it shares with them is computed once
// (e.g. a controller's chained coordinates and the laws that use them).
struct NamedValue {
  GiNaC::symbol symbol;
  GiNaC::ex value;  // over the inputs and earlier definitions
};
// The same, with definitions: an output equal to a definition's symbol is
// that definition's value. Throws std::invalid_argument also for a definition
// whose symbol is an input or defined twice.
Straightline eliminate_common(const std::vector<GiNaC::ex>& outputs, const std::vector<GiNaC::symbol>& inputs,
                              const std::vector<NamedValue>& definitions);

}  // namespace nhgen

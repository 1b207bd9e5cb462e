// Common-subexpression elimination over all outputs of a unit: the expression
// DAG becomes single assignments, each one flat operation on atoms, so that a
// printer never sees a tree (GiNaC has no CSE of its own).
#pragma once
#include <ginac/ginac.h>

#include <cstddef>
#include <vector>

#include "eval/operations.h"

namespace nhgen {

// The flat IR: single assignments, each one flat operation on operands. The
// C++ printer (emit/cpp_printer.h) writes it, the in-process evaluator
// (compiled_expr.h) runs it and the operation count counts what the printer
// writes, so all three read one program.
struct Operand {
  enum class Kind { Number, Input, Temp } kind = Kind::Number;
  std::size_t index = 0;   // Input: position in the inputs; Temp: position in Straightline::temps
  GiNaC::numeric number;   // Number: a real number
};

// coeff * operand^exponent, exponent +-1 (-1: a division).
struct Term {
  Operand operand;
  GiNaC::numeric coeff;  // a sum's coefficient; 1 in a product
  int exponent = 1;
};

// One of
//   Add    constant + sum of coeff*a and coeff/a (two terms at least, or one and a constant)
//   Mul    constant * a1^e1 * ... with distinct operands, e = +-1
//   Power  a^2, a^(1/2), a^(1/3), a^k for another number k, or a^b for an operand b
//   Call   a function of the table (eval/operations.h) on operands
struct Instruction {
  enum class Kind { Add, Mul, Power, Call } kind = Kind::Add;
  GiNaC::numeric constant;            // Add: the constant term; Mul: the coefficient
  std::vector<Term> terms;            // Add, Mul
  std::vector<Operand> args;          // Power: base, exponent; Call: the arguments
  const Operation* call = nullptr;    // Call
};

struct Straightline {
  std::vector<Instruction> temps;  // in evaluation order; every operand is an input, a number or an earlier temp
  std::vector<Operand> outputs;    // one per output, in the order given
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
// (also one a symbol-free subexpression evaluates to, e.g. log(-2)), a
// function the table does not have, or a node that is not add, mul, power,
// function, symbol, numeric or constant.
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

// How a product of the flat IR (eval/straightline.h) is written and computed:
// the numerator's items multiplied left to right, divided by the
// denominator's product when there is one. The C++ printer writes exactly
// this ("c*a*b/(q*d*e)") and the in-process evaluator computes exactly this,
// so the two round alike. Integer powers up to kMaxExpandedPower are repeated
// items, +-1/2 a square root, 1/3 a cube root, other powers one pow.
#pragma once
#include <ginac/ginac.h>

#include <optional>
#include <vector>

#include "eval/straightline.h"

namespace nhgen {

struct LayoutItem {
  enum class Kind { Number, Operand, Sqrt, CubeRoot, Pow } kind = Kind::Number;
  GiNaC::numeric number;             // Number: a positive literal; Pow: the exponent unless `exponent`
  Operand operand;                   // Operand, Sqrt, CubeRoot; Pow: the base
  std::optional<Operand> exponent;   // Pow: an operand exponent
};

struct ProductLayout {
  bool negative = false;  // the product is minus the magnitude numer / denom
  std::vector<LayoutItem> numer, denom;
  std::size_t calls() const;
};

// A factor base^k, k a number or an operand.
struct LayoutFactor {
  Operand base;
  GiNaC::numeric k;
  std::optional<Operand> k_operand;
};

// coeff * prod factors, the factors in the order given: a small fraction's
// numerator p first above the bar (unless 1 and something else is there), its
// denominator q first below; another coefficient first above the bar unless
// it is 1 and something else is there.
ProductLayout product_layout(const GiNaC::numeric& coeff, const std::vector<LayoutFactor>& factors);

// The layout of one term of a sum (coeff * operand^(+-1)), of a Mul and of a Power instruction.
ProductLayout term_layout(const Term& t);
ProductLayout instruction_layout(const Instruction& in);

}  // namespace nhgen

// An order on expressions that depends only on their structure.
//
// GiNaC orders the operands of sums and products, and ex_is_less orders
// exset / exmap / std::map<ex, ..., ex_is_less>, by hash values that mix in the
// address of each class's type information: they change with address-space
// randomization and with how the binary was built (sanitizers, -O0). Whatever
// reaches output (printed expressions, emitted code) or picks "the first" of a
// collection must not follow that order. The rule used instead, everywhere:
//
//   * numbers < constants < symbols < functions < powers < products < sums <
//     anything else (a fixed rank per class);
//   * numbers by value (GiNaC's numeric::compare: real part, then imaginary);
//     constants and symbols by name, symbols of one name by creation (serial
//     number, which follows the order nhgen creates them in);
//   * functions by name, then arguments in order; powers by base, then
//     exponent;
//   * sums and products by their number of operands other than the number
//     (coefficient, constant), then those operands sorted by this same order,
//     compared one by one, then the number;
//   * other classes by class name, then operands in order.
// structural_compare orders the keys of sets and maps (symbols, angles, linear
// forms) and breaks ties; it sees GiNaC's signs of sum factors (below), so
// operand orders and sign choices use CanonicalKeys.
//
// A sum that is a factor (of a product, or the base of an integer power) is
// also ambiguous in sign: c*(a - b) and (-c)*(b - a) are equal, and GiNaC
// itself (mul::eval makes each sum factor "unit normal" by its first term in
// hash order; normal(), factor() and gcd() likewise) picks the sign by
// address. It cannot be fixed in a GiNaC expression (evaluation re-applies
// GiNaC's choice), so CanonicalKeys describes every expression up to those
// signs: a key that is the same for every such variant, and the sign of the
// variant relative to the canonical one. A sum is canonical when its term of
// least key has a positive sign.
#pragma once
#include <ginac/ginac.h>

#include <cstdint>
#include <map>
#include <unordered_map>
#include <set>
#include <vector>

namespace nhgen {

// < 0, 0 (is_equal), > 0.
int structural_compare(const GiNaC::ex& a, const GiNaC::ex& b);

struct ex_structural_less {
  bool operator()(const GiNaC::ex& a, const GiNaC::ex& b) const { return structural_compare(a, b) < 0; }
};

using StructuralSet = std::set<GiNaC::ex, ex_structural_less>;
template <class V>
using StructuralMap = std::map<GiNaC::ex, V, ex_structural_less>;

// e's operands in the structural order (sums and products), else in GiNaC's
// (which is then fixed: function arguments, a power's base and exponent).
GiNaC::exvector structural_operands(const GiNaC::ex& e);

// The symbols in e, each once, in the structural order (by name).
std::vector<GiNaC::symbol> structural_symbols(const GiNaC::ex& e);

// Keys of expressions, memoized: `hash` is the same for e and for any
// re-signed variant of e (sum factors negated, the coefficient compensating);
// `sign` is +1 or -1: e = sign * (the canonical variant). Numbers: the hash of
// |value|, the sign of the value. Sums: sign -1 when the term of least hash
// has sign -1. Products: the product of their factors' signs. Built from
// names, values and class ranks only (FNV-1a), never from addresses.
class CanonicalKeys {
 public:
  struct Key {
    std::uint64_t hash = 0;
    int sign = 1;
  };
  Key of(const GiNaC::ex& e);
  // Sums' and products' operands ordered by hash (which ignores their signs:
  // s and -s, and any GiNaC variant, list their terms in the same order);
  // ties by structural_compare. Other expressions: GiNaC's (fixed) order.
  GiNaC::exvector sorted_operands(const GiNaC::ex& e);
  // Whether a sum is in canonical sign (anything else is).
  bool canonical_sign(const GiNaC::ex& e) { return !GiNaC::is_a<GiNaC::add>(e) || of(e).sign > 0; }

 private:
  std::unordered_map<GiNaC::ex, Key, std::hash<GiNaC::ex>, GiNaC::ex_is_equal> memo_;
};

// Whether the sum s is in canonical sign (true for anything that is not a sum).
bool sum_sign_is_canonical(const GiNaC::ex& s);

}  // namespace nhgen

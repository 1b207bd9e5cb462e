// How emitted code writes a number, and the double that text denotes: the
// printer (emit/cpp_printer.h) writes it, the in-process evaluator
// (compiled_expr.h) computes the same double, so both round alike.
//   a small fraction p/q (not dyadic, p and q below 2^53) is "p.0/q.0": one
//   correctly rounded division at run time (or by the compiler);
//   any other number the shortest decimal of its nearest double.
#pragma once
#include <ginac/ginac.h>

namespace nhgen {

// |v| is a small fraction, written p.0/q.0.
bool is_small_fraction(const GiNaC::numeric& v);
// The double the literal of v denotes (v real).
double literal_double(const GiNaC::numeric& v);

}  // namespace nhgen

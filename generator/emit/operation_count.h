// Operation counts of emitted code, by the printer's rules
// (emit/cpp_printer.h): each +, -, *, / and call counts one; x^k for integer
// |k| <= kMaxExpandedPower counts its |k| - 1 multiplications, plus one
// division when k < 0; any other power one call. The benchmarks compare these
// counts with the SymPy peer's (docs/benchmarks.md).
#pragma once
#include <ginac/ginac.h>

#include <cstddef>
#include <vector>

#include "emit/straightline.h"

namespace nhgen {

// The outputs as trees (every occurrence counted), and the same outputs after
// elimination.
std::size_t tree_operations(const std::vector<GiNaC::ex>& outputs);
std::size_t straightline_operations(const Straightline& sl);

}  // namespace nhgen

// Operation counts of emitted code: what the printer writes (emit/cpp_printer.h,
// cpp_instruction), each +, -, *, / and call counting one. The benchmarks
// compare these counts with the SymPy peer's (docs/benchmarks.md).
#pragma once
#include <ginac/ginac.h>

#include <cstddef>
#include <vector>

#include "eval/straightline.h"

namespace nhgen {

// The printed temps of a straight line, every one counted once.
std::size_t straightline_operations(const Straightline& sl);
// The same program as trees: each temp counted as often as the outputs reach
// it (what the code would cost without sharing).
std::size_t tree_operations(const Straightline& sl);
// The outputs as trees, over the symbols they hold.
std::size_t tree_operations(const std::vector<GiNaC::ex>& outputs);

}  // namespace nhgen

#include "emit/operation_count.h"

#include <algorithm>
#include <string>

#include "emit/cpp_printer.h"

namespace nhgen {
using namespace GiNaC;

namespace {

// The operations of each temp as printed (names do not change the count).
std::vector<std::size_t> printed_operations(const Straightline& sl) {
  const auto name = [](const Operand& o) { return (o.kind == Operand::Kind::Input ? "i" : "t") + std::to_string(o.index); };
  std::vector<std::size_t> ops;
  for (const Instruction& in : sl.temps) ops.push_back(cpp_instruction(in, name).operations);
  return ops;
}

}  // namespace

std::size_t straightline_operations(const Straightline& sl) {
  std::size_t n = 0;
  for (std::size_t k : printed_operations(sl)) n += k;
  return n;
}

std::size_t tree_operations(const Straightline& sl) {
  // uses[i]: how often the outputs reach temp i through every path; a temp's
  // operands are earlier temps, so one pass from the last temp down suffices
  std::vector<std::size_t> uses(sl.temps.size(), 0);
  for (const Operand& o : sl.outputs)
    if (o.kind == Operand::Kind::Temp) ++uses[o.index];
  const std::vector<std::size_t> ops = printed_operations(sl);
  std::size_t n = 0;
  for (std::size_t i = sl.temps.size(); i-- > 0;) {
    n += uses[i] * ops[i];
    auto reach = [&](const Operand& o) {
      if (o.kind == Operand::Kind::Temp) uses[o.index] += uses[i];
    };
    for (const Term& t : sl.temps[i].terms) reach(t.operand);
    for (const Operand& o : sl.temps[i].args) reach(o);
  }
  return n;
}

std::size_t tree_operations(const std::vector<ex>& outputs) {
  exset seen;
  std::vector<symbol> symbols;
  for (const ex& e : outputs)
    for (const_preorder_iterator it = e.preorder_begin(); it != e.preorder_end(); ++it)
      if (is_a<symbol>(*it) && seen.insert(*it).second) symbols.push_back(ex_to<symbol>(*it));
  return tree_operations(eliminate_common(outputs, symbols));
}

}  // namespace nhgen

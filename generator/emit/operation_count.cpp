#include "emit/operation_count.h"

#include <cstdint>
#include <unordered_map>

#include "eval/operations.h"

namespace nhgen {
using namespace GiNaC;

namespace {

using ExMap = std::unordered_map<ex, std::uint64_t, std::hash<ex>, ex_is_equal>;

// Operations of e as printed without sharing; memo holds totals per subtree so
// a DAG is walked once.
std::uint64_t operations(const ex& e, ExMap& memo);

// A product's operands as emit/cpp_printer.h prints them, "c*a*a/(b*std::sqrt(d))":
// x^k with small integer k is |k| operands, other powers one call; the
// coefficient p/q is p and q (one literal when 1 or dyadic).
std::uint64_t product_operations(const ex& e, ExMap& memo) {
  std::uint64_t numer = 0, denom = 0, inner = 0;
  const numeric limit(kMaxExpandedPower), two53 = numeric(2).power(53);
  auto factor = [&](const ex& f) {
    if (is_a<numeric>(f)) {
      const numeric c = abs(ex_to<numeric>(f));
      const numeric q = c.denom();
      const bool dyadic = numeric(2).power(q.int_length() - 1).is_equal(q);
      if (c.is_rational() && !dyadic && c.numer() < two53 && q < two53) {
        numer += c.numer().is_equal(numeric(1)) ? 0 : 1;
        denom += 1;
      } else {
        numer += c.is_equal(numeric(1)) ? 0 : 1;
      }
      return;
    }
    ex base = f, k = 1;
    if (is_a<power>(f)) {
      base = f.op(0);
      k = f.op(1);
    }
    inner += operations(base, memo);
    if (is_a<numeric>(k) && ex_to<numeric>(k).is_integer() && abs(ex_to<numeric>(k)) <= limit) {
      std::uint64_t n = static_cast<std::uint64_t>(abs(ex_to<numeric>(k)).to_long());
      (ex_to<numeric>(k).is_positive() ? numer : denom) += n;
    } else {
      (k.is_equal(numeric(-1, 2)) ? denom : numer) += 1;  // 1.0/std::sqrt(x) divides
      inner += 1 + operations(k, memo);
    }
  };
  if (is_a<mul>(e))
    for (size_t i = 0; i < e.nops(); ++i) factor(e.op(i));
  else
    factor(e);
  if (numer == 0 && denom > 0) numer = 1;  // 1.0 / d
  std::uint64_t slots = numer + denom;
  return inner + (slots > 0 ? slots - 1 : 0);
}

std::uint64_t operations(const ex& e, ExMap& memo) {
  if (is_a<numeric>(e) || is_a<symbol>(e) || is_a<constant>(e)) return 0;
  auto it = memo.find(e);
  if (it != memo.end()) return it->second;
  std::uint64_t n = 0;
  if (is_a<mul>(e) || is_a<power>(e)) {
    n = product_operations(e, memo);
  } else {
    for (size_t i = 0; i < e.nops(); ++i) n += operations(e.op(i), memo);
    if (is_a<add>(e)) {
      n += e.nops() - 1;  // the additions
    } else {
      const Operation* op = is_a<function>(e) ? function_operation(ex_to<function>(e)) : nullptr;
      n += op ? static_cast<std::uint64_t>(op->cost) : 1;  // the call, as the table prices it
    }
  }
  memo.emplace(e, n);
  return n;
}

}  // namespace

std::size_t tree_operations(const std::vector<ex>& outputs) {
  ExMap memo;
  std::uint64_t n = 0;
  for (const ex& e : outputs) n += operations(e, memo);
  return static_cast<std::size_t>(n);
}

std::size_t straightline_operations(const Straightline& sl) {
  ExMap memo;
  std::uint64_t n = 0;
  for (const Assignment& a : sl.temps) n += operations(a.value, memo);
  return static_cast<std::size_t>(n);
}

}  // namespace nhgen

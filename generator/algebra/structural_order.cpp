#include "algebra/structural_order.h"

#include <algorithm>
#include <functional>
#include <sstream>
#include <string>
#include <unordered_map>

namespace nhgen {
using namespace GiNaC;

namespace {

// symbol::serial is protected; a pointer to member formed through a derived
// class reads it (creation order: the same in every run of the same input).
struct SerialOf : symbol {
  static unsigned get(const symbol& s) { return s.*(&SerialOf::serial); }
};

int rank(const ex& e) {
  if (is_a<numeric>(e)) return 0;
  if (is_a<constant>(e)) return 1;
  if (is_a<symbol>(e)) return 2;
  if (is_a<function>(e)) return 3;
  if (is_a<power>(e)) return 4;
  if (is_a<mul>(e)) return 5;
  if (is_a<add>(e)) return 6;
  return 7;
}

template <class T>
int three_way(const T& a, const T& b) {
  return a < b ? -1 : (b < a ? 1 : 0);
}

int compare_in_order(const ex& a, const ex& b) {
  if (int c = three_way(a.nops(), b.nops())) return c;
  for (size_t i = 0; i < a.nops(); ++i)
    if (int c = structural_compare(a.op(i), b.op(i))) return c;
  return 0;
}

// Sums and products: the number (a product's coefficient, a sum's constant)
// sorts first but is compared last, so that 2*x*y and -2*x*y, and the terms of
// s and of -s, fall in the same order.
int compare_sorted(const ex& a, const ex& b) {
  const exvector x = structural_operands(a), y = structural_operands(b);
  const size_t i0 = !x.empty() && is_a<numeric>(x[0]) ? 1 : 0, j0 = !y.empty() && is_a<numeric>(y[0]) ? 1 : 0;
  if (int c = three_way(x.size() - i0, y.size() - j0)) return c;
  for (size_t k = 0; k + i0 < x.size(); ++k)
    if (int c = structural_compare(x[k + i0], y[k + j0])) return c;
  const numeric none = is_a<mul>(a) ? 1 : 0;
  const numeric cx = i0 ? ex_to<numeric>(x[0]) : none, cy = j0 ? ex_to<numeric>(y[0]) : none;
  return cx.compare(cy);
}

std::string text_of(const ex& e) {
  std::ostringstream os;
  os << e;
  return os.str();
}

constexpr std::uint64_t kOffset = 14695981039346656037ull, kPrime = 1099511628211ull;

void mix(std::uint64_t& h, const std::string& s) {
  for (unsigned char c : s) h = (h ^ c) * kPrime;
  h = (h ^ 0xff) * kPrime;  // separator: "ab"+"c" differs from "a"+"bc"
}
void mix(std::uint64_t& h, std::uint64_t v) {
  for (int i = 0; i < 8; ++i) h = (h ^ ((v >> (8 * i)) & 0xff)) * kPrime;
}
std::uint64_t signed_hash(const CanonicalKeys::Key& k) {
  std::uint64_t h = k.hash;
  mix(h, k.sign < 0 ? "-" : "+");
  return h;
}

bool is_integer(const ex& k) { return is_a<numeric>(k) && ex_to<numeric>(k).is_integer(); }

}  // namespace

int structural_compare(const ex& a, const ex& b) {
  if (are_ex_trivially_equal(a, b) || a.is_equal(b)) return 0;
  const int ra = rank(a), rb = rank(b);
  if (ra != rb) return ra < rb ? -1 : 1;
  switch (ra) {
    case 0:
      return ex_to<numeric>(a).compare(ex_to<numeric>(b));
    case 1:
      return three_way(text_of(a), text_of(b));
    case 2: {
      const symbol &x = ex_to<symbol>(a), &y = ex_to<symbol>(b);
      if (int c = three_way(x.get_name(), y.get_name())) return c;
      return three_way(SerialOf::get(x), SerialOf::get(y));
    }
    case 3: {
      if (int c = three_way(ex_to<function>(a).get_name(), ex_to<function>(b).get_name())) return c;
      if (int c = compare_in_order(a, b)) return c;
      break;  // same name and arguments, not equal: fderivative parameters, below
    }
    case 4:
      if (int c = compare_in_order(a, b)) return c;
      break;
    case 5:
    case 6:
      if (int c = compare_sorted(a, b)) return c;
      break;
    default:
      if (int c = three_way(std::string(ex_to<basic>(a).class_name()), std::string(ex_to<basic>(b).class_name())))
        return c;
      if (int c = compare_in_order(a, b)) return c;
      break;
  }
  // Distinct, and nothing above tells them apart (function derivatives that
  // differ in their parameters): GiNaC's text of them.
  return three_way(text_of(a), text_of(b));
}

exvector structural_operands(const ex& e) {
  exvector ops;
  for (size_t i = 0; i < e.nops(); ++i) ops.push_back(e.op(i));
  if (is_a<add>(e) || is_a<mul>(e)) std::stable_sort(ops.begin(), ops.end(), ex_structural_less());
  return ops;
}

std::vector<symbol> structural_symbols(const ex& e) {
  StructuralSet found;
  for (const_preorder_iterator it = e.preorder_begin(); it != e.preorder_end(); ++it)
    if (is_a<symbol>(*it)) found.insert(*it);
  std::vector<symbol> out;
  for (const ex& s : found) out.push_back(ex_to<symbol>(s));
  return out;
}

CanonicalKeys::Key CanonicalKeys::of(const ex& e) {
  if (is_a<numeric>(e)) {
    const numeric& n = ex_to<numeric>(e);
    Key k;
    k.hash = kOffset;
    const bool negative = n.is_real() && n.is_negative();
    mix(k.hash, "n" + text_of(negative ? -n : n));
    k.sign = negative ? -1 : 1;
    return k;
  }
  if (is_a<symbol>(e) || is_a<constant>(e)) {
    Key k;
    k.hash = kOffset;
    mix(k.hash, (is_a<symbol>(e) ? "s" : "c") + (is_a<symbol>(e) ? ex_to<symbol>(e).get_name() : text_of(e)));
    return k;
  }
  auto it = memo_.find(e);
  if (it != memo_.end()) return it->second;
  Key k;
  k.hash = kOffset;
  if (is_a<add>(e)) {
    std::vector<Key> terms;
    size_t least = 0;
    for (size_t i = 0; i < e.nops(); ++i) {
      terms.push_back(of(e.op(i)));
      if (terms.back().hash < terms[least].hash) least = i;
    }
    k.sign = terms[least].sign;
    std::vector<std::uint64_t> hs;
    for (Key t : terms) {
      t.sign *= k.sign;
      hs.push_back(signed_hash(t));
    }
    std::sort(hs.begin(), hs.end());
    mix(k.hash, "a");
    for (std::uint64_t h : hs) mix(k.hash, h);
  } else if (is_a<mul>(e)) {
    std::vector<std::uint64_t> hs;
    for (size_t i = 0; i < e.nops(); ++i) {
      const Key f = of(e.op(i));
      k.sign *= f.sign;
      // a coefficient +-1 is only a sign: A*S and (-1)*A*(-S) share the key
      if (!(is_a<numeric>(e.op(i)) && abs(ex_to<numeric>(e.op(i))).is_equal(numeric(1)))) hs.push_back(f.hash);
    }
    std::sort(hs.begin(), hs.end());
    if (hs.size() == 1) {
      k.hash = hs[0];  // -x has the key of x, its sign -1
    } else {
      mix(k.hash, "m");
      for (std::uint64_t h : hs) mix(k.hash, h);
    }
  } else if (is_a<power>(e)) {
    mix(k.hash, "p");
    const Key b = of(e.op(0));
    if (is_a<add>(e.op(0)) && is_integer(e.op(1))) {
      mix(k.hash, b.hash);  // (-s)^k = (-1)^k s^k
      k.sign = b.sign < 0 && ex_to<numeric>(e.op(1)).is_odd() ? -1 : 1;
    } else {
      mix(k.hash, signed_hash(b));
    }
    mix(k.hash, signed_hash(of(e.op(1))));
  } else {
    mix(k.hash, is_a<function>(e) ? "f" + ex_to<function>(e).get_name() : "o" + std::string(ex_to<basic>(e).class_name()));
    for (size_t i = 0; i < e.nops(); ++i) mix(k.hash, signed_hash(of(e.op(i))));
  }
  memo_.emplace(e, k);
  return k;
}

exvector CanonicalKeys::sorted_operands(const ex& e) {
  exvector ops;
  for (size_t i = 0; i < e.nops(); ++i) ops.push_back(e.op(i));
  if (!is_a<add>(e) && !is_a<mul>(e)) return ops;
  std::vector<std::pair<std::uint64_t, ex>> keyed;
  for (const ex& o : ops) keyed.emplace_back(of(o).hash, o);
  std::stable_sort(keyed.begin(), keyed.end(), [](const auto& a, const auto& b) {
    if (a.first != b.first) return a.first < b.first;
    return structural_compare(a.second, b.second) < 0;  // a hash collision
  });
  for (size_t i = 0; i < ops.size(); ++i) ops[i] = keyed[i].second;
  return ops;
}

bool sum_sign_is_canonical(const ex& s) { return CanonicalKeys().canonical_sign(s); }

}  // namespace nhgen

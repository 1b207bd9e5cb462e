#include "algebra/expr_printer.h"

#include "algebra/structural_order.h"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <map>
#include <sstream>
#include <unordered_map>
#include <vector>

namespace nhgen {
using namespace GiNaC;

namespace {

enum Prec { kAdd = 1, kMul = 2, kUnary = 3, kPow = 4, kAtom = 5 };

struct Printed {
  std::string text;
  int prec;
  bool negative = false;  // text is "-<rest>"
};

Printed print(const ex& e);

std::string wrap(const Printed& p, int min_prec) {
  if (p.prec < min_prec) return "(" + p.text + ")";
  return p.text;
}

std::string int_text(const numeric& n) {
  std::ostringstream os;
  os << n;
  return os.str();
}

std::string numeric_text(const numeric& n) {
  if (n.is_integer()) return int_text(n);
  if (n.is_rational()) return int_text(n.numer()) + "/" + int_text(n.denom());
  double v = n.to_double();
  std::string s = fmt::format("{}", v);
  return s;
}

Printed print_numeric(const numeric& n) {
  if (n.is_negative()) {
    Printed p = print_numeric(-n);
    return {"-" + wrap(p, kPow), kUnary, true};
  }
  if (n.is_integer() || !n.is_rational()) return {numeric_text(n), kAtom};
  return {numeric_text(n), kMul};
}

// sin(a)^p / cos(a)^q (q > 0) as tan(a)^min(p, q) sec(a)^(q - min): the
// factors' exponents are lowered accordingly; returns the printed tan and sec factors.
std::vector<std::string> tan_and_sec(std::vector<std::pair<ex, ex>>& factors) {
  StructuralMap<std::pair<int, int>> trig;  // arg -> (index of sin, index of cos)
  for (size_t i = 0; i < factors.size(); ++i) {
    const ex& b = factors[i].first;
    if (!is_a<numeric>(factors[i].second) || !ex_to<numeric>(factors[i].second).is_integer()) continue;
    if (is_ex_the_function(b, sin)) trig[b.op(0)].first = static_cast<int>(i) + 1;
    if (is_ex_the_function(b, cos)) trig[b.op(0)].second = static_cast<int>(i) + 1;
  }
  std::vector<std::string> extra;
  auto power_text = [](const std::string& f, long k) { return k == 1 ? f : f + "^" + std::to_string(k); };
  for (auto& [arg, idx] : trig) {
    if (!idx.second) continue;
    auto& cf = factors[idx.second - 1];
    long q = ex_to<numeric>(cf.second).to_long();
    if (q >= 0) continue;
    long tan_power = 0;
    if (idx.first) {
      auto& sf = factors[idx.first - 1];
      long p = ex_to<numeric>(sf.second).to_long();
      if (p > 0) {
        tan_power = std::min(p, -q);
        sf.second = p - tan_power;
      }
    }
    long sec_power = -q - tan_power;
    cf.second = 0;
    std::string a = print(arg).text;
    if (tan_power) extra.push_back(power_text("tan(" + a + ")", tan_power));
    if (sec_power) extra.push_back(power_text("sec(" + a + ")", sec_power));
  }
  return extra;
}

// A product split into coefficient, numerator and denominator factors, with
// sin^p / cos^q pairs turned into tan and sec.
Printed print_mul(const ex& e) {
  numeric coeff(1);
  std::vector<std::pair<ex, ex>> factors;  // base, exponent
  auto absorb = [&](const ex& f) {
    if (is_a<numeric>(f)) coeff *= ex_to<numeric>(f);
    else if (is_a<power>(f)) factors.emplace_back(f.op(0), f.op(1));
    else factors.emplace_back(f, 1);
  };
  if (is_a<mul>(e))
    for (size_t i = 0; i < e.nops(); ++i) absorb(e.op(i));
  else
    absorb(e);
  // c*(a - b) and (-c)*(b - a) are one value, and GiNaC's normal() and
  // factor() pick either by its hash order: a sum factor (integer exponent) is
  // printed with its first term positive, its sign moving into the coefficient.
  for (auto& [b, x] : factors)
    if (is_a<add>(b) && is_a<numeric>(x) && ex_to<numeric>(x).is_integer() && print(b).negative) {
      b = -b;
      if (ex_to<numeric>(x).is_odd()) coeff = -coeff;
    }
  std::vector<std::string> extra = tan_and_sec(factors);  // already printed
  std::vector<std::string> num = extra, den;
  for (const auto& [b, x] : factors) {
    if (x.is_zero()) continue;
    bool neg = is_a<numeric>(x) && ex_to<numeric>(x).is_negative();
    ex ax = neg ? -x : x;
    std::string s;
    Printed pb = print(b);
    // an odd function of a negated argument (sin(-a) -> -sin(a)): its sign moves
    // into the coefficient, so that -(-sin(a)) never appears
    if (pb.negative && is_a<function>(b) && is_a<numeric>(ax) && ex_to<numeric>(ax).is_integer()) {
      pb = {pb.text.substr(1), kAtom};
      if (ex_to<numeric>(ax).is_odd()) coeff = -coeff;
    }
    if (ax.is_equal(1)) s = wrap(pb, kPow);
    else if (ax.is_equal(numeric(1, 2))) s = "sqrt(" + pb.text + ")";
    else s = wrap(pb, kAtom) + "^" + wrap(print(ax), kAtom);
    (neg ? den : num).push_back(s);
  }
  std::sort(num.begin(), num.end());
  std::sort(den.begin(), den.end());
  bool negative = coeff.is_negative();
  numeric c = negative ? -coeff : coeff;
  if (!c.numer().is_equal(1) || num.empty()) num.insert(num.begin(), numeric_text(c.numer()));
  if (!c.denom().is_equal(1)) den.insert(den.begin(), numeric_text(c.denom()));
  std::string text;
  for (size_t i = 0; i < num.size(); ++i) text += (i ? "*" : "") + num[i];
  if (!den.empty()) {
    std::string d;
    for (size_t i = 0; i < den.size(); ++i) d += (i ? "*" : "") + den[i];
    text += "/" + (den.size() > 1 ? "(" + d + ")" : d);
  }
  if (negative) return {"-" + text, kUnary, true};
  return {text, kMul};
}

// Results of print() during one to_spec_string(): a subexpression prints once
// (the sign rules print a sum and its negation).
thread_local std::unordered_map<ex, Printed, std::hash<ex>, ex_is_equal>* printed_cache = nullptr;

Printed print_uncached(const ex& e);

Printed print(const ex& e) {
  if (e.nops() == 0 || !printed_cache) return print_uncached(e);
  auto it = printed_cache->find(e);
  if (it != printed_cache->end()) return it->second;
  Printed p = print_uncached(e);
  printed_cache->emplace(e, p);
  return p;
}

Printed print_uncached(const ex& e) {
  if (is_a<numeric>(e)) return print_numeric(ex_to<numeric>(e));
  if (is_a<symbol>(e)) return {ex_to<symbol>(e).get_name(), kAtom};
  if (is_a<constant>(e)) {
    if (e.is_equal(Pi)) return {"pi", kAtom};
    std::ostringstream os;
    os << e;
    return {os.str(), kAtom};
  }
  if (is_a<function>(e)) {
    std::string name = ex_to<function>(e).get_name();
    // cos is even: cos(-a + b) prints as cos(a - b)
    if (name == "cos" && print(e.op(0)).negative) return {"cos(" + print(expand(-e.op(0))).text + ")", kAtom};
    // and sin, tan odd: sin(-a) prints as -sin(a)
    if ((name == "sin" || name == "tan") && print(e.op(0)).negative)
      return {"-" + name + "(" + print(expand(-e.op(0))).text + ")", kUnary, true};
    std::string args;
    for (size_t i = 0; i < e.nops(); ++i) args += (i ? ", " : "") + print(e.op(i)).text;
    return {name + "(" + args + ")", kAtom};
  }
  if (is_a<add>(e)) {
    std::vector<Printed> terms;
    for (size_t i = 0; i < e.nops(); ++i) terms.push_back(print(e.op(i)));
    // constants last, otherwise alphabetical: a stable, readable order
    std::stable_sort(terms.begin(), terms.end(), [](const Printed& a, const Printed& b) {
      auto key = [](const Printed& p) {
        std::string s = p.negative ? p.text.substr(1) : p.text;
        bool constant = !s.empty() && (std::isdigit(static_cast<unsigned char>(s[0])) != 0) &&
                        s.find_first_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ_") == std::string::npos;
        return std::make_pair(constant, s);
      };
      return key(a) < key(b);
    });
    std::string text;
    for (size_t i = 0; i < terms.size(); ++i) {
      const Printed& t = terms[i];
      if (i == 0) text = t.negative ? t.text : wrap(t, kAdd);
      else if (t.negative) text += " - " + t.text.substr(1);
      else text += " + " + t.text;
    }
    return {text, kAdd, !terms.empty() && terms[0].negative};
  }
  if (is_a<mul>(e)) return print_mul(e);
  if (is_a<power>(e)) {
    const ex& x = e.op(1);
    if (is_a<numeric>(x) && (ex_to<numeric>(x).is_negative() || x.is_equal(numeric(1, 2)))) return print_mul(e);
    // (b - a)^2 prints as (a - b)^2, (b - a)^3 as -(a - b)^3 (see print_mul)
    if (is_a<add>(e.op(0)) && is_a<numeric>(x) && ex_to<numeric>(x).is_integer() && print(e.op(0)).negative) {
      std::string text = wrap(print(-e.op(0)), kAtom) + "^" + wrap(print(x), kAtom);
      if (ex_to<numeric>(x).is_odd()) return {"-" + text, kUnary, true};
      return {text, kPow};
    }
    return {wrap(print(e.op(0)), kAtom) + "^" + wrap(print(x), kAtom), kPow};
  }
  std::ostringstream os;
  os << e;
  return {os.str(), kAtom};
}

}  // namespace

std::string to_spec_string(const ex& e) {
  std::unordered_map<ex, Printed, std::hash<ex>, ex_is_equal> cache;
  auto* outer = printed_cache;
  if (!outer) printed_cache = &cache;
  std::string text;
  try {
    text = print(e).text;
  } catch (...) {
    printed_cache = outer;
    throw;
  }
  printed_cache = outer;
  return text;
}

}  // namespace nhgen

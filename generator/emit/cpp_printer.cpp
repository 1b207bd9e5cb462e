#include "emit/cpp_printer.h"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <regex>
#include <set>
#include <sstream>
#include <stdexcept>
#include <unordered_map>
#include <unordered_set>

#include "emit/operation_count.h"
#include "emit/straightline.h"
#include "algebra/nonsmooth.h"
#include "eval/operations.h"

namespace nhgen {
using namespace GiNaC;

namespace {

using NameOf = std::function<std::string(const symbol&)>;

std::string text_of(const ex& e) {
  std::ostringstream os;
  os << e;
  return os.str();
}

// Integers below 2^53 are exact doubles, so "p.0" and "p.0/q.0" are exact.
bool exact_in_double(const numeric& n) { return abs(n) < numeric(2).power(53); }

// p/2^k: its double is exact (for small p), so one decimal literal says it.
bool dyadic(const numeric& v) {
  const numeric q = v.denom();
  return numeric(2).power(q.int_length() - 1).is_equal(q);
}

std::string shortest(double d) {
  if (!std::isfinite(d)) throw std::invalid_argument(fmt::format("cpp_literal: {} is not a finite double", d));
  std::string s = fmt::format("{}", d);  // shortest text that reads back as d
  if (s.find_first_of(".e") == std::string::npos) s += ".0";
  return s;
}

// |v| as a literal; compound when it is a division (p.0/q.0).
std::string magnitude(const numeric& v, bool& compound) {
  if (!v.is_real()) throw std::invalid_argument("cpp_literal: complex number " + text_of(v));
  numeric a = abs(v);
  compound = false;
  if (a.is_integer()) return exact_in_double(a) ? text_of(a) + ".0" : shortest(a.to_double());
  if (a.is_rational()) {
    const numeric p = a.numer(), q = a.denom();
    if (!dyadic(a) && exact_in_double(p) && exact_in_double(q)) {
      compound = true;
      return text_of(p) + ".0/" + text_of(q) + ".0";
    }
  }
  return shortest(a.to_double());
}

// A literal in an operand position: parenthesized when negative or compound.
std::string literal(const numeric& v) {
  bool compound = false;
  std::string m = magnitude(v, compound);
  if (v.is_negative()) return "(-" + m + ")";
  return compound ? "(" + m + ")" : m;
}

numeric constant_value(const ex& c) {
  const long saved = Digits;
  Digits = 40;
  ex v = c.evalf();
  Digits = saved;
  if (!is_a<numeric>(v)) throw std::invalid_argument("cpp_operation: constant without a value " + text_of(c));
  return ex_to<numeric>(v);
}

std::string atom_text(const ex& e, const NameOf& name_of) {
  if (is_a<symbol>(e)) return name_of(ex_to<symbol>(e));
  if (is_a<numeric>(e)) return literal(ex_to<numeric>(e));
  if (is_a<constant>(e)) return literal(constant_value(e));
  throw std::invalid_argument("cpp_operation: operand " + text_of(e) + " is not an atom (run eliminate_common first)");
}

// "t2" < "t10": temps read in the order they were computed.
bool natural_less(const std::string& a, const std::string& b) {
  size_t i = 0, j = 0;
  while (i < a.size() && j < b.size()) {
    if (std::isdigit(static_cast<unsigned char>(a[i])) && std::isdigit(static_cast<unsigned char>(b[j]))) {
      size_t i2 = i, j2 = j;
      while (i2 < a.size() && std::isdigit(static_cast<unsigned char>(a[i2]))) ++i2;
      while (j2 < b.size() && std::isdigit(static_cast<unsigned char>(b[j2]))) ++j2;
      std::string x = a.substr(i, i2 - i), y = b.substr(j, j2 - j);
      if (x.size() != y.size()) return x.size() < y.size();
      if (x != y) return x < y;
      i = i2;
      j = j2;
    } else {
      if (a[i] != b[j]) return a[i] < b[j];
      ++i;
      ++j;
    }
  }
  return a.size() - i < b.size() - j;
}

std::string join(std::vector<std::string> parts, const char* sep) {
  std::sort(parts.begin(), parts.end(), natural_less);
  std::string s;
  for (size_t i = 0; i < parts.size(); ++i) s += (i ? sep : "") + parts[i];
  return s;
}

struct Product {
  bool negative = false;
  std::string text;  // of the magnitude
  std::string key;   // the factors without the coefficient, numerator first: orders a sum's terms
};

// coeff * prod atom^k as "c*a*b/(d*e)": integer powers repeated, +-1/2 sqrt,
// 1/3 nhgen::cube_root, other powers std::pow.
Product print_product(const ex& e, const NameOf& name_of) {
  numeric coeff(1);
  std::vector<std::string> numer, denom;
  auto factor = [&](const ex& f) {
    if (is_a<numeric>(f)) {
      coeff *= ex_to<numeric>(f);
      return;
    }
    ex base = f, k = 1;
    if (is_a<power>(f)) {
      base = f.op(0);
      k = f.op(1);
    }
    std::string b = atom_text(base, name_of);
    const numeric limit(kMaxExpandedPower);
    if (is_a<numeric>(k) && ex_to<numeric>(k).is_integer() && abs(ex_to<numeric>(k)) <= limit) {
      const numeric& n = ex_to<numeric>(k);
      for (long i = 0; i < abs(n).to_long(); ++i) (n.is_positive() ? numer : denom).push_back(b);
    } else if (k.is_equal(numeric(1, 2)) || k.is_equal(numeric(-1, 2))) {
      (k.is_equal(numeric(1, 2)) ? numer : denom).push_back("std::sqrt(" + b + ")");
    } else if (k.is_equal(numeric(1, 3))) {
      numer.push_back("nhgen::cube_root(" + b + ")");
    } else {
      std::string x = is_a<numeric>(k) ? literal(ex_to<numeric>(k)) : atom_text(k, name_of);
      numer.push_back("std::pow(" + b + ", " + x + ")");
    }
  };
  if (is_a<mul>(e))
    for (size_t i = 0; i < e.nops(); ++i) factor(e.op(i));
  else
    factor(e);

  Product p;
  p.negative = coeff.is_negative();
  p.key = numer.empty() ? join(denom, "*") : join(numer, "*") + "/" + join(denom, "*");
  std::string n = join(numer, "*"), d = join(denom, "*");
  size_t dn = denom.size();
  const numeric c = abs(coeff);
  if (c.is_rational() && !dyadic(c) && exact_in_double(c.numer()) && exact_in_double(c.denom())) {
    bool compound = false;
    if (!c.numer().is_equal(numeric(1)) || numer.empty()) {
      std::string m = magnitude(c.numer(), compound);
      n = n.empty() ? m : m + "*" + n;
    }
    if (!c.denom().is_equal(numeric(1))) {
      d = magnitude(c.denom(), compound) + (d.empty() ? "" : "*" + d);
      ++dn;
    }
  } else if (!c.is_equal(numeric(1)) || numer.empty()) {
    bool compound = false;  // never: c is not a small non-dyadic rational
    std::string m = magnitude(c, compound);
    n = n.empty() ? m : m + "*" + n;
  }
  p.text = dn == 0 ? n : n + "/" + (dn == 1 ? d : "(" + d + ")");
  return p;
}

std::string print_add(const ex& e, const NameOf& name_of) {
  numeric constant(0);
  std::vector<Product> terms;
  for (size_t i = 0; i < e.nops(); ++i) {
    if (is_a<numeric>(e.op(i)))
      constant += ex_to<numeric>(e.op(i));
    else
      terms.push_back(print_product(e.op(i), name_of));
  }
  std::stable_sort(terms.begin(), terms.end(), [](const Product& a, const Product& b) {
    if (a.key != b.key) return natural_less(a.key, b.key);
    return natural_less(a.text, b.text);
  });
  std::string s;
  for (size_t i = 0; i < terms.size(); ++i) {
    if (i == 0)
      s = (terms[i].negative ? "-" : "") + terms[i].text;
    else
      s += (terms[i].negative ? " - " : " + ") + terms[i].text;
  }
  if (!constant.is_zero()) {
    bool compound = false;
    std::string m = magnitude(constant, compound);  // "/" binds tighter than "+": no parentheses
    s += (constant.is_negative() ? " - " : " + ") + m;
  }
  return s;
}

const char* cpp_function(const function& f) {
  const Operation* op = function_operation(f);
  if (op) return op->cpp;
  std::string known;
  for (const Operation& o : operations())
    if (o.is_function) known += (known.empty() ? "" : " ") + std::string(o.name);
  throw std::invalid_argument("cpp_operation: no C++ for the function " + f.get_name() + " (known: " + known + ")");
}

const std::set<std::string>& reserved_words() {
  static const std::set<std::string> words = {
      // C++20 keywords and alternative tokens
      "alignas", "alignof", "and", "and_eq", "asm", "auto", "bitand", "bitor", "bool", "break", "case", "catch", "char",
      "char8_t", "char16_t", "char32_t", "class", "compl", "concept", "const", "consteval", "constexpr", "constinit",
      "const_cast", "continue", "co_await", "co_return", "co_yield", "decltype", "default", "delete", "do", "double",
      "dynamic_cast", "else", "enum", "explicit", "export", "extern", "false", "float", "for", "friend", "goto", "if",
      "inline", "int", "long", "mutable", "namespace", "new", "noexcept", "not", "not_eq", "nullptr", "operator", "or",
      "or_eq", "private", "protected", "public", "register", "reinterpret_cast", "requires", "return", "short",
      "signed", "sizeof", "static", "static_assert", "static_cast", "struct", "switch", "template", "this",
      "thread_local", "throw", "true", "try", "typedef", "typeid", "typename", "union", "unsigned", "using", "virtual",
      "void", "volatile", "wchar_t", "while", "xor", "xor_eq",
      // namespaces emitted code names
      "std", "nhgen", "nhgen_gen",
      // macros of the standard headers a unit includes (object-like or function-like)
      "errno", "assert", "stdin", "stdout", "stderr", "math_errhandling", "offsetof", "setjmp", "va_arg", "va_copy",
      "va_end", "va_start", "NAN", "INFINITY", "HUGE_VAL", "HUGE_VALF", "HUGE_VALL", "EOF", "NULL", "M_PI", "M_E",
      // macros of GNU modes (-std=gnu++17)
      "linux", "unix", "i386"};
  return words;
}

bool is_name(const std::string& name) {
  if (name.empty()) return false;
  for (char c : name)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_') return false;
  return true;
}

std::string prefixed(const char* prefix, const std::string& name) {
  if (!is_name(name)) throw std::invalid_argument("emit: '" + name + "' is not a name ([A-Za-z0-9_]+)");
  return prefix + name;
}

// tmp0, tmp1, ...: no s_<name> or g_<name> has this shape.
bool is_temp_name(const std::string& s) {
  if (s.size() < 4 || s.compare(0, 3, "tmp") != 0) return false;
  return std::all_of(s.begin() + 3, s.end(), [](char c) { return std::isdigit(static_cast<unsigned char>(c)); });
}

void collect_symbols(const ex& e, std::unordered_set<ex, std::hash<ex>, ex_is_equal>& out) {
  if (is_a<symbol>(e)) out.insert(e);
  for (size_t i = 0; i < e.nops(); ++i) collect_symbols(e.op(i), out);
}

}  // namespace

std::string cpp_literal(const numeric& v) { return literal(v); }

std::string spec_identifier(const std::string& name) { return prefixed("s_", name); }
std::string generated_identifier(const std::string& name) { return prefixed("g_", name); }
bool is_reserved_identifier(const std::string& name) { return reserved_words().count(name) > 0; }

std::string cpp_operation(const ex& value, const NameOf& name_of) {
  if (is_a<symbol>(value) || is_a<numeric>(value) || is_a<constant>(value)) return atom_text(value, name_of);
  if (is_a<add>(value)) return print_add(value, name_of);
  if (is_a<mul>(value) || is_a<power>(value)) {
    Product p = print_product(value, name_of);
    return (p.negative ? "-" : "") + p.text;
  }
  if (is_a<function>(value)) {
    std::string s = std::string(cpp_function(ex_to<function>(value))) + "(";
    for (size_t i = 0; i < value.nops(); ++i) s += (i ? ", " : "") + atom_text(value.op(i), name_of);
    return s + ")";
  }
  throw std::invalid_argument("cpp_operation: cannot print " + text_of(value));
}

std::string emit_body(const std::vector<EmitBinding>& inputs, const std::vector<EmitOutput>& outputs,
                      const std::string& indent) {
  return emit_body(inputs, {}, outputs, indent);
}

std::string emit_body(const std::vector<EmitBinding>& inputs, const std::vector<NamedValue>& definitions,
                      const std::vector<EmitOutput>& outputs, const std::string& indent) {
  std::vector<symbol> symbols;
  std::unordered_set<ex, std::hash<ex>, ex_is_equal> bound;
  for (const EmitBinding& b : inputs) {
    if (!bound.insert(b.symbol).second)
      throw std::invalid_argument("emit_body: symbol '" + b.symbol.get_name() + "' is bound twice");
    symbols.push_back(b.symbol);
  }
  std::vector<ex> values;
  for (const EmitOutput& o : outputs) values.push_back(o.value);
  const Straightline sl = eliminate_common(values, symbols, definitions);

  // Identifiers the bindings and the lhs expressions name: a local must not
  // shadow them (a local x would break "x[0]"), and none may be a temp.
  static const std::regex identifier("[A-Za-z_][A-Za-z0-9_]*");
  std::set<std::string> taken;
  auto reserve = [&](const std::string& text) {
    for (std::sregex_iterator it(text.begin(), text.end(), identifier), end; it != end; ++it) {
      // members (p.l, p->l), qualified names (a::b) and exponents (1e5) are no locals' business
      const std::string before = text.substr(0, static_cast<size_t>(it->position()));
      if (!before.empty() && (std::isdigit(static_cast<unsigned char>(before.back())) || before.back() == '.'))
        continue;
      if (before.size() >= 2 &&
          (before.compare(before.size() - 2, 2, "->") == 0 || before.compare(before.size() - 2, 2, "::") == 0))
        continue;
      if (is_temp_name(it->str()))
        throw std::invalid_argument("emit_body: '" + it->str() + "' in '" + text +
                                    "' clashes with the temps tmp0, tmp1, ...");
      taken.insert(it->str());
    }
  };
  for (const EmitBinding& b : inputs) reserve(b.cpp);
  for (const EmitOutput& o : outputs) reserve(o.lhs);

  std::unordered_set<ex, std::hash<ex>, ex_is_equal> used;
  for (const Assignment& a : sl.temps) collect_symbols(a.value, used);
  for (const ex& o : sl.outputs) collect_symbols(o, used);

  std::unordered_map<ex, std::string, std::hash<ex>, ex_is_equal> names;
  for (size_t i = 0; i < sl.temps.size(); ++i) names.emplace(sl.temps[i].symbol, "tmp" + std::to_string(i));
  std::set<std::string> locals;
  std::string body;
  for (const EmitBinding& b : inputs) {
    if (b.local.empty()) {
      names.emplace(b.symbol, b.cpp);
      continue;
    }
    const std::string& name = b.local;
    const char* why = !std::regex_match(name, identifier) ? "is not an identifier"
                      : is_reserved_identifier(name)      ? "is reserved"
                      : is_temp_name(name)                ? "has the shape of a temp"
                      : !locals.insert(name).second       ? "is given twice"
                      : taken.count(name)                 ? "is named by a binding or an output"
                                                          : nullptr;
    if (why) throw std::invalid_argument("emit_body: the local '" + name + "' of '" + b.symbol.get_name() + "' " + why);
    names.emplace(b.symbol, name);
    if (used.count(b.symbol)) body += indent + "const double " + name + " = " + b.cpp + ";\n";
  }
  const NameOf name_of = [&](const symbol& s) { return names.at(s); };
  for (size_t i = 0; i < sl.temps.size(); ++i)
    body += indent + "const double " + names.at(sl.temps[i].symbol) + " = " +
            cpp_operation(sl.temps[i].value, name_of) + ";\n";
  for (size_t i = 0; i < outputs.size(); ++i) {
    const ex& o = sl.outputs[i];
    std::string rhs;
    if (is_a<numeric>(o)) {
      bool compound = false;
      rhs = (ex_to<numeric>(o).is_negative() ? "-" : "") + magnitude(ex_to<numeric>(o), compound);
    } else {
      rhs = name_of(ex_to<symbol>(o));
    }
    body += indent + outputs[i].lhs + " = " + rhs + ";\n";
  }
  return body;
}

EmitStats emit_stats(const std::vector<EmitBinding>& inputs, const std::vector<EmitOutput>& outputs) {
  std::vector<symbol> symbols;
  for (const EmitBinding& b : inputs) symbols.push_back(b.symbol);
  std::vector<ex> values;
  for (const EmitOutput& o : outputs) values.push_back(o.value);
  const Straightline sl = eliminate_common(values, symbols);
  return {sl.temps.size(), straightline_operations(sl), tree_operations(values)};
}

}  // namespace nhgen

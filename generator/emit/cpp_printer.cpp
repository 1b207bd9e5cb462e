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
#include "eval/straightline.h"
#include "algebra/nonsmooth.h"
#include "eval/literal.h"
#include "eval/product_layout.h"
#include "eval/operations.h"

namespace nhgen {
using namespace GiNaC;

namespace {

using OperandName = std::function<std::string(const Operand&)>;

std::string text_of(const ex& e) {
  std::ostringstream os;
  os << e;
  return os.str();
}

// Integers below 2^53 are exact doubles, so "p.0" and "p.0/q.0" are exact.
bool exact_in_double(const numeric& n) { return abs(n) < numeric(2).power(53); }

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
  if (is_small_fraction(a)) {  // eval/literal.h: the evaluator divides the same way
    compound = true;
    return text_of(a.numer()) + ".0/" + text_of(a.denom()) + ".0";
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

// An operand's text: a number as a literal, an input or a temp by its name.
std::string operand_text(const Operand& o, const OperandName& name_of) {
  return o.kind == Operand::Kind::Number ? literal(o.number) : name_of(o);
}

std::string join(const std::vector<std::string>& parts, const char* sep) {
  std::string s;
  for (size_t i = 0; i < parts.size(); ++i) s += (i ? sep : "") + parts[i];
  return s;
}

struct Product {
  bool negative = false;
  std::string text;  // of the magnitude
  std::size_t operations = 0;  // the operators and calls of the text
};

// A product as eval/product_layout.h lays it out: "c*a*b/(q*d*e)".
Product print_product(const ProductLayout& layout, const OperandName& name_of) {
  auto item = [&](const LayoutItem& it) -> std::string {
    const std::string b = operand_text(it.operand, name_of);
    switch (it.kind) {
      case LayoutItem::Kind::Number: {
        bool compound = false;  // never: a whole number, or no small fraction
        return magnitude(it.number, compound);
      }
      case LayoutItem::Kind::Operand: return b;
      case LayoutItem::Kind::Sqrt: return "std::sqrt(" + b + ")";
      case LayoutItem::Kind::CubeRoot: return "nhgen::cube_root(" + b + ")";
      case LayoutItem::Kind::Pow: break;
    }
    return "std::pow(" + b + ", " + (it.exponent ? operand_text(*it.exponent, name_of) : literal(it.number)) + ")";
  };
  std::vector<std::string> numer, denom;
  for (const LayoutItem& it : layout.numer) numer.push_back(item(it));
  for (const LayoutItem& it : layout.denom) denom.push_back(item(it));
  Product p;
  p.negative = layout.negative;
  const std::string n = join(numer, "*"), d = join(denom, "*");
  p.text = denom.empty() ? n : n + "/" + (denom.size() == 1 ? d : "(" + d + ")");
  p.operations = numer.size() + denom.size() - 1 + layout.calls();
  return p;
}

PrintedOperation print_add(const Instruction& in, const OperandName& name_of) {
  std::vector<Product> terms;  // in the IR's order
  for (const Term& t : in.terms) terms.push_back(print_product(term_layout(t), name_of));
  PrintedOperation out;
  std::string& s = out.text;
  for (size_t i = 0; i < terms.size(); ++i) {
    if (i == 0)
      s = (terms[i].negative ? "-" : "") + terms[i].text;
    else
      s += (terms[i].negative ? " - " : " + ") + terms[i].text;
    out.operations += terms[i].operations;
  }
  const numeric& constant = in.constant;
  if (!constant.is_zero()) {
    bool compound = false;
    std::string m = magnitude(constant, compound);  // "/" binds tighter than "+": no parentheses
    s += (constant.is_negative() ? " - " : " + ") + m;
  }
  out.operations += terms.size() + (constant.is_zero() ? 0 : 1) - 1;  // the additions
  return out;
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

}  // namespace

std::string cpp_literal(const numeric& v) { return literal(v); }

std::string spec_identifier(const std::string& name) { return prefixed("s_", name); }
std::string generated_identifier(const std::string& name) { return prefixed("g_", name); }
bool is_reserved_identifier(const std::string& name) { return reserved_words().count(name) > 0; }

PrintedOperation cpp_instruction(const Instruction& in, const OperandName& name_of) {
  switch (in.kind) {
    case Instruction::Kind::Add:
      return print_add(in, name_of);
    case Instruction::Kind::Mul:
    case Instruction::Kind::Power: {
      Product p = print_product(instruction_layout(in), name_of);
      return {(p.negative ? "-" : "") + p.text, p.operations};
    }
    case Instruction::Kind::Call:
      break;
  }
  std::string s = std::string(in.call->cpp) + "(";
  for (size_t i = 0; i < in.args.size(); ++i) s += (i ? ", " : "") + operand_text(in.args[i], name_of);
  return {s + ")", static_cast<std::size_t>(in.call->cost)};
}

std::string emit_body(const std::vector<EmitBinding>& inputs, const std::vector<EmitOutput>& outputs,
                      const std::string& indent) {
  return emit_body(inputs, {}, outputs, indent);
}

namespace {

const std::regex& identifier_pattern() {
  static const std::regex identifier("[A-Za-z_][A-Za-z0-9_]*");
  return identifier;
}

// Identifiers the bindings and the lhs expressions name: a local must not
// shadow them (a local x would break "x[0]"), and none may be a temp.
std::set<std::string> named_identifiers(const std::vector<EmitBinding>& inputs, const std::vector<EmitOutput>& outputs) {
  std::set<std::string> taken;
  auto reserve = [&](const std::string& text) {
    const std::regex& identifier = identifier_pattern();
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
  return taken;
}

// The inputs some temp or output reads.
std::vector<bool> inputs_read(const Straightline& sl, size_t n_inputs) {
  std::vector<bool> used(n_inputs, false);
  auto note = [&](const Operand& o) {
    if (o.kind == Operand::Kind::Input) used[o.index] = true;
  };
  for (const Instruction& in : sl.temps) {
    for (const Term& t : in.terms) note(t.operand);
    for (const Operand& o : in.args) note(o);
  }
  for (const Operand& o : sl.outputs) note(o);
  return used;
}

}  // namespace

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
  const std::set<std::string> taken = named_identifiers(inputs, outputs);
  const std::vector<bool> used = inputs_read(sl, inputs.size());

  std::vector<std::string> input_names(inputs.size());
  std::set<std::string> locals;
  std::string body;
  for (size_t i = 0; i < inputs.size(); ++i) {
    const EmitBinding& b = inputs[i];
    if (b.local.empty()) {
      input_names[i] = b.cpp;
      continue;
    }
    const std::string& name = b.local;
    const char* why = !std::regex_match(name, identifier_pattern()) ? "is not an identifier"
                      : is_reserved_identifier(name)                ? "is reserved"
                      : is_temp_name(name)                          ? "has the shape of a temp"
                      : !locals.insert(name).second                 ? "is given twice"
                      : taken.count(name)                           ? "is named by a binding or an output"
                                                                    : nullptr;
    if (why) throw std::invalid_argument("emit_body: the local '" + name + "' of '" + b.symbol.get_name() + "' " + why);
    input_names[i] = name;
    if (used[i]) body += indent + "const double " + name + " = " + b.cpp + ";\n";
  }
  const OperandName name_of = [&](const Operand& o) {
    return o.kind == Operand::Kind::Input ? input_names[o.index] : "tmp" + std::to_string(o.index);
  };
  for (size_t i = 0; i < sl.temps.size(); ++i)
    body += indent + "const double tmp" + std::to_string(i) + " = " + cpp_instruction(sl.temps[i], name_of).text + ";\n";
  for (size_t i = 0; i < outputs.size(); ++i) {
    const Operand& o = sl.outputs[i];
    std::string rhs;
    if (o.kind == Operand::Kind::Number) {
      bool compound = false;
      rhs = (o.number.is_negative() ? "-" : "") + magnitude(o.number, compound);
    } else {
      rhs = name_of(o);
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
  return {sl.temps.size(), straightline_operations(sl), tree_operations(sl)};
}

}  // namespace nhgen

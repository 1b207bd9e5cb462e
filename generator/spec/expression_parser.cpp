#include "spec/expression_parser.h"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <sstream>

namespace nhgen {
using namespace GiNaC;

const std::vector<std::pair<std::string, int>>& supported_functions() {
  static const std::vector<std::pair<std::string, int>> table = {
      {"sin", 1},  {"cos", 1},  {"tan", 1},  {"sec", 1},  {"csc", 1},   {"cot", 1},
      {"asin", 1}, {"acos", 1}, {"atan", 1}, {"atan2", 2}, {"sinh", 1}, {"cosh", 1},
      {"tanh", 1}, {"exp", 1},  {"log", 1},  {"sqrt", 1}, {"abs", 1}};
  return table;
}

namespace {

// sec, csc and cot are not GiNaC functions: they are read as reciprocals, and the
// printer writes them back where that is shorter.
ex read_sec(const exvector& a) { return 1 / cos(a[0]); }
ex read_csc(const exvector& a) { return 1 / sin(a[0]); }
ex read_cot(const exvector& a) { return cos(a[0]) / sin(a[0]); }

const prototype_table& function_table() {
  static const prototype_table table = [] {
    const prototype_table& builtin = get_default_reader();
    prototype_table t;
    for (const auto& [name, arity] : supported_functions()) {
      auto it = builtin.find(prototype(name, arity));
      if (it != builtin.end()) t[prototype(name, arity)] = it->second;
    }
    t[prototype("sec", 1)] = read_sec;
    t[prototype("csc", 1)] = read_csc;
    t[prototype("cot", 1)] = read_cot;
    return t;
  }();
  return table;
}

int function_arity(const std::string& name) {
  for (const auto& [fn, arity] : supported_functions())
    if (fn == name) return arity;
  return -1;
}

std::string function_list() {
  std::string s;
  for (const auto& [fn, arity] : supported_functions()) s += (s.empty() ? "" : " ") + fn;
  return s;
}

SourceLocation at(const SourceLocation& start, size_t offset) {
  SourceLocation w = start;
  if (w.line > 0) w.column += static_cast<int>(offset);
  return w;
}

}  // namespace

numeric exact_number(const std::string& literal) {
  // mantissa digits, optional fraction, optional exponent
  size_t epos = literal.find_first_of("eE");
  std::string mant = literal.substr(0, epos);
  long exp10 = 0;
  if (epos != std::string::npos) exp10 = std::stol(literal.substr(epos + 1));
  size_t dot = mant.find('.');
  std::string digits = mant;
  if (dot != std::string::npos) {
    digits = mant.substr(0, dot) + mant.substr(dot + 1);
    exp10 -= static_cast<long>(mant.size() - dot - 1);
  }
  if (digits.empty()) digits = "0";
  numeric value(digits.c_str());
  numeric scale(1);
  for (long k = 0; k < (exp10 < 0 ? -exp10 : exp10); ++k) scale *= 10;
  return exp10 >= 0 ? value * scale : value / scale;
}

ex parse_expression(const std::string& text, const NameTable& table, const SourceLocation& start,
                    const std::string& key) {
  std::string rewritten;
  symtab symbols;
  std::map<std::string, std::string> internal;  // user name -> parser-safe name
  std::vector<size_t> open_parens;
  bool expect_operand = true;
  size_t i = 0;
  auto fail = [&](size_t offset, const std::string& msg) -> void {
    throw SpecError(at(start, offset), key, msg);
  };
  while (i < text.size()) {
    char c = text[i];
    if (std::isspace(static_cast<unsigned char>(c))) {
      rewritten += ' ';
      ++i;
      continue;
    }
    if (std::isalpha(static_cast<unsigned char>(c)) || c == '_') {
      size_t j = i;
      while (j < text.size() && (std::isalnum(static_cast<unsigned char>(text[j])) || text[j] == '_')) ++j;
      std::string name = text.substr(i, j - i);
      size_t k = j;
      while (k < text.size() && std::isspace(static_cast<unsigned char>(text[k]))) ++k;
      bool is_call = k < text.size() && text[k] == '(';
      if (!expect_operand) fail(i, fmt::format("expected an operator before '{}' in '{}'", name, text));
      if (is_call) {
        if (function_arity(name) < 0)
          fail(i, fmt::format("unknown function '{}' (expected one of: {})", name, function_list()));
        rewritten += name;
      } else if (table.names.count(name)) {
        auto it = internal.find(name);
        if (it == internal.end()) {
          std::string safe = fmt::format("nhv{}", internal.size());
          internal[name] = safe;
          symbols[safe] = table.names.at(name);
          it = internal.find(name);
        }
        rewritten += it->second;
        expect_operand = false;
      } else if (name == "pi") {
        rewritten += "Pi";
        expect_operand = false;
      } else if (function_arity(name) >= 0) {
        fail(i, fmt::format("function '{}' needs an argument list '(...)'", name));
      } else {
        fail(i, fmt::format("unknown name '{}' (expected {})", name, table.description));
      }
      i = j;
      continue;
    }
    if (std::isdigit(static_cast<unsigned char>(c)) || c == '.') {
      size_t j = i;
      while (j < text.size() && (std::isdigit(static_cast<unsigned char>(text[j])) || text[j] == '.')) ++j;
      if (j < text.size() && (text[j] == 'e' || text[j] == 'E')) {
        size_t k = j + 1;
        if (k < text.size() && (text[k] == '+' || text[k] == '-')) ++k;
        if (k < text.size() && std::isdigit(static_cast<unsigned char>(text[k]))) {
          j = k;
          while (j < text.size() && std::isdigit(static_cast<unsigned char>(text[j]))) ++j;
        }
      }
      std::string lit = text.substr(i, j - i);
      if (std::count(lit.begin(), lit.end(), '.') > 1 || lit == ".")
        fail(i, fmt::format("malformed number '{}'", lit));
      if (!expect_operand) fail(i, fmt::format("expected an operator before '{}' in '{}'", lit, text));
      std::ostringstream os;
      os << "(" << exact_number(lit) << ")";
      rewritten += os.str();
      expect_operand = false;
      i = j;
      continue;
    }
    switch (c) {
      case '(':
        open_parens.push_back(i);
        expect_operand = true;
        break;
      case ')':
        if (open_parens.empty()) fail(i, fmt::format("unbalanced ')' in '{}'", text));
        if (expect_operand) fail(i, fmt::format("expected an operand before ')' in '{}'", text));
        open_parens.pop_back();
        expect_operand = false;
        break;
      case '+': case '-':
        expect_operand = true;
        break;
      case '*': case '/': case '^': case ',':
        if (expect_operand) fail(i, fmt::format("expected an operand before '{}' in '{}'", c, text));
        expect_operand = true;
        break;
      default:
        fail(i, fmt::format("unexpected character '{}' in '{}'", c, text));
    }
    rewritten += c;
    ++i;
  }
  if (!open_parens.empty()) fail(open_parens.back(), fmt::format("unclosed '(' in '{}'", text));
  if (text.find_first_not_of(" \t\r\n") == std::string::npos) fail(0, "expected an expression, got an empty string");
  if (expect_operand) fail(text.size(), fmt::format("expression '{}' ends where an operand was expected", text));
  try {
    parser p(symbols, true, function_table());
    return p(rewritten);
  } catch (const std::exception& e) {
    std::string why = e.what();
    why = why.substr(0, why.find('\n'));
    throw SpecError(start, key, fmt::format("cannot parse expression '{}': {}", text, why));
  }
}

}  // namespace nhgen

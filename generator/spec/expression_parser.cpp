#include "spec/expression_parser.h"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cfloat>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "eval/operations.h"

namespace nhgen {
using namespace GiNaC;

const std::vector<std::pair<std::string, int>>& supported_functions() {
  static const std::vector<std::pair<std::string, int>> table = [] {
    std::vector<std::pair<std::string, int>> t;
    for (const Operation& op : operations())
      if (op.in_spec) t.push_back({op.name, op.arity});
    return t;
  }();
  return table;
}

numeric exact_number(const std::string& literal) {
  // mantissa digits, optional fraction, optional exponent
  size_t epos = literal.find_first_of("eE");
  std::string mant = literal.substr(0, epos);
  std::string exp_text = epos == std::string::npos ? "" : literal.substr(epos + 1);
  size_t dot = mant.find('.');
  std::string digits = mant;
  long frac = 0;
  if (dot != std::string::npos) {
    digits = mant.substr(0, dot) + mant.substr(dot + 1);
    frac = static_cast<long>(mant.size() - dot - 1);
  }
  size_t first = digits.find_first_not_of('0');
  if (first == std::string::npos) return 0;  // 0, 0.0, 0e99999999
  digits = digits.substr(first);
  // the exponent is bounded before it is converted: 1e99999999999999999999 is no long
  bool negative_exp = !exp_text.empty() && exp_text[0] == '-';
  if (!exp_text.empty() && (exp_text[0] == '-' || exp_text[0] == '+')) exp_text = exp_text.substr(1);
  size_t nz = exp_text.find_first_not_of('0');
  exp_text = nz == std::string::npos ? "0" : exp_text.substr(nz);
  if (exp_text.size() > 6) throw std::out_of_range("outside the range of a double");
  long exp10 = std::stol(exp_text) * (negative_exp ? -1 : 1) - frac;
  // decimal position of the leading digit: the double range is about 1e-308 .. 1.8e308
  long lead = exp10 + static_cast<long>(digits.size()) - 1;
  if (lead > 308 || lead < -308) throw std::out_of_range("outside the range of a double");
  if (lead >= 300 || lead <= -300) {
    double d = std::strtod(literal.c_str(), nullptr);
    if (!std::isfinite(d) || d < DBL_MIN) throw std::out_of_range("outside the range of a double");
  }
  numeric value(digits.c_str());
  numeric scale = pow(numeric(10), numeric(exp10 < 0 ? -exp10 : exp10));
  return exp10 >= 0 ? value * scale : value / scale;
}

namespace {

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

// sec, csc and cot are not GiNaC functions: they are read as reciprocals
// (eval/operations.h), and the printer writes them back where that is shorter.
ex apply_function(const std::string& name, const exvector& a) { return spec_operation(name)->build(a); }

enum class Tok { Number, Name, Call, LParen, RParen, Plus, Minus, Star, Slash, Caret, Comma };

struct Token {
  Tok kind;
  size_t at;         // offset in the text
  std::string text;  // name or literal
  ex value;          // numbers and names
};

class ExpressionReader {
 public:
  ExpressionReader(const std::string& text, const NameTable& table, const SourceLocation& start,
                   const std::string& key)
      : text_(text), table_(table), start_(start), key_(key) {}

  ex read() {
    if (text_.size() > kMaxExpressionLength)
      fail(0, fmt::format("the expression has {} characters; the limit is {}", text_.size(), kMaxExpressionLength));
    tokenize();
    ex e = sum();
    if (pos_ < tokens_.size()) fail(tokens_[pos_].at, fmt::format("unexpected '{}' in '{}'", tokens_[pos_].text, shown()));
    return e;
  }

 private:
  const std::string& text_;
  const NameTable& table_;
  const SourceLocation& start_;
  const std::string& key_;
  std::vector<Token> tokens_;
  size_t pos_ = 0;
  int depth_ = 0;

  std::string shown() const { return shown_text(text_); }

  [[noreturn]] void fail(size_t offset, const std::string& msg) const {
    SourceLocation w = start_;
    if (w.line > 0) w.column += static_cast<int>(std::min(offset, text_.size()));
    throw SpecError(w, key_, msg);
  }

  // The token pass checks names, numbers and the operator/operand alternation,
  // so each of these errors points at its own column.
  void tokenize() {
    std::vector<size_t> open_parens;
    bool expect_operand = true;
    size_t i = 0;
    while (i < text_.size()) {
      const unsigned char uc = static_cast<unsigned char>(text_[i]);
      if (std::isspace(uc)) {
        ++i;
      } else if (std::isalpha(uc) || uc == '_') {
        i = read_name(i, expect_operand);
      } else if (std::isdigit(uc) || uc == '.') {
        i = read_number(i, expect_operand);
      } else {
        read_operator(i, open_parens, expect_operand);
        ++i;
      }
    }
    if (!open_parens.empty()) fail(open_parens.back(), fmt::format("unclosed '(' in '{}'", shown()));
    if (tokens_.empty()) fail(0, "expected an expression, got an empty string");
    if (expect_operand) fail(text_.size(), fmt::format("expression '{}' ends where an operand was expected", shown()));
  }

  // A name at i: a call, a state, input, parameter or pi; returns where it ends.
  size_t read_name(size_t i, bool& expect_operand) {
    size_t j = i;
    while (j < text_.size() && (std::isalnum(static_cast<unsigned char>(text_[j])) || text_[j] == '_')) ++j;
    std::string name = text_.substr(i, j - i);
    if (j < text_.size() && static_cast<unsigned char>(text_[j]) >= 0x80)
      fail(j, fmt::format("unexpected non-ASCII character in '{}' (names are ASCII letters, digits and '_')", shown()));
    if (name.size() > kMaxNameLength)
      fail(i, fmt::format("a name of {} characters; the limit is {}", name.size(), kMaxNameLength));
    size_t k = j;
    while (k < text_.size() && std::isspace(static_cast<unsigned char>(text_[k]))) ++k;
    bool is_call = k < text_.size() && text_[k] == '(';
    if (!expect_operand) fail(i, fmt::format("expected an operator before '{}' in '{}'", name, shown()));
    if (is_call) {
      if (function_arity(name) < 0)
        fail(i, fmt::format("unknown function '{}' (expected one of: {})", name, function_list()));
      tokens_.push_back({Tok::Call, i, name, ex()});
    } else if (table_.names.count(name)) {
      tokens_.push_back({Tok::Name, i, name, table_.names.at(name)});
      expect_operand = false;
    } else if (name == "pi") {
      tokens_.push_back({Tok::Name, i, name, Pi});
      expect_operand = false;
    } else if (function_arity(name) >= 0) {
      fail(i, fmt::format("function '{}' needs an argument list '(...)'", name));
    } else {
      fail(i, fmt::format("unknown name '{}' (expected {})", name, table_.description));
    }
    return j;
  }

  // A number at i (digits, '.', an exponent), read exactly; returns where it ends.
  size_t read_number(size_t i, bool& expect_operand) {
    size_t j = i;
    while (j < text_.size() && (std::isdigit(static_cast<unsigned char>(text_[j])) || text_[j] == '.')) ++j;
    if (j < text_.size() && (text_[j] == 'e' || text_[j] == 'E')) {
      size_t k = j + 1;
      if (k < text_.size() && (text_[k] == '+' || text_[k] == '-')) ++k;
      if (k < text_.size() && std::isdigit(static_cast<unsigned char>(text_[k]))) {
        j = k;
        while (j < text_.size() && std::isdigit(static_cast<unsigned char>(text_[j]))) ++j;
      }
    }
    std::string lit = text_.substr(i, j - i);
    if (std::count(lit.begin(), lit.end(), '.') > 1 || lit == ".")
      fail(i, fmt::format("malformed number '{}'", shown_text(lit)));
    if (!expect_operand) fail(i, fmt::format("expected an operator before '{}' in '{}'", shown_text(lit), shown()));
    numeric v;
    try {
      v = exact_number(lit);
    } catch (const std::out_of_range&) {
      fail(i, fmt::format("the number '{}' is outside the range of a double (about 2.2e-308 to 1.8e308)",
                          shown_text(lit, 40)));
    }
    tokens_.push_back({Tok::Number, i, lit, v});
    expect_operand = false;
    return j;
  }

  // One operator or parenthesis at i.
  void read_operator(size_t i, std::vector<size_t>& open_parens, bool& expect_operand) {
    const char c = text_[i];
    const unsigned char uc = static_cast<unsigned char>(c);
    Tok kind;
    switch (c) {
      case '(':
        open_parens.push_back(i);
        if (open_parens.size() > static_cast<size_t>(kMaxNesting))
          fail(i, fmt::format("parentheses nested deeper than {}", kMaxNesting));
        expect_operand = true;
        kind = Tok::LParen;
        break;
      case ')':
        if (open_parens.empty()) fail(i, fmt::format("unbalanced ')' in '{}'", shown()));
        if (expect_operand) fail(i, fmt::format("expected an operand before ')' in '{}'", shown()));
        open_parens.pop_back();
        expect_operand = false;
        kind = Tok::RParen;
        break;
      case '+': case '-':
        expect_operand = true;
        kind = c == '+' ? Tok::Plus : Tok::Minus;
        break;
      case '*': case '/': case '^': case ',':
        if (expect_operand) fail(i, fmt::format("expected an operand before '{}' in '{}'", c, shown()));
        expect_operand = true;
        kind = c == '*' ? Tok::Star : c == '/' ? Tok::Slash : c == '^' ? Tok::Caret : Tok::Comma;
        break;
      default:
        if (uc >= 0x80) fail(i, fmt::format("unexpected non-ASCII character in '{}'", shown()));
        fail(i, fmt::format("unexpected character '{}' in '{}'", shown_text(std::string(1, c)), shown()));
    }
    tokens_.push_back({kind, i, std::string(1, c), ex()});
  }

  bool at(Tok k) const { return pos_ < tokens_.size() && tokens_[pos_].kind == k; }
  size_t offset() const { return pos_ < tokens_.size() ? tokens_[pos_].at : text_.size(); }

  ex sum() {
    ex r = product();
    while (at(Tok::Plus) || at(Tok::Minus)) {
      bool plus = tokens_[pos_++].kind == Tok::Plus;
      ex rhs = product();
      r = plus ? r + rhs : r - rhs;
    }
    return r;
  }

  ex product() {
    ex r = signed_power();
    while (at(Tok::Star) || at(Tok::Slash)) {
      const Token& op = tokens_[pos_++];
      ex rhs = signed_power();
      if (op.kind == Tok::Slash && rhs.is_zero()) fail(op.at, fmt::format("division by zero in '{}'", shown()));
      r = op.kind == Tok::Star ? r * rhs : r / rhs;
    }
    return r;
  }

  // Leading signs bind looser than '^' (-x^2 is -(x^2)); read in a loop, not by
  // recursion, so that a long run of signs cannot exhaust the stack.
  int signs() {
    int s = 1;
    while (at(Tok::Plus) || at(Tok::Minus))
      if (tokens_[pos_++].kind == Tok::Minus) s = -s;
    return s;
  }

  ex signed_power() {
    int s = signs();
    ex base = primary();
    if (at(Tok::Caret)) {
      size_t caret = tokens_[pos_++].at;
      int es = signs();
      ex e = primary();
      if (es < 0) e = -e;
      if (at(Tok::Caret))
        fail(tokens_[pos_].at, fmt::format("'a^b^c' is ambiguous in '{}': write a^(b^c) or (a^b)^c", shown()));
      base = bounded_power(base, e, caret);
      check_constant_value(base, caret);
    }
    return s < 0 ? -base : base;
  }

  // A power whose exact value would be astronomically large (10^(10^10)) or
  // whose expansion would be (x^1000000) is refused before GiNaC computes it.
  ex bounded_power(const ex& base, const ex& e, size_t at) const {
    // 0^(-pi) or 0^(pi - pi): GiNaC's evalf would throw a pole from inside
    // power::evalf, which leaks; decided here from the exponent's value
    if (base.is_zero() && !is_a<numeric>(e) && is_constant(e)) {
      ex v;
      try {
        v = evalf(e);
      } catch (const std::exception&) {
        v = e;
      }
      if (is_a<numeric>(v) && ex_to<numeric>(v).is_real() && !ex_to<numeric>(v).is_positive())
        fail(at, fmt::format(ex_to<numeric>(v).is_zero() ? "0^0 is undefined in '{}'" : "division by zero in '{}'", shown()));
    }
    if (!is_a<numeric>(e)) return pow(base, e);
    const numeric& k = ex_to<numeric>(e);
    if (!k.is_real()) return pow(base, e);  // refused as complex by the caller
    numeric num = k.numer(), den = k.denom();
    if (den > kMaxSymbolicExponent)
      fail(at, fmt::format("the exponent {} has a denominator above {} in '{}'", shown_text(to_text(e), 40),
                           kMaxSymbolicExponent, shown()));
    if (is_a<numeric>(base)) {
      const numeric& b = ex_to<numeric>(base);
      if (b.is_zero() && k.is_negative()) fail(at, fmt::format("division by zero in '{}'", shown()));
      if (b.is_zero() && k.is_zero()) fail(at, fmt::format("0^0 is undefined in '{}'", shown()));
      if (b.is_zero() || abs(b) == 1 || !b.is_real()) return pow(base, e);
      // |log2 b| from the bit lengths: no conversion of a huge rational to double
      double log2b = std::fabs(static_cast<double>(b.numer().int_length()) - static_cast<double>(b.denom().int_length())) + 1;
      double bits = std::fabs(num.to_double() / den.to_double()) * log2b;
      if (bits > kMaxExactBits)
        fail(at, fmt::format("the power in '{}' is too large to compute exactly (about {:.3g} bits; the limit is {})",
                             shown(), bits, kMaxExactBits));
      return pow(base, e);
    }
    if (abs(k) > kMaxSymbolicExponent)
      fail(at, fmt::format("the exponent {} is larger than {} in magnitude in '{}'", shown_text(to_text(e), 40),
                           kMaxSymbolicExponent, shown()));
    return pow(base, e);
  }

  static bool is_constant(const ex& e) {
    for (const_preorder_iterator it = e.preorder_begin(); it != e.preorder_end(); ++it)
      if (is_a<symbol>(*it)) return false;
    return true;
  }

  static std::string to_text(const ex& e) {
    std::ostringstream os;
    os << e;
    return os.str();
  }

  ex primary() {
    if (pos_ >= tokens_.size()) fail(text_.size(), fmt::format("expression '{}' ends where an operand was expected", shown()));
    const Token& t = tokens_[pos_++];
    switch (t.kind) {
      case Tok::Number:
      case Tok::Name:
        return t.value;
      case Tok::LParen: {
        ex inner = nested([&] { return sum(); });
        expect_close(t.at);
        return inner;
      }
      case Tok::Call: {
        ++pos_;  // the '(' the token pass saw after the name
        if (++depth_ > kMaxNesting) fail(t.at, fmt::format("function calls nested deeper than {}", kMaxNesting));
        exvector args;
        args.push_back(sum());
        while (at(Tok::Comma)) {
          ++pos_;
          args.push_back(sum());
        }
        --depth_;
        expect_close(t.at);
        int arity = function_arity(t.text);
        if (static_cast<int>(args.size()) != arity)
          fail(t.at, fmt::format("function '{}' takes {} argument{}, got {}", t.text, arity, arity == 1 ? "" : "s",
                                 args.size()));
        check_constant_arguments(t, args);
        check_poles(t, args);
        ex value = apply_function(t.text, args);
        check_constant_value(value, t.at);
        return value;
      }
      default:
        fail(t.at, fmt::format("expected an operand before '{}' in '{}'", t.text, shown()));
    }
  }

  // A function of a constant is evaluated in floating point later (a parameter,
  // t_final, emitted code); CLN silently returns exp(1e300) = 1 and
  // sin(1e300) = 0, so arguments past what a double can honour are refused.
  void check_constant_arguments(const Token& t, const exvector& args) const {
    for (const ex& a : args) {
      bool constant = true;
      for (const_preorder_iterator it = a.preorder_begin(); constant && it != a.preorder_end(); ++it)
        if (is_a<symbol>(*it)) constant = false;
      if (!constant) continue;
      ex v;
      try {
        v = evalf(a);
      } catch (const std::exception&) {
        continue;  // reported when the whole expression is evaluated
      }
      if (!is_a<numeric>(v) || !ex_to<numeric>(v).is_real()) continue;
      numeric x = abs(ex_to<numeric>(v));
      const std::string& f = t.text;
      const Operation& op = *spec_operation(f);
      if (op.overflow_past > 0 && x > op.overflow_past)
        fail(t.at, fmt::format("{}() of {} is outside the range of a double in '{}'", f, shown_text(to_text(a), 40), shown()));
      if (op.periodic && x > numeric(1000000000000000LL))
        fail(t.at, fmt::format("the argument {} of {}() is too large for an accurate value in '{}'",
                               shown_text(to_text(a), 40), f, shown()));
    }
  }

  // A constant power or function value is refused where it is formed when it is
  // complex (asin(2), (-8)^(1/3) in floating point) or an inexact value past
  // the double range (884^889.8): such values are refused at the end anyway,
  // and a parent evaluating them (116444488^asin(10^2600)) can spend minutes
  // in CLN. Exact rationals keep their own bound (kMaxExactBits).
  void check_constant_value(const ex& value, size_t at) const {
    if (is_a<numeric>(value) && ex_to<numeric>(value).is_rational()) return;
    for (const_preorder_iterator it = value.preorder_begin(); it != value.preorder_end(); ++it)
      if (is_a<symbol>(*it)) return;
    ex v;
    try {
      v = evalf(value);
    } catch (const std::exception&) {
      return;  // reported when the whole expression is evaluated
    }
    if (!is_a<numeric>(v)) return;
    const numeric& x = ex_to<numeric>(v);
    if (!x.is_real())
      fail(at, fmt::format("'{}' has a complex value (e.g. sqrt of a negative number); expected real expressions", shown()));
    if (abs(x) > numeric(DBL_MAX))
      fail(at, fmt::format("a constant in '{}' is outside the range of a double (about 1.8e308)", shown()));
  }

  // Poles GiNaC would find by throwing from eval(), which leaks the object
  // under construction: refused here first.
  void check_poles(const Token& t, const exvector& a) const {
    const Operation& op = *spec_operation(t.text);
    if (op.pole && op.pole(a)) fail(t.at, fmt::format("{}() has a pole at its argument in '{}'", t.text, shown()));
  }

  template <class F>
  ex nested(F f) {
    if (++depth_ > kMaxNesting) fail(offset(), fmt::format("parentheses nested deeper than {}", kMaxNesting));
    ex r = f();
    --depth_;
    return r;
  }

  void expect_close(size_t open_at) {
    if (at(Tok::Comma)) fail(tokens_[pos_].at, fmt::format("unexpected ',' in '{}'", shown()));
    if (!at(Tok::RParen)) fail(open_at, fmt::format("unclosed '(' in '{}'", shown()));
    ++pos_;
  }
};

bool has_complex_number(const ex& e) {
  for (const_preorder_iterator it = e.preorder_begin(); it != e.preorder_end(); ++it)
    if (is_a<numeric>(*it) && !ex_to<numeric>(*it).is_real()) return true;
  return false;
}

// A constant the emitted code could not hold as a double (1e300*1e300 folds
// to 10^600), or none.
std::optional<numeric> constant_outside_double_range(const ex& e) {
  for (const_preorder_iterator it = e.preorder_begin(); it != e.preorder_end(); ++it) {
    if (!is_a<numeric>(*it)) continue;
    numeric x = abs(ex_to<numeric>(*it));
    if (x > numeric(DBL_MAX) || (!x.is_zero() && x < numeric(DBL_MIN))) return ex_to<numeric>(*it);
  }
  return std::nullopt;
}

}  // namespace

ex parse_expression(const std::string& text, const NameTable& table, const SourceLocation& start,
                    const std::string& key) {
  ex e;
  try {
    e = ExpressionReader(text, table, start, key).read();
  } catch (const SpecError&) {
    throw;
  } catch (const std::exception& err) {
    // GiNaC evaluates as it builds: tan(pi/2), log(0) are poles
    std::string why = err.what();
    throw SpecError(start, key, fmt::format("cannot evaluate '{}': {}", shown_text(text), shown_text(why.substr(0, why.find('\n')))));
  }
  if (has_complex_number(e))
    throw SpecError(start, key,
                    fmt::format("'{}' has a complex value (e.g. sqrt of a negative number); expected real expressions",
                                shown_text(text)));
  if (auto c = constant_outside_double_range(e))
    throw SpecError(start, key,
                    fmt::format("'{}' has a constant outside the range of a double (about 2.2e-308 to 1.8e308)",
                                shown_text(text)));
  return e;
}

}  // namespace nhgen

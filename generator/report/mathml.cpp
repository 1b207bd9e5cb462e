#include "report/mathml.h"

#include <cctype>
#include <map>
#include <memory>
#include <stdexcept>
#include <vector>

#include "algebra/expr_printer.h"

namespace nhgen {

std::string markup_escape(const std::string& s) {
  std::string o;
  for (char c : s) {
    if (c == '<') o += "&lt;";
    else if (c == '>') o += "&gt;";
    else if (c == '&') o += "&amp;";
    else if (c == '"') o += "&quot;";
    else o += c;
  }
  return o;
}

namespace {

const std::map<std::string, std::string>& greek() {
  static const std::map<std::string, std::string> g = {
      {"alpha", "α"}, {"beta", "β"},   {"gamma", "γ"}, {"delta", "δ"},   {"epsilon", "ε"}, {"zeta", "ζ"},
      {"eta", "η"},   {"theta", "θ"},  {"iota", "ι"},  {"kappa", "κ"},   {"lambda", "λ"},  {"mu", "μ"},
      {"nu", "ν"},    {"xi", "ξ"},     {"pi", "π"},    {"rho", "ρ"},     {"sigma", "σ"},   {"tau", "τ"},
      {"upsilon", "υ"}, {"phi", "φ"},  {"chi", "χ"},   {"psi", "ψ"},     {"omega", "ω"},   {"Gamma", "Γ"},
      {"Delta", "Δ"}, {"Theta", "Θ"},  {"Lambda", "Λ"}, {"Xi", "Ξ"},     {"Pi", "Π"},      {"Sigma", "Σ"},
      {"Phi", "Φ"},   {"Psi", "Ψ"},    {"Omega", "Ω"}};
  return g;
}

std::string base_mi(const std::string& b) {
  auto it = greek().find(b);
  return "<mi>" + (it != greek().end() ? it->second : markup_escape(b)) + "</mi>";
}

// ---- a small reader of the spec syntax -------------------------------------

struct Node {
  enum Kind { kNum, kName, kNeg, kAdd, kMul, kPow, kCall } kind;
  std::string text;                         // number, name or function
  std::vector<std::unique_ptr<Node>> kids;  // operands
  std::vector<char> ops;                    // kAdd: '+'/'-' per kid; kMul: '*'/'/' per kid
};
using NodeP = std::unique_ptr<Node>;

NodeP make(Node::Kind k, std::string text = {}) {
  auto n = std::make_unique<Node>();
  n->kind = k;
  n->text = std::move(text);
  return n;
}

class Reader {
 public:
  explicit Reader(const std::string& s) : s_(s) {}
  NodeP read() {
    NodeP e = sum();
    skip();
    if (i_ != s_.size()) throw std::runtime_error("trailing text");
    return e;
  }

 private:
  void skip() {
    while (i_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[i_]))) ++i_;
  }
  bool eat(char c) {
    skip();
    if (i_ < s_.size() && s_[i_] == c) {
      ++i_;
      return true;
    }
    return false;
  }
  NodeP sum() {
    auto n = make(Node::kAdd);
    char op = eat('-') ? '-' : '+';
    if (op == '+') eat('+');
    for (;;) {
      n->ops.push_back(op);
      n->kids.push_back(product());
      if (eat('+')) op = '+';
      else if (eat('-')) op = '-';
      else break;
    }
    if (n->kids.size() == 1 && n->ops[0] == '+') return std::move(n->kids[0]);
    return n;
  }
  NodeP product() {
    auto n = make(Node::kMul);
    n->ops.push_back('*');
    n->kids.push_back(power());
    for (;;) {
      if (eat('*')) n->ops.push_back('*');
      else if (eat('/')) n->ops.push_back('/');
      else break;
      n->kids.push_back(power());
    }
    if (n->kids.size() == 1) return std::move(n->kids[0]);
    return n;
  }
  NodeP power() {
    NodeP b = atom();
    if (!eat('^')) return b;
    auto p = make(Node::kPow);
    p->kids.push_back(std::move(b));
    if (eat('-')) {  // x^-2
      auto neg = make(Node::kNeg);
      neg->kids.push_back(atom());
      p->kids.push_back(std::move(neg));
    } else {
      p->kids.push_back(power());
    }
    return p;
  }
  NodeP atom() {
    skip();
    if (i_ >= s_.size()) throw std::runtime_error("unexpected end");
    const char c = s_[i_];
    if (c == '(') {
      ++i_;
      NodeP e = sum();
      if (!eat(')')) throw std::runtime_error("missing )");
      return e;
    }
    if (c == '-') {
      ++i_;
      auto n = make(Node::kNeg);
      n->kids.push_back(power());
      return n;
    }
    if (c == '+') {  // the spec syntax allows a unary plus
      ++i_;
      return power();
    }
    if (std::isdigit(static_cast<unsigned char>(c)) || c == '.') {
      const size_t b = i_;
      while (i_ < s_.size() && (std::isdigit(static_cast<unsigned char>(s_[i_])) || s_[i_] == '.')) ++i_;
      if (i_ < s_.size() && (s_[i_] == 'e' || s_[i_] == 'E')) {
        size_t j = i_ + 1;
        if (j < s_.size() && (s_[j] == '+' || s_[j] == '-')) ++j;
        if (j < s_.size() && std::isdigit(static_cast<unsigned char>(s_[j]))) {
          i_ = j;
          while (i_ < s_.size() && std::isdigit(static_cast<unsigned char>(s_[i_]))) ++i_;
        }
      }
      return make(Node::kNum, s_.substr(b, i_ - b));
    }
    if (std::isalpha(static_cast<unsigned char>(c)) || c == '_') {
      const size_t b = i_;
      while (i_ < s_.size() && (std::isalnum(static_cast<unsigned char>(s_[i_])) || s_[i_] == '_')) ++i_;
      std::string name = s_.substr(b, i_ - b);
      if (eat('(')) {
        auto n = make(Node::kCall, name);
        if (!eat(')')) {
          do n->kids.push_back(sum());
          while (eat(','));
          if (!eat(')')) throw std::runtime_error("missing )");
        }
        return n;
      }
      return make(Node::kName, name);
    }
    throw std::runtime_error("unexpected character");
  }
  const std::string& s_;
  size_t i_ = 0;
};

// ---- typesetting -------------------------------------------------------------

std::string render(const Node& n);

std::string paren(const std::string& body) { return "<mrow><mo>(</mo>" + body + "<mo>)</mo></mrow>"; }

bool is_atomic(const Node& n) {
  return n.kind == Node::kNum || n.kind == Node::kName || n.kind == Node::kCall;
}

std::string number(const std::string& t) {
  const size_t e = t.find_first_of("eE");
  if (e == std::string::npos) return "<mn>" + t + "</mn>";
  std::string mant = t.substr(0, e), ex = t.substr(e + 1);
  if (!ex.empty() && ex[0] == '+') ex = ex.substr(1);
  bool neg = !ex.empty() && ex[0] == '-';
  if (neg) ex = ex.substr(1);
  while (ex.size() > 1 && ex[0] == '0') ex = ex.substr(1);
  const std::string power = "<msup><mn>10</mn><mrow>" + std::string(neg ? "<mo>−</mo>" : "") + "<mn>" + ex +
                            "</mn></mrow></msup>";
  if (mant == "1") return "<mrow>" + power + "</mrow>";
  return "<mrow><mn>" + mant + "</mn><mo>×</mo>" + power + "</mrow>";
}

// A factor of a product: sums and negations in parentheses.
std::string factor(const Node& n) {
  if (n.kind == Node::kAdd || n.kind == Node::kNeg) return paren(render(n));
  return render(n);
}

// A name of several letters that is not a Greek letter (dir, xi_bar): beside
// another factor it would read as a product of letters.
bool is_word(const Node& n) {
  if (n.kind != Node::kName) return false;
  size_t letters = 0;
  while (letters < n.text.size() && std::isalpha(static_cast<unsigned char>(n.text[letters]))) ++letters;
  return letters > 1 && !greek().count(n.text.substr(0, letters));
}

std::string product(const std::vector<const Node*>& fs) {
  std::string o;
  for (size_t i = 0; i < fs.size(); ++i) {
    if (i) {
      // a number after another factor (x*2) needs a visible dot
      const bool numbers = fs[i]->kind == Node::kNum;
      o += numbers || is_word(*fs[i - 1]) || is_word(*fs[i]) ? "<mo>·</mo>" : "<mo>&#x2062;</mo>";
    }
    o += factor(*fs[i]);
  }
  return "<mrow>" + o + "</mrow>";
}

std::string call(const Node& n) {
  std::string args;
  for (size_t i = 0; i < n.kids.size(); ++i) args += (i ? "<mo>,</mo>" : "") + render(*n.kids[i]);
  if (n.text == "sqrt" && n.kids.size() == 1) return "<msqrt>" + args + "</msqrt>";
  if (n.text == "abs" && n.kids.size() == 1) return "<mrow><mo>|</mo>" + args + "<mo>|</mo></mrow>";
  std::string name = n.text;
  if (name == "max2") name = "max";
  if (name == "min2") name = "min";
  return "<mrow><mi>" + markup_escape(name) + "</mi><mo>&#x2061;</mo>" + paren(args) + "</mrow>";
}

std::string render(const Node& n) {
  switch (n.kind) {
    case Node::kNum: return number(n.text);
    case Node::kName: return mathml_name(n.text);
    case Node::kNeg: return "<mrow><mo>−</mo>" + factor(*n.kids[0]) + "</mrow>";
    case Node::kCall: return call(n);
    case Node::kPow: {
      const Node& b = *n.kids[0];
      const std::string base = is_atomic(b) && !(b.kind == Node::kNum && b.text[0] == '-') ? render(b) : paren(render(b));
      return "<msup>" + base + "<mrow>" + render(*n.kids[1]) + "</mrow></msup>";
    }
    case Node::kMul: {
      std::vector<const Node*> num, den;
      for (size_t i = 0; i < n.kids.size(); ++i) (n.ops[i] == '/' ? den : num).push_back(n.kids[i].get());
      if (den.empty()) return product(num);
      // the numerator's sums keep their parentheses only when multiplied
      auto side = [](const std::vector<const Node*>& fs) {
        return fs.size() == 1 ? "<mrow>" + render(*fs[0]) + "</mrow>" : product(fs);
      };
      return "<mfrac>" + side(num) + side(den) + "</mfrac>";
    }
    case Node::kAdd: {
      std::string o;
      for (size_t i = 0; i < n.kids.size(); ++i) {
        if (n.ops[i] == '-') o += "<mo>−</mo>";
        else if (i) o += "<mo>+</mo>";
        o += n.kids[i]->kind == Node::kAdd ? paren(render(*n.kids[i])) : render(*n.kids[i]);
      }
      return "<mrow>" + o + "</mrow>";
    }
  }
  return {};
}

}  // namespace

std::string mathml_name(const std::string& name) {
  if (name == "pi") return "<mi>π</mi>";
  if (!name.empty() && name.find_first_not_of("0123456789") == std::string::npos) return "<mn>" + name + "</mn>";
  const size_t u = name.find('_');
  if (u != std::string::npos && u > 0 && u + 1 < name.size()) {
    const std::string b = name.substr(0, u), sub = name.substr(u + 1);
    // the derivatives of a state of an order-p spec: q_dot, q_d1, q_d2, ...
    if (sub == "dot" || sub == "d1") return "<mover>" + base_mi(b) + "<mo>.</mo></mover>";
    if (sub == "ddot" || sub == "d2") return "<mover>" + base_mi(b) + "<mo>..</mo></mover>";
    if (sub.size() >= 2 && sub[0] == 'd' && sub.find_first_not_of("0123456789", 1) == std::string::npos)
      return "<msup>" + base_mi(b) + "<mrow><mo>(</mo><mn>" + sub.substr(1) + "</mn><mo>)</mo></mrow></msup>";
    // xi1_2: the indices 1 and 2 of xi
    size_t d = b.size();
    while (d > 0 && std::isdigit(static_cast<unsigned char>(b[d - 1]))) --d;
    if (d > 0 && d < b.size())
      return "<msub>" + base_mi(b.substr(0, d)) + "<mrow><mn>" + b.substr(d) + "</mn><mo separator=\"true\">,</mo>" +
             mathml_name(sub) + "</mrow></msub>";
    return "<msub>" + base_mi(b) + "<mrow>" + mathml_name(sub) + "</mrow></msub>";
  }
  size_t d = name.size();
  while (d > 0 && std::isdigit(static_cast<unsigned char>(name[d - 1]))) --d;
  if (d > 0 && d < name.size()) return "<msub>" + base_mi(name.substr(0, d)) + "<mn>" + name.substr(d) + "</mn></msub>";
  return base_mi(name);
}

std::string mathml_text(const std::string& spec_text) {
  try {
    Reader r(spec_text);
    NodeP n = r.read();
    return "<mrow>" + render(*n) + "</mrow>";
  } catch (const std::runtime_error&) {
    return "<ms>" + markup_escape(spec_text) + "</ms>";
  }
}

std::string mathml_expr(const GiNaC::ex& e) { return mathml_text(to_spec_string(e)); }

std::string math_equation(const std::string& lhs, const std::string& rhs, bool block) {
  return std::string("<math") + (block ? " display=\"block\"" : "") + "><mrow>" + lhs + "<mo>=</mo>" + rhs +
         "</mrow></math>";
}

std::string math_inline(const std::string& body) { return "<math>" + body + "</math>"; }

}  // namespace nhgen

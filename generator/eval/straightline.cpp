#include "eval/straightline.h"

#include "algebra/structural_order.h"
#include "eval/operations.h"

#include <algorithm>
#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <tuple>
#include <unordered_map>
#include <utility>

namespace nhgen {
using namespace GiNaC;

namespace {


std::string text_of(const ex& e) {
  std::ostringstream os;
  os << e;
  return os.str();
}

// Restores Digits on scope exit: folding uses 40 digits, the rest of nhgen the default.
class ScopedDigits {
 public:
  explicit ScopedDigits(long digits) : saved_(Digits) { Digits = digits; }
  ~ScopedDigits() { Digits = saved_; }
  ScopedDigits(const ScopedDigits&) = delete;
  ScopedDigits& operator=(const ScopedDigits&) = delete;

 private:
  long saved_;
};

// A value without symbols as one number, evaluated with 40 digits; nullopt
// when it does not evaluate (a function without evalf). Throws when the value
// is not real: the code would compute NaN.
std::optional<numeric> fold(const ex& e) {
  ScopedDigits digits(40);
  ex v = e.evalf();
  if (!is_a<numeric>(v)) return std::nullopt;
  if (!ex_to<numeric>(v).is_real()) throw std::invalid_argument("eliminate_common: " + text_of(e) + " is not real");
  return ex_to<numeric>(v);
}

struct Atom {
  enum class Kind { Number, Input, Temp } kind = Kind::Number;
  std::size_t index = 0;  // Input: position in inputs; Temp: node index
  numeric number;         // Number

  bool is_number() const { return kind == Kind::Number; }
  std::string key() const {
    switch (kind) {
      case Kind::Number:
        return "n" + text_of(number);
      case Kind::Input:
        return "i" + std::to_string(index);
      case Kind::Temp:
        break;
    }
    return "t" + std::to_string(index);
  }
};

Atom number_atom(const numeric& v) {
  if (!v.is_real()) throw std::invalid_argument("eliminate_common: complex number " + text_of(v));
  Atom a;
  a.number = v;
  return a;
}

// coeff * atom^exponent with exponent +-1: a term of a sum or a factor of a product
// (the IR's Term, on the lowering's atoms).
struct Part {
  Atom atom;
  numeric coeff;
  int exponent = 1;
};

struct Node {
  enum class Kind { Add, Mul, Power, Function } kind = Kind::Add;
  numeric constant;         // Add: the constant term; Mul: the coefficient
  std::vector<Part> terms;  // Add, Mul (Mul uses exponent only)
  std::vector<Atom> args;   // Power: base, exponent; Function: arguments
  unsigned serial = 0;      // Function
  const Operation* call = nullptr;  // Function: its entry of the table
};

constexpr std::size_t kNone = static_cast<std::size_t>(-1);
// Pairs are searched in products and sums of up to this many operands (the
// search is quadratic in it).
constexpr std::size_t kMaxPairTerms = 32;

// Lowers expressions into interned flat nodes: a DAG whose node keys are
// their operation and operands, so equal operations are one node.
class Lowering {
 public:
  explicit Lowering(const std::vector<symbol>& inputs) : inputs_(inputs) {
    for (std::size_t i = 0; i < inputs.size(); ++i) input_index_.emplace(inputs[i], i);
  }

  Atom lower(const ex& e) {
    if (is_a<numeric>(e)) return number_atom(ex_to<numeric>(e));
    if (is_a<constant>(e)) {
      std::optional<numeric> v = fold(e);
      if (!v) throw std::invalid_argument("eliminate_common: constant without a value " + text_of(e));
      return number_atom(*v);
    }
    if (is_a<symbol>(e)) {
      auto d = defined_.find(e);
      if (d != defined_.end()) return d->second;
      auto it = input_index_.find(e);
      if (it == input_index_.end())
        throw std::invalid_argument("eliminate_common: symbol '" + ex_to<symbol>(e).get_name() +
                                    "' is not among the inputs");
      Atom a;
      a.kind = Atom::Kind::Input;
      a.index = it->second;
      return a;
    }
    auto it = memo_.find(e);
    if (it != memo_.end()) return it->second;
    Atom a;
    if (is_a<add>(e)) {
      a = lower_add(e);
    } else if (is_a<mul>(e)) {
      a = lower_mul(e);
    } else if (is_a<power>(e)) {
      auto [c, factors] = split_product(e);
      a = product(c, factors);
    } else if (is_a<function>(e)) {
      a = lower_function(e);
    } else {
      throw std::invalid_argument("eliminate_common: cannot emit " + text_of(e) +
                                  " (only sums, products, powers, functions, symbols and numbers)");
    }
    memo_.emplace(e, a);
    return a;
  }

  // From here on, `s` reads as the atom of `value`.
  void define(const symbol& s, const ex& value) {
    if (input_index_.count(s) || defined_.count(s))
      throw std::invalid_argument("eliminate_common: '" + s.get_name() + "' is " +
                                  (input_index_.count(s) ? "an input" : "defined twice"));
    const Atom a = lower(value);
    defined_.emplace(s, a);
  }

  Straightline finish(const std::vector<Atom>& outputs) {
    // Nodes no output needs (left behind when a product's factors cancel) are
    // dropped and take no part in sharing.
    std::vector<bool> live(nodes_.size(), false);
    std::vector<std::size_t> stack;
    auto visit = [&](const Atom& a) {
      if (a.kind == Atom::Kind::Temp && !live[a.index]) {
        live[a.index] = true;
        stack.push_back(a.index);
      }
    };
    for (const Atom& a : outputs) visit(a);
    while (!stack.empty()) {
      std::size_t i = stack.back();
      stack.pop_back();
      for (const Atom& a : operands(nodes_[i])) visit(a);
    }
    share_scaled_products(live);
    for (Node::Kind kind : {Node::Kind::Mul, Node::Kind::Add})
      while (share_pairs(kind, live)) {
      }

    Straightline sl;
    std::vector<std::size_t> temp(nodes_.size(), kNone);  // node -> its temp
    auto operand_of = [&](const Atom& a) {
      Operand o;
      switch (a.kind) {
        case Atom::Kind::Number:
          o.kind = Operand::Kind::Number;
          o.number = a.number;
          break;
        case Atom::Kind::Input:
          o.kind = Operand::Kind::Input;
          o.index = a.index;
          break;
        case Atom::Kind::Temp:
          o.kind = Operand::Kind::Temp;
          o.index = temp[a.index];
          break;
      }
      return o;
    };
    // Post-order from the outputs, operands oldest first: every temp is
    // defined just before its first use (pair nodes are younger than their users).
    std::vector<bool> done(nodes_.size(), false);
    std::vector<std::pair<std::size_t, std::vector<std::size_t>>> path;
    auto enter = [&](std::size_t i) {
      std::vector<std::size_t> next;
      for (const Atom& a : operands(nodes_[i]))
        if (a.kind == Atom::Kind::Temp) next.push_back(a.index);
      std::sort(next.begin(), next.end(), std::greater<>());  // popped from the back: oldest first
      path.emplace_back(i, std::move(next));
    };
    for (const Atom& out : outputs) {
      if (out.kind != Atom::Kind::Temp || done[out.index]) continue;
      enter(out.index);
      while (!path.empty()) {
        auto& [i, next] = path.back();
        if (!next.empty()) {
          std::size_t j = next.back();
          next.pop_back();
          if (!done[j]) enter(j);
          continue;
        }
        if (!done[i]) {
          done[i] = true;
          sl.temps.push_back(instruction(nodes_[i], operand_of));
          temp[i] = sl.temps.size() - 1;
        }
        path.pop_back();
      }
    }
    for (const Atom& a : outputs) sl.outputs.push_back(operand_of(a));
    return sl;
  }

 private:
  // x^k as (atom, sign): the atom holds x^|k|, sign -1 means its reciprocal.
  using Signed = std::pair<Atom, int>;

  // A sum's terms and a product's factors are taken in the order of their
  // canonical keys, and every sum factor in its canonical sign (the sign moves
  // to the coefficient): GiNaC's own order and signs follow addresses.
  Atom lower_add(const ex& e) {
    numeric constant(0);
    std::map<std::string, Part> terms;
    for (const ex& t : keys_.sorted_operands(e)) {
      if (is_a<numeric>(t)) {
        constant += number_atom(ex_to<numeric>(t)).number;
        continue;
      }
      auto [c, factors] = split_product(t);
      Atom p;
      int sign = 1;
      if (factors.size() == 1) {
        p = factors[0].atom;
        sign = factors[0].exponent;
      } else {
        p = product(numeric(1), factors);
      }
      if (p.is_number()) {
        constant += c * (sign > 0 ? p.number : p.number.inverse());
        continue;
      }
      std::string key = p.key() + (sign > 0 ? "*" : "/");
      auto it = terms.find(key);
      if (it == terms.end())
        terms.emplace(key, Part{p, c, sign});
      else
        it->second.coeff += c;
    }
    Node n;
    n.kind = Node::Kind::Add;
    n.constant = constant;
    for (auto& [key, t] : terms)
      if (!t.coeff.is_zero()) n.terms.push_back(t);
    if (n.terms.empty()) return number_atom(constant);
    if (n.terms.size() == 1 && constant.is_zero()) {
      const Part& t = n.terms[0];
      if (t.exponent > 0 && t.coeff.is_equal(numeric(1))) return t.atom;
      return product(t.coeff, {{t.atom, numeric(1), t.exponent}});
    }
    return intern(std::move(n));
  }

  // e (a product, or one factor) as coefficient * factors, sum factors with an
  // integer exponent in canonical sign.
  std::pair<numeric, std::vector<Part>> split_product(const ex& e) {
    numeric coeff(1);
    std::vector<Part> factors;
    const exvector ops = is_a<mul>(e) ? keys_.sorted_operands(e) : exvector{e};
    for (ex f : ops) {
      if (is_a<numeric>(f)) {
        coeff *= number_atom(ex_to<numeric>(f)).number;
        continue;
      }
      const ex base = is_a<power>(f) ? f.op(0) : f, k = is_a<power>(f) ? f.op(1) : ex(1);
      if (is_a<add>(base) && is_a<numeric>(k) && ex_to<numeric>(k).is_integer() && !keys_.canonical_sign(base)) {
        // (-s)^k lowered from the atom of -s: GiNaC's pow() would put the sign back
        if (ex_to<numeric>(k).is_odd()) coeff = -coeff;
        auto [p, sign] = power_of(lower(-base), k);
        factors.push_back({p, numeric(1), sign});
        continue;
      }
      auto [p, sign] = lower_factor(f);
      factors.push_back({p, numeric(1), sign});
    }
    return {coeff, factors};
  }

  Atom lower_mul(const ex& e) {
    auto [coeff, factors] = split_product(e);
    return product(coeff, factors);
  }

  // coeff * prod atom^exponent, numbers folded into coeff and repeated atoms
  // merged (their powers expanded again), interned as one Mul node.
  Atom product(numeric coeff, const std::vector<Part>& factors) {
    std::map<std::string, Part> merged;
    std::vector<Part> pending = factors;
    while (!pending.empty()) {
      Part f = pending.back();
      pending.pop_back();
      if (f.atom.is_number()) {
        coeff *= f.exponent > 0 ? f.atom.number : f.atom.number.inverse();
        continue;
      }
      auto it = merged.find(f.atom.key());
      if (it == merged.end()) {
        merged.emplace(f.atom.key(), f);
        continue;
      }
      // only when distinct subexpressions fold to one atom: x * x -> x^2
      int k = it->second.exponent + f.exponent;
      Atom base = it->second.atom;
      merged.erase(it);
      if (k == 0) continue;
      auto [p, sign] = int_power(base, k);
      pending.push_back({p, numeric(1), sign});
    }
    Node n;
    n.kind = Node::Kind::Mul;
    n.constant = coeff;
    for (auto& [key, t] : merged) n.terms.push_back(t);
    if (coeff.is_zero() || n.terms.empty()) return number_atom(coeff);
    if (n.terms.size() == 1 && n.terms[0].exponent > 0 && coeff.is_equal(numeric(1))) return n.terms[0].atom;
    return intern(std::move(n));
  }

  Signed lower_factor(const ex& f) {
    if (is_a<power>(f)) return lower_power(f.op(0), f.op(1));
    return {lower(f), 1};
  }

  Signed lower_power(const ex& base, const ex& exponent) { return power_of(lower(base), exponent); }

  Signed power_of(const Atom& b, const ex& exponent) {
    if (!is_a<numeric>(exponent)) return {power_node(b, lower(exponent)), 1};
    const numeric& k = ex_to<numeric>(exponent);
    const numeric limit(kMaxExpandedPower);
    if (k.is_integer() && abs(k) <= limit) return int_power(b, k.to_long());
    if (k.is_rational() && k.denom().is_equal(numeric(2)) && abs(k) <= limit) {
      // x^(m + 1/2) = x^m * sqrt(x)
      Atom root = power_node(b, number_atom(numeric(1, 2)));
      long m = (abs(k.numer()).to_long() - 1) / 2;
      const int sign = k.is_positive() ? 1 : -1;
      if (m == 0) return {root, sign};
      return {product(numeric(1), {{int_power(b, m).first, numeric(1), 1}, {root, numeric(1), 1}}), sign};
    }
    if (k.is_rational() && k.denom().is_equal(numeric(3)) && abs(k) <= limit) {
      // x^(j/3) = cube_root(x)^j: a cube root is cheaper than pow, and its powers are shared
      Atom root = power_node(b, number_atom(numeric(1, 3)));
      return int_power(root, k.numer().to_long());
    }
    return {power_node(b, number_atom(k)), 1};
  }

  // Repeated squaring: x^(2j) = (x^j)^2, x^(j+1) = x^j * x; every step is a
  // shared node, so x^2, x^3 and x^6 of one base reuse each other.
  Signed int_power(const Atom& b, long k) {
    long n = k < 0 ? -k : k;
    int sign = k < 0 ? -1 : 1;
    if (b.is_number()) return {number_atom(b.number.power(numeric(n))), sign};
    if (n == 1) return {b, sign};
    if (n % 2 == 0) return {power_node(int_power(b, n / 2).first, number_atom(numeric(2))), sign};
    return {product(numeric(1), {{int_power(b, n - 1).first, numeric(1), 1}, {b, numeric(1), 1}}), sign};
  }

  Atom power_node(const Atom& base, const Atom& exponent) {
    if (base.is_number() && exponent.is_number())
      if (std::optional<numeric> v = fold(pow(ex(base.number), ex(exponent.number)))) return number_atom(*v);
    Node n;
    n.kind = Node::Kind::Power;
    n.args = {base, exponent};
    return intern(std::move(n));
  }

  Atom lower_function(const ex& e) {
    Node n;
    n.kind = Node::Kind::Function;
    n.serial = ex_to<function>(e).get_serial();
    n.call = function_operation(ex_to<function>(e));
    if (!n.call)
      throw std::invalid_argument("eliminate_common: no operation for the function " + ex_to<function>(e).get_name() +
                                  " (eval/operations.h)");
    bool all_numbers = true;
    for (size_t i = 0; i < e.nops(); ++i) {
      n.args.push_back(lower(e.op(i)));
      all_numbers = all_numbers && n.args.back().is_number();
    }
    if (all_numbers)
      if (std::optional<numeric> v = fold(e)) return number_atom(*v);
    return intern(std::move(n));
  }

  static std::vector<Atom> operands(const Node& n) {
    std::vector<Atom> ops = n.args;
    for (const Part& t : n.terms) ops.push_back(t.atom);
    return ops;
  }

  // Products that differ only in their coefficient (a/b and -a/b, 2*a*b and
  // 3*a*b) become multiples of one product: c*P costs one multiplication.
  void share_scaled_products(std::vector<bool>& live) {
    std::map<std::string, std::vector<std::size_t>> by_factors;
    for (std::size_t i = 0; i < nodes_.size(); ++i) {
      const Node& n = nodes_[i];
      if (!live[i] || n.kind != Node::Kind::Mul) continue;
      if (n.terms.size() == 1 && n.terms[0].exponent > 0) continue;  // c*a: nothing to share
      std::string key;
      for (const Part& t : n.terms) key += " " + t.atom.key() + (t.exponent > 0 ? "*" : "/");
      by_factors[key].push_back(i);
    }
    for (auto& [key, members] : by_factors) {
      if (members.size() < 2) continue;
      Atom product;
      product.kind = Atom::Kind::Temp;
      product.index = kNone;
      for (std::size_t i : members)
        if (nodes_[i].constant.is_equal(numeric(1))) product.index = i;
      if (product.index == kNone) {
        Node n = nodes_[members.front()];
        n.constant = 1;
        // a coefficient-1 key never meets the stale key of a node changed here
        product = intern(std::move(n));
        live.resize(nodes_.size(), false);
        live[product.index] = true;
      }
      for (std::size_t i : members)
        if (i != product.index) nodes_[i].terms = {{product, numeric(1), 1}};
    }
  }

  // A product pair is two factors of one side, numerator or denominator: the
  // node a*b is used as a*b or 1/(a*b), so sharing adds no division.
  struct Pair {
    std::size_t exact = kNone;              // a live node that is the pair itself
    std::vector<std::size_t> users;         // nodes of three or more terms holding it
    std::vector<std::pair<Part, Part>> at;  // the pair as it occurs in each user (lo, hi)
  };
  using PairKey = std::tuple<std::uint64_t, std::uint64_t, std::string>;

  // Every pair of terms of the live nodes of this kind (up to kMaxPairTerms terms), with where it occurs.
  std::map<PairKey, Pair> collect_pairs(Node::Kind kind, const std::vector<bool>& live) const {
    std::map<PairKey, Pair> pairs;
    const std::size_t count = nodes_.size();
    for (std::size_t i = 0; i < count; ++i) {
      const Node& n = nodes_[i];
      if (!live[i] || n.kind != kind || n.terms.size() < 2 || n.terms.size() > kMaxPairTerms) continue;
      std::vector<std::string> coeffs;  // a sum's pairs match with their coefficients
      for (const Part& t : n.terms) coeffs.push_back(kind == Node::Kind::Add ? text_of(t.coeff) : "");
      for (std::size_t p = 0; p < n.terms.size(); ++p)
        for (std::size_t q = p + 1; q < n.terms.size(); ++q) {
          std::size_t l = p, h = q;
          if (code(n.terms[h]) < code(n.terms[l])) std::swap(l, h);
          const Part &lo = n.terms[l], &hi = n.terms[h];
          if (kind == Node::Kind::Mul && lo.exponent != hi.exponent) continue;
          auto key = kind == Node::Kind::Mul ? std::make_tuple(atom_code(lo.atom), atom_code(hi.atom), std::string())
                                             : std::make_tuple(code(lo), code(hi), coeffs[l] + "," + coeffs[h]);
          Pair& pair = pairs[key];
          if (n.terms.size() >= 3) {
            pair.users.push_back(i);
            pair.at.emplace_back(lo, hi);
          } else if (kind == Node::Kind::Mul ? n.constant.is_equal(numeric(1)) && lo.exponent > 0
                                             : n.constant.is_zero()) {
            pair.exact = i;
          }
        }
    }
    return pairs;
  }

  // Products that hold the same two factors (sums the same two terms) share
  // them as one new node, most shared pairs first. One round replaces each
  // node's pair at most once, counts being stale after that; the caller repeats
  // rounds until nothing is gained. Returns whether anything changed.
  bool share_pairs(Node::Kind kind, std::vector<bool>& live) {
    const std::map<PairKey, Pair> pairs = collect_pairs(kind, live);
    const std::size_t count = nodes_.size();
    // gain: the multiplications (additions) saved, less one for a new node
    std::vector<std::pair<long, const Pair*>> ranked;
    for (const auto& [key, pair] : pairs) {
      long gain = static_cast<long>(pair.users.size()) + (pair.exact != kNone ? 1 : 0) - 1;
      if (gain > 0) ranked.emplace_back(gain, &pair);
    }
    std::stable_sort(ranked.begin(), ranked.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
    std::vector<bool> touched(count, false);
    bool changed = false;
    for (const auto& [gain, pair] : ranked) {
      long users = 0;
      for (std::size_t u : pair->users) users += touched[u] ? 0 : 1;
      if (users + (pair->exact != kNone ? 1 : 0) < 2) continue;
      const auto& [lo, hi] = pair->at.front();
      Atom shared;
      shared.kind = Atom::Kind::Temp;
      shared.index = pair->exact;
      if (pair->exact == kNone) {
        Node n;
        n.kind = kind;
        n.constant = kind == Node::Kind::Mul ? numeric(1) : numeric(0);
        n.terms = {lo, hi};
        if (kind == Node::Kind::Mul) n.terms[0].exponent = n.terms[1].exponent = 1;
        // A two-term key never meets the stale key of a node changed here:
        // only nodes of three or more terms are changed.
        shared = intern(std::move(n));
        live.resize(nodes_.size(), false);
        live[shared.index] = true;
        touched.resize(nodes_.size(), false);
      }
      for (std::size_t k = 0; k < pair->users.size(); ++k) {
        const std::size_t u = pair->users[k];
        if (touched[u]) continue;
        const auto& [ulo, uhi] = pair->at[k];
        std::vector<Part>& terms = nodes_[u].terms;
        // keeps the operands distinct: GiNaC would fold N * N into N^2
        if (std::any_of(terms.begin(), terms.end(),
                        [&](const Part& t) { return atom_code(t.atom) == atom_code(shared); }))
          continue;
        std::vector<Part> kept;
        for (const Part& t : terms)
          if (code(t) != code(ulo) && code(t) != code(uhi)) kept.push_back(t);
        kept.push_back({shared, numeric(1), kind == Node::Kind::Mul ? ulo.exponent : 1});
        terms = std::move(kept);
        touched[u] = true;
        changed = true;
      }
    }
    return changed;
  }

  static std::uint64_t atom_code(const Atom& a) {
    return 2 * static_cast<std::uint64_t>(a.index) + (a.kind == Atom::Kind::Temp ? 1 : 0);
  }
  static std::uint64_t code(const Part& t) { return 2 * atom_code(t.atom) + (t.exponent < 0 ? 1 : 0); }

  Atom intern(Node n) {
    std::string key;
    switch (n.kind) {
      case Node::Kind::Add:
        key = "+" + text_of(n.constant);
        break;
      case Node::Kind::Mul:
        key = "*" + text_of(n.constant);
        break;
      case Node::Kind::Power:
        key = "^";
        break;
      case Node::Kind::Function:
        key = "f" + std::to_string(n.serial);
        break;
    }
    for (const Part& t : n.terms) key += " " + t.atom.key() + (t.exponent > 0 ? "*" : "/") + text_of(t.coeff);
    for (const Atom& a : n.args) key += " " + a.key();
    Atom a;
    a.kind = Atom::Kind::Temp;
    auto it = interned_.find(key);
    if (it != interned_.end()) {
      a.index = it->second;
      return a;
    }
    a.index = nodes_.size();
    nodes_.push_back(std::move(n));
    interned_.emplace(key, a.index);
    return a;
  }

  // The terms in the order the printer writes and the evaluator computes them:
  // inputs by position, then temps in evaluation order (a term and its
  // reciprocal: the product first). Names play no part, so the in-process
  // evaluator rounds as the printed code does.
  template <class OperandOf>
  static Instruction instruction(const Node& n, const OperandOf& operand_of) {
    Instruction in;
    in.constant = n.constant;
    for (const Part& t : n.terms) in.terms.push_back(Term{operand_of(t.atom), t.coeff, t.exponent});
    std::stable_sort(in.terms.begin(), in.terms.end(), [](const Term& a, const Term& b) {
      auto rank = [](const Term& t) {
        return std::make_tuple(t.operand.kind == Operand::Kind::Temp ? 1 : 0, t.operand.index, t.exponent < 0 ? 1 : 0);
      };
      return rank(a) < rank(b);
    });
    for (const Atom& a : n.args) in.args.push_back(operand_of(a));
    switch (n.kind) {
      case Node::Kind::Add:
        in.kind = Instruction::Kind::Add;
        break;
      case Node::Kind::Mul:
        in.kind = Instruction::Kind::Mul;
        break;
      case Node::Kind::Power:
        in.kind = Instruction::Kind::Power;
        break;
      case Node::Kind::Function:
        in.kind = Instruction::Kind::Call;
        in.call = n.call;
        break;
    }
    return in;
  }

  const std::vector<symbol>& inputs_;
  std::unordered_map<ex, std::size_t, std::hash<ex>, ex_is_equal> input_index_;
  std::unordered_map<ex, Atom, std::hash<ex>, ex_is_equal> memo_;
  std::unordered_map<ex, Atom, std::hash<ex>, ex_is_equal> defined_;
  std::unordered_map<std::string, std::size_t> interned_;
  std::vector<Node> nodes_;
  CanonicalKeys keys_;  // operand order and sum signs, the same in every run
};

}  // namespace

Straightline eliminate_common(const std::vector<ex>& outputs, const std::vector<symbol>& inputs) {
  return eliminate_common(outputs, inputs, {});
}

Straightline eliminate_common(const std::vector<ex>& outputs, const std::vector<symbol>& inputs,
                              const std::vector<NamedValue>& definitions) {
  Lowering lowering(inputs);
  for (const NamedValue& d : definitions) lowering.define(d.symbol, d.value);
  std::vector<Atom> atoms;
  // sum factors in one sign, whichever GiNaC's hash order picked upstream
  for (const ex& e : outputs) atoms.push_back(lowering.lower(e));
  return lowering.finish(atoms);
}

}  // namespace nhgen

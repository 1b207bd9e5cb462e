#include "eval/compiled_expr.h"

#include <cmath>
#include <limits>
#include <stdexcept>

#include "eval/literal.h"
#include "eval/product_layout.h"
#include "eval/straightline.h"

namespace nhgen {
using namespace GiNaC;

namespace {

// runtime/nhgen/math.hpp's nhgen::cube_root, which the emitted code calls
double cube_root(double x) {
  if (x > 0) return std::cbrt(x);
  if (x == 0) return 0.0;
  return x == -std::numeric_limits<double>::infinity() ? std::numeric_limits<double>::infinity()
                                                        : std::numeric_limits<double>::quiet_NaN();
}

}  // namespace

// Lowers the IR's instructions to steps on slots: the inputs (the constants
// last among them), then one per temp, then each number the program reads (as
// its printed literal denotes).
struct CompiledExprs::Lowering {
  size_t n_inputs;
  int first_number;
  std::vector<double> numbers;

  int number_slot(const numeric& v) {
    numbers.push_back(literal_double(v));
    return first_number + static_cast<int>(numbers.size()) - 1;
  }

  int slot(const Operand& o) {
    switch (o.kind) {
      case Operand::Kind::Input:
        return static_cast<int>(o.index);
      case Operand::Kind::Temp:
        return static_cast<int>(n_inputs + o.index);
      case Operand::Kind::Number:
        break;
    }
    return number_slot(o.number);
  }

  Item item(const LayoutItem& it) {
    Item r;
    switch (it.kind) {
      case LayoutItem::Kind::Number:
        r.a = number_slot(it.number);
        return r;
      case LayoutItem::Kind::Operand:
        r.a = slot(it.operand);
        return r;
      case LayoutItem::Kind::Sqrt:
        r.kind = Item::Kind::Sqrt;
        break;
      case LayoutItem::Kind::CubeRoot:
        r.kind = Item::Kind::CubeRoot;
        break;
      case LayoutItem::Kind::Pow:
        r.kind = Item::Kind::Pow;
        r.b = it.exponent ? slot(*it.exponent) : number_slot(it.number);
        break;
    }
    r.a = slot(it.operand);
    return r;
  }

  Product product(const ProductLayout& l) {
    Product p;
    p.negative = l.negative;
    for (const LayoutItem& it : l.numer) p.numer.push_back(item(it));
    for (const LayoutItem& it : l.denom) p.denom.push_back(item(it));
    return p;
  }

  Step step(const Instruction& in) {
    Step s;
    switch (in.kind) {
      case Instruction::Kind::Add:
        s.kind = Step::Kind::Sum;
        for (const Term& t : in.terms) s.terms.push_back(product(term_layout(t)));
        s.constant_negative = in.constant.is_negative();
        s.constant = literal_double(abs(in.constant));
        break;
      case Instruction::Kind::Mul:
      case Instruction::Kind::Power:
        s.kind = Step::Kind::Product;
        s.terms.push_back(product(instruction_layout(in)));
        break;
      case Instruction::Kind::Call:
        s.a = slot(in.args[0]);
        if (in.call->arity == 2) {
          s.kind = Step::Kind::Call2;
          s.b = slot(in.args[1]);
          s.fn2 = in.call->eval2;
        } else {
          s.kind = Step::Kind::Call1;
          s.fn1 = in.call->eval1;
        }
        break;
    }
    return s;
  }
};

CompiledExprs::CompiledExprs(const std::vector<ex>& outputs, const std::vector<symbol>& inputs,
                             const exmap& constants, const std::vector<NamedValue>& definitions)
    : inputs_(inputs.size()), first_temp_(inputs.size() + constants.size()) {
  std::vector<symbol> read = inputs;
  std::vector<double> fixed;
  for (const auto& [s, v] : constants) {
    const ex value = evalf(v);  // as the emitter writes plant::<name>'s literal (emit/units.cpp)
    if (!is_a<symbol>(s) || !is_a<numeric>(value) || !ex_to<numeric>(value).is_real())
      throw std::invalid_argument("CompiledExprs: a constant must be a symbol with a real value");
    read.push_back(ex_to<symbol>(s));
    fixed.push_back(literal_double(ex_to<numeric>(value)));
  }
  const Straightline sl = eliminate_common(outputs, read, definitions);
  Lowering lower{read.size(), static_cast<int>(read.size() + sl.temps.size()), {}};
  for (const Instruction& in : sl.temps) steps_.push_back(lower.step(in));
  for (const Operand& o : sl.outputs) outputs_.push_back(lower.slot(o));
  const size_t first = static_cast<size_t>(lower.first_number);
  values_.assign(first + lower.numbers.size(), 0.0);
  std::copy(fixed.begin(), fixed.end(), values_.begin() + static_cast<long>(inputs_));
  for (size_t i = 0; i < lower.numbers.size(); ++i) values_[first + i] = lower.numbers[i];
}

// left to right, as the printed "a*b*c/(d*e)" is computed
double CompiledExprs::product(const Product& p) const {
  const std::vector<double>& v = values_;
  auto item = [&](const Item& it) {
    switch (it.kind) {
      case Item::Kind::Value: return v[static_cast<size_t>(it.a)];
      case Item::Kind::Sqrt: return std::sqrt(v[static_cast<size_t>(it.a)]);
      case Item::Kind::CubeRoot: return cube_root(v[static_cast<size_t>(it.a)]);
      case Item::Kind::Pow: break;
    }
    return std::pow(v[static_cast<size_t>(it.a)], v[static_cast<size_t>(it.b)]);
  };
  double n = item(p.numer[0]);
  for (size_t i = 1; i < p.numer.size(); ++i) n *= item(p.numer[i]);
  if (!p.denom.empty()) {
    double d = item(p.denom[0]);
    for (size_t i = 1; i < p.denom.size(); ++i) d *= item(p.denom[i]);
    n /= d;
  }
  return p.negative ? -n : n;
}

void CompiledExprs::run(const double* in) const {
  std::vector<double>& v = values_;
  for (size_t i = 0; i < inputs_; ++i) v[i] = in[i];
  for (size_t i = 0; i < steps_.size(); ++i) {
    const Step& s = steps_[i];
    double r = 0;
    switch (s.kind) {
      case Step::Kind::Sum:
        // "t0 + t1 - t2 + c": a term's sign is the operator before its magnitude
        r = product(s.terms[0]);
        for (size_t k = 1; k < s.terms.size(); ++k) r += product(s.terms[k]);
        if (s.constant != 0) r = s.constant_negative ? r - s.constant : r + s.constant;
        break;
      case Step::Kind::Product: r = product(s.terms[0]); break;
      case Step::Kind::Call1: r = s.fn1(v[static_cast<size_t>(s.a)]); break;
      case Step::Kind::Call2: r = s.fn2(v[static_cast<size_t>(s.a)], v[static_cast<size_t>(s.b)]); break;
    }
    v[first_temp_ + i] = r;
  }
}

void CompiledExprs::eval(const double* in, double* out) const {
  run(in);
  for (size_t k = 0; k < outputs_.size(); ++k) {
    const double x = values_[static_cast<size_t>(outputs_[k])];
    out[k] = std::isfinite(x) ? x : std::numeric_limits<double>::quiet_NaN();
  }
}

void CompiledExprs::eval_as_emitted(const double* in, double* out) const {
  run(in);
  for (size_t k = 0; k < outputs_.size(); ++k) out[k] = values_[static_cast<size_t>(outputs_[k])];
}

}  // namespace nhgen

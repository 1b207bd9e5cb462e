#include "eval/compiled_expr.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "algebra/structural_order.h"
#include "eval/operations.h"

namespace nhgen {
using namespace GiNaC;

namespace {
double fn_sqrt(double x) { return std::sqrt(x); }
}  // namespace

CompiledExprs::CompiledExprs(const std::vector<ex>& outputs, const std::vector<symbol>& inputs) {
  CanonicalKeys keys;
  for (const ex& e : outputs) outputs_.push_back(emit(e, inputs, keys));
}

int CompiledExprs::emit(const ex& e, const std::vector<symbol>& inputs, CanonicalKeys& keys) {
  auto it = numbering_.find(e);
  if (it != numbering_.end()) return it->second;
  Node n;
  if (is_a<numeric>(e)) {
    n.op = Op::Const;
    n.c = ex_to<numeric>(e).to_double();
  } else if (is_a<constant>(e)) {
    n.op = Op::Const;
    n.c = ex_to<numeric>(evalf(e)).to_double();
  } else if (is_a<symbol>(e)) {
    n.op = Op::Input;
    for (size_t i = 0; i < inputs.size(); ++i)
      if (inputs[i] == e) n.a = static_cast<int>(i);
    if (n.a < 0) throw std::invalid_argument("CompiledExprs: free symbol " + ex_to<symbol>(e).get_name());
  } else if (is_a<add>(e) || is_a<mul>(e)) {
    // operands in the order of their canonical keys: the rounding is the same
    // in every run (GiNaC's order follows addresses), and for every re-signed
    // variant of e (the same value to the last bit)
    const exvector ops = keys.sorted_operands(e);
    int acc = emit(ops[0], inputs, keys);
    for (size_t i = 1; i < ops.size(); ++i) {
      Node step;
      step.op = is_a<add>(e) ? Op::Add : Op::Mul;
      step.a = acc;
      step.b = emit(ops[i], inputs, keys);
      nodes_.push_back(step);
      acc = static_cast<int>(nodes_.size()) - 1;
    }
    numbering_[e] = acc;
    return acc;
  } else if (is_a<power>(e)) {
    const ex& x = e.op(1);
    int base = emit(e.op(0), inputs, keys);
    if (is_a<numeric>(x) && ex_to<numeric>(x).is_integer()) {
      long k = ex_to<numeric>(x).to_long();
      n.op = Op::PowInt;
      n.a = base;
      n.k = k;
    } else if (x.is_equal(numeric(1, 2))) {
      n.op = Op::Fn1;
      n.a = base;
      n.fn = fn_sqrt;
    } else {
      n.op = Op::Pow;
      n.a = base;
      n.b = emit(x, inputs, keys);
    }
  } else if (is_a<function>(e)) {
    const Operation* op = function_operation(ex_to<function>(e));
    if (!op) throw std::invalid_argument("CompiledExprs: unsupported function " + ex_to<function>(e).get_name());
    n.a = emit(e.op(0), inputs, keys);
    if (op->arity == 2) {
      n.op = Op::Fn2;
      n.fn2 = op->eval2;
      n.b = emit(e.op(1), inputs, keys);
    } else {
      n.op = Op::Fn1;
      n.fn = op->eval1;
    }
  } else {
    throw std::invalid_argument("CompiledExprs: unsupported expression");
  }
  nodes_.push_back(n);
  int id = static_cast<int>(nodes_.size()) - 1;
  numbering_[e] = id;
  return id;
}

void CompiledExprs::eval(const double* in, double* out) const {
  std::vector<double>& v = values_;  // reused: no allocation per evaluation
  v.resize(nodes_.size());
  for (size_t i = 0; i < nodes_.size(); ++i) {
    const Node& n = nodes_[i];
    switch (n.op) {
      case Op::Const: v[i] = n.c; break;
      case Op::Input: v[i] = in[n.a]; break;
      case Op::Add: v[i] = v[n.a] + v[n.b]; break;
      case Op::Mul: v[i] = v[n.a] * v[n.b]; break;
      case Op::Neg: v[i] = -v[n.a]; break;
      case Op::Inv: v[i] = 1.0 / v[n.a]; break;
      case Op::PowInt: {
        long k = n.k < 0 ? -n.k : n.k;
        double base = v[n.a], r = 1.0;
        while (k) {
          if (k & 1) r *= base;
          base *= base;
          k >>= 1;
        }
        v[i] = n.k < 0 ? 1.0 / r : r;
        break;
      }
      case Op::Pow: v[i] = std::pow(v[n.a], v[n.b]); break;
      case Op::Fn1: v[i] = n.fn(v[n.a]); break;
      case Op::Fn2: v[i] = n.fn2(v[n.a], v[n.b]); break;
    }
  }
  for (size_t k = 0; k < outputs_.size(); ++k) {
    double x = v[outputs_[k]];
    out[k] = std::isfinite(x) ? x : std::numeric_limits<double>::quiet_NaN();
  }
}

}  // namespace nhgen

#include "eval/compiled_expr.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "algebra/nonsmooth.h"
#include "algebra/structural_order.h"

namespace nhgen {
using namespace GiNaC;

namespace {
double fn_sin(double x) { return std::sin(x); }
double fn_cos(double x) { return std::cos(x); }
double fn_tan(double x) { return std::tan(x); }
double fn_exp(double x) { return std::exp(x); }
double fn_log(double x) { return std::log(x); }
double fn_sqrt(double x) { return std::sqrt(x); }
double fn_abs(double x) { return std::fabs(x); }
double fn_atan(double x) { return std::atan(x); }
double fn_asin(double x) { return std::asin(x); }
double fn_acos(double x) { return std::acos(x); }
double fn_sinh(double x) { return std::sinh(x); }
double fn_cosh(double x) { return std::cosh(x); }
double fn_tanh(double x) { return std::tanh(x); }
double fn_sgn(double x) { return sgn_value(x); }
double fn_sat(double x) { return sat_value(x); }

double (*unary_function(const std::string& name))(double) {
  if (name == "sin") return fn_sin;
  if (name == "cos") return fn_cos;
  if (name == "tan") return fn_tan;
  if (name == "exp") return fn_exp;
  if (name == "log") return fn_log;
  if (name == "abs") return fn_abs;
  if (name == "atan") return fn_atan;
  if (name == "asin") return fn_asin;
  if (name == "acos") return fn_acos;
  if (name == "sinh") return fn_sinh;
  if (name == "cosh") return fn_cosh;
  if (name == "tanh") return fn_tanh;
  if (name == "sgn") return fn_sgn;
  if (name == "sat") return fn_sat;
  return nullptr;
}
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
    std::string name = ex_to<function>(e).get_name();
    if (name == "atan2" || name == "max2" || name == "min2") {
      n.op = name == "atan2" ? Op::Atan2 : (name == "max2" ? Op::Max : Op::Min);
      n.a = emit(e.op(0), inputs, keys);
      n.b = emit(e.op(1), inputs, keys);
    } else {
      n.fn = unary_function(name);
      if (!n.fn) throw std::invalid_argument("CompiledExprs: unsupported function " + name);
      n.op = Op::Fn1;
      n.a = emit(e.op(0), inputs, keys);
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
      case Op::Atan2: v[i] = std::atan2(v[n.a], v[n.b]); break;
      // NaN propagates, as in the runtime's nhgen::max2 / min2
      case Op::Max: v[i] = std::isnan(v[n.a]) || std::isnan(v[n.b]) ? NAN : std::max(v[n.a], v[n.b]); break;
      case Op::Min: v[i] = std::isnan(v[n.a]) || std::isnan(v[n.b]) ? NAN : std::min(v[n.a], v[n.b]); break;
    }
  }
  for (size_t k = 0; k < outputs_.size(); ++k) {
    double x = v[outputs_[k]];
    out[k] = std::isfinite(x) ? x : std::numeric_limits<double>::quiet_NaN();
  }
}

}  // namespace nhgen

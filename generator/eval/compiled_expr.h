// Fast double evaluation of many expressions at many points.
//
// The expressions are flattened once into a tape of single assignments with
// shared subexpressions (value numbering over GiNaC's hash and structural
// equality); evaluation then runs the tape. Used to sample a domain (thousands
// of points) where GiNaC's evalf would be far too slow.
#pragma once
#include <ginac/ginac.h>

#include <unordered_map>
#include <vector>

namespace nhgen {

class CanonicalKeys;

class CompiledExprs {
 public:
  CompiledExprs(const std::vector<GiNaC::ex>& outputs, const std::vector<GiNaC::symbol>& inputs);
  // out[i] = outputs[i](in); NaN where an expression is undefined. Not
  // thread-safe on one object (it reuses a scratch buffer).
  void eval(const double* in, double* out) const;
  size_t tape_size() const { return nodes_.size(); }
  size_t outputs() const { return outputs_.size(); }

 private:
  enum class Op { Const, Input, Add, Mul, PowInt, Pow, Neg, Inv, Fn1, Fn2 };
  struct Node {
    Op op;
    int a = -1, b = -1;
    double c = 0;
    long k = 0;
    double (*fn)(double) = nullptr;          // Fn1: operations.h's double implementation
    double (*fn2)(double, double) = nullptr; // Fn2
  };
  std::vector<Node> nodes_;
  std::vector<int> outputs_;
  mutable std::vector<double> values_;  // scratch of eval (an object is not shared between threads)
  int emit(const GiNaC::ex& e, const std::vector<GiNaC::symbol>& inputs, CanonicalKeys& keys);
  std::unordered_map<GiNaC::ex, int, std::hash<GiNaC::ex>, GiNaC::ex_is_equal> numbering_;
};

}  // namespace nhgen

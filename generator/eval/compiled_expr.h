// Fast double evaluation of many expressions at many points.
//
// The expressions are lowered once into the flat IR the emitter prints
// (eval/straightline.h: shared subexpressions, powers as products and roots,
// constants folded at 40 digits), and evaluation computes what the printed
// C++ computes, operation for operation in the same order
// (eval/product_layout.h, eval/literal.h), so the reference simulator and
// `run --no-compile` round as the generated code does. Also used to sample a
// domain (thousands of points), where GiNaC's evalf would be far too slow.
#pragma once
#include <ginac/ginac.h>

#include <vector>

#include "eval/straightline.h"

namespace nhgen {

class CompiledExprs {
 public:
  // Throws std::invalid_argument for a free symbol, a function the operation
  // table lacks, or a constant that is not real (eliminate_common's errors).
  // constants: symbols (the spec's parameters) read as fixed values, not folded
  // into the expressions, as the emitted code reads plant::<name>: both then
  // compute x / r with the same rounding (substituted, r = 0.3 would fold 2/r
  // at 40 digits into one constant, and round otherwise).
  // definitions: named values the outputs read as symbols, lowered in the same
  // pass (as the emitter's one pass of a controller mode lowers them).
  CompiledExprs(const std::vector<GiNaC::ex>& outputs, const std::vector<GiNaC::symbol>& inputs,
                const GiNaC::exmap& constants = {}, const std::vector<NamedValue>& definitions = {});
  // out[i] = outputs[i](in); NaN where an expression is undefined. Not
  // thread-safe on one object (it reuses a scratch buffer).
  void eval(const double* in, double* out) const;
  // The same values as the emitted code leaves them: +-inf where a division by
  // zero or an overflow gives it, NaN only where IEEE arithmetic gives NaN (the
  // in-process closed loop, whose guards, events and CSVs must be the
  // generated simulator's).
  void eval_as_emitted(const double* in, double* out) const;
  size_t tape_size() const { return steps_.size(); }
  size_t outputs() const { return outputs_.size(); }

 private:
  // one item of a product: a value, or a call on values (slots)
  struct Item {
    enum class Kind { Value, Sqrt, CubeRoot, Pow } kind = Kind::Value;
    int a = -1, b = -1;
  };
  // -(numer[0] * numer[1] * ... / (denom[0] * ...)) when negative
  struct Product {
    bool negative = false;
    std::vector<Item> numer, denom;
  };
  struct Step {
    enum class Kind { Sum, Product, Call1, Call2 } kind = Kind::Sum;
    std::vector<Product> terms;  // Sum: the terms; Product: one
    bool constant_negative = false;
    double constant = 0;         // Sum: the constant's magnitude (0: none)
    int a = -1, b = -1;          // Call: the arguments' slots
    double (*fn1)(double) = nullptr;
    double (*fn2)(double, double) = nullptr;
  };
  double product(const Product& p) const;
  void run(const double* in) const;  // every slot at the point
  struct Lowering;  // the constructor's slot assignment (compiled_expr.cpp)
  // slots: the inputs, the constants, then one per temp, then the numbers the program reads
  std::vector<Step> steps_;
  std::vector<int> outputs_;
  size_t inputs_ = 0;
  size_t first_temp_ = 0;
  mutable std::vector<double> values_;  // scratch of eval, the numbers preset (an object is not shared between threads)
};

}  // namespace nhgen

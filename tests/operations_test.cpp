// eval/operations.h, the one table of functions, against independent sources:
// the parser builds what GiNaC builds for the spelling, the double
// implementations agree with GiNaC's own evaluation at 40 digits, the interval
// bounds enclose sampled values, and the printer and the evaluator read the
// table (an expression with every function compiles and evaluates as GiNaC).
#include <gtest/gtest.h>
#include <fmt/format.h>

#include <cmath>
#include <random>
#include <set>

#include "algebra/nonsmooth.h"
#include "emit/cpp_printer.h"
#include "eval/compiled_expr.h"
#include "eval/interval.h"
#include "eval/operations.h"
#include "spec/expression_parser.h"

namespace nhgen {
namespace {

using namespace GiNaC;

double reference(const ex& e) {
  Digits = 40;
  const ex v = evalf(e);
  if (!is_a<numeric>(v) || !ex_to<numeric>(v).is_real()) return NAN;
  return ex_to<numeric>(v).to_double();
}

TEST(Operations, TheSpecFunctionsAreTheParsersAndTheErrorsList) {
  std::vector<std::string> names;
  for (const auto& [name, arity] : supported_functions()) names.push_back(name);
  EXPECT_EQ(names, (std::vector<std::string>{"sin", "cos", "tan", "sec", "csc", "cot", "asin", "acos", "atan", "atan2",
                                             "sinh", "cosh", "tanh", "exp", "log", "sqrt", "abs"}));
  symbol x("x"), y("y");
  NameTable table;
  table.names = {{"x", x}, {"y", y}};
  table.description = "x, y";
  // what each spelling means, written out by hand
  const std::map<std::string, ex> meaning = {
      {"sin", sin(x)},   {"cos", cos(x)},   {"tan", tan(x)},       {"sec", 1 / cos(x)},  {"csc", 1 / sin(x)},
      {"cot", cos(x) / sin(x)}, {"asin", asin(x)}, {"acos", acos(x)}, {"atan", atan(x)}, {"atan2", atan2(x, y)},
      {"sinh", sinh(x)}, {"cosh", cosh(x)}, {"tanh", tanh(x)},     {"exp", exp(x)},      {"log", log(x)},
      {"sqrt", sqrt(x)}, {"abs", abs(x)}};
  for (const auto& [name, arity] : supported_functions()) {
    const std::string text = arity == 2 ? name + "(x, y)" : name + "(x)";
    const ex parsed = parse_expression(text, table, {"t.yaml", 1, 1}, "dynamics.x");
    EXPECT_TRUE((parsed - meaning.at(name)).is_zero()) << text << " -> " << parsed;
  }
}

TEST(Operations, DoubleImplementationsAgreeWithGinac) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-0.95, 0.95);
  int checked = 0;
  for (const Operation& op : operations()) {
    if (!op.is_function) continue;
    for (int k = 0; k < 50; ++k) {
      const double a = u(rng), b = u(rng);
      const numeric na(a), nb(b);
      const ex value = op.arity == 2 ? op.build({na, nb}) : op.build({na});
      const double got = op.arity == 2 ? op.eval2(a, b) : op.eval1(a);
      const double want = reference(value);
      if (std::isnan(want))  // log of a negative number: not real
        EXPECT_TRUE(std::isnan(got)) << op.name << "(" << a << ")";
      else
        EXPECT_NEAR(got, want, 4e-16 * std::max(1.0, std::fabs(want))) << op.name << "(" << a << ", " << b << ")";
      ++checked;
    }
  }
  EXPECT_EQ(checked, 50 * 17);  // 13 of the spec's are GiNaC functions, and sgn, sat, max2, min2
}

TEST(Operations, IntervalBoundsEncloseSampledValues) {
  std::mt19937_64 rng(6);
  std::uniform_real_distribution<double> u(-3, 3), w(0, 2);
  for (const Operation& op : operations()) {
    if (!op.interval) continue;
    for (int k = 0; k < 200; ++k) {
      const double lo = u(rng), hi = lo + w(rng);
      const Interval1 box = op.interval({lo, hi});
      for (int s = 0; s <= 20; ++s) {
        const double a = s == 20 ? hi : std::min(hi, lo + (hi - lo) * s / 20.0);
        const double v = op.eval1(a);
        EXPECT_TRUE(v >= box.lo && v <= box.hi) << op.name << " on [" << lo << ", " << hi << "] at " << a << ": " << v
                                                << " outside [" << box.lo << ", " << box.hi << "]";
      }
    }
  }
}

TEST(Operations, ThePrinterAndTheEvaluatorReadTheTable) {
  symbol x("x"), y("y");
  std::set<std::string> spelled;
  for (const Operation& op : operations()) {
    if (!op.is_function) continue;
    const ex e = op.arity == 2 ? op.build({x, y}) : op.build({x});
    // the evaluator, at a point, against GiNaC
    CompiledExprs c({e}, {x, y});
    const double in[2] = {0.3, -0.7};
    double out = 0;
    c.eval(in, &out);
    EXPECT_NEAR(out, reference(e.subs(lst{x == numeric(3, 10), y == numeric(-7, 10)})), 1e-15) << op.name;
    spelled.insert(op.cpp);
    // the printer writes the table's spelling
    const std::string printed = emit_body({{x, "x", ""}, {y, "y", ""}}, {{"out", e}});
    EXPECT_NE(printed.find(op.cpp), std::string::npos) << op.name << ": " << printed;
  }
  EXPECT_EQ(spelled.size(), 17u) << "one C++ spelling per function";
}

}  // namespace
}  // namespace nhgen

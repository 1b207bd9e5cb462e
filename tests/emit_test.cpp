// Code emission: common subexpressions, the C++ printer's rules, and emitted
// code compiled strictly and compared with GiNaC at 40 digits.
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <stdlib.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <random>
#include <regex>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "emit/cpp_printer.h"
#include "emit/lanes_text.h"
#include "emit/operation_count.h"
#include "eval/compiled_expr.h"
#include "eval/straightline.h"
#include "emit/template_renderer.h"
#include "algebra/exact_rank.h"
#include "algebra/nonsmooth.h"
#include "nhgen/math.hpp"
#include "test_support.h"

namespace {
using namespace GiNaC;
using namespace nhgen;

// The outputs of a straight line (eval/straightline.h) at exact input values,
// each instruction read by its documented meaning and computed by GiNaC: an
// evaluation of the IR independent of the printer and of CompiledExprs.
std::vector<ex> program_values(const Straightline& sl, const std::vector<ex>& inputs) {
  std::vector<ex> temps;
  auto value = [&](const Operand& o) -> ex {
    switch (o.kind) {
      case Operand::Kind::Number: return o.number;
      case Operand::Kind::Input: return inputs.at(o.index);
      case Operand::Kind::Temp: break;
    }
    return temps.at(o.index);
  };
  for (const Instruction& in : sl.temps) {
    ex v;
    switch (in.kind) {
      case Instruction::Kind::Add:
        v = in.constant;
        for (const Term& t : in.terms) v += t.coeff * pow(value(t.operand), t.exponent);
        break;
      case Instruction::Kind::Mul:
        v = in.constant;
        for (const Term& t : in.terms) v *= pow(value(t.operand), t.exponent);
        break;
      case Instruction::Kind::Power:
        v = pow(value(in.args[0]), value(in.args[1]));
        break;
      case Instruction::Kind::Call: {
        exvector args;
        for (const Operand& o : in.args) args.push_back(value(o));
        v = in.call->build(args);
        break;
      }
    }
    temps.push_back(v);
  }
  std::vector<ex> out;
  for (const Operand& o : sl.outputs) out.push_back(value(o));
  return out;
}

// ---- Compile-and-compare harness: emit, build with the strict flags, run at
// seeded random points, compare with exact GiNaC. Copy freely.

// An emitted function `void <name>(const double* in, double* out)`: input i is
// in[i], output k is out[k].
struct TestFunction {
  std::string name;
  std::vector<symbol> inputs;
  std::vector<std::pair<double, double>> box;  // where each input is sampled
  std::vector<ex> outputs;
};

std::string function_source(const TestFunction& f) {
  std::vector<EmitBinding> in;
  for (size_t i = 0; i < f.inputs.size(); ++i)
    in.push_back({f.inputs[i], "in[" + std::to_string(i) + "]", spec_identifier(f.inputs[i].get_name())});
  std::vector<EmitOutput> out;
  for (size_t k = 0; k < f.outputs.size(); ++k) out.push_back({"out[" + std::to_string(k) + "]", f.outputs[k]});
  return "void " + f.name + "([[maybe_unused]] const double* in, double* out) {\n" + emit_body(in, out) + "}\n";
}

// A scratch directory, removed with everything in it.
struct TempDir {
  std::string path;
  TempDir() {
    char name[] = "/tmp/nhgen_emit_XXXXXX";
    if (!mkdtemp(name)) throw std::runtime_error("mkdtemp failed");
    path = name;
  }
  ~TempDir() { std::filesystem::remove_all(path); }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
};

std::string read_file(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// One program holding every function; main reads "k x0 x1 ..." lines and
// prints function k's outputs with %.17g. nhgen::sgn and friends come from the
// runtime, as for any generated unit.
std::string program_source(const std::vector<TestFunction>& fns) {
  std::string s = "#include <cmath>\n#include <cstdio>\n\n#include \"nhgen/math.hpp\"\n\n";
  std::string table, n_in, n_out;
  for (const TestFunction& f : fns) {
    s += function_source(f) + "\n";
    table += f.name + ", ";
    n_in += std::to_string(f.inputs.size()) + ", ";
    n_out += std::to_string(f.outputs.size()) + ", ";
  }
  return s + fmt::format(R"(using Fn = void (*)(const double*, double*);
const Fn fns[] = {{{}}};
const int n_in[] = {{{}}};
const int n_out[] = {{{}}};
int main() {{
  int k;
  double in[64], out[64];
  while (std::scanf("%d", &k) == 1) {{
    for (int i = 0; i < n_in[k]; ++i)
      if (std::scanf("%lf", &in[i]) != 1) return 1;
    fns[k](in, out);
    for (int i = 0; i < n_out[k]; ++i) std::printf("%.17g%c", out[i], i + 1 < n_out[k] ? ' ' : '\n');
  }}
  return 0;
}}
)",
                         table, n_in, n_out);
}

// Builds the program in dir with the flags generated code must survive;
// throws with the compiler's messages (and the source) when it does not.
std::string compile_program(const std::string& source, const std::string& dir) {
  test::forbid_in_unit_tier("the C++ compiler");
  const std::string src = dir + "/emitted.cpp", exe = dir + "/emitted", log = dir + "/compile.log";
  std::ofstream(src) << source;
  const std::string cmd = "c++ -std=c++17 -O2 -Wall -Wextra -Wshadow -Wconversion -Werror -pedantic -I" + std::string(NHGEN_SOURCE_DIR) +
                          "/runtime " + src + " -o " + exe + " 2>" + log;
  if (std::system(cmd.c_str()) != 0)
    throw std::runtime_error("emitted code does not compile:\n" + read_file(log) + "\n" + source);
  return exe;
}

// The exact rational equal to d, so that GiNaC sees the very point the
// compiled code saw.
numeric exact(double d) {
  int e = 0;
  double m = std::frexp(d, &e);
  return numeric(static_cast<long>(std::ldexp(m, 53))) * numeric(2).power(e - 53);
}

double exact_value(const ex& e, const std::vector<symbol>& inputs, const std::vector<double>& point) {
  exmap at;
  for (size_t i = 0; i < inputs.size(); ++i) at[inputs[i]] = exact(point[i]);
  const long saved = Digits;
  Digits = 40;
  ex v = e.subs(at).evalf();
  Digits = saved;
  if (!is_a<numeric>(v) || !ex_to<numeric>(v).is_real()) {
    std::ostringstream os;
    os << e << " has no real value at the sample: " << v;
    throw std::runtime_error(os.str());
  }
  return ex_to<numeric>(v).to_double();
}

// Every function at `points` seeded random points of its box, each output
// within |a - b| <= tol * max(1, |b|) of GiNaC's value.
void expect_agreement(const std::vector<TestFunction>& fns, int points, unsigned seed, double tol = 1e-12) {
  TempDir dir;
  const std::string exe = compile_program(program_source(fns), dir.path);
  std::mt19937 rng(seed);
  std::vector<std::pair<size_t, std::vector<double>>> queries;
  std::ostringstream in;
  for (size_t k = 0; k < fns.size(); ++k)
    for (int p = 0; p < points; ++p) {
      std::vector<double> x;
      for (const auto& [lo, hi] : fns[k].box) x.push_back(std::uniform_real_distribution<double>(lo, hi)(rng));
      char buf[32];
      in << k;
      for (double v : x) {
        std::snprintf(buf, sizeof buf, " %.17g", v);
        in << buf;
      }
      in << "\n";
      queries.emplace_back(k, x);
    }
  std::ofstream(dir.path + "/points.txt") << in.str();
  const std::string cmd = exe + " <" + dir.path + "/points.txt >" + dir.path + "/values.txt";
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  std::istringstream values(read_file(dir.path + "/values.txt"));
  // the in-process evaluator of the same outputs computes what the printed code computes, to the bit
  std::vector<std::unique_ptr<CompiledExprs>> evaluators;
  for (const TestFunction& f : fns) evaluators.push_back(std::make_unique<CompiledExprs>(f.outputs, f.inputs));
  for (const auto& [k, x] : queries) {
    const TestFunction& f = fns[k];
    std::vector<double> in_process(f.outputs.size());
    evaluators[k]->eval(x.data(), in_process.data());
    for (size_t j = 0; j < f.outputs.size(); ++j) {
      std::string token;
      ASSERT_TRUE(values >> token) << "missing output of " << f.name;
      const double got = std::strtod(token.c_str(), nullptr);
      if (std::isfinite(got))
        EXPECT_EQ(got, in_process[j]) << f.name << " output " << j << ": compiled " << token << ", in process "
                                      << in_process[j];
      else
        EXPECT_TRUE(std::isnan(in_process[j])) << f.name << " output " << j;
      const double want = exact_value(f.outputs[j], f.inputs, x);
      EXPECT_LE(std::fabs(got - want), tol * std::max(1.0, std::fabs(want)))
          << f.name << " output " << j << " = " << f.outputs[j] << ": got " << token << ", want " << want;
    }
  }
}

// ---- The tests

std::vector<EmitBinding> bind_inputs(const std::vector<symbol>& xs) {
  std::vector<EmitBinding> b;
  for (size_t i = 0; i < xs.size(); ++i) b.push_back({xs[i], "in[" + std::to_string(i) + "]", xs[i].get_name()});
  return b;
}

std::vector<EmitOutput> to_outputs(const std::vector<ex>& es) {
  std::vector<EmitOutput> o;
  for (size_t k = 0; k < es.size(); ++k) o.push_back({"out[" + std::to_string(k) + "]", es[k]});
  return o;
}

size_t count(const std::string& text, const std::string& what) {
  size_t n = 0;
  for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

// A body on lanes: V locals, nhgen::lanes calls, and a sin and cos of one
// operand fused into one sincos at the first of them (the rest untouched).
TEST(EmitLanes, LocalsAndCallsOnLanesWithSinAndCosFused) {
  const std::string body =
      "    const double s_theta = x[2];\n"
      "    const double tmp0 = std::cos(s_theta);\n"
      "    const double tmp1 = s_u1*tmp0;\n"
      "    const double tmp2 = std::sin(s_theta);\n"
      "    const double tmp3 = std::tan(s_phi);\n"
      "    const double tmp4 = nhgen::cube_root(tmp3);\n"
      "    const double tmp5 = std::sin(tmp4);\n"
      "    dx[0] = tmp1*tmp2/plant::s_l;\n";
  EXPECT_EQ(on_lanes(body),
            "    const V s_theta = x[2];\n"
            "    const auto sc_s_theta = nhgen::lanes::sincos(s_theta);\n"
            "    const V tmp0 = sc_s_theta.cos;\n"
            "    const V tmp1 = s_u1*tmp0;\n"
            "    const V tmp2 = sc_s_theta.sin;\n"
            "    const V tmp3 = nhgen::lanes::tan(s_phi);\n"
            "    const V tmp4 = nhgen::lanes::cube_root(tmp3);\n"
            "    const V tmp5 = nhgen::lanes::sin(tmp4);\n"
            "    dx[0] = tmp1*tmp2/plant::s_l;\n");
  EXPECT_EQ(on_lanes(""), "");
}

TEST(EmitLiteral, AlwaysFloatingAndExact) {
  EXPECT_EQ(cpp_literal(numeric(2)), "2.0");
  EXPECT_EQ(cpp_literal(numeric(0)), "0.0");
  EXPECT_EQ(cpp_literal(numeric(-2)), "(-2.0)");
  EXPECT_EQ(cpp_literal(numeric(1, 3)), "(1.0/3.0)");
  EXPECT_EQ(cpp_literal(numeric(-2, 3)), "(-2.0/3.0)");
  EXPECT_EQ(cpp_literal(numeric(1, 2)), "0.5");
  EXPECT_EQ(cpp_literal(numeric(-3, 8)), "(-0.375)");
  EXPECT_EQ(cpp_literal(ex_to<numeric>(Pi.evalf())), "3.141592653589793");
  EXPECT_EQ(cpp_literal(numeric(10).power(20)), "1e+20");
  EXPECT_EQ(cpp_literal(numeric(0.1)), "0.1");
  EXPECT_THROW(cpp_literal(numeric(1) + I), std::invalid_argument);
  // every literal reads back as the double nearest to the value
  for (const numeric& v : {numeric(1, 3), numeric(22, 7), numeric(1, 10), numeric(123456789), numeric(7, 1024)}) {
    std::string s = cpp_literal(v);
    double back = s.find('/') != std::string::npos
                      ? std::strtod(s.c_str() + 1, nullptr) / std::strtod(s.c_str() + s.find('/') + 1, nullptr)
                      : std::strtod(s.c_str(), nullptr);
    EXPECT_EQ(back, v.to_double()) << s;
  }
}

TEST(EmitStraightline, SharesRepeatedSubexpressions) {
  symbol x("x"), y("y");
  // sin(x) and cos(y)*sin(x) occur in both outputs
  std::vector<ex> es = {pow(sin(x), 2) + sin(x) * cos(y), cos(y) * sin(x)};
  Straightline sl = eliminate_common(es, {x, y});
  // sin(x), cos(y), sin(x)*cos(y), sin(x)^2, the sum
  EXPECT_EQ(sl.temps.size(), 5u);
  ASSERT_EQ(sl.outputs.size(), 2u);
  EXPECT_TRUE(sl.outputs[0].kind == Operand::Kind::Temp && sl.outputs[1].kind == Operand::Kind::Temp);
  std::string body = emit_body(bind_inputs({x, y}), to_outputs(es));
  EXPECT_EQ(count(body, "std::sin("), 1u) << body;
  EXPECT_EQ(count(body, "std::cos("), 1u) << body;
  EXPECT_EQ(tree_operations(es), 9u);  // sin^2 + sin*cos: 6, cos*sin: 3
  EXPECT_EQ(straightline_operations(sl), 5u);
  EmitStats st = emit_stats(bind_inputs({x, y}), to_outputs(es));
  EXPECT_EQ(st.temps, 5u);
  EXPECT_EQ(st.operations, 5u);
  EXPECT_EQ(st.tree_operations, 9u);
}

// Definitions (a controller's chained coordinates) are lowered in the same pass
// as the outputs that read them, so their trigonometry is computed once.
TEST(EmitStraightline, DefinitionsShareWithTheOutputs) {
  symbol th("theta"), ph("phi"), z2("z2"), z3("z3");
  const std::vector<NamedValue> defs = {{z2, tan(ph) / pow(cos(th), 3)}, {z3, tan(th) + z2}};
  // the outputs: the definition itself, a law in the definitions, and one in the states
  const std::vector<ex> es = {z2, -3 * z2 + z3 / cos(th), sin(ph) / cos(th)};
  const std::string body = emit_body(bind_inputs({th, ph}), defs, to_outputs(es), "  ");
  EXPECT_EQ(count(body, "std::cos(theta)"), 1u) << body;
  EXPECT_EQ(count(body, "std::tan(phi)"), 1u) << body;
  EXPECT_EQ(body.find("z2"), std::string::npos) << "a definition is not loaded: " << body;
  // the same values as the outputs with the definitions substituted
  const ex z2v = defs[0].value, z3v = defs[1].value.subs(z2 == z2v);
  const std::vector<ex> flat = {z2v, -3 * z2v + z3v / cos(th), sin(ph) / cos(th)};
  const Straightline with = eliminate_common(es, {th, ph}, defs), without = eliminate_common(flat, {th, ph});
  auto evaluate = [&](const Straightline& sl) {
    std::vector<double> v;
    for (const ex& o : program_values(sl, {numeric(3, 10), numeric(-1, 5)}))
      v.push_back(ex_to<numeric>(evalf(o)).to_double());
    return v;
  };
  const std::vector<double> a = evaluate(with), b = evaluate(without);
  ASSERT_EQ(a.size(), 3u);
  for (size_t i = 0; i < a.size(); ++i) EXPECT_NEAR(a[i], b[i], 1e-14 * std::fabs(b[i])) << i;
  EXPECT_LE(straightline_operations(with), straightline_operations(without));
  // a definition may not rename an input or be given twice
  EXPECT_THROW(eliminate_common({th}, {th, ph}, {{th, ph}}), std::invalid_argument);
  EXPECT_THROW(eliminate_common({z2}, {th, ph}, {{z2, th}, {z2, ph}}), std::invalid_argument);
}

TEST(EmitStraightline, SharesFactorsAndTermsAcrossNodes) {
  symbol a("a"), b("b"), c("c"), d("d"), e("e");
  // a*b*c once: (a*b)*c, then times d and times e
  Straightline products = eliminate_common({a * b * c * d, a * b * c * e}, {a, b, c, d, e});
  EXPECT_EQ(products.temps.size(), 4u);
  EXPECT_EQ(straightline_operations(products), 4u);
  EXPECT_EQ(tree_operations({a * b * c * d, a * b * c * e}), 6u);
  // a shared denominator stays one division per output
  Straightline quotients = eliminate_common({d / (a * b * c), e / (a * b * c * d)}, {a, b, c, d, e});
  EXPECT_EQ(straightline_operations(quotients), 5u);
  // sums: a + b + c once
  Straightline sums = eliminate_common({a + b + c + d, a + b + c - e}, {a, b, c, d, e});
  EXPECT_EQ(straightline_operations(sums), 4u);
  // products that differ in their coefficient only: one division, then -P
  std::string scaled = emit_body(bind_inputs({a, b}), to_outputs({sin(a / b), abs(-a / b)}));
  EXPECT_EQ(count(scaled, "/"), 1u) << scaled;
  // a/b and b/a are not merged into a product with an extra division
  std::string body = emit_body(bind_inputs({a, b, c, d}), to_outputs({a * c * d / b, b * c * d / a}));
  EXPECT_EQ(count(body, "/"), 2u) << body;
}

// The counts are the operators and calls of the printed temps (the sign of a
// leading term is free).
TEST(EmitStraightline, CountsWhatIsPrinted) {
  symbol th("theta"), ph("phi"), l("l"), u1("u1"), u2("u2");
  const ex v2 =
      u2 / (l * pow(cos(th), 3) * pow(cos(ph), 2)) + 3 * sin(th) * pow(tan(ph), 2) * u1 / (pow(l, 2) * pow(cos(th), 4));
  std::vector<ex> es = {v2, v2.diff(th), v2.diff(ph).diff(l), sqrt(u1 * u1 + 1) / 3 - 1 / sqrt(l) + 5 * u2 / 4};
  const std::vector<symbol> xs = {th, ph, l, u1, u2};
  const std::string body = emit_body(bind_inputs(xs), to_outputs(es));
  size_t printed = count(body, " + ") + count(body, " - ") + count(body, "*") + count(body, "/") +
                   count(body, "std::") + count(body, "nhgen::");
  const EmitStats st = emit_stats(bind_inputs(xs), to_outputs(es));
  EXPECT_EQ(st.operations, printed) << body;
  EXPECT_EQ(st.operations, straightline_operations(eliminate_common(es, xs)));
  EXPECT_LT(st.operations, st.tree_operations);
}

TEST(EmitStraightline, PowersReuseSquares) {
  symbol x("x");
  // x2 = x*x, x3 = x2*x, x6 = x3*x3, 1/x2
  Straightline sl = eliminate_common({pow(x, 2), pow(x, 3), pow(x, 6), pow(x, -2)}, {x});
  EXPECT_EQ(sl.temps.size(), 4u);
  std::string body = emit_body(bind_inputs({x}), to_outputs({pow(x, 2), pow(x, 3), pow(x, 6), pow(x, -2)}));
  EXPECT_NE(body.find("const double tmp0 = x*x;"), std::string::npos) << body;
  EXPECT_NE(body.find("= 1.0/tmp0;"), std::string::npos) << body;
  EXPECT_EQ(body.find("pow"), std::string::npos) << body;
}

TEST(EmitStraightline, AtomsAndFoldedConstants) {
  symbol x("x");
  Straightline sl = eliminate_common({x, numeric(3), sqrt(numeric(2)) * Pi, sin(numeric(1)) + 1}, {x});
  EXPECT_TRUE(sl.temps.empty());
  ASSERT_EQ(sl.outputs.size(), 4u);
  EXPECT_TRUE(sl.outputs[0].kind == Operand::Kind::Input && sl.outputs[0].index == 0);
  EXPECT_TRUE(sl.outputs[1].kind == Operand::Kind::Number && sl.outputs[1].number.is_equal(3));
  EXPECT_DOUBLE_EQ(sl.outputs[2].number.to_double(), std::sqrt(2.0) * M_PI);
  EXPECT_DOUBLE_EQ(sl.outputs[3].number.to_double(), std::sin(1.0) + 1);
}

TEST(EmitStraightline, RejectsWhatItCannotEmit) {
  symbol x("x"), q("q");
  EXPECT_THROW(eliminate_common({x + q}, {x}), std::invalid_argument);                 // q is no input
  EXPECT_THROW(eliminate_common({x + I}, {x}), std::invalid_argument);                 // complex
  EXPECT_THROW(eliminate_common({x + log(numeric(-2))}, {x}), std::invalid_argument);  // complex, folded
  EXPECT_THROW(eliminate_common({lst{x, x}}, {x}), std::invalid_argument);             // not an expression node
  try {
    emit_body(bind_inputs({x}), to_outputs({zeta(x) + 1}));
    FAIL() << "zeta has no C++";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("zeta"), std::string::npos) << e.what();
  }
  EXPECT_THROW(emit_body({{x, "a", ""}, {x, "b", ""}}, to_outputs({x})), std::invalid_argument);  // bound twice
  EXPECT_THROW(emit_body({{x, "tmp3[0]", ""}}, to_outputs({sin(x)})), std::invalid_argument);  // clashes with temps
  EXPECT_NO_THROW(emit_body({{x, "p.tmp3", ""}}, to_outputs({sin(x)})));                       // a member does not
  EXPECT_NO_THROW(emit_body({{x, "t3[0]", "x"}}, to_outputs({sin(x)})));                   // t3 is no temp's shape
  // locals: an identifier, not reserved, not a temp's shape, given once, naming no binding or lhs
  symbol y("y");
  for (const char* bad : {"x y", "3d", "int", "std", "and", "tmp0", "in"})
    EXPECT_THROW(emit_body({{x, "in[0]", bad}}, to_outputs({sin(x)})), std::invalid_argument) << bad;
  EXPECT_THROW(emit_body({{x, "in[0]", "a"}, {y, "in[1]", "a"}}, to_outputs({x + y})), std::invalid_argument);
  EXPECT_THROW(emit_body({{x, "in[0]", "out"}}, to_outputs({x})), std::invalid_argument);  // the lhs' array
  EXPECT_THROW(spec_identifier("x y"), std::invalid_argument);
  EXPECT_THROW(generated_identifier(""), std::invalid_argument);
}

// Equal expressions built from fresh symbols (other serial numbers, so other
// GiNaC hashes and operand orders) print the same text.
TEST(EmitStraightline, Deterministic) {
  auto build = [](bool reverse) {
    std::vector<std::string> names = {"x", "y", "theta", "phi", "u1", "u2", "l"};
    std::vector<symbol> s(names.size());
    if (reverse)
      for (size_t i = names.size(); i-- > 0;) s[i] = symbol(names[i]);
    else
      for (size_t i = 0; i < names.size(); ++i) s[i] = symbol(names[i]);
    const ex &x = s[0], &y = s[1], &th = s[2], &ph = s[3], &u1 = s[4], &u2 = s[5], &l = s[6];
    std::vector<ex> es = {u2 / (l * pow(cos(th), 3) * pow(cos(ph), 2)) +
                              3 * sin(th) * pow(tan(ph), 2) * u1 / (pow(l, 2) * pow(cos(th), 4)),
                          x + y + th + ph + u1 + u2 + l + x * y * th * ph + sin(x + y) * cos(th - ph) - 2 * x * u1 * u2,
                          pow(x + y, 3) / (l + 1) + sgn(u1 - u2) * max2(x, y) + exp(-pow(th, 2)),
                          cos(th) * sin(ph) * u1 - cos(ph) * sin(th) * u2 + y * x / 3};
    return emit_body(bind_inputs(s), to_outputs(es));
  };
  const std::string first = build(false);
  EXPECT_EQ(first, build(true));
  EXPECT_EQ(first, build(false));
}

TEST(EmitPrinter, Rules) {
  symbol x("x"), y("y"), th("theta");
  std::vector<ex> es = {pow(x, 2) * y,
                        pow(x, -3) + 2 * pow(y, 5),
                        pow(x, numeric(1, 2)) + pow(y, numeric(-1, 2)) + pow(x, numeric(5, 2)),
                        2 * x + 3 * y / 2 - x * y / 3 + 2,
                        Pi * x + sin(Pi / 7) * y,
                        pow(cos(th), 16) / pow(sin(th), 4),
                        -3 * x * th};
  std::string body = emit_body(bind_inputs({x, y, th}), to_outputs(es));
  std::istringstream lines(body);
  std::string line;
  const std::regex temp_line(R"(^  const double tmp[0-9]+ = (.*);$)"),
      input_line(R"(^  const double \w+ = in\[[0-9]\];$)"), output_line(R"(^  out\[[0-9]\] = tmp[0-9]+;$)");
  // a number token (not part of an identifier); group 2 must be floating
  const std::regex number(R"((^|[^A-Za-z0-9_.])([0-9]+(\.[0-9]*)?([eE][-+]?[0-9]+)?))");
  const std::regex int_pow(R"(pow\([^,]*, \(?-?[0-9]+(\.0)?\)?\))");
  int temps = 0, inputs = 0, outs = 0;
  while (std::getline(lines, line)) {
    std::smatch m;
    if (std::regex_match(line, m, temp_line)) {
      ++temps;
      const std::string rhs = m[1];
      for (std::sregex_iterator it(rhs.begin(), rhs.end(), number), end; it != end; ++it) {
        const std::string lit = (*it)[2];
        EXPECT_NE(lit.find_first_of(".e"), std::string::npos) << "integer literal " << lit << " in " << line;
      }
      EXPECT_FALSE(std::regex_search(rhs, int_pow)) << line;
      EXPECT_FALSE(std::regex_search(rhs, std::regex(R"(\b(Pi|pi|M_PI)\b)"))) << line;
    } else if (std::regex_match(line, input_line)) {
      ++inputs;
    } else if (std::regex_match(line, output_line)) {
      ++outs;
    } else {
      ADD_FAILURE() << "unexpected line: " << line;
    }
  }
  EXPECT_EQ(inputs, 3);
  EXPECT_EQ(outs, 7);
  EXPECT_GT(temps, 0);
  EXPECT_NE(body.find("std::sqrt(x)"), std::string::npos) << body;
  EXPECT_NE(body.find("std::sqrt(y)"), std::string::npos) << body;
  // 2x + 3y/2 - xy/3 + 2: the inputs' terms by position, then the temps', a
  // dyadic coefficient one literal, the constant last
  EXPECT_TRUE(std::regex_search(body, std::regex(R"(= 2\.0\*x \+ 1\.5\*y - tmp[0-9]+/3\.0 \+ 2\.0;)"))) << body;
  EXPECT_NE(body.find("3.141592653589793*x"), std::string::npos) << body;
  EXPECT_NE(body.find("= -3.0*x*theta;"), std::string::npos) << body;  // factors by input position
  EXPECT_EQ(body.find("pow"), std::string::npos) << body;
}

// x^(j/3) is printed through one cube root of x (runtime/nhgen/math.hpp), whose
// powers are shared; cube_root keeps std::pow(x, 1/3)'s values off the positive axis.
TEST(EmitPrinter, CubeRoots) {
  symbol x("x");
  const std::vector<ex> es = {pow(x, numeric(1, 3)), pow(x, numeric(2, 3)), pow(x, numeric(-1, 3))};
  const std::string body = emit_body(bind_inputs({x}), to_outputs(es));
  EXPECT_EQ(count(body, "nhgen::cube_root(x)"), 1u) << body;
  EXPECT_EQ(body.find("pow"), std::string::npos) << body;
  EXPECT_TRUE(std::isnan(nhgen::cube_root(-8.0)));  // as std::pow(-8, 1.0/3)
  EXPECT_TRUE(std::isnan(std::pow(-8.0, 1.0 / 3)));
  EXPECT_FALSE(std::signbit(nhgen::cube_root(-0.0)));  // +0, as std::pow(-0, 1.0/3)
  EXPECT_FALSE(std::signbit(std::pow(-0.0, 1.0 / 3)));
  EXPECT_TRUE(std::isnan(nhgen::cube_root(NAN)));
  EXPECT_EQ(nhgen::cube_root(INFINITY), INFINITY);
  EXPECT_EQ(nhgen::cube_root(-INFINITY), std::pow(-INFINITY, 1.0 / 3));  // +inf, as C's pow says
  EXPECT_EQ(1.0 / nhgen::cube_root(-INFINITY), std::pow(-INFINITY, -1.0 / 3));  // x^(-1/3): +0
  // within 2 ulp of the cube root (GiNaC, 40 digits), at cubes k^3 and across the range,
  // where pow(x, 1.0/3) is off by up to |ln x| 2^-54 relative (1/3 is not a double)
  auto ulps_off = [](double got, double x) {
    DigitsScope digits(40);
    const double exact = ex_to<numeric>(evalf(pow(numeric(x), numeric(1, 3)))).to_double();
    return std::fabs(got - exact) / std::ldexp(1.0, std::ilogb(exact) - 52);
  };
  for (int k = 2; k <= 1000; ++k) {
    const double c = static_cast<double>(k) * k * k;
    EXPECT_LE(ulps_off(nhgen::cube_root(c), c), 2.0) << k;
  }
  for (double v : {1e-300, 0.3, 2.0, 1e10, 7.5e307}) EXPECT_LE(ulps_off(nhgen::cube_root(v), v), 2.0) << v;
  EXPECT_GT(ulps_off(std::pow(1e-300, 1.0 / 3), 1e-300), 10.0) << "the premise: pow is worse far from 1";
}

TEST(EmitPrinter, LoadsOnlyUsedInputsUnderTheirLocals) {
  symbol x("x"), y("y"), in("in"), t0("t0"), kw("int"), st("std"), l("l");
  std::vector<EmitBinding> b = {{x, "in[0]", spec_identifier("x")},  {y, "in[1]", spec_identifier("y")},
                                {in, "in[2]", spec_identifier("in")}, {t0, "in[3]", generated_identifier("t0")},
                                {kw, "in[4]", spec_identifier("int")}, {st, "in[5]", spec_identifier("std")},
                                {l, "plant::s_l", ""}};
  std::string body = emit_body(b, {{"out[0]", x * in + t0 * sin(kw) + st * l}});
  EXPECT_EQ(body.find("= in[1];"), std::string::npos) << body;  // y unused
  for (const char* decl : {"double s_x = in[0];", "double s_in = in[2];", "double g_t0 = in[3];",
                           "double s_int = in[4];", "double s_std = in[5];"})
    EXPECT_NE(body.find(decl), std::string::npos) << decl << " in\n" << body;
  // a binding without a local is read in place
  EXPECT_EQ(body.find("= plant::s_l;"), std::string::npos) << body;
  EXPECT_NE(body.find("s_std*plant::s_l"), std::string::npos) << body;  // by input position
  // a member or a qualified name is not shadowed by a local of its name
  std::string members = emit_body({{x, "p.x", "x"}, {y, "q->y", "y"}}, {{"out[0]", x * y}});
  EXPECT_NE(members.find("const double x = p.x;"), std::string::npos) << members;
  EXPECT_NE(members.find("const double y = q->y;"), std::string::npos) << members;
  EXPECT_EQ(spec_identifier("theta"), "s_theta");
  EXPECT_EQ(generated_identifier("xi1_2"), "g_xi1_2");
  EXPECT_TRUE(is_reserved_identifier("int") && is_reserved_identifier("not") && is_reserved_identifier("std") &&
              is_reserved_identifier("linux") && is_reserved_identifier("errno"));
  EXPECT_FALSE(is_reserved_identifier("four_wheel_car") || is_reserved_identifier("s_int"));
}

// The numbers: one strict compile of every function, 100 points each.
TEST(EmitCompiled, AgreesWithGiNaC) {
  symbol x("x"), y("y"), th("theta"), ph("phi"), l("l"), u1("u1"), u2("u2");
  std::vector<TestFunction> fns;
  fns.push_back({"trig",
                 {x, y},
                 {{-2, 2}, {-2, 2}},
                 {pow(sin(x), 2) + sin(x) * cos(y), cos(y) * sin(x), tan(x / 2) / pow(cos(y / 2), 2),
                  sin(x) * cos(x) * pow(cos(y), 3) - 2 * pow(sin(y), 2) * cos(x)}});
  fns.push_back({"powers",
                 {x, y},
                 {{0.5, 2}, {-1.5, 1.5}},
                 {pow(x, -3), pow(x, -2) * y, 1 / x + y, pow(x, 2) * y, pow(x, 3) - pow(y, 3), pow(x, 4) * pow(y, 2),
                  pow(x, 5) * y / 3, pow(x + y, 4), pow(x * y + 3, -3), pow(x, 16), pow(x, 20), pow(x, -17)}});
  fns.push_back({"half_powers",
                 {x, y},
                 {{0.5, 3}, {0.1, 2}},
                 {sqrt(x), pow(x, numeric(-1, 2)), pow(x, numeric(3, 2)), pow(x, numeric(-5, 2)) * y,
                  pow(x * x + y * y, numeric(3, 2)), pow(x + y, numeric(1, 3)), pow(x, y), sqrt(numeric(2)) * x}});
  // cube roots: nhgen::cube_root and its powers (x > 0; 0 and negatives in EmitPrinter.CubeRoots)
  fns.push_back({"third_powers",
                 {x, y},
                 {{0.1, 3}, {-2, 2}},
                 {pow(x, numeric(1, 3)), pow(x, numeric(2, 3)), pow(x, numeric(-1, 3)), pow(x, numeric(4, 3)) * y,
                  pow(abs(y), numeric(1, 3)) + pow(abs(y), numeric(5, 3)), pow(x * x + y * y, numeric(-2, 3))}});
  fns.push_back({"nonsmooth",
                 {x, y},
                 {{-2, 2}, {-2, 2}},
                 {sgn(x - y) * sat(3 * x), max2(x * y, sin(y)), min2(x, pow(y, 2)) - max2(-x, numeric(1, 3)),
                  abs(x - y) * sgn(y), sat(x * y / 2)}});
  // the car's chained input map and its coordinate x3
  fns.push_back({"car",
                 {th, ph, l, u1, u2},
                 {{-1.2, 1.2}, {-1.2, 1.2}, {0.5, 3}, {-2, 2}, {-2, 2}},
                 {u2 / (l * pow(cos(th), 3) * pow(cos(ph), 2)) +
                      3 * sin(th) * pow(tan(ph), 2) * u1 / (pow(l, 2) * pow(cos(th), 4)),
                  tan(ph) / (l * pow(cos(th), 3)), u1 * cos(th), pow(1 / cos(th), 2) * u1}});
  // derivatives share many factors: exercises the pair sharing
  const ex v2 =
      u2 / (l * pow(cos(th), 3) * pow(cos(ph), 2)) + 3 * sin(th) * pow(tan(ph), 2) * u1 / (pow(l, 2) * pow(cos(th), 4));
  std::vector<ex> derivatives;
  for (const symbol& s : {th, ph, l})
    for (const symbol& r : {th, ph, u1}) derivatives.push_back(v2.diff(s).diff(r));
  fns.push_back(
      {"car_derivatives", {th, ph, l, u1, u2}, {{-1.2, 1.2}, {-1.2, 1.2}, {0.5, 3}, {-2, 2}, {-2, 2}}, derivatives});
  fns.push_back({"functions",
                 {x, y},
                 {{-0.9, 0.9}, {0.2, 2}},
                 {exp(-pow(x, 2) / 2), log(1 + pow(x, 2)), atan(x), atan2(x, y), atan2(y, 2), asin(x), acos(x / 2),
                  sinh(x), cosh(y), tanh(x * y), Pi * x + Euler * y, exp(numeric(1)) * x}});
  fns.push_back({"rational",
                 {x, y},
                 {{0.5, 2}, {0.5, 2}},
                 {1 / (x + 1 / (y + 1 / (x * y + 2))), (pow(x, 2) - y) / pow(x * y + 1, 2),
                  x / 3 + 2 * y / 7 - 3 * x * y, numeric(1, 3), numeric(-5, 2), x, 0}});
  // names that are C++ keywords, std, temps or locals of the harness: s_<name> locals
  symbol in("in"), t0("t0"), kw("int"), tmp("tmp0"), st("std"), out("out"), nw("new");
  fns.push_back({"names",
                 {in, t0, kw, tmp, st, out, nw},
                 {{0.5, 1.5}, {0.5, 1.5}, {0.5, 1.5}, {0.5, 1.5}, {0.5, 1.5}, {0.5, 1.5}, {0.5, 1.5}},
                 {in * t0 + kw * sin(st), tmp / in - pow(t0, 3) + out * nw, nw - kw * out}});
  expect_agreement(fns, 100, 20240611u);
}

TEST(EmitTemplate, RendersCodeUnescaped) {
  kainjow::mustache::data d;
  d.set("name", "step");
  d.set("body", "  y[0] = x[0] < 1.0 && x[1] > 2.0 ? 1.0 : 0.0;\n");
  kainjow::mustache::data list{kainjow::mustache::data::type::list};
  list.push_back(kainjow::mustache::data("n", "a<b>"));
  list.push_back(kainjow::mustache::data("n", "c&d"));
  d.set("items", list);
  std::string out = render_template("void {{name}}() {\n{{body}}}\n{{#items}}{{n}};{{/items}}", d, "test");
  EXPECT_EQ(out, "void step() {\n  y[0] = x[0] < 1.0 && x[1] > 2.0 ? 1.0 : 0.0;\n}\na<b>;c&d;");
}

TEST(EmitTemplate, ErrorsNameTheTemplate) {
  kainjow::mustache::data d;
  try {
    render_template("{{#open}} never closed", d, "plant.hpp.mustache");
    FAIL() << "unclosed section accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("plant.hpp.mustache"), std::string::npos) << e.what();
  }
  try {
    render_template_file("/nonexistent/meta.hpp.mustache", d);
    FAIL() << "missing file accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/meta.hpp.mustache"), std::string::npos) << e.what();
  }
}

// Mustache renders an unknown name as empty text; nhgen refuses it instead,
// with the template's name and line, resolving names the way mustache does
// (innermost context first, `.` the current element, `a.b` inside `a`).
TEST(EmitTemplate, UnknownNamesAreErrors) {
  using kainjow::mustache::data;
  data d;
  d.set("system", "car");
  data obj;
  obj.set("nx", "4");
  d.set("meta", obj);
  data list{data::type::list};
  list.push_back(data("name", "a"));
  list.push_back(data("name", "b"));
  d.set("modes", list);
  d.set("none", data{data::type::list});
  d.set("flag", data{data::type::bool_true});
  // defined names: outer names inside a section, dotted names, '.', an empty
  // list's body (its elements' names cannot be known), inverted sections
  EXPECT_EQ(render_template("{{system}}:{{meta.nx}};{{#modes}}{{name}}@{{system}},{{/modes}}{{#none}}{{whatever}}{{/none}}"
                            "{{^none}}empty{{/none}}{{#flag}}!{{/flag}}{{! a comment }}",
                            d, "t"),
            "car:4;a@car,b@car,empty!");
  auto message = [&](const std::string& text) {
    try {
      render_template(text, d, "controller.hpp.mustache");
    } catch (const std::runtime_error& e) {
      return std::string(e.what());
    }
    return std::string("(rendered)");
  };
  EXPECT_EQ(message("line 1\n{{{sytem}}}"),
            "template controller.hpp.mustache:2: 'sytem' is not defined by the emitter (mustache would render it as empty text)");
  EXPECT_NE(message("{{#modes}}{{nmae}}{{/modes}}").find("'nmae' is not defined"), std::string::npos);
  EXPECT_NE(message("{{meta.ny}}").find("'meta.ny' is not defined"), std::string::npos);
  EXPECT_NE(message("{{#missing}}x{{/missing}}").find("'missing' is not defined"), std::string::npos);
}

TEST(EmitTemplate, RendersFile) {
  TempDir dir;
  const std::string path = dir.path + "/unit.hpp.mustache";
  std::ofstream(path) << "constexpr int nx = {{nx}};\n";
  kainjow::mustache::data d;
  d.set("nx", "4");
  EXPECT_EQ(render_template_file(path, d), "constexpr int nx = 4;\n");
}

}  // namespace

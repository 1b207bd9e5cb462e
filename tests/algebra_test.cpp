// The algebra underneath: parsing, exact trig zero tests, printing that reads
// back, Hall basis sizes, exact ranks, intervals.
#include <gtest/gtest.h>

#include "algebra/exact_rank.h"
#include "algebra/expr_printer.h"
#include "algebra/hall_basis.h"
#include "algebra/readable.h"
#include "algebra/trig_factor.h"
#include "algebra/trig_form.h"
#include "algebra/work_limits.h"
#include "eval/interval.h"
#include "spec/expression_parser.h"

using namespace nhgen;
using namespace GiNaC;

namespace {
struct Vars {
  symbol a{"a"}, b{"b"}, x{"x"}, y{"y"};
  NameTable table() const {
    NameTable t;
    t.description = "a, b, x or y";
    t.names = {{"a", a}, {"b", b}, {"x", x}, {"y", y}};
    return t;
  }
  ex parse(const std::string& s) const { return parse_expression(s, table(), {"t.yaml", 1, 1}, "e"); }
};
ex x_half(const Vars& v) { return v.x / 2; }
// The zero test of spec text, in a TrigForm of its own.
struct ZeroOf {
  Vars v;
  TrigForm t;
  ZeroTest operator()(const std::string& s) { return t.is_zero(t.to_sc(v.parse(s))); }
};
}  // namespace

TEST(Parser, FunctionsAndExactNumbers) {
  Vars v;
  EXPECT_TRUE((v.parse("sec(a)") - 1 / cos(v.a)).is_zero());
  EXPECT_TRUE((v.parse("csc(a)") - 1 / sin(v.a)).is_zero());
  EXPECT_TRUE((v.parse("cot(a)") - cos(v.a) / sin(v.a)).is_zero());
  EXPECT_TRUE((v.parse("0.5*x") - x_half(v)).is_zero());
  EXPECT_TRUE((v.parse("1e-3") - numeric(1, 1000)).is_zero());
  EXPECT_TRUE((v.parse("2.5E2") - numeric(250)).is_zero());
  EXPECT_TRUE((v.parse("pi/2") - Pi / 2).is_zero());
  EXPECT_TRUE((v.parse("-x^2") + pow(v.x, 2)).is_zero());
  EXPECT_TRUE((v.parse("atan2(y, x)") - atan2(v.y, v.x)).is_zero());
  EXPECT_TRUE((v.parse("sqrt(x)*abs(y)") - sqrt(v.x) * abs(v.y)).is_zero());
}

TEST(Parser, UnknownNameIsReportedAtItsColumn) {
  Vars v;
  try {
    parse_expression("cos(a) + q*x", v.table(), {"f.yaml", 3, 10}, "dynamics.x");
    FAIL();
  } catch (const SpecError& e) {
    EXPECT_EQ(e.where().line, 3);
    EXPECT_EQ(e.where().column, 19);
    EXPECT_EQ(std::string(e.what()), "f.yaml:3:19: error: dynamics.x: unknown name 'q' (expected a, b, x or y)");
  }
  EXPECT_THROW(v.parse("I*x"), SpecError);   // GiNaC's literal I is not a spec name
  EXPECT_THROW(v.parse("Pi*x"), SpecError);  // nor is Pi (pi is)
  EXPECT_THROW(v.parse("zeta(x)"), SpecError);
}

TEST(TrigForm, ExactZeroTests) {
  ZeroOf zero;
  EXPECT_TRUE(zero("sin(a)^2 + cos(a)^2 - 1").zero);
  EXPECT_TRUE(zero("sin(a)^2 + cos(a)^2 - 1").exact);
  EXPECT_TRUE(zero("sin(a - b) - (sin(a)*cos(b) - cos(a)*sin(b))").zero);
  EXPECT_TRUE(zero("cos(2*a) - (cos(a)^2 - sin(a)^2)").zero);
  EXPECT_TRUE(zero("tan(a) * cos(a) - sin(a)").zero);
  EXPECT_TRUE(zero("sec(a)^2 - 1 - tan(a)^2").zero);
  EXPECT_TRUE(zero("sin(3*a) - 3*sin(a) + 4*sin(a)^3").zero);
  EXPECT_TRUE(zero("cos(a + pi/2) + sin(a)").zero);
  EXPECT_FALSE(zero("sin(a)^2 + cos(a)^2").zero);
  EXPECT_FALSE(zero("sin(a - b) - sin(b - a)").zero);
  ZeroTest z = zero("sqrt(x^2) - abs(x)");  // beyond the exact class: sampled
  EXPECT_TRUE(z.zero);
  EXPECT_FALSE(z.exact);
  EXPECT_GT(z.points, 0);
  EXPECT_FALSE(zero("exp(x) - 1 - x").zero);
}

// is_zero puts a sum over one denominator without gcds (the bases' largest
// powers): sums whose terms share, nest or repeat denominators, worked by hand.
TEST(TrigForm, ZeroTestsOverOneDenominatorWithoutGcds) {
  ZeroOf zero;
  // 1/(1 - s) + 1/(1 + s) = 2/(1 - s^2) = 2/c^2
  EXPECT_TRUE(zero("1/(1 - sin(a)) + 1/(1 + sin(a)) - 2/cos(a)^2").zero);
  EXPECT_TRUE(zero("x/(x + cos(a)) - 1 + cos(a)/(x + cos(a))").zero);
  EXPECT_TRUE(zero("1/(1/cos(a) + 1) - cos(a)/(1 + cos(a))").zero);  // a denominator inside a denominator
  EXPECT_TRUE(zero("(x*cos(a))^(-2)*x^2 - 1/cos(a)^2").zero);       // the power of a product
  EXPECT_TRUE(zero("(2/3)/(x*cos(a)) - 2/(3*x*cos(a))").zero);
  EXPECT_TRUE(zero("(x + y)^3/((x + y)^2*cos(b)) - x/cos(b) - y/cos(b)").zero);
  const ZeroTest z = zero("1/(1 - sin(a)) - 1/(1 + sin(a))");  // 2 s / c^2
  EXPECT_FALSE(z.zero);
  EXPECT_TRUE(z.exact);
  EXPECT_FALSE(zero("1/(1 - sin(a)) + 1/(1 + sin(a)) - 2/cos(a)").zero);
}

// Past 10^4 nodes canonical() takes the common denominator first: the same
// function as normal() gives (a zero difference, and the value of the original
// at a point), the circle relation applied.
TEST(TrigForm, LargeExpressionsCanonicalAsNormalGivesThem) {
  Vars v;
  TrigForm t;
  const ex p = v.parse("(x + y + sin(a) + cos(a) + sin(b) + cos(b))^8");
  const ex e = t.to_sc(expand(p) / (cos(v.a) * (v.x + v.y)) - expand(p) * sin(v.b) / pow(cos(v.a), 2) +
                       pow(sin(v.a), 2) + pow(cos(v.a), 2));
  ASSERT_GT(expression_nodes(e, 20000), 10000u);
  const ex fast = t.canonical(e), slow = t.canonical_by_normal(e);
  EXPECT_TRUE(t.is_zero(fast - slow).zero);
  for (const auto& angle : t.angles()) {  // reduced: no S^2
    EXPECT_LE(fast.numer().degree(angle.S), 1);
    EXPECT_LE(fast.denom().degree(angle.S), 1);
  }
  const exmap at = {{v.x, numeric(3, 10)}, {v.y, numeric(-7, 10)}, {v.a, numeric(1, 3)}, {v.b, numeric(-6, 5)}};
  const ex original = evalf((expand(p) / (cos(v.a) * (v.x + v.y)) - expand(p) * sin(v.b) / pow(cos(v.a), 2) + 1).subs(at));
  const ex got = evalf(t.from_sc(fast).subs(at));
  EXPECT_NEAR(ex_to<numeric>(got).to_double(), ex_to<numeric>(original).to_double(),
              1e-9 * std::abs(ex_to<numeric>(original).to_double()));
}

TEST(TrigForm, DerivativeMatchesGinac) {
  Vars v;
  TrigForm t;
  ex e = v.parse("sin(a - b)*tan(a)/(1 + cos(b)^2) + x*sqrt(1 + sin(a)^2)");
  ex d = t.diff(t.to_sc(e), v.a);
  EXPECT_TRUE(t.is_zero(d - t.to_sc(e.diff(v.a))).zero);
}

// Regression (issue 9): differentiating a nested argument appends angles while
// diff() walks them; it once read a dangling reference (ASan: use after free,
// Release: a crash from about 15 levels).
TEST(TrigForm, DerivativeOfNestedFunctions) {
  Vars v;
  TrigForm t;
  ex e = v.parse("sin(sin(sin(a)))");
  ex d = t.from_sc(t.diff(t.to_sc(e), v.a));
  // chain rule by hand: cos(sin(sin a)) cos(sin a) cos a
  ex expected = cos(sin(sin(v.a))) * cos(sin(v.a)) * cos(v.a);
  for (double a : {-1.3, 0.2, 0.9, 2.4}) {
    double got = ex_to<numeric>(evalf(d.subs(v.a == a))).to_double();
    double want = ex_to<numeric>(evalf(expected.subs(v.a == a))).to_double();
    EXPECT_NEAR(got, want, 1e-12) << "a = " << a;
  }
  std::string deep = "a";
  for (int i = 0; i < 16; ++i) deep = "sin(" + deep + ")";
  EXPECT_NO_THROW(t.diff(t.to_sc(v.parse(deep)), v.a));
}

// The parser's bounds (docs/spec-format.md, Limits), at and past each limit.
TEST(Parser, BoundsAtTheLimit) {
  Vars v;
  std::string ok = std::string(100, '(') + "x" + std::string(100, ')');
  EXPECT_TRUE((v.parse(ok) - v.x).is_zero());
  EXPECT_THROW(v.parse("(" + ok + ")"), SpecError);
  EXPECT_TRUE((v.parse(std::string(10001, '-') + "x") + v.x).is_zero());  // odd count: -x, no recursion
  EXPECT_TRUE((v.parse("x^1000") - pow(v.x, 1000)).is_zero());
  EXPECT_THROW(v.parse("x^1001"), SpecError);
  EXPECT_TRUE((v.parse("1.7e308") - numeric(17) * pow(numeric(10), 307)).is_zero());
  EXPECT_THROW(v.parse("1.8e308"), SpecError);  // DBL_MAX is 1.797...e308
  EXPECT_TRUE((v.parse("3e-308") - numeric(3) / pow(numeric(10), 308)).is_zero());
  EXPECT_THROW(v.parse("2e-308"), SpecError);   // below DBL_MIN = 2.225e-308
  EXPECT_TRUE(v.parse("0e999999").is_zero());
  EXPECT_THROW(v.parse("exp(710)"), SpecError);
  EXPECT_NO_THROW(v.parse("exp(709)"));
  EXPECT_THROW(v.parse("x^2^3"), SpecError);
  EXPECT_TRUE((v.parse("(x^2)^3") - pow(v.x, 6)).is_zero());
  EXPECT_TRUE((v.parse("2*-x") + 2 * v.x).is_zero());
  EXPECT_TRUE((v.parse("x^-2") - pow(v.x, -2)).is_zero());
  EXPECT_TRUE((v.parse("-2^2") + 4).is_zero());  // -(2^2), as GiNaC's parser read it
  EXPECT_THROW(v.parse(std::string(20001, 'x')), SpecError);
}

// Constant values are checked where they are formed (fuzz campaign 6: chains
// like 116444488^asin(884^889.8*...) spent minutes in CLN). By hand: asin is
// real only on [-1, 1]; 884^889.8 = 10^(889.8 log10 884) = 10^2621.8 > 1.8e308;
// 2^0.5 and asin(1/2) = pi/6 are ordinary reals; an exact 10^400 keeps its
// own bound (kMaxExactBits) and folds back into range.
TEST(Parser, ConstantValuesMustBeRealAndInRangeWhereFormed) {
  Vars v;
  EXPECT_THROW(v.parse("asin(2)"), SpecError);
  EXPECT_THROW(v.parse("x + acos(-1.5)"), SpecError);
  EXPECT_THROW(v.parse("(-8)^0.5*x"), SpecError);
  EXPECT_THROW(v.parse("x*884^889.8/10^2600"), SpecError);
  EXPECT_NEAR(ex_to<numeric>(evalf(v.parse("2^0.5"))).to_double(), 1.4142135623730951, 1e-15);
  EXPECT_NEAR(ex_to<numeric>(evalf(v.parse("6*asin(1/2)"))).to_double(), 3.141592653589793, 1e-15);
  EXPECT_TRUE((v.parse("10^400/10^399*x") - 10 * v.x).is_zero());
  // zero to a non-positive constant power (fuzz campaign 8: 0^-pi leaked from
  // GiNaC's evalf); 0^pi = 0 is fine
  EXPECT_THROW(v.parse("pi/0^-pi"), SpecError);
  EXPECT_THROW(v.parse("x*0^(-sqrt(2))"), SpecError);
  EXPECT_NO_THROW(v.parse("0^pi*x"));
}

TEST(Printer, ReadsBackAndFollowsTheRules) {
  Vars v;
  TrigForm t;
  for (const char* s : {"sin(a)/cos(a)^3", "1/cos(a)^2", "-x^2/(3*y)", "x^(1/2) + y^(3/2)", "pi*x/2",
                        "cos(a - b)*sec(b)", "atan2(y, x) - abs(x)", "(x + 1)^2*(y - 2)^(-3)", "-(x - y)", "2.5*x"}) {
    ex e = v.parse(s);
    std::string printed = to_spec_string(e);
    ex back = v.parse(printed);
    EXPECT_TRUE(t.is_zero(t.to_sc(e - back)).zero) << s << " -> " << printed;
    EXPECT_EQ(printed.find("Pi"), std::string::npos);
  }
  EXPECT_EQ(to_spec_string(v.parse("sin(a)/cos(a)")), "tan(a)");
  EXPECT_EQ(to_spec_string(v.parse("1/cos(a)^2")), "sec(a)^2");
  EXPECT_EQ(to_spec_string(v.parse("sqrt(x)")), "sqrt(x)");
  EXPECT_EQ(to_spec_string(v.parse("cos(b - a)")), "cos(a - b)");
}

TEST(Readable, RecombinesAngleSums) {
  Vars v;
  TrigForm t;
  ex sc = t.to_sc(v.parse("cos(a)*cos(b) + sin(a)*sin(b)"));
  EXPECT_EQ(to_spec_string(readable(sc, t)), "cos(a - b)");
}

TEST(TrigFactor, FindsFactorsThatTheCircleReductionHides) {
  Vars v;
  TrigForm t;
  // cos(a - b) * cos(a + b) * x, reduced modulo sin^2 + cos^2 = 1, is no longer a
  // product of polynomials; the half-angle factorization recovers it
  ex p = t.canonical(t.to_sc(v.parse("cos(a - b)*cos(a + b)*x*(1 + cos(b))")));
  TrigFactorization f = factor_sc(p, t);
  ASSERT_TRUE(f.verified);
  ex prod = f.constant;
  for (const auto& [g, k] : f.factors) prod *= pow(g, k);
  EXPECT_TRUE(t.is_zero(prod - p).zero);
  EXPECT_GE(f.factors.size(), 4u);
}

TEST(HallBasis, WittDimensions) {
  HallBasis two({"g1", "g2"});
  for (int d = 2; d <= 6; ++d) two.add_level(d);
  std::vector<int> count(7, 0);
  for (const auto& e : two.elements()) count[e.depth]++;
  EXPECT_EQ(count, (std::vector<int>{0, 2, 1, 2, 3, 6, 9}));
  HallBasis three({"f", "g1", "g2"});
  for (int d = 2; d <= 4; ++d) three.add_level(d);
  std::vector<int> c3(5, 0);
  for (const auto& e : three.elements()) c3[e.depth]++;
  EXPECT_EQ(c3, (std::vector<int>{0, 3, 3, 8, 18}));
  EXPECT_EQ(two[2].name, "[g1,g2]");
  EXPECT_EQ(two[3].name, "[g1,[g1,g2]]");
  EXPECT_EQ(two[4].name, "[g2,[g1,g2]]");
}

TEST(ExactRank, RationalElimination) {
  IncrementalRank r(3);
  EXPECT_TRUE(r.add({1, 2, 3}));
  EXPECT_TRUE(r.add({numeric(1, 3), 0, 1}));
  EXPECT_FALSE(r.add({numeric(4, 3), 2, 4}));  // the sum of the two
  EXPECT_TRUE(r.exact());
  EXPECT_EQ(r.rank(), 2u);
}

TEST(Interval, ProvesAbsenceAndFindsZeros) {
  symbol x("x"), y("y");
  std::vector<symbol> v{x, y};
  double inf = std::numeric_limits<double>::infinity();
  EXPECT_EQ(find_zero(1 + pow(x, 2), {x}, {{-inf, inf}}).verdict, ZeroVerdict::kNoZero);
  EXPECT_EQ(find_zero(cos(x - y), v, {{-0.7, 0.7}, {-0.7, 0.7}}).verdict, ZeroVerdict::kNoZero);
  EXPECT_EQ(find_zero(cos(x), {x}, {{-M_PI / 2, M_PI / 2}}).verdict, ZeroVerdict::kNoZero);
  ZeroSearch z = find_zero(cos(x - y), v, {{-0.7, 0.7}, {-inf, inf}});
  EXPECT_EQ(z.verdict, ZeroVerdict::kHasZero);
  ASSERT_EQ(z.witness.size(), 2u);
  EXPECT_NEAR(std::cos(z.witness[0] - z.witness[1]), 0.0, 1e-9);
}

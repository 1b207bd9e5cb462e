// generator/numeric/ on its own: the expression compiler (CompiledExprs), the
// interval arithmetic and its zero search, and the reference law simulator.
// Every expectation is derived independently of the code under test: GiNaC's
// evalf at 40 digits at the exact rational of each double point, hand counts,
// closed forms of the discrete-time solutions, known identities.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <sstream>
#include <string>
#include <vector>

// The code under test: the eval stage (compiled expressions, intervals) and the
// reference simulator (sim/).
#include "eval/compiled_expr.h"
#include "eval/interval.h"
#include "sim/law_simulator.h"

#include "spec/spec_loader.h"
#include "synthesis/control_law.h"
#include "algebra/nonsmooth.h"

namespace nhgen {
namespace {

using namespace GiNaC;
constexpr double kInf = std::numeric_limits<double>::infinity();

// The exact rational equal to d (finite d), so that GiNaC sees the very point
// the double code saw.
numeric exact(double d) {
  int e = 0;
  const double m = std::frexp(d, &e);
  return numeric(static_cast<long>(std::ldexp(m, 53))) * numeric(2).power(e - 53);
}

// e at the point, by GiNaC at 40 digits: the true value to far below a double's ulp.
numeric reference(const ex& e, const std::vector<symbol>& vars, const std::vector<double>& point) {
  exmap at;
  for (size_t i = 0; i < vars.size(); ++i) at[vars[i]] = exact(point[i]);
  const long saved = Digits;
  Digits = 40;
  const ex v = evalf(e.subs(at));
  Digits = saved;
  if (!is_a<numeric>(v) || !ex_to<numeric>(v).is_real()) {
    ADD_FAILURE() << e << " has no real value at the sample: " << v;
    return 0;
  }
  return ex_to<numeric>(v);
}

std::vector<double> eval(const CompiledExprs& c, const std::vector<double>& in) {
  std::vector<double> out(c.outputs());
  c.eval(in.data(), out.data());
  return out;
}

// ================================================================ CompiledExprs

// Every node kind of the tape (sums, products, integer powers by squaring,
// square roots, general powers, every unary function, atan2, constants) at 200
// seeded random points of a box where each expression is real.
TEST(NumericCompiledExprs, AgreesWithGinacEvalfAtRandomPoints) {
  symbol x("x"), y("y"), z("z");
  const std::vector<symbol> vars{x, y, z};
  const std::vector<std::pair<double, double>> box{{0.3, 1.7}, {-1.5, 1.5}, {0.2, 2.0}};
  const std::vector<ex> outputs = {
      x + y + z,
      x * y * z - 3 * x / 7,
      pow(x, 2) * y - pow(z, -3),
      pow(x, 13),
      pow(y, 20),
      pow(x, -7) + pow(y, 3),
      sqrt(x * z),
      pow(x, numeric(1, 3)),
      pow(z, y),
      pow(x, numeric(-3, 2)) * y,
      sin(x * y) + cos(y - z),
      tan(x / 2),
      exp(-y * y) * log(1 + z),
      abs(y) + atan(y),
      asin(y / 2) - acos(y / 2),
      sinh(y) * cosh(y) + tanh(x * y),
      atan2(y, x - 1),  // all four quadrants over the box
      atan2(-y, z),
      Pi * x + Euler * z,
      sin(cos(x)) * exp(sin(y)),
      pow(x + y, 3) / (1 + pow(z, 2)),
      // shared subexpressions across outputs
      sin(x * y) * sin(x * y) - x * y,
      numeric(5, 3),
      sqrt(numeric(2)),
  };
  CompiledExprs c(outputs, vars);
  ASSERT_EQ(c.outputs(), outputs.size());
  std::mt19937_64 rng(20250612);
  for (int k = 0; k < 200; ++k) {
    std::vector<double> p;
    for (const auto& [lo, hi] : box) p.push_back(std::uniform_real_distribution<double>(lo, hi)(rng));
    const std::vector<double> got = eval(c, p);
    for (size_t i = 0; i < outputs.size(); ++i) {
      const double want = reference(outputs[i], vars, p).to_double();
      EXPECT_LE(std::fabs(got[i] - want), 1e-12 * std::max(1.0, std::fabs(want)))
          << outputs[i] << " at (" << p[0] << ", " << p[1] << ", " << p[2] << "): got " << got[i] << ", want " << want;
    }
  }
}

// The tape numbers equal subexpressions once (counted by hand).
TEST(NumericCompiledExprs, SharesEqualSubexpressions) {
  symbol x("x"), y("y");
  // the instructions of the IR: sin(x), and the second output is it again
  EXPECT_EQ(CompiledExprs({sin(x), sin(x)}, {x}).tape_size(), 1u);
  // sin(x), sin(x) + 1
  EXPECT_EQ(CompiledExprs({sin(x), sin(x) + 1}, {x}).tape_size(), 2u);
  // x*y, sin(x*y), x*y + sin(x*y)
  CompiledExprs c({x * y + sin(x * y), x * y}, {x, y});
  EXPECT_EQ(c.tape_size(), 3u);
  EXPECT_EQ(c.outputs(), 2u);
  const std::vector<double> v = eval(c, {0.5, 3.0});
  EXPECT_DOUBLE_EQ(v[0], 1.5 + std::sin(1.5));
  EXPECT_EQ(v[1], 1.5);
}

// Inputs are bound by position in the input list, not by name or order of appearance.
TEST(NumericCompiledExprs, InputsAreBoundByPosition) {
  symbol x("x"), y("y");
  CompiledExprs c({x - 2 * y, y}, {y, x});
  const std::vector<double> v = eval(c, {1.0, 5.0});  // y = 1, x = 5
  EXPECT_EQ(v[0], 3.0);
  EXPECT_EQ(v[1], 1.0);
  // a symbol listed but unused is fine; one used but not listed is refused
  EXPECT_NO_THROW(CompiledExprs({x}, {x, y}));
  EXPECT_THROW(CompiledExprs({x + y}, {x}), std::invalid_argument);
}

// A constant (a spec parameter) is read as a value, as the emitted code reads
// plant::r: x/r + r*x at r = 0.3 is one division, one product and a sum in
// doubles (2.5433333333333334 at x = 0.7), not GiNaC's 109/30 x, which
// substituting r = 3/10 folds it into (2.543333333333333).
TEST(NumericCompiledExprs, ConstantsAreReadNotFolded) {
  symbol x("x"), r("r");
  CompiledExprs c({x / r + r * x, r}, {x}, exmap{{r, numeric(3, 10)}});
  const std::vector<double> v = eval(c, {0.7});
  EXPECT_EQ(v[0], 0.7 / 0.3 + 0.3 * 0.7);
  EXPECT_NE(v[0], 0.7 * (109.0 / 30.0));  // the folded form rounds otherwise here
  EXPECT_EQ(v[1], 0.3);
  EXPECT_THROW(CompiledExprs({x * r}, {x}, exmap{{r, I}}), std::invalid_argument);
  EXPECT_THROW(CompiledExprs({x * r}, {x}, exmap{{r, x}}), std::invalid_argument);
}

// eval_as_emitted leaves what IEEE arithmetic gives, as the emitted code does
// (1/0 = +inf, log(0) = -inf, sqrt(-1) = NaN); eval makes every non-finite
// output NaN.
TEST(NumericCompiledExprs, AsEmittedKeepsInfinities) {
  symbol x("x");
  CompiledExprs c({1 / x, log(x), sqrt(x - 1)}, {x});
  const double at = 0.0;
  std::vector<double> raw(3), undefined(3);
  c.eval_as_emitted(&at, raw.data());
  c.eval(&at, undefined.data());
  EXPECT_EQ(raw[0], kInf);
  EXPECT_EQ(raw[1], -kInf);
  EXPECT_TRUE(std::isnan(raw[2]));
  for (double v : undefined) EXPECT_TRUE(std::isnan(v));
}

// NaN where an expression is undefined or leaves the double range, and only there.
TEST(NumericCompiledExprs, NanWhereUndefined) {
  symbol x("x");
  CompiledExprs c({log(x), sqrt(x), 1 / (x + 1), pow(x, numeric(1, 3)), exp(-1000 * x), pow(x, 2), x + 1}, {x});
  const std::vector<double> v = eval(c, {-1.0});
  EXPECT_TRUE(std::isnan(v[0])) << "log(-1)";
  EXPECT_TRUE(std::isnan(v[1])) << "sqrt(-1)";
  EXPECT_TRUE(std::isnan(v[2])) << "1/0";
  EXPECT_TRUE(std::isnan(v[3])) << "(-1)^(1/3): real only for x >= 0";
  EXPECT_TRUE(std::isnan(v[4])) << "exp(1000) overflows";
  EXPECT_EQ(v[5], 1.0);
  EXPECT_EQ(v[6], 0.0);
  const std::vector<double> w = eval(c, {8.0});  // the same object, another point
  EXPECT_DOUBLE_EQ(w[0], std::log(8.0));
  EXPECT_DOUBLE_EQ(w[3], 2.0);
  EXPECT_EQ(w[4], std::exp(-8000.0));  // 0: underflow is not undefined
}

// sgn, sat, max2, min2 by their definitions (nonsmooth.h), worked out by hand.
TEST(NumericCompiledExprs, NonsmoothFunctionsByHand) {
  symbol x("x"), y("y");
  CompiledExprs c({sgn(x - y), sat(3 * x), max2(x, y * y), min2(x, -y), max2(x, log(y))}, {x, y});
  struct Case {
    double x, y, sgn, sat, max, min;
  };
  for (const Case& k : {Case{0.5, 0.5, 0.0, 1.0, 0.5, -0.5}, Case{-0.1, 2.0, -1.0, -0.3, 4.0, -2.0},
                        Case{2.0, -1.0, 1.0, 1.0, 2.0, 1.0}, Case{-7.0, 0.25, -1.0, -1.0, 0.0625, -7.0}}) {
    const std::vector<double> v = eval(c, {k.x, k.y});
    EXPECT_EQ(v[0], k.sgn) << k.x << ", " << k.y;
    EXPECT_NEAR(v[1], k.sat, 1e-15) << k.x << ", " << k.y;
    EXPECT_EQ(v[2], k.max) << k.x << ", " << k.y;
    EXPECT_EQ(v[3], k.min) << k.x << ", " << k.y;
  }
  // max2 propagates NaN (log of a negative y), as the runtime's nhgen::max2
  EXPECT_TRUE(std::isnan(eval(c, {1.0, -1.0})[4]));
  EXPECT_EQ(eval(c, {1.0, 1.0})[4], 1.0);
}

TEST(NumericCompiledExprs, RefusesWhatItCannotEvaluate) {
  symbol x("x");
  EXPECT_THROW(CompiledExprs({zeta(x)}, {x}), std::invalid_argument);
  EXPECT_THROW(CompiledExprs({lst{x, x}}, {x}), std::invalid_argument);
}

// ================================================================ interval arithmetic

// lo <= v <= hi for v the true (40-digit) value, compared exactly.
void expect_encloses(const Interval1& r, const numeric& v, const std::string& what) {
  if (std::isfinite(r.lo)) EXPECT_TRUE(exact(r.lo) <= v) << what << ": lo " << r.lo << " > " << v;
  if (std::isfinite(r.hi)) EXPECT_TRUE(v <= exact(r.hi)) << what << ": hi " << r.hi << " < " << v;
  EXPECT_LE(r.lo, r.hi) << what;
}

// Random boxes (degenerate ones included), sampled at their corners and inside:
// every true value lies in the interval evaluation over the box.
TEST(NumericInterval, EnclosesSampledValues) {
  symbol x("x"), y("y");
  const std::vector<symbol> vars{x, y};
  const std::vector<ex> fs = {
      x * y - 3 * x + numeric(1, 3),
      pow(x, 2) - 2 * x * y + pow(y, 3),
      pow(x, -2) + pow(y, 5),
      sqrt(x * x + y * y + 1),
      sin(x) * cos(y),
      sin(3 * x + y),
      cos(x - y) + cos(x),
      tan(x / 2) - y,
      exp(x) * atan(y),
      sinh(x) + tanh(y),
      cosh(x - y),
      abs(x * y - 1),
      Pi * x - Euler * y,
      (x + 1) * (x - 1) - pow(x, 2),  // dependency: wide, but it must still contain 0
  };
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> centre(-2.5, 2.5), width(0, 2);
  for (int trial = 0; trial < 300; ++trial) {
    std::vector<Interval1> box;
    for (size_t i = 0; i < vars.size(); ++i) {
      const double c = centre(rng), w = trial % 10 == 0 ? 0 : width(rng);
      box.push_back({c - w / 2, c + w / 2});
    }
    for (const ex& f : fs) {
      if (f.has(pow(x, -2)) && box[0].contains_zero()) continue;  // x^-2 is unbounded there (entire anyway)
      const Interval1 r = eval_interval(f, vars, box);
      for (int s = 0; s < 6; ++s) {
        std::vector<double> p;
        for (size_t i = 0; i < vars.size(); ++i) {
          const double lo = box[i].lo, hi = box[i].hi;
          p.push_back(s < 4 ? ((s >> i) & 1 ? hi : lo) : std::uniform_real_distribution<double>(lo, hi)(rng));
        }
        std::ostringstream what;
        what << f << " over [" << box[0].lo << ", " << box[0].hi << "] x [" << box[1].lo << ", " << box[1].hi
             << "] at (" << p[0] << ", " << p[1] << ")";
        expect_encloses(r, reference(f, vars, p), what.str());
      }
    }
  }
}

// cos at and around its zero pi/2, where the value is tiny and a rounding of
// the argument (cos x = sin(x + pi/2) with x + pi/2 rounded) would exceed the
// one-ulp outward widening.
TEST(NumericInterval, EnclosesCosineNearItsZeros) {
  symbol x("x");
  const double h = M_PI / 2;  // below the true pi/2 by 6.1e-17: cos(h) = 6.12e-17
  for (const Interval1& b : {Interval1{h, h}, Interval1{h - 1e-9, h + 1e-9}, Interval1{h - 1e-3, h},
                             Interval1{-h, -h}, Interval1{3 * h, 3 * h}, Interval1{1.0, 2.0}}) {
    const Interval1 r = eval_interval(cos(x), {x}, {b});
    for (double p : {b.lo, b.hi, 0.5 * (b.lo + b.hi)}) {
      std::ostringstream what;
      what << "cos over [" << b.lo << ", " << b.hi << "] at " << p;
      expect_encloses(r, reference(cos(x), {x}, {p}), what.str());
    }
  }
}

// Intervals worked out by hand, and how wide they may be (a few ulps).
TEST(NumericInterval, KnownEnclosures) {
  symbol x("x"), y("y");
  auto ev = [&](const ex& e, Interval1 bx, Interval1 by = {0, 0}) { return eval_interval(e, {x, y}, {bx, by}); };
  auto near = [](double a, double b) { return std::fabs(a - b) <= 2e-15 * std::max(1.0, std::fabs(b)); };
  // x^2 over the whole line: [0, inf) (the lower end rounded outward to -0 or the smallest denormal)
  Interval1 sq = ev(pow(x, 2), {-kInf, kInf});
  EXPECT_LE(sq.lo, 0.0);
  EXPECT_GE(sq.lo, -1e-300);
  EXPECT_EQ(sq.hi, kInf);
  // [1, 2] * [-3, 4] = [-6, 8]
  Interval1 p = ev(x * y, {1, 2}, {-3, 4});
  EXPECT_TRUE(p.lo <= -6 && near(p.lo, -6)) << p.lo;
  EXPECT_TRUE(p.hi >= 8 && near(p.hi, 8)) << p.hi;
  // 1/[2, 4] = [1/4, 1/2]; 1/[-1, 1] is unbounded both ways
  Interval1 q = ev(1 / x, {2, 4});
  EXPECT_TRUE(q.lo <= 0.25 && near(q.lo, 0.25) && q.hi >= 0.5 && near(q.hi, 0.5)) << q.lo << " " << q.hi;
  Interval1 pole = ev(1 / x, {-1, 1});
  EXPECT_EQ(pole.lo, -kInf);
  EXPECT_EQ(pole.hi, kInf);
  // sin over [0, pi]: [0, 1], the maximum at pi/2 inside
  Interval1 s = ev(sin(x), {0, M_PI});
  EXPECT_EQ(s.hi, 1.0);
  EXPECT_TRUE(s.lo <= 0 && s.lo > -1e-15) << s.lo;
  // sin over [4, 5] (inside (pi, 3 pi/2 + 0.3)): the minimum -1 at 3 pi/2
  EXPECT_EQ(ev(sin(x), {4, 5}).lo, -1.0);
  // cos over [-1/2, 1/2]: [cos(1/2), 1]
  Interval1 c = ev(cos(x), {-0.5, 0.5});
  EXPECT_EQ(c.hi, 1.0);
  EXPECT_TRUE(c.lo <= std::cos(0.5) && near(c.lo, std::cos(0.5))) << c.lo;
  // exp over [0, 1]: [1, e]; cosh over [-1, 2]: [1, cosh 2]; |x| over [-2, 1]: [0, 2]
  Interval1 e = ev(exp(x), {0, 1});
  EXPECT_TRUE(e.lo <= 1 && near(e.lo, 1) && e.hi >= M_E && near(e.hi, M_E)) << e.lo << " " << e.hi;
  Interval1 ch = ev(cosh(x), {-1, 2});
  EXPECT_TRUE(ch.lo <= 1 && near(ch.lo, 1) && ch.hi >= std::cosh(2.0)) << ch.lo << " " << ch.hi;
  Interval1 a = ev(abs(x), {-2, 1});
  EXPECT_TRUE(a.lo <= 0 && a.lo > -1e-300 && a.hi >= 2 && near(a.hi, 2)) << a.lo << " " << a.hi;
  // tan over [1.5, 1.6] has the pole pi/2 inside
  Interval1 t = ev(tan(x), {1.5, 1.6});
  EXPECT_EQ(t.lo, -kInf);
  EXPECT_EQ(t.hi, kInf);
  // constants: 1/3 and pi are not doubles; the interval holds the exact values
  expect_encloses(ev(numeric(1, 3) + 0 * x, {0, 0}), numeric(1, 3), "1/3");
  Interval1 third = ev(numeric(1, 3) + 0 * x, {0, 0});
  EXPECT_LT(third.lo, third.hi);
  expect_encloses(ev(Pi + 0 * x, {0, 0}), reference(Pi, {}, {}), "pi");
}

TEST(NumericInterval, RefusesWhatItCannotBound) {
  symbol x("x"), q("q");
  EXPECT_THROW(eval_interval(log(x), {x}, {{1, 2}}), std::invalid_argument);
  EXPECT_THROW(eval_interval(pow(x, numeric(1, 3)), {x}, {{1, 2}}), std::invalid_argument);
  EXPECT_THROW(eval_interval(sqrt(x), {x}, {{-2, -1}}), std::invalid_argument);
  EXPECT_THROW(eval_interval(x + q, {x}, {{1, 2}}), std::invalid_argument);
}

// find_zero: a sign change gives a witness, a positive function a proof, and
// a double root (no sign change) never a false "no zero".
TEST(NumericInterval, FindZeroVerdicts) {
  symbol x("x"), y("y");
  ZeroSearch r2 = find_zero(pow(x, 2) - 2, {x}, {{0, 2}});
  EXPECT_EQ(r2.verdict, ZeroVerdict::kHasZero);
  ASSERT_EQ(r2.witness.size(), 1u);
  EXPECT_NEAR(r2.witness[0], std::sqrt(2.0), 1e-9);
  ZeroSearch hyp = find_zero(x * y - 1, {x, y}, {{0, 2}, {0, 2}});
  EXPECT_EQ(hyp.verdict, ZeroVerdict::kHasZero);
  ASSERT_EQ(hyp.witness.size(), 2u);
  EXPECT_NEAR(hyp.witness[0] * hyp.witness[1], 1.0, 1e-9);
  // (x - 1)^2 + 1/1000 > 0: proved by intervals
  ZeroSearch pos = find_zero(pow(x - 1, 2) + numeric(1, 1000), {x}, {{-5, 5}});
  EXPECT_EQ(pos.verdict, ZeroVerdict::kNoZero) << pos.evidence;
  EXPECT_GT(pos.boxes, 0);
  // expanded, the same kind of function needs many boxes (the dependency of x^2 and -2x):
  // undecided within 3 boxes, proved with the default budget
  const ex expanded = pow(x, 2) - 2 * x + numeric(1001, 1000);
  EXPECT_EQ(find_zero(expanded, {x}, {{-5, 5}}, 3).verdict, ZeroVerdict::kUnknown);
  ZeroSearch proved = find_zero(expanded, {x}, {{-5, 5}});
  EXPECT_EQ(proved.verdict, ZeroVerdict::kNoZero) << proved.evidence;
  EXPECT_GT(proved.boxes, 3);
  // (x - 1)^2 touches 0 at x = 1 without changing sign
  EXPECT_NE(find_zero(pow(x - 1, 2), {x}, {{-5, 5}}).verdict, ZeroVerdict::kNoZero);
  // the open box: a zero on a face does not count (x in (0, 1))
  EXPECT_EQ(find_zero(x, {x}, {{0, 1}}).verdict, ZeroVerdict::kNoZero);
}

// ================================================================ the reference law simulator

Spec parse(const std::string& yaml) { return parse_system(yaml, "numeric_test.yaml"); }

ControlLaw one_mode_law(const Spec& sys, std::vector<ex> inputs) {
  ControlLaw law;
  law.method = "test";
  law.state = sys.state;
  law.time = sys.time;
  Mode m = make_mode("only", "the test's law");
  m.inputs = std::move(inputs);
  law.modes = {m};
  law.initial_mode = "only";
  return law;
}

// x' = u, u = -k x held over each step: RK4 is exact for a constant right-hand
// side, so x_j = x0 r^j with r = 1 - k dt, and every metric has a closed form.
TEST(NumericLawSimulator, ProportionalLawOnAnIntegratorHasClosedForms) {
  Spec sys = parse("name: integrator\nstates: [x, w]\ninputs: [u, v]\ndynamics: {x: u, w: v}\n");
  const double k = 2, x0 = 0.8, dt = 1e-3, T = 3;
  const symbol& x = sys.state[0];
  ControlLaw law = one_mode_law(sys, {-k * x, 0});
  LawSimOptions o;
  o.dt = dt;
  o.t_final = T;
  const LawSimResult r = simulate_law(sys, nullptr, law, {x0, 0}, o);
  const long N = 3000;
  const double q = 1 - k * dt;
  ASSERT_TRUE(r.finite);
  EXPECT_NEAR(r.t_end, T, 1e-12);
  ASSERT_EQ(r.norm_history.size(), static_cast<size_t>(N + 1));
  for (long j : {0L, 1L, 10L, 1234L, N}) EXPECT_NEAR(r.norm_history[j], x0 * std::pow(q, j), 1e-13) << j;
  EXPECT_NEAR(r.final_state[0], x0 * std::pow(q, N), 1e-13);
  EXPECT_EQ(r.final_state[1], 0.0);
  EXPECT_NEAR(r.final_norm, x0 * std::pow(q, N), 1e-13);
  EXPECT_DOUBLE_EQ(r.max_abs_input, k * x0);  // at t = 0
  // effort: sum_j (k x_j)^2 dt; total variation: sum_j |u_j - u_(j-1)| = k x0 (1 - r^(N-1))
  const double effort = k * k * x0 * x0 * dt * (1 - std::pow(q, 2 * N)) / (1 - q * q);
  EXPECT_NEAR(r.control_effort, effort, 1e-12 * effort);
  EXPECT_NEAR(r.chattering, k * x0 * (1 - std::pow(q, N - 1)), 1e-11);
  // settling to 0.1: the first j with x0 r^j <= 0.1, times dt; not settled to 1e-4
  const long js = static_cast<long>(std::ceil(std::log(0.1 / x0) / std::log(q)));
  EXPECT_NEAR(r.settling_time(0.1, dt), js * dt, 1e-12);
  EXPECT_LT(r.settling_time(1e-4, dt), 0);
  EXPECT_EQ(r.settling_time(1.0, dt), 0.0);  // always inside
  EXPECT_EQ(r.modes_visited, (std::vector<std::string>{"only"}));
}

// The plant's own dynamics by RK4: x'' = -x (u = 0) from (1, 0) is (cos t, -sin t),
// and one RK4 step multiplies by the degree-4 Taylor polynomial of the rotation.
TEST(NumericLawSimulator, Rk4OnTheHarmonicOscillator) {
  Spec sys = parse("name: oscillator\nstates: [x, y]\ninputs: [u, v]\ndynamics: {x: y + v, y: -x + u}\n");
  ControlLaw law = one_mode_law(sys, {0, 0});
  LawSimOptions o;
  o.dt = 1e-2;
  o.t_final = 2 * M_PI / 4 * 3;  // 471 steps (rounded): compare at t = 471 dt
  o.log_every = 1;
  const LawSimResult r = simulate_law(sys, nullptr, law, {1, 0}, o);
  const long N = std::lround(o.t_final / o.dt);
  const double T = N * o.dt;
  ASSERT_TRUE(r.finite);
  // global error of RK4 ~ T h^4 / 120: below 1e-9 here
  EXPECT_NEAR(r.final_state[0], std::cos(T), 1e-9);
  EXPECT_NEAR(r.final_state[1], -std::sin(T), 1e-9);
  // one step exactly: R(h) = [[a, b], [-b, a]], a = 1 - h^2/2 + h^4/24, b = h - h^3/6
  const double h = o.dt, a = 1 - h * h / 2 + h * h * h * h / 24, b = h - h * h * h / 6;
  ASSERT_FALSE(r.trajectory.empty());
  EXPECT_NEAR(r.trajectory[0][0], a, 1e-15);
  EXPECT_NEAR(r.trajectory[0][1], -b, 1e-15);
  // the norm is preserved to RK4's order: |x| = 1 + O(h^6) per step
  EXPECT_NEAR(r.final_norm, 1.0, 1e-9);
}

// Internal states advance by explicit Euler at the step's start and are seen by
// the input of the same step: c' = 1, u = c, so u_j = j dt and x_N = dt^2 N (N - 1) / 2;
// the monitor shows c at the last step's evaluation, (N - 1) dt.
TEST(NumericLawSimulator, InternalStatesAndMonitors) {
  Spec sys = parse("name: integrator\nstates: [x, w]\ninputs: [u, v]\ndynamics: {x: u, w: v}\n");
  ControlLaw law = one_mode_law(sys, {0, 0});
  symbol c("c");
  law.internal.push_back({c, 0, "a clock"});
  law.modes[0].inputs = {c, 0};
  law.modes[0].internal_rates = {1};
  law.monitors = {{"c", c}, {"twice_x", 2 * sys.state[0]}};
  LawSimOptions o;
  o.dt = 1e-2;
  o.t_final = 1;
  const LawSimResult r = simulate_law(sys, nullptr, law, {0, 0}, o);
  const long N = 100;
  ASSERT_TRUE(r.finite);
  EXPECT_NEAR(r.final_state[0], o.dt * o.dt * N * (N - 1) / 2, 1e-13);
  ASSERT_EQ(r.final_monitors.size(), 2u);
  EXPECT_NEAR(r.final_monitors[0], (N - 1) * o.dt, 1e-13);
  // the monitor is evaluated before the step's integration: 2 x_(N-1)
  EXPECT_NEAR(r.final_monitors[1], 2 * o.dt * o.dt * (N - 1) * (N - 2) / 2, 1e-13);
  EXPECT_NEAR(r.max_abs_input, (N - 1) * o.dt, 1e-13);
  EXPECT_NEAR(r.chattering, (N - 1) * o.dt, 1e-12);  // u rises by dt each step from 0
}

// A switch with a latched value: "push" (u = 1) until t >= 0.4995 (step 500),
// latching L = 2 x = 1; then "track" (u = L - x), so x_j = 1 - 0.5 (1 - dt)^(j - 500).
// The common definition d = 2 x is used by the latch.
TEST(NumericLawSimulator, TransitionsLatchValuesBeforeTheSwitch) {
  Spec sys = parse("name: integrator\nstates: [x, w]\ninputs: [u, v]\ndynamics: {x: u, w: v}\n");
  const symbol& x = sys.state[0];
  symbol L("L"), d("d");
  ControlLaw law;
  law.method = "test";
  law.state = sys.state;
  law.time = sys.time;
  law.common = {{d, 2 * x, "twice x"}};
  law.latched.push_back({L, -7, "the target"});
  Mode push = make_mode("push", "u = 1"), track = make_mode("track", "u = L - x");
  push.inputs = {1, 0};
  Transition tr;
  tr.target = "track";
  tr.guard = sys.time - numeric(4995, 10000);
  tr.latches = {{0, d}};
  push.transitions = {tr};
  track.inputs = {L - x, 0};
  law.modes = {push, track};
  law.initial_mode = "push";
  law.monitors = {{"L", L}};
  LawSimOptions o;
  o.dt = 1e-3;
  o.t_final = 2;
  const LawSimResult r = simulate_law(sys, nullptr, law, {0, 0}, o);
  ASSERT_TRUE(r.finite);
  EXPECT_EQ(r.modes_visited, (std::vector<std::string>{"push", "track"}));
  EXPECT_NEAR(r.norm_history[500], 0.5, 1e-12);  // 500 steps of u = 1
  ASSERT_EQ(r.final_monitors.size(), 1u);
  EXPECT_NEAR(r.final_monitors[0], 1.0, 1e-12);  // L = d = 2 x at the switch, not its initial -7
  EXPECT_NEAR(r.final_state[0], 1 - 0.5 * std::pow(1 - o.dt, 1500), 1e-12);
  EXPECT_DOUBLE_EQ(r.max_abs_input, 1.0);
}

// A law undefined from some time on stops the run, flagged, at that step:
// u = sqrt(0.2505 - t) is real up to step 250 (t = 0.25) and NaN from step 251.
TEST(NumericLawSimulator, UndefinedInputEndsTheRun) {
  Spec sys = parse("name: integrator\nstates: [x, w]\ninputs: [u, v]\ndynamics: {x: u, w: v}\n");
  ControlLaw law = one_mode_law(sys, {sqrt(numeric(2505, 10000) - sys.time), 0});
  LawSimOptions o;
  o.t_final = 1;
  const LawSimResult r = simulate_law(sys, nullptr, law, {0, 0}, o);
  EXPECT_FALSE(r.finite);
  EXPECT_NEAR(r.t_end, 0.251, 1e-12);
  EXPECT_EQ(r.norm_history.size(), 252u);  // x_0 .. x_251
  // x_251 = dt * sum_(j <= 250) sqrt(0.2505 - j dt)
  double x = 0;
  for (int j = 0; j <= 250; ++j) x += o.dt * std::sqrt(0.2505 - j * o.dt);
  EXPECT_NEAR(r.final_state[0], x, 1e-12);
}

}  // namespace
}  // namespace nhgen

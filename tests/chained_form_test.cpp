// Chained forms: construction, verification, input maps and singular sets,
// checked against hand derivations, a SymPy fixture and, for every example,
// finite differences of the coordinates along the real dynamics.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>
#include <random>

#include "algebra/expr_printer.h"
#include "algebra/trig_form.h"
#include "eval/compiled_expr.h"
#include "spec/expression_parser.h"
#include "spec/spec_loader.h"
#include "test_support.h"
#include "transform/chained_form.h"

using namespace nhgen;
using namespace GiNaC;

namespace {

ChainedForm chained(const Spec& sys) { return build_chained_form(sys, *sys.chained_form); }

std::vector<double> eval(const std::vector<ex>& e, const std::vector<symbol>& vars, const Spec& sys,
                         const std::vector<double>& x) {
  std::vector<ex> s;
  for (const ex& c : e) s.push_back(c.subs(sys.parameter_values()));
  CompiledExprs c(s, vars);
  std::vector<double> out(e.size());
  c.eval(x.data(), out.data());
  return out;
}

// dZ/dt by central differences along x' = f(x) + g(x) u, against the canonical
// right-hand side built from v(x, u): level k < p-1 jets feed level k+1; at the
// top level z1 -> v1, each chain head -> its own v, a follower -> previous * v1.
void expect_canonical_numerically(const Spec& sys, const ChainedForm& cf, bool power = false) {
  const size_t n = sys.n(), m = sys.m(), nq = n / sys.order;
  std::vector<symbol> xu = sys.state;
  xu.insert(xu.end(), sys.inputs.begin(), sys.inputs.end());
  std::mt19937 rng(3);
  for (int trial = 0; trial < 5; ++trial) {
    std::vector<double> x = test::random_point_in_domain(sys, 40 + trial), u(m);
    for (double& ui : u) ui = std::uniform_real_distribution<double>(-1, 1)(rng);
    std::vector<double> point = x;
    point.insert(point.end(), u.begin(), u.end());
    std::vector<ex> rhs = sys.drift;
    for (size_t i = 0; i < n; ++i)
      for (size_t j = 0; j < m; ++j) rhs[i] += sys.input_fields[j][i] * sys.inputs[j];
    std::vector<double> xdot = eval(rhs, xu, sys, point);
    const double h = 1e-6;
    std::vector<double> xp = x, xm = x;
    for (size_t i = 0; i < n; ++i) {
      xp[i] += h * xdot[i];
      xm[i] -= h * xdot[i];
    }
    std::vector<double> zp = eval(cf.coordinates, sys.state, sys, xp), zm = eval(cf.coordinates, sys.state, sys, xm);
    std::vector<double> z = eval(cf.coordinates, sys.state, sys, x), v = eval(cf.inputs, xu, sys, point);
    std::vector<double> expected(n);
    for (size_t k = 0; k + nq < n; ++k) expected[k] = z[k + nq];
    size_t top = n - nq;
    if (power) {
      expected[0] = v[0];
      expected[1] = v[1];
      for (size_t k = 3; k <= n; ++k) expected[k - 1] = std::pow(z[0], k - 2) / std::tgamma(k - 1) * v[1];
    } else {
      expected[top] = v[0];
      size_t vi = 1;
      for (const auto& chain : cf.chains)
        for (size_t pos = 0; pos < chain.size(); ++pos) {
          size_t idx = top + chain[pos] - 1;
          expected[idx] = pos == 0 ? v[vi] : z[chain[pos - 1] - 1] * v[0];
          if (pos == 0) ++vi;
        }
    }
    for (size_t k = 0; k < n; ++k) {
      double fd = (zp[k] - zm[k]) / (2 * h);
      EXPECT_NEAR(fd, expected[k], 1e-5 * std::max(1.0, std::fabs(fd))) << sys.name << " " << cf.state_names[k];
    }
    // the inverse map returns u
    std::vector<symbol> xv = sys.state;
    xv.insert(xv.end(), cf.v.begin(), cf.v.end());
    std::vector<double> pv = x;
    pv.insert(pv.end(), v.begin(), v.end());
    std::vector<double> back = eval(cf.inverse_inputs, xv, sys, pv);
    for (size_t j = 0; j < m; ++j) EXPECT_NEAR(back[j], u[j], 1e-9 * std::max(1.0, std::fabs(u[j]))) << sys.name;
  }
}

bool has_factor(const ChainedForm& cf, const std::string& printed, bool in_domain) {
  for (const auto& f : cf.singular)
    if (to_spec_string(f.readable) == printed && f.in_domain == in_domain) return true;
  return false;
}

ex parse_in(const Spec& sys, const std::string& s) {
  NameTable t;
  t.description = "spec names";
  for (size_t i = 0; i < sys.n(); ++i) t.names[sys.state_names[i]] = sys.state[i];
  for (size_t i = 0; i < sys.m(); ++i) t.names[sys.input_names[i]] = sys.inputs[i];
  for (const auto& p : sys.parameters) t.names[p.name] = p.symbol;
  return parse_expression(s, t, {"test", 0, 0}, "expected");
}

void expect_equal(const Spec& sys, const ex& got, const std::string& want) {
  TrigForm trig;
  EXPECT_TRUE(trig.is_zero(trig.to_sc(got - parse_in(sys, want))).zero) << to_spec_string(got) << " vs " << want;
}

}  // namespace

// Car, by hand: z2 = L_g^2 y with g = g1/cos(theta): L_g y = tan(theta),
// L_g tan(theta) = sec^2(theta) tan(phi)/(l cos(theta)) = tan(phi)/(l cos^3 theta).
// z2' = sec^2(phi) u2/(l cos^3 theta) + 3 tan(phi) sin(theta) theta'/(l cos^4 theta), theta' = tan(phi) u1/l:
// v2 = u2/(l cos^3(theta) cos^2(phi)) + 3 sin(theta) tan^2(phi) u1/(l^2 cos^4(theta)).
TEST(ChainedForm, FourWheelCarFromGeneratorAndChain) {
  Spec sys = load_system(test::example("four_wheel_car"));
  ChainedForm cf = chained(sys);
  EXPECT_TRUE(cf.verified);
  ASSERT_EQ(cf.coordinates.size(), 4u);
  expect_equal(sys, cf.coordinates[0], "x");
  expect_equal(sys, cf.coordinates[1], "tan(phi)/(l*cos(theta)^3)");
  expect_equal(sys, cf.coordinates[2], "tan(theta)");
  expect_equal(sys, cf.coordinates[3], "y");
  expect_equal(sys, cf.inputs[0], "cos(theta)*u1");
  expect_equal(sys, cf.inputs[1], "u2/(l*cos(theta)^3*cos(phi)^2) + 3*sin(theta)*tan(phi)^2*u1/(l^2*cos(theta)^4)");
  EXPECT_EQ(cf.chains, (std::vector<std::vector<int>>{{2, 3, 4}}));
  // singular where theta = +-pi/2 or phi = +-pi/2: outside the open domain
  EXPECT_TRUE(has_factor(cf, "cos(theta)", false));
  EXPECT_TRUE(has_factor(cf, "cos(phi)", false));
  EXPECT_TRUE(cf.valid_in_domain);
  EXPECT_TRUE(cf.conditions.applies);
  EXPECT_TRUE(cf.conditions.all());
  expect_canonical_numerically(sys, cf);
}

TEST(ChainedForm, ExplicitCoordinatesOfEveryExample) {
  for (const char* name : {"underwater_vehicle", "manipulator_3dof", "ppr_planar", "ppr_jerk"}) {
    Spec sys = load_system(test::example(name));
    ChainedForm cf = chained(sys);
    EXPECT_TRUE(cf.verified) << name;
    EXPECT_EQ(cf.order, sys.order) << name;
    expect_canonical_numerically(sys, cf);
  }
}

TEST(ChainedForm, UnderwaterVehicleBothWaysAgree) {
  Spec sys = load_system(test::example("underwater_vehicle"));
  ChainedForm printed = chained(sys);
  EXPECT_EQ(printed.chains, (std::vector<std::vector<int>>{{2, 3}, {4, 5}, {6}}));
  ChainedFormSpec spec;
  spec.generator = sys.state[0];
  spec.chains = {sys.state[1], sys.state[2], sys.state[3]};  // y, z, phi
  ChainedForm built = build_chained_form(sys, spec);
  EXPECT_TRUE(built.verified);
  EXPECT_TRUE(built.valid_in_domain);
  ASSERT_EQ(built.coordinates.size(), 6u);
  // the same coordinates as the thesis' (4.31), up to order
  TrigForm trig;
  for (const ex& c : printed.coordinates) {
    bool found = false;
    for (const ex& d : built.coordinates) found = found || trig.is_zero(trig.to_sc(c - d)).zero;
    EXPECT_TRUE(found) << to_spec_string(c);
  }
  expect_canonical_numerically(sys, built);
}

TEST(ChainedForm, FireTruckTwoChainsSingularInTheThesisDomain) {
  Spec sys = load_system(test::example("fire_truck"));
  ChainedFormSpec spec;
  spec.generator = sys.state[0];
  spec.chains = {sys.state[4], sys.state[5]};  // x5 (theta1), x6 (y)
  ChainedForm cf = build_chained_form(sys, spec);
  EXPECT_TRUE(cf.verified);
  EXPECT_EQ(cf.chains.size(), 2u);
  EXPECT_EQ(cf.inputs.size(), 3u);
  EXPECT_TRUE(has_factor(cf, "cos(x4 - x5)", true));
  EXPECT_FALSE(cf.valid_in_domain);
  expect_canonical_numerically(sys, cf);
}

TEST(ChainedForm, OneTrailerAgreesWithTheSympyPeer) {
  Spec sys = load_system(test::source_path("tests/data/ntrailer_1.yaml"));
  ChainedForm cf = chained(sys);
  EXPECT_TRUE(cf.verified);
  std::ifstream in(test::source_path("tests/data/ntrailer_1_sympy_chained.json"));
  nlohmann::json j = nlohmann::json::parse(in);
  ASSERT_EQ(j["coordinates"].size(), cf.coordinates.size());
  for (size_t i = 0; i < cf.coordinates.size(); ++i) expect_equal(sys, cf.coordinates[i], j["coordinates"][i]);
  expect_canonical_numerically(sys, cf);
}

TEST(ChainedForm, PowerFormOfTheCar) {
  Spec sys = load_system(test::example("four_wheel_car"));
  ChainedFormSpec spec = *sys.chained_form;
  spec.target = "power";
  ChainedForm cf = build_chained_form(sys, spec);
  EXPECT_TRUE(cf.verified);
  EXPECT_EQ(cf.state_names[0], "xi1");
  // xi3 = -z3 + z1 z2 (thesis 3.24 with our sign convention derived in chained_form.cpp)
  expect_equal(sys, cf.coordinates[2], "x*tan(phi)/(l*cos(theta)^3) - tan(theta)");
  expect_canonical_numerically(sys, cf, true);
}

TEST(ChainedForm, WrongProposalIsRefusedWithItsResidual) {
  Spec sys = load_system(test::example("four_wheel_car"));
  ChainedFormSpec spec;
  spec.coordinates = {sys.state[0], tan(sys.state[3]) / sys.parameters[0].symbol, tan(sys.state[2]), sys.state[1]};
  try {
    build_chained_form(sys, spec);
    FAIL() << "accepted a wrong proposal";
  } catch (const SpecError& e) {
    EXPECT_NE(e.message().find("z3' - z2*v1 = "), std::string::npos) << e.message();
  }
  // h1 = x + phi is moved by both fields: g2 drives (L_g2 h1 = 1) and
  // g1' = g1 - cos(theta) g2 moves y already (L_g1' y = sin(theta)), so the
  // chain ending in y is y alone: 2 coordinates for 4 states
  ChainedFormSpec two;
  two.generator = sys.state[0] + sys.state[3];
  two.chains = {sys.state[1]};
  try {
    build_chained_form(sys, two);
    FAIL() << "accepted a proposal with too few coordinates";
  } catch (const SpecError& e) {
    EXPECT_NE(e.message().find("give 2 coordinates for 4 states"), std::string::npos) << e.message();
  }
}

TEST(ChainedForm, FindChainedTriesCandidates) {
  Spec sys = load_system(test::example("four_wheel_car"));
  std::vector<ChainedCandidate> c = find_chained_forms(sys);
  EXPECT_EQ(c.size(), 12u);  // 4 generators x 3 chain ends
  bool x_y = false;
  for (const auto& k : c)
    if (k.generator == "x" && k.chains == std::vector<std::string>{"y"}) x_y = k.works && k.valid_in_domain;
  EXPECT_TRUE(x_y);
}

// The search's rank and involutivity tests draw from the reported seed: another
// seed draws other points and finds the same candidates (the answers are generic).
TEST(ChainedForm, FindChainedAnswersTheSameForAnotherSeed) {
  Spec sys = load_system(test::example("four_wheel_car"));
  const std::vector<ChainedCandidate> a = find_chained_forms(sys, 1), b = find_chained_forms(sys, 987654321);
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].generator, b[i].generator);
    EXPECT_EQ(a[i].chains, b[i].chains);
    EXPECT_EQ(a[i].works, b[i].works) << a[i].generator;
    EXPECT_EQ(a[i].valid_in_domain, b[i].valid_in_domain) << a[i].generator;
  }
}

// Beyond n = 6 det B and det dPhi/dx are sampled, not factored: the report says
// so, and the form is still proved and checked along the dynamics.
TEST(ChainedForm, ThreeTrailersUseSampledDeterminants) {
  Spec sys = load_system(test::source_path("tests/data/ntrailer_3.yaml"));
  ChainedForm cf = chained(sys);
  EXPECT_TRUE(cf.verified);
  EXPECT_TRUE(cf.determinants_sampled);
  EXPECT_FALSE(cf.sampled_sign_change);
  EXPECT_NE(cf.sampling_note.find("no sign change"), std::string::npos) << cf.sampling_note;
  EXPECT_TRUE(cf.valid_in_domain);
  expect_canonical_numerically(sys, cf);
}

// The car in another input basis (speed s = u1 + u2, steering rate w = u2):
// both fields move x, so g1 drives and g2' = g2 - g1 = d/dphi (Murray & Sastry
// 1993: any input basis). The coordinates are the car's; the input map is the
// car's (above) composed with s = u1 + u2, w = u2, and its inverse is
// s = v1/cos(theta), w = (v2 - 3 sin(theta) tan^2(phi) s/(l^2 cos^4 theta)) l cos^3(theta) cos^2(phi),
// u1 = s - w, u2 = w -- evaluated here in doubles, independently of nhgen.
TEST(ChainedForm, RecombinedInputsOfTheCarGetTheInputTransformation) {
  Spec sys = load_system(test::source_path("tests/specs/four_wheel_car_recombined.yaml"));
  ChainedForm cf = chained(sys);
  EXPECT_TRUE(cf.verified);
  ASSERT_EQ(cf.coordinates.size(), 4u);
  expect_equal(sys, cf.coordinates[0], "x");
  expect_equal(sys, cf.coordinates[1], "tan(phi)/(l*cos(theta)^3)");
  expect_equal(sys, cf.coordinates[2], "tan(theta)");
  expect_equal(sys, cf.coordinates[3], "y");
  EXPECT_EQ(cf.chains, (std::vector<std::vector<int>>{{2, 3, 4}}));
  EXPECT_NE(cf.recombination.find("g1 drives"), std::string::npos) << cf.recombination;
  EXPECT_NE(cf.recombination.find("g2' = g2 - g1"), std::string::npos) << cf.recombination;
  EXPECT_TRUE(cf.valid_in_domain);
  EXPECT_TRUE(cf.conditions.all());
  const double l = 1.0;
  std::vector<symbol> xu = sys.state, xv = sys.state;
  xu.insert(xu.end(), sys.inputs.begin(), sys.inputs.end());
  xv.insert(xv.end(), cf.v.begin(), cf.v.end());
  std::mt19937 rng(11);
  for (unsigned trial = 0; trial < 20; ++trial) {
    std::vector<double> x = test::random_point_in_domain(sys, 100 + trial);
    double u1 = std::uniform_real_distribution<double>(-2, 2)(rng), u2 = std::uniform_real_distribution<double>(-2, 2)(rng);
    double th = x[2], ph = x[3], s = u1 + u2, w = u2;
    double v1 = std::cos(th) * s;
    double v2 = w / (l * std::pow(std::cos(th), 3) * std::pow(std::cos(ph), 2)) +
                3 * std::sin(th) * std::pow(std::tan(ph), 2) * s / (l * l * std::pow(std::cos(th), 4));
    std::vector<double> pu = x;
    pu.push_back(u1);
    pu.push_back(u2);
    std::vector<double> v = eval(cf.inputs, xu, sys, pu);
    EXPECT_NEAR(v[0], v1, 1e-9 * std::max(1.0, std::fabs(v1)));
    EXPECT_NEAR(v[1], v2, 1e-9 * std::max(1.0, std::fabs(v2)));
    // the inverse, from an independent (v1, v2)
    double a = std::uniform_real_distribution<double>(-2, 2)(rng), b = std::uniform_real_distribution<double>(-2, 2)(rng);
    double s2 = a / std::cos(th);
    double w2 = (b - 3 * std::sin(th) * std::pow(std::tan(ph), 2) * s2 / (l * l * std::pow(std::cos(th), 4))) * l *
                std::pow(std::cos(th), 3) * std::pow(std::cos(ph), 2);
    std::vector<double> pv = x;
    pv.push_back(a);
    pv.push_back(b);
    std::vector<double> u = eval(cf.inverse_inputs, xv, sys, pv);
    EXPECT_NEAR(u[0], s2 - w2, 1e-9 * std::max(1.0, std::fabs(s2 - w2)));
    EXPECT_NEAR(u[1], w2, 1e-9 * std::max(1.0, std::fabs(w2)));
  }
  expect_canonical_numerically(sys, cf);
  // --find-chained finds it too
  bool x_y = false;
  for (const auto& k : find_chained_forms(sys))
    if (k.generator == "x" && k.chains == std::vector<std::string>{"y"}) x_y = k.works && k.valid_in_domain;
  EXPECT_TRUE(x_y);
}

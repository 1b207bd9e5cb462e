// The thesis' two AISMC methods as reproduced: certificates on every example
// where they apply, the adaptive laws against hand derivations (after the
// errata), the hopping robot's extended matrix, and the Brockett failures of
// stabilizers.md 1.4 / 1.5 on the real plant.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <optional>
#include <sstream>

#include "analysis/larc.h"
#include "sim/law_simulator.h"
#include "spec/spec_loader.h"
#include "synthesis/certificate.h"
#include "algebra/nonsmooth.h"
#include "synthesis/thesis_chain.h"
#include "synthesis/thesis_extended.h"
#include "test_support.h"
#include "transform/chained_form.h"

using namespace GiNaC;

namespace nhgen {
namespace {

struct Loaded {
  Spec sys;
  LarcReport larc;
  std::optional<ChainedForm> chained;
  SynthesisInput input() const {
    return {sys, larc, chained ? &*chained : nullptr, sys.controller ? *sys.controller : ControllerSpec{}};
  }
};

Loaded analyse(Spec sys) {
  Loaded l{std::move(sys), {}, {}};
  l.larc = check_larc(l.sys, LarcOptions{});
  if (l.sys.chained_form) l.chained = build_chained_form(l.sys, *l.sys.chained_form);
  return l;
}
Loaded example(const std::string& name) { return analyse(load_system(test::example(name))); }
Loaded from_text(const std::string& yaml) { return analyse(parse_system(yaml, "test.yaml")); }
// An example with extra YAML appended (perturbations for the perturbed sections).
Loaded example_plus(const std::string& name, const std::string& extra) {
  std::ifstream in(test::example(name));
  std::stringstream text;
  text << in.rdbuf() << "\n" << extra;
  return analyse(parse_system(text.str(), name + "+.yaml"));
}

// Every symbol of the law by name: state, internal states, definitions.
symbol named(const ControlLaw& law, const std::string& name) {
  for (const auto& s : law.state)
    if (s.get_name() == name) return s;
  for (const auto& v : law.internal)
    if (v.symbol.get_name() == name) return v.symbol;
  for (const auto& d : law.common)
    if (d.symbol.get_name() == name) return d.symbol;
  for (const auto& d : law.modes[0].definitions)
    if (d.symbol.get_name() == name) return d.symbol;
  ADD_FAILURE() << "no symbol " << name;
  return symbol(name);
}

// An expression of the law with its mode's definitions substituted.
ex flat(const ControlLaw& law, const ex& e) { return thesis::flatten(e, law.modes[0].definitions); }
ex rate_of(const ControlLaw& law, const std::string& internal) {
  for (size_t i = 0; i < law.internal.size(); ++i)
    if (law.internal[i].symbol.get_name() == internal) return flat(law, law.modes[0].internal_rates[i]);
  ADD_FAILURE() << "no internal state " << internal;
  return 0;
}
void expect_same(const ex& a, const ex& b, const std::string& what) {
  EXPECT_TRUE(identically_zero(a - b).zero) << what << ": " << a << " vs " << b;
}

// ---------------------------------------------------------------- certificates

struct Expectation {
  const char* example;
  bool extended, chain;  // whether each method applies
};

class ThesisExampleCertificates : public ::testing::TestWithParam<Expectation> {};

TEST_P(ThesisExampleCertificates, VerifiedWhereTheMethodApplies) {
  const Expectation& e = GetParam();
  Loaded l = example(e.example);
  SynthesisInput in = l.input();
  Applicability ae = thesis_extended_applies(in), ac = thesis_chain_applies(in);
  EXPECT_EQ(ae.applies, e.extended) << ae.reason;
  EXPECT_EQ(ac.applies, e.chain) << ac.reason;
  EXPECT_FALSE(ae.reason.empty());
  EXPECT_FALSE(ac.reason.empty());
  for (bool use_chain : {false, true}) {
    if (!(use_chain ? ac.applies : ae.applies)) continue;
    ControlLaw law = use_chain ? thesis_chain(in) : thesis_extended(in);
    EXPECT_TRUE(law.thesis_reproduction);
    EXPECT_EQ(law.order, l.sys.order);
    ASSERT_EQ(law.modes.size(), 1u);
    EXPECT_EQ(law.modes[0].inputs.size(), l.sys.m());
    EXPECT_EQ(law.modes[0].internal_rates.size(), law.internal.size());
    ASSERT_FALSE(law.certificates.empty());
    for (const auto& c : law.certificates) {
      EXPECT_EQ(c.status, "verified") << e.example << " " << law.method << ": " << c.residual;
      EXPECT_NE(c.scope.find("not"), std::string::npos) << "the scope says what it does not cover";
      bool true_loop = false;
      for (const auto& k : c.checks) true_loop = true_loop || k.find("true closed loop") != std::string::npos;
      EXPECT_TRUE(true_loop) << "the residual along the true closed loop is recorded";
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Thesis, ThesisExampleCertificates,
                         ::testing::Values(Expectation{"hopping_robot", true, false},
                                           Expectation{"fire_truck", true, true},
                                           Expectation{"four_wheel_car", true, true},
                                           Expectation{"underwater_vehicle", true, true},
                                           Expectation{"underwater_vehicle_case2", true, true},
                                           Expectation{"manipulator_3dof", true, true},
                                           Expectation{"ppr_planar", true, true},
                                           Expectation{"ppr_jerk", true, true},
                                           Expectation{"surface_vessel", false, false}),
                         [](const auto& info) { return std::string(info.param.example); });

TEST(ThesisCertificates, PerturbedSecondAndThirdOrder) {
  // 5.4.2.1 and 6.2.2.1: unknown constant input disturbances d1, d2 (regressor 1)
  const std::string d = "perturbations:\n  - {input: v1, regressor: 1, theta: 0.2}\n"
                        "  - {input: v2, regressor: 1, theta: -0.1}\n";
  for (const char* name : {"manipulator_3dof", "ppr_jerk"}) {
    Loaded l = example_plus(name, d);
    ControlLaw law = thesis_chain(l.input());
    EXPECT_NE(law.title.find(std::string(name) == "ppr_jerk" ? "6.2.2.1" : "5.4.2.1"), std::string::npos);
    EXPECT_EQ(law.certificates[0].status, "verified") << name << ": " << law.certificates[0].residual;
  }
}

TEST(ThesisCertificates, SaturationAndPoles) {
  Loaded l = example_plus("four_wheel_car", "controller:\n  switching: {type: saturation, eps: 0.1}\n"
                                            "  poles: [-1, -2, -3]\n");
  ControlLaw law = thesis_chain(l.input());
  EXPECT_EQ(law.certificates[0].status, "verified");
  // s0 = z1 + 11 z3 + 6 z4 + z2 ... from (lambda+1)(lambda+2)(lambda+3) = 6 + 11 l + 6 l^2 + l^3
  const ex s0 = flat(law, named(law, "s0"));
  expect_same(s0, 6 * named(law, "z1") + 11 * named(law, "z3") + 6 * named(law, "z4") + named(law, "z2"), "s0");
  bool has_sat = false;
  const ex u2 = flat(law, law.modes[0].inputs[1]);
  for (const_preorder_iterator it = u2.preorder_begin(); it != u2.preorder_end(); ++it)
    has_sat = has_sat || is_ex_the_function(*it, sat);
  EXPECT_TRUE(has_sat);
  // wrong pole count and super-twisting: not applicable, with the reason
  Loaded bad = example_plus("four_wheel_car", "controller:\n  poles: [-1, -2]\n");
  Applicability a = thesis_chain_applies(bad.input());
  EXPECT_FALSE(a.applies);
  EXPECT_NE(a.reason.find("degree 3"), std::string::npos) << a.reason;
  Loaded st = example_plus("four_wheel_car", "controller:\n  switching: {type: super-twisting}\n");
  EXPECT_FALSE(thesis_chain_applies(st.input()).applies);
  EXPECT_FALSE(thesis_extended_applies(st.input()).applies);
}

// ---------------------------------------------------------------- adaptive laws

TEST(ThesisChainLaws, FourWheelCar434) {
  // Derived by hand from the chained form z1' = v1, z2' = v2, z3' = z2 v1, z4' = z3 v1 with v1 = z3:
  // the chain z1 -> z3 -> z4 -> z2 -> v, F3 = z3' - z4 = z2 z3 - z4, F4 = z4' - z2 = z3^2 - z2,
  // s0 = (1 + d/dt)^3 z1 = z1 + 3 z3 + 3 z4 + z2, zeta' = k s0, F^' = c s + kF (F - F^).
  Loaded l = example("four_wheel_car");
  ControlLaw law = thesis_chain(l.input());
  const ex z1 = named(law, "z1"), z2 = named(law, "z2"), z3 = named(law, "z3"), z4 = named(law, "z4");
  const ex zeta = named(law, "zeta"), F3h = named(law, "F_z3_hat"), F4h = named(law, "F_z4_hat");
  const ex s0 = z1 + 3 * z3 + 3 * z4 + z2, s = s0 + zeta;
  expect_same(flat(law, named(law, "s")), s, "s");
  expect_same(rate_of(law, "zeta"), s0, "zeta'");
  expect_same(rate_of(law, "F_z3_hat"), 3 * s + (z2 * z3 - z4 - F3h), "F^3'");
  expect_same(rate_of(law, "F_z4_hat"), 3 * s + (z3 * z3 - z2 - F4h), "F^4'");
  const auto& v = law.modes[0].chained_inputs;
  expect_same(flat(law, v[0]), z3, "v1 = z3");
  const ex v0 = -(z3 + 3 * z4 + 3 * z2) - s0;
  expect_same(flat(law, v[1]), v0 - 3 * F3h - 3 * F4h - numeric(1, 2) * sgn(s), "v2 = v0 + v_s");
}

TEST(ThesisChainLaws, UnderwaterCase1_445) {
  // v1 = x2, v2 = x3, v3 = x5, v4 = v: x3' = x2 v1 = x2^2, x5' = x4 v1 = x4 x2 (the thesis prints x3 x2),
  // F3 = x2^2 - x4, F5 = x4 x2 - x6, sigma0 = (1 + d/dt)^5 x1.
  // Errata's consistent set: F~3' = -10 sigma - k1 F~3, F~5' = -5 sigma - k2 F~5, F^' = -F~'.
  Loaded l = example("underwater_vehicle");
  ControlLaw law = thesis_chain(l.input());
  EXPECT_NE(law.title.find("4.4.5"), std::string::npos);
  std::vector<ex> x;
  for (int i = 1; i <= 6; ++i) x.push_back(named(law, "z" + std::to_string(i)));
  const ex zeta = named(law, "zeta"), F3h = named(law, "F_z3_hat"), F5h = named(law, "F_z5_hat");
  const ex sigma0 = x[0] + 5 * x[1] + 10 * x[2] + 10 * x[3] + 5 * x[4] + x[5], sigma = sigma0 + zeta;
  const ex F3t = x[1] * x[1] - x[3] - F3h, F5t = x[3] * x[1] - x[5] - F5h;  // F~ = F - F^
  expect_same(-rate_of(law, "F_z3_hat"), -10 * sigma - F3t, "F~3'");
  expect_same(-rate_of(law, "F_z5_hat"), -5 * sigma - F5t, "F~5'");
  const auto& v = law.modes[0].chained_inputs;
  expect_same(flat(law, v[0]), x[1], "v1");
  expect_same(flat(law, v[1]), x[2], "v2");
  expect_same(flat(law, v[2]), x[4], "v3");
  // k > M: the switching gain defaults to 0.5 + M with the spec's bound M = 2
  const ex v0 = -(x[1] + 5 * x[2] + 10 * x[3] + 10 * x[4] + 5 * x[5]) - sigma0;
  expect_same(flat(law, v[3]), v0 - 10 * F3h - 5 * F5h - numeric(5, 2) * sgn(sigma), "v4");
  // the certificate carries Delta: V' = -eta sigma sgn(sigma) + sigma Delta - F~3^2 - F~5^2
  const Certificate& c = law.certificates[0];
  EXPECT_EQ(c.status, "verified");
  bool condition = false;
  for (const auto& k : c.checks) condition = condition || k.find("eta = 2.5 > M") != std::string::npos;
  EXPECT_TRUE(condition);
}

TEST(ThesisChainLaws, UnderwaterCase2_446) {
  // v_k = (next state) - x_k phi_k theta^_k; s' gets theta~1 x1 phi1 (1 + 10 x2 + 5 x4) (the x5 line of
  // (4.42)-(4.45) misprints x3 / x2), theta~2 5 x2 phi2, theta~3 10 x4 phi3, theta~4 x6 phi4;
  // theta~' = -b s - l theta~, theta^' = -theta~' with l = 1 and the spec's theta.
  Loaded l = example("underwater_vehicle_case2");
  ControlLaw law = thesis_chain(l.input());
  EXPECT_NE(law.title.find("4.4.6"), std::string::npos);
  std::vector<ex> x;
  for (int i = 1; i <= 6; ++i) x.push_back(named(law, "z" + std::to_string(i)));
  const ex t = law.time;
  const ex sigma = x[0] + 5 * x[1] + 10 * x[2] + 10 * x[3] + 5 * x[4] + x[5] + named(law, "zeta");
  const ex phi1 = numeric(1, 2) * sin(x[0]) + numeric(3, 10) * sin(2 * x[1]), phi2 = x[0] + t * x[2];
  const ex phi3 = numeric(1, 5) * cos(x[4]) + numeric(1, 2) * sin(x[3]), phi4 = x[4] + x[3] * x[4] + t * x[5];
  const ex th[4] = {-4, -2, 4, 3};
  const ex b[4] = {x[0] * phi1 * (1 + 10 * x[1] + 5 * x[3]), 5 * x[1] * phi2, 10 * x[3] * phi3, x[5] * phi4};
  for (int k = 0; k < 4; ++k) {
    const std::string name = "theta" + std::to_string(k + 1) + "_hat";
    expect_same(rate_of(law, name), b[k] * sigma + (th[k] - named(law, name)), name + "'");
  }
  const auto& v = law.modes[0].chained_inputs;
  expect_same(flat(law, v[0]), x[1] - x[0] * phi1 * named(law, "theta1_hat"), "v1");
  expect_same(flat(law, v[2]), x[4] - x[3] * phi3 * named(law, "theta3_hat"), "v3");
}

TEST(ThesisChainLaws, SecondOrder5332And5421) {
  // x = (y1, y1', y3, y3', y2, y2'), v1 = x3 = y3: x4' = x5 x3 = x5 + F, F = y2 y3 - y2, c = (1,5,10,10,5,1)
  Loaded l = example_plus("manipulator_3dof", "perturbations:\n  - {input: v1, regressor: 1, theta: 0.2}\n"
                                              "  - {input: v2, regressor: 1, theta: -0.1}\n");
  ControlLaw law = thesis_chain(l.input());
  const ex y1 = named(law, "z1"), y2 = named(law, "z2"), y3 = named(law, "z3");
  const ex y1d = named(law, "z1_dot"), y2d = named(law, "z2_dot"), y3d = named(law, "z3_dot");
  const ex s = y1 + 5 * y1d + 10 * y3 + 10 * y3d + 5 * y2 + y2d + named(law, "zeta");
  expect_same(rate_of(law, "F_z3_dot_hat"), 10 * s + (y2 * y3 - y2 - named(law, "F_z3_dot_hat")), "w^' (phi = 1)");
  // 5.4.2.1: d~1' = -5 s - 10 s x5 - k2 d~1, d~2' = -s - k3 d~2
  expect_same(rate_of(law, "theta1_hat"), (5 + 10 * y2) * s + (numeric(1, 5) - named(law, "theta1_hat")), "d^1'");
  expect_same(rate_of(law, "theta2_hat"), s + (numeric(-1, 10) - named(law, "theta2_hat")), "d^2'");
  expect_same(flat(law, law.modes[0].chained_inputs[0]), y3 - named(law, "theta1_hat"), "v1 = x3 - d^1");
}

TEST(ThesisChainLaws, ThirdOrder615And6221) {
  // x = (y1, y1', y1'', y3, y3', y3'', y2, y2', y2''), v1 = x4 = y3, F = x7 x4 - x7 at x6, c = (1+l)^8;
  // 6.1.5 uses -k sgn(s0) in v0, 6.2.2.1 -k s0; (6.28) dropped the y2 on d~1: d~1' = -28 s - 56 x7 s - k2 d~1
  for (bool perturbed : {false, true}) {
    Loaded l = perturbed ? example_plus("ppr_jerk", "perturbations:\n  - {input: v1, regressor: 1, theta: 0.3}\n")
                         : example("ppr_jerk");
    ControlLaw law = thesis_chain(l.input());
    const ex y2 = named(law, "z2"), y3 = named(law, "z3");
    const ex s0 = named(law, "z1") + 8 * named(law, "z1_dot") + 28 * named(law, "z1_ddot") + 56 * y3 +
                  70 * named(law, "z3_dot") + 56 * named(law, "z3_ddot") + 28 * y2 + 8 * named(law, "z2_dot") +
                  named(law, "z2_ddot");
    const ex s = s0 + named(law, "zeta");
    expect_same(rate_of(law, "F_z3_ddot_hat"), 56 * s + (y2 * y3 - y2 - named(law, "F_z3_ddot_hat")), "w^'");
    expect_same(rate_of(law, "zeta"), perturbed ? s0 : sgn(s0), "zeta' = k s0 or k sgn(s0)");
    if (perturbed)
      expect_same(rate_of(law, "theta1_hat"), (28 + 56 * y2) * s + (numeric(3, 10) - named(law, "theta1_hat")),
                  "d^1'");
  }
}

// ---------------------------------------------------------------- Method-1

TEST(ThesisExtended, HoppingRobotMatrices) {
  Loaded l = example("hopping_robot");
  std::vector<ExtendedMatrix> G = extended_matrices(l.input());
  ASSERT_GE(G.size(), 2u);
  // by hand: Y1 = (1, 0, -x2^2/(1+x2^2)), Y2 = (0, 1, 0), [f, g] = Dg f - Df g
  const symbol x2 = l.sys.state[1];
  const std::vector<ex> Y1 = {1, 0, -pow(x2, 2) / (1 + pow(x2, 2))}, Y2 = {0, 1, 0};
  auto bracket = [&](const std::vector<ex>& f, const std::vector<ex>& g) {
    std::vector<ex> r(3);
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        r[i] += g[i].diff(l.sys.state[j]) * f[j] - f[i].diff(l.sys.state[j]) * g[j];
    return r;
  };
  auto det = [](const std::vector<std::vector<ex>>& cols) {
    matrix M(3, 3);
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) M(i, j) = cols[j][i];
    return normal(M.determinant());
  };
  const std::vector<ex> B1 = bracket(Y1, Y2), B2 = bracket(Y2, B1);
  // the analysis' basis, used by the law: [Y1, Y2, [Y1,Y2]], singular at x2 = 0
  EXPECT_EQ(G[0].names, (std::vector<std::string>{"g1", "g2", "[g1,g2]"}));
  expect_same(G[0].det, det({Y1, Y2, B1}), "det G");
  EXPECT_FALSE(G[0].zeros.empty());
  // the thesis' G = [Y1, Y2, [Y2,[Y1,Y2]]] (4.12): det (2 - 6 x2^2)/(1 + x2^2)^3, zero at x2^2 = 1/3
  const ExtendedMatrix& thesis = G[1];
  EXPECT_EQ(thesis.names, (std::vector<std::string>{"g1", "g2", "[g2,[g1,g2]]"}));
  const ex d = det({Y1, Y2, B2});
  expect_same(d, (2 - 6 * pow(x2, 2)) / pow(1 + pow(x2, 2), 3), "hand derivation");
  expect_same(thesis.det, d, "det of the thesis' G");
  EXPECT_TRUE(thesis.det.subs(x2 == 1 / sqrt(ex(3))).evalf().is_zero());
  EXPECT_FALSE(thesis.det.subs(x2 == 0).is_zero());
  ASSERT_EQ(thesis.zeros.size(), 1u);
  ASSERT_TRUE(thesis.zeros[0].in_domain.has_value()) << "x2^2 = 1/3 meets |x2| < ...: decidable";
  EXPECT_TRUE(*thesis.zeros[0].in_domain);
  // the law says so
  ControlLaw law = thesis_extended(l.input());
  bool noted = false;
  for (const auto& n : law.notes) noted = noted || n.find("[g2,[g1,g2]]") != std::string::npos;
  EXPECT_TRUE(noted);
}

const char* kChainedN3 = "name: chained3\nstates: [x1, x2, x3]\ninputs: [u1, u2]\n"
                         "dynamics: {x1: u1, x2: u2, x3: x2*u1}\n";

TEST(ThesisExtended, NominalInputIsMinusGInverseX) {
  // 1.5: G = [g1, g2, [g1,g2]] = [(1,0,x2), (0,1,0), (0,0,-1)], w0 = -G^-1 x = -(x1, x2, x1 x2 - x3)
  Loaded l = from_text(kChainedN3);
  ControlLaw law = thesis_extended(l.input());
  const ex x1 = l.sys.state[0], x2 = l.sys.state[1], x3 = l.sys.state[2];
  exmap at_reset;  // S = 0 (R = -x), v^ = 0: w = w0
  for (int i = 0; i < 3; ++i) {
    at_reset[named(law, "R" + std::to_string(i + 1))] = -l.sys.state[i];
    at_reset[named(law, "v" + std::to_string(i + 1) + "_hat")] = 0;
  }
  const ex w3 = flat(law, named(law, "w3")).subs(at_reset);
  expect_same(flat(law, law.modes[0].inputs[0]).subs(at_reset), -x1, "u1 = w1");
  expect_same(flat(law, law.modes[0].inputs[1]).subs(at_reset), -x2, "u2 = w2");
  expect_same(w3, -(x1 * x2 - x3), "w3 (never applied)");
  // Z' = -G w0 = x, v^' = (v - v^) - S/gamma
  expect_same(rate_of(law, "R3"), x3, "R3'");
  expect_same(rate_of(law, "v3_hat"), -flat(law, named(law, "w3")) - named(law, "v3_hat") - flat(law, named(law, "S3")),
              "v^3'");
}

// ---------------------------------------------------------------- Brockett failures on the real plant

TEST(ThesisBrockett, ExtendedLeavesTheBracketDirection) {
  // 1.5: the plant receives only w1, w2; x1, x2 decay and x3 stops away from 0 (nominal: x3 -> 1 - 1/2)
  Loaded l = from_text(kChainedN3);
  ControlLaw law = thesis_extended(l.input());
  LawSimOptions o;
  o.t_final = 20;
  LawSimResult r = simulate_law(l.sys, nullptr, law, {1, 1, 1}, o);
  ASSERT_TRUE(r.finite);
  std::printf("Method-1, chained n = 3 from (1,1,1): x(20) = (%.4f, %.4f, %.4f)\n", r.final_state[0],
              r.final_state[1], r.final_state[2]);
  EXPECT_LT(std::fabs(r.final_state[0]), 1e-2);
  EXPECT_LT(std::fabs(r.final_state[1]), 1e-2);
  EXPECT_NEAR(r.final_state[2], 0.5, 0.05);
}

TEST(ThesisBrockett, ExtendedOnFourStatesMatchesTheHandSolution) {
  // n = 4: the bracket parts of v sit in rows 3, 4, so S1 = S2 = v^1 = v^2 = 0 and u = (-x1, -x2) exactly;
  // with x1 = a e^-t, x2 = b e^-t: x3 -> c - ab/2, x4 -> d - a(c - ab/2) - a^2 b/6
  // (errata's harness: (1, -2, 0.577, -0.5) -> (0, 0, 1.577, -1.744)); S3, S4 and v^ grow instead
  Loaded l = from_text("name: chained4\nstates: [x1, x2, x3, x4]\ninputs: [u1, u2]\n"
                       "dynamics: {x1: u1, x2: u2, x3: x2*u1, x4: x3*u1}\n");
  ControlLaw law = thesis_extended(l.input());
  const double a = 1, b = -2, c = 0.577, d = -0.5;
  LawSimOptions o;
  o.t_final = 20;
  LawSimResult r = simulate_law(l.sys, nullptr, law, {a, b, c, d}, o);
  ASSERT_TRUE(r.finite);
  EXPECT_NEAR(r.final_state[2], c - a * b / 2, 2e-3);
  EXPECT_NEAR(r.final_state[3], d - a * (c - a * b / 2) - a * a * b / 6, 2e-3);
  EXPECT_GT(std::fabs(r.final_monitors[2]), 1.0) << "S3 does not slide";
}

TEST(ThesisBrockett, ChainOnTheCarMatchesTheErrataHarness) {
  // errata: chained (1, 0.3, 0.5, 2.0), k = 1, switching 0.5, adaptation 1, 30 s -> (1.26, -7.51, 0.00, 2.08)
  Loaded l = example("four_wheel_car");
  ControlLaw law = thesis_chain(l.input());
  const double theta = std::atan(0.5), phi = std::atan(0.3 * std::pow(std::cos(theta), 3));  // l = 1
  LawSimOptions o;
  o.t_final = 30;
  LawSimResult r = simulate_law(l.sys, &*l.chained, law, {1, 2.0, theta, phi}, o);
  ASSERT_TRUE(r.finite);
  const auto& x = r.final_state;
  const double z2 = std::tan(x[3]) / std::pow(std::cos(x[2]), 3);
  EXPECT_NEAR(x[0], 1.26, 0.01);
  EXPECT_NEAR(z2, -7.51, 0.01);
  EXPECT_NEAR(std::tan(x[2]), 0.0, 0.01);
  EXPECT_NEAR(x[1], 2.08, 0.01);
}

TEST(ThesisBrockett, ChainKeepsTheCarsLastCoordinateGrowing) {
  // 1.4: v1 = z3 gives z4' = z3^2 >= 0: z4 = y never decreases, the car cannot reach the origin
  Loaded l = example("four_wheel_car");
  ControlLaw law = thesis_chain(l.input());
  LawSimOptions o;
  o.t_final = 20;
  o.log_every = 10;
  const double y0 = 0.5;
  LawSimResult r = simulate_law(l.sys, &*l.chained, law, {1, y0, 0.3, -0.2}, o);
  ASSERT_TRUE(r.finite);
  double y_prev = y0;
  for (const auto& x : r.trajectory) {
    EXPECT_GE(x[1], y_prev - 1e-9);
    y_prev = x[1];
  }
  std::printf("Method-2, car from (1, 0.5, 0.3, -0.2): y(20) = %.4f, |x(20)| = %.4f\n", r.final_state[1],
              r.final_norm);
  EXPECT_GE(r.final_state[1], y0);
  EXPECT_GT(r.final_norm, 0.4);
}

TEST(ThesisBrockett, ChainMakesTheUnderwaterVehiclesYPositive) {
  // 1.4 / errata: case 1 from the thesis' condition: z3' = z2 v1 = z2^2 >= 0 with z3(0) = y(0) = 0
  Loaded l = example("underwater_vehicle");
  ControlLaw law = thesis_chain(l.input());
  LawSimOptions o;
  o.t_final = 20;
  o.log_every = 10;
  std::vector<double> x0;
  for (const ex& e : l.sys.simulation->initial_conditions[0]) x0.push_back(ex_to<numeric>(e.evalf()).to_double());
  ASSERT_EQ(x0[1], 0.0);
  LawSimResult r = simulate_law(l.sys, &*l.chained, law, x0, o);
  // while the state stays where the chained form holds (cos theta, cos psi != 0)
  double y_prev = 0;
  size_t k = 0;
  for (; k < r.trajectory.size(); ++k) {
    const auto& x = r.trajectory[k];
    if (std::fabs(x[4]) >= M_PI / 2 || std::fabs(x[5]) >= M_PI / 2) break;
    EXPECT_GE(x[1], y_prev - 1e-9 * std::max(1.0, y_prev));  // relative: y grows large
    y_prev = x[1];
  }
  std::printf("Method-2, underwater case 1 (perturbed): in the domain until t = %.2f, y there = %.4g\n",
              k * o.log_every * o.dt, y_prev);
  EXPECT_GT(k, 0u);
  EXPECT_GT(y_prev, 1e-3);
}

}  // namespace
}  // namespace nhgen

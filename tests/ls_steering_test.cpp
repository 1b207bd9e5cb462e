// Repeated Lafferriere-Sussmann steering: the run-time planner against numbers
// derived by hand and in ../shared/docs/beyond-chained.md §1 (re-derived there
// symbolically and by RK4, tagged [verified]), the method's Hall fields against
// brackets computed by hand, and the generated controller against the
// reference simulation.
#include <gtest/gtest.h>
#include <fmt/format.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <memory>
#include <nlohmann/json.hpp>
#include <unistd.h>

#include "nhgen/ls_steering.hpp"
#include "sim/law_simulator.h"
#include "spec/spec_error.h"
#include "spec/spec_loader.h"
#include "synthesis/analysed_system.h"
#include "synthesis/method.h"
#include "test_support.h"

namespace nhgen {
namespace {

namespace fs = std::filesystem;
using Planner = LsSteering<8, 3, 16, 200, 512>;
using Fields = std::function<void(const double*, double*)>;

// A system given by hand: input fields G (n x m) and Hall fields B (n x s).
struct HandSystem {
  int n, m, r;
  std::vector<HallNode> hall;
  Fields G, B;
};

std::unique_ptr<Planner> planner(const HandSystem& h, int corrections, double max_amplitude = 100) {
  auto p = std::make_unique<Planner>();
  Planner::Config c;
  c.n = h.n;
  c.m = h.m;
  c.r = h.r;
  c.s = static_cast<int>(h.hall.size());
  c.hall = h.hall.data();
  c.max_amplitude = max_amplitude;
  c.plan_steps = 200;
  c.corrections = corrections;
  EXPECT_TRUE(p->configure(c));
  return p;
}

// Runs the planned segments on the system with 2000 RK4 steps per segment
// (independent of the planner's own 8-step model check).
void execute(const HandSystem& h, const Planner& p, std::vector<double>& x) {
  std::vector<double> g(h.n * h.m), k1(h.n), k2(h.n), k3(h.n), k4(h.n), y(h.n);
  for (int k = 0; k < p.segments(); ++k) {
    const auto sg = p.segment_data()[k];
    auto f = [&](const std::vector<double>& a, std::vector<double>& d) {
      h.G(a.data(), g.data());
      for (int i = 0; i < h.n; ++i) d[i] = sg.amplitude * g[i * h.m + sg.channel];
    };
    const int N = 2000;
    const double dt = 1.0 / N;
    for (int q = 0; q < N; ++q) {
      f(x, k1);
      for (int i = 0; i < h.n; ++i) y[i] = x[i] + 0.5 * dt * k1[i];
      f(y, k2);
      for (int i = 0; i < h.n; ++i) y[i] = x[i] + 0.5 * dt * k2[i];
      f(y, k3);
      for (int i = 0; i < h.n; ++i) y[i] = x[i] + dt * k3[i];
      f(y, k4);
      for (int i = 0; i < h.n; ++i) x[i] += dt / 6 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
    }
  }
}

double norm(const std::vector<double>& v) {
  double s = 0;
  for (double a : v) s += a * a;
  return std::sqrt(s);
}

const auto anywhere = [](const double*) { return true; };

// |x_k| over plan-and-execute cycles toward the origin
std::vector<double> cycles(const HandSystem& h, Planner& p, std::vector<double> x, int count) {
  std::vector<double> out, goal(h.n, 0.0);
  for (int k = 0; k < count; ++k) {
    p.plan(x.data(), goal.data(), h.B, h.G, anywhere);
    execute(h, p, x);
    out.push_back(norm(x));
  }
  return out;
}

const std::vector<HallNode> kStep2 = {{-1, -1, 0}, {-1, -1, 1}, {0, 1, -1}};
const std::vector<HallNode> kStep3 = {{-1, -1, 0}, {-1, -1, 1}, {0, 1, -1}, {0, 2, -1}, {1, 2, -1}};

// g1 = d1, g2 = d2 + x1 d3 + x1^2/2 d4 + x1 x2 d5: by hand [g1,g2] = (0,0,1,x1,x2),
// [g1,[g1,g2]] = d4, [g2,[g1,g2]] = d5; nilpotent of step 3.
HandSystem free_step3() {
  HandSystem h{5, 2, 3, kStep3, nullptr, nullptr};
  h.G = [](const double* x, double* G) {
    const double g[10] = {1, 0, 0, 1, 0, x[0], 0, 0.5 * x[0] * x[0], 0, x[0] * x[1]};
    std::copy(g, g + 10, G);
  };
  h.B = [](const double* x, double* B) {
    const double b[25] = {1, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, x[0], 1, 0, 0, 0, 0.5 * x[0] * x[0], x[0], 1, 0, 0, x[0] * x[1], x[1], 0, 1};
    std::copy(b, b + 25, B);
  };
  return h;
}

// unicycle: [g1,g2] = (sin th, -cos th, 0) by hand
HandSystem unicycle() {
  HandSystem h{3, 2, 2, kStep2, nullptr, nullptr};
  h.G = [](const double* x, double* G) {
    const double g[6] = {std::cos(x[2]), 0, std::sin(x[2]), 0, 0, 1};
    std::copy(g, g + 6, G);
  };
  h.B = [](const double* x, double* B) {
    const double b[9] = {std::cos(x[2]), 0, std::sin(x[2]), std::sin(x[2]), 0, -std::cos(x[2]), 0, 1, 0};
    std::copy(b, b + 9, B);
  };
  return h;
}

// car (x, y, phi, theta), l = 1: the note's B3 = (0,0,0,-sec^2 phi),
// B4 = sec^2 phi (-sin th, cos th, 0, 0), B5 = (0,0,0,-2 tan phi sec^2 phi)
HandSystem car() {
  HandSystem h{4, 2, 3, kStep3, nullptr, nullptr};
  h.G = [](const double* x, double* G) {
    const double g[8] = {std::cos(x[3]), 0, std::sin(x[3]), 0, 0, 1, std::tan(x[2]), 0};
    std::copy(g, g + 8, G);
  };
  h.B = [](const double* x, double* B) {
    const double s2 = 1 / (std::cos(x[2]) * std::cos(x[2]));
    const double b[20] = {std::cos(x[3]), 0, 0, -s2 * std::sin(x[3]), 0, std::sin(x[3]), 0, 0, s2 * std::cos(x[3]), 0,
                          0, 1, 0, 0, 0, std::tan(x[2]), 0, -s2, 0, -2 * std::tan(x[2]) * s2};
    std::copy(b, b + 20, B);
  };
  return h;
}

TEST(LsPlanner, ChenSeriesOfTheFreeStep3Plan) {
  // the note's test: (0.3,-0.2,0.1,0.4,-0.5) -> (-0.5,0.6,0.9,-0.3,0.2) has
  // second-kind coordinates h* = (-0.8, 0.8, 0.56, ...). For S = exp(c1 X1 + c2 X2
  // + c3 [X1,X2] + ...) the degree-2 words are X1X1: c1^2/2, X1X2: c3 + c1 c2/2,
  // X2X1: -c3 + c1 c2/2, with c3 = h3 - h1 h2/2 = 0.88 (the note's conversion).
  HandSystem h = free_step3();
  auto p = planner(h, 0);
  const std::vector<double> x0 = {0.3, -0.2, 0.1, 0.4, -0.5}, xf = {-0.5, 0.6, 0.9, -0.3, 0.2};
  ASSERT_TRUE(p->chen_of_extended_plan(x0.data(), xf.data(), h.B));
  const double* S = p->series();
  EXPECT_NEAR(S[1], -0.8, 1e-12);
  EXPECT_NEAR(S[2], 0.8, 1e-12);
  EXPECT_NEAR(S[3], 0.32, 1e-10);   // X1X1
  EXPECT_NEAR(S[4], 0.56, 1e-10);   // X1X2 = h3
  EXPECT_NEAR(S[5], -1.2, 1e-10);   // X2X1
  EXPECT_NEAR(S[6], 0.32, 1e-10);   // X2X2
}

TEST(LsPlanner, ExactOnANilpotentSystemInOnePlan) {
  HandSystem h = free_step3();
  auto p = planner(h, 0);
  std::vector<double> x = {0.3, -0.2, 0.1, 0.4, -0.5};
  const std::vector<double> xf = {-0.5, 0.6, 0.9, -0.3, 0.2};
  p->plan(x.data(), xf.data(), h.B, h.G, anywhere);
  ASSERT_EQ(p->status(), Planner::kPlanned);
  EXPECT_EQ(p->lambda(), 1.0);
  // N(generator) = 1, N([a,b]) = 2(N(a) + N(b)): 4 + 10 + 10 + 2 segments at most
  EXPECT_LE(p->segments(), 26);
  execute(h, *p, x);
  for (int i = 0; i < 5; ++i) EXPECT_NEAR(x[i], xf[i], 1e-10) << i;
}

TEST(LsPlanner, UnicyclePlainIterationsMatchTheNote) {
  HandSystem h = unicycle();
  auto p = planner(h, 0);
  // from (0, 0.5, 0): h* = (0,0,0.5), one K(alpha, alpha), alpha = sqrt(0.5); the
  // first cycle ends at (alpha (1 - cos alpha), 0.5 - alpha sin alpha, 0) (by hand)
  std::vector<double> x = {0, 0.5, 0}, goal = {0, 0, 0};
  p->plan(x.data(), goal.data(), h.B, h.G, anywhere);
  ASSERT_EQ(p->segments(), 4);
  execute(h, *p, x);
  const double a = std::sqrt(0.5);
  EXPECT_NEAR(x[0], a * (1 - std::cos(a)), 1e-9);
  EXPECT_NEAR(x[1], 0.5 - a * std::sin(a), 1e-9);
  EXPECT_NEAR(x[2], 0, 1e-12);
  // the note's |x_k|: 1.74e-1 -> 4.09e-3 -> 2.28e-6 -> 7.1e-13
  std::vector<double> n = cycles(h, *p, {0, 0.5, 0}, 4);
  EXPECT_NEAR(n[0], 1.74e-1, 0.005e-1);
  EXPECT_NEAR(n[1], 4.09e-3, 0.005e-3);
  EXPECT_NEAR(n[2], 2.28e-6, 0.005e-6);
  EXPECT_LT(n[3], 1e-11);
}

TEST(LsPlanner, CarPlainIterationsMatchTheNote) {
  HandSystem h = car();
  auto p = planner(h, 0);
  // the note: from (0, 0.3, 0, 0), 9.94e-2 -> 2.75e-3 -> 1.09e-5 -> 1.2e-9
  std::vector<double> n = cycles(h, *p, {0, 0.3, 0, 0}, 4);
  EXPECT_NEAR(n[0], 9.94e-2, 0.005e-2);
  EXPECT_NEAR(n[1], 2.75e-3, 0.005e-3);
  EXPECT_NEAR(n[2], 1.09e-5, 0.005e-5);
  EXPECT_NEAR(n[3], 1.2e-9, 0.05e-9);
}

TEST(LsPlanner, DampingBringsTheCarInFromFarOut) {
  // the note: from (2, 2, 0.5, 1) plain LS diverges and damped LS (a_max = 0.8)
  // converges in 9 iterations
  HandSystem h = car();
  auto p = planner(h, 0, 0.8);
  std::vector<double> n = cycles(h, *p, {2, 2, 0.5, 1}, 10);
  EXPECT_LT(n.back(), 1e-8);
  for (size_t k = 1; k < n.size(); ++k)
    if (n[k - 1] > 1e-10) EXPECT_LT(n[k], n[k - 1]) << k;  // every accepted plan ends closer on the model
}

TEST(LsPlanner, CorrectionsOnTheModelSpeedUpANonNilpotentSystem) {
  // re-aiming at the model's miss: the first unicycle cycle lands far closer
  HandSystem h = unicycle();
  auto plain = planner(h, 0), corrected = planner(h, 4);
  const double n0 = cycles(h, *plain, {0.3, 0.4, 0.5}, 1)[0];
  const double n1 = cycles(h, *corrected, {0.3, 0.4, 0.5}, 1)[0];
  EXPECT_LT(n1, 0.01 * n0) << n0 << " " << n1;
}

TEST(LsPlanner, NoPlanWhereTheFieldsLoseRankAndAtTheGoal) {
  // step-2 fields of the hopping robot at x2 = 0: [g1,g2] = 0 there, so the
  // straight-line plan has no solution; at the goal there is nothing to do
  HandSystem h{3, 2, 2, kStep2, nullptr, nullptr};
  h.G = [](const double* x, double* G) {
    const double q = x[1] * x[1];
    const double g[6] = {1, 0, 0, 1, -q / (1 + q), 0};
    std::copy(g, g + 6, G);
  };
  h.B = [](const double* x, double* B) {
    const double y = x[1], q = y * y, d = 1 + q;
    const double b[9] = {1, 0, 0, 0, 1, 0, -q / d, 0, 2 * y / (d * d)};
    std::copy(b, b + 9, B);
  };
  auto p = planner(h, 0);
  std::vector<double> x = {0, 0, 0.5}, goal = {0, 0, 0};
  p->plan(x.data(), goal.data(), h.B, h.G, anywhere);
  EXPECT_EQ(p->status(), Planner::kNoPlan);
  double u[2] = {1, 1};
  p->step(x.data(), goal.data(), u, h.B, h.G, anywhere);
  EXPECT_EQ(u[0], 0.0);
  EXPECT_EQ(u[1], 0.0);
  p->plan(goal.data(), goal.data(), h.B, h.G, anywhere);
  EXPECT_EQ(p->status(), Planner::kAtGoal);
}

TEST(LsPlanner, RefusesSizesPastItsCapacity) {
  LsSteering<3, 2, 5, 15, 26> small;
  LsSteering<3, 2, 5, 15, 26>::Config c;
  c.n = 3;
  c.m = 2;
  c.r = 4;  // 31 words > 15
  c.s = 5;
  c.hall = kStep3.data();
  EXPECT_FALSE(small.configure(c));
  c.r = 3;
  EXPECT_TRUE(small.configure(c));
}

// ---------------------------------------------------------------- synthesis

TEST(LsSteering, HoppingRobotPlansWithTheDepth3FieldsDerivedByHand) {
  AnalysedSystem a = analyse_system(test::example("hopping_robot"));
  SynthesisInput in{a.sys, a.larc, nullptr, effective_controller(a, "")};
  EXPECT_EQ(default_method(in), "ls-steering");
  ControlLaw law = synthesize_law(a, "");
  ASSERT_TRUE(law.steering);
  const SteeringPlanner& p = *law.steering;
  // the generic basis {g1, g2, [g1,g2]} is singular at x2 = 0, where the origin
  // lies; [g2,[g1,g2]] restores it: length 3
  EXPECT_EQ(p.step, 3);
  ASSERT_EQ(p.hall.size(), 5u);
  EXPECT_EQ(p.hall[2].name, "[g1,g2]");
  // by hand: g1 = (1, 0, -x2^2/(1+x2^2)), g2 = (0, 1, 0);
  // [g1,g2] = -Dg1 g2 = (0, 0, 2 x2/(1+x2^2)^2), [g1,[g1,g2]] = 0,
  // [g2,[g1,g2]] = d/dx2 [g1,g2] = (0, 0, (2 - 6 x2^2)/(1+x2^2)^3)
  const GiNaC::symbol x2 = a.sys.state[1];
  auto value = [&](const GiNaC::ex& e, double v) {
    return GiNaC::ex_to<GiNaC::numeric>(GiNaC::evalf(e.subs(x2 == v))).to_double();
  };
  for (double v : {-1.3, 0.0, 0.4, 2.0}) {
    const double d = 1 + v * v;
    EXPECT_NEAR(value(p.fields[2][2], v), 2 * v / (d * d), 1e-14) << v;
    EXPECT_NEAR(value(p.fields[3][2], v), 0, 1e-14) << v;
    EXPECT_NEAR(value(p.fields[4][2], v), (2 - 6 * v * v) / (d * d * d), 1e-14) << v;
    EXPECT_NEAR(value(p.fields[0][2], v), -v * v / d, 1e-14) << v;
  }
  ASSERT_EQ(law.certificates.size(), 1u);
  EXPECT_EQ(law.certificates[0].status, "not-claimed");  // no Lyapunov function: said so
}

TEST(LsSteering, ReferenceSimulationConvergesThroughTheSingularLine) {
  AnalysedSystem a = analyse_system(test::example("hopping_robot"));
  ControlLaw law = synthesize_law(a, "");
  LawSimOptions o;
  o.t_final = 12;
  // x2 = 0 at the start: only [g2,[g1,g2]] moves x3 there
  LawSimResult r = simulate_law(a.sys, nullptr, law, {0, 0, -0.8}, o);
  EXPECT_TRUE(r.finite);
  EXPECT_LT(r.final_norm, 1e-8);
  EXPECT_LE(r.max_abs_input, 10 + 1e-9);  // the default max_input
}

TEST(LsSteering, FireTruckFromTheThesisStartStaysInItsChart) {
  // near x4 = -pi/2 tan and sec blow up: the model check must step with the
  // field's size to see a plan leave the domain (with 8 fixed steps per
  // segment the truck left the chart at t = 2.84 s)
  AnalysedSystem a = analyse_system(test::example("fire_truck"));
  ControlLaw law = synthesize_law(a, "ls-steering");
  LawSimOptions o;
  o.t_final = 10;
  LawSimResult r = simulate_law(a.sys, a.chained ? &*a.chained : nullptr, law, {0.9, -0.7, 0.8, -0.6, 0.5, -0.4}, o);
  EXPECT_TRUE(r.finite);
  EXPECT_DOUBLE_EQ(r.t_end, 10);
  EXPECT_LT(r.final_norm, 1e-2);
}

TEST(LsSteering, BrockettWithThreeInputsIsStep2) {
  AnalysedSystem a = analyse_system(test::example("brockett_3"));
  ControlLaw law = synthesize_law(a, "");
  ASSERT_TRUE(law.steering);
  EXPECT_EQ(law.steering->step, 2);
  EXPECT_EQ(law.steering->hall.size(), 6u);  // three inputs and their three brackets
  LawSimOptions o;
  o.t_final = 3;
  LawSimResult r = simulate_law(a.sys, nullptr, law, {0.5, -0.3, 0.2, 0.4, -0.5, 0.3}, o);
  EXPECT_LT(r.final_norm, 1e-8);  // nilpotent of step 2: exact plans
}

TEST(LsSteering, SteersToTheSpecsTarget) {
  // simulation.target (1, 0.5, 0.3): the default is ls-steering, and the
  // reference simulation measures every norm from the target
  AnalysedSystem a = analyse_system(test::source_path("tests/specs/unicycle_target.yaml"));
  ControlLaw law = synthesize_law(a, "");
  ASSERT_EQ(law.method, "ls-steering");
  ASSERT_TRUE(law.steering);
  EXPECT_EQ(law.steering->goal, (std::vector<double>{1, 0.5, 0.3}));
  LawSimOptions o;
  o.t_final = 5;
  LawSimResult r = simulate_law(a.sys, nullptr, law, {0, 0, 0}, o);
  EXPECT_LT(r.final_norm, 1e-9);
  EXPECT_NEAR(r.final_state[0], 1, 1e-9);
  EXPECT_NEAR(r.final_state[1], 0.5, 1e-9);
  EXPECT_NEAR(r.final_state[2], 0.3, 1e-9);
  EXPECT_NEAR(r.norm_history[0], std::sqrt(1 + 0.25 + 0.09), 1e-12);  // |x0 - target|
}

TEST(LsSteering, MethodsForTheOriginOnlyRefuseATargetAtItsKey) {
  // the car has a chained form: with a target its default stays the
  // sigma-process (re-centred at the target), and the thesis' Method-2 (which
  // steers to the origin only) is refused
  Spec sys = load_system(test::example("four_wheel_car"));
  ASSERT_TRUE(sys.simulation);
  AnalysedSystem a = analyse_system(test::example("four_wheel_car"));
  a.sys.simulation->target = {GiNaC::ex(1), GiNaC::ex(0), GiNaC::ex(0), GiNaC::ex(0)};
  a.sys.simulation->target_where = {a.sys.source_file, 7, 3};
  EXPECT_EQ(synthesize_law(a, "").method, "sigma-process");
  try {
    synthesize_law(a, "thesis-chain");
    ADD_FAILURE() << "a target was accepted by the thesis' Method-2";
  } catch (const SpecError& e) {
    EXPECT_EQ(e.key(), "simulation.target");
    EXPECT_EQ(e.where().line, 7);
    EXPECT_NE(e.message().find("origin only"), std::string::npos) << e.message();
  }
}

SynthesisInput input(const AnalysedSystem& a, ControllerSpec c) { return {a.sys, a.larc, nullptr, std::move(c)}; }

TEST(LsSteering, RefusalsSayWhy) {
  AnalysedSystem hop = analyse_system(test::example("hopping_robot"));
  ControllerSpec c;
  c.robust = "ism";
  c.robust_given = true;
  c.where = {hop.sys.source_file, 1, 1};
  EXPECT_THROW(synthesize(input(hop, c), "ls-steering"), SpecError);
  c = ControllerSpec{};
  c.gains["corrections"] = -1;
  EXPECT_THROW(synthesize(input(hop, c), "ls-steering"), SpecError);
  c.gains = {{"max_input", 0}};
  EXPECT_THROW(synthesize(input(hop, c), "ls-steering"), SpecError);
  c.gains = {{"no_such_gain", 1}};
  EXPECT_THROW(synthesize(input(hop, c), "ls-steering"), SpecError);
  // the surface vessel: second order, with drift
  AnalysedSystem sv = analyse_system(test::example("surface_vessel"));
  Applicability ap = find_method("ls-steering")->applies(input(sv, ControllerSpec{}));
  EXPECT_FALSE(ap.applies);
  EXPECT_NE(ap.reason.find("first-order"), std::string::npos) << ap.reason;
}

// ---------------------------------------------------------------- generated code

TEST(LsSteeringRun, GeneratedControllerAgreesWithTheReference) {
  for (const std::string spec : {test::example("brockett_3"), test::example("hopping_robot"),
                                 test::source_path("tests/specs/unicycle_target.yaml")}) {
    const std::string name = fs::path(spec).stem().string();
    const fs::path out = fs::temp_directory_path() / fmt::format("nhgen_ls_test_{}_{}", name, ::getpid());
    fs::remove_all(out);
    auto r = test::run_nhgen(fmt::format("run {} --out {} --quiet", spec, out.string()));
    ASSERT_EQ(r.status, 0) << r.err;
    std::ifstream in(out / "summary.json");
    nlohmann::json s = nlohmann::json::parse(in);
    EXPECT_EQ(s["method"], "ls-steering");
    AnalysedSystem a = analyse_system(spec);
    EXPECT_EQ(s["target"].get<std::vector<double>>(), a.sys.target()) << name;
    ControlLaw law = synthesize_law(a, "");
    LawSimOptions o;
    o.t_final = a.sys.simulation->t_final;
    const auto& ics = a.sys.simulation->initial_conditions;
    ASSERT_EQ(s["runs"].size(), ics.size());
    for (size_t k = 0; k < ics.size(); ++k) {
      std::vector<double> x0;
      for (const auto& e : ics[k]) x0.push_back(GiNaC::ex_to<GiNaC::numeric>(GiNaC::evalf(e)).to_double());
      LawSimResult ref = simulate_law(a.sys, nullptr, law, x0, o);
      const auto& run = s["runs"][k];
      EXPECT_TRUE(run["converged"].get<bool>()) << name << " run " << k;
      EXPECT_LT(ref.final_norm, a.sys.simulation->success_radius) << name << " run " << k;
      // same planner, fields from emitted code vs from the expressions: the
      // same segments up to rounding, so the same trajectory
      EXPECT_NEAR(run["settling_time"].get<double>(), ref.settling_time(a.sys.simulation->success_radius, o.dt), 2e-3)
          << name << " run " << k;
      EXPECT_NEAR(run["control_effort"].get<double>(), ref.control_effort, 1e-6 * ref.control_effort) << name << " " << k;
      EXPECT_NEAR(run["max_abs_input"].get<double>(), ref.max_abs_input, 1e-6 * ref.max_abs_input) << name << " " << k;
    }
    fs::remove_all(out);
  }
}

TEST(LsSteeringRun, RobustIsmIsRefusedWithItsKey) {
  const fs::path dir = fs::temp_directory_path() / fmt::format("nhgen_ls_ism_{}", ::getpid());
  fs::create_directories(dir);
  std::ifstream in(test::example("brockett_3"));
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  text += "controller:\n  method: ls-steering\n  robust: ism\n";
  { std::ofstream(dir / "b.yaml") << text; }
  auto r = test::run_nhgen(fmt::format("run {} --out {}", (dir / "b.yaml").string(), (dir / "out").string()));
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("controller.robust"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "out" / "summary.json"));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace nhgen

// Chained-form laws steered to simulation.target (synthesis/chained_coordinates.h,
// recentre_at_target): the group translation of the chained coordinates.
// Checked independently of the construction: the re-centred coordinates vanish
// at the target (exactly), and their time derivatives along the plant's own
// fields, by central differences, are the chained form's (z~1' = v1,
// z~2' = v2, z~3' = z~2 v1, z~4' = z~3 v1, with v = v(x, u) of the chained
// form) at random states and inputs; the closed loop ends at the target.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>

#include "sim/law_simulator.h"
#include "spec/spec_error.h"
#include "synthesis/analysed_system.h"
#include "synthesis/method.h"
#include "test_support.h"

using namespace GiNaC;

namespace nhgen {
namespace {

const char* kCar =
    "name: car_target\nstates: [x, y, theta, phi]\ninputs: [u1, u2]\nparameters: {l: 1.2}\n"
    "dynamics: {x: cos(theta)*u1, y: sin(theta)*u1, theta: tan(phi)/l*u1, phi: u2}\n"
    "domain: {theta: [-1.5, 1.5], phi: [-1.5, 1.5]}\n"
    "chained_form: {generator: x, chains: [y]}\n"
    "simulation: {t_final: 20, target: {x: 2, y: 1, theta: 0.4, phi: 0.2}, "
    "initial_conditions: [[0, 0, 0, 0]]}\n";

double value(const ex& e, const exmap& at) { return ex_to<numeric>(evalf(e.subs(at))).to_double(); }

TEST(ChainedTarget, RecentredCoordinatesVanishAtTheTargetAndKeepTheChainedForm) {
  AnalysedSystem a = test::analyse_text(kCar, "car_target.yaml");
  ControlLaw law = synthesize_law(a, "");
  ASSERT_EQ(law.method, "sigma-process");
  std::vector<ex> z;  // z~ in the state
  for (const auto& d : law.common)
    if (d.meaning == "chained coordinate") z.push_back(d.value);
  ASSERT_EQ(z.size(), 4u);
  exmap params = a.sys.parameter_values(), at = params;
  for (size_t i = 0; i < 4; ++i) at[a.sys.state[i]] = a.sys.simulation->target[i];
  for (size_t i = 0; i < 4; ++i) EXPECT_TRUE(normal(z[i].subs(at)).is_zero()) << "z~" << i + 1 << " at the target";

  std::mt19937 rng(5);
  std::uniform_real_distribution<double> box(-1.0, 1.0);
  for (int sample = 0; sample < 20; ++sample) {
    const double x[4] = {2 * box(rng), 2 * box(rng), 1.2 * box(rng), 1.2 * box(rng)};
    const double u[2] = {2 * box(rng), 2 * box(rng)};
    exmap pt = params;
    for (size_t i = 0; i < 4; ++i) pt[a.sys.state[i]] = x[i];
    for (size_t j = 0; j < 2; ++j) pt[a.sys.inputs[j]] = u[j];
    // the plant's velocity at x for u
    double xdot[4];
    for (size_t i = 0; i < 4; ++i) {
      ex f = 0;
      for (size_t j = 0; j < 2; ++j) f += a.sys.input_fields[j][i] * a.sys.inputs[j];
      xdot[i] = value(f, pt);
    }
    // d/dt z~_i by central differences along x + h xdot
    auto zdot = [&](size_t i) {
      const double h = 1e-6;
      exmap p1 = params, p2 = params;
      for (size_t k = 0; k < 4; ++k) {
        p1[a.sys.state[k]] = x[k] + h * xdot[k];
        p2[a.sys.state[k]] = x[k] - h * xdot[k];
      }
      return (value(z[i], p1) - value(z[i], p2)) / (2 * h);
    };
    const double v1 = value(a.chained->inputs[0], pt), v2 = value(a.chained->inputs[1], pt);
    const double zt2 = value(z[1], pt), zt3 = value(z[2], pt);
    const double want[4] = {v1, v2, zt2 * v1, zt3 * v1};
    for (size_t i = 0; i < 4; ++i)
      EXPECT_NEAR(zdot(i), want[i], 1e-5 * (1 + std::fabs(want[i]))) << "z~" << i + 1 << "' at sample " << sample;
  }
}

TEST(ChainedTarget, TheSigmaProcessEndsAtTheTarget) {
  AnalysedSystem a = test::analyse_text(kCar, "car_target.yaml");
  ControlLaw law = synthesize_law(a, "");
  LawSimOptions o;
  for (const std::vector<double>& x0 : {std::vector<double>{0, 0, 0, 0}, std::vector<double>{1, -2, 0.5, -0.7}}) {
    LawSimResult r = simulate_law(a.sys, &*a.chained, law, x0, o);
    EXPECT_TRUE(r.finite);
    EXPECT_LT(r.final_norm, a.sys.simulation->success_radius);
    EXPECT_NEAR(r.final_state[0], 2, 1e-2);
    EXPECT_NEAR(r.final_state[1], 1, 1e-2);
    EXPECT_NEAR(r.final_state[2], 0.4, 1e-2);
    EXPECT_NEAR(r.final_state[3], 0.2, 1e-2);
  }
  bool said = false;
  for (const auto& n : law.notes) said = said || n.find("re-centred at simulation.target") != std::string::npos;
  EXPECT_TRUE(said);
}

// Without a domain the car's chained form applies wherever it exists; a target
// at theta = pi/2 (cos(theta) = 0, a pole of z = Phi(x)) has no chart, and the
// chained-form law says so at simulation.target.
TEST(ChainedTarget, ATargetOnTheSingularSetIsRefused) {
  std::string text = kCar;
  text.replace(text.find("domain:"), text.find("chained_form:") - text.find("domain:"), "");
  text.replace(text.find("theta: 0.4"), 10, "theta: 1.5707963267948966");
  AnalysedSystem a = test::analyse_text(text, "car_target.yaml");
  try {
    synthesize_law(a, "sigma-process");
    ADD_FAILURE() << "a target on the singular set was accepted";
  } catch (const SpecError& e) {
    EXPECT_EQ(e.key(), "simulation.target");
    EXPECT_NE(e.message().find("singular set (cos(theta) = 0"), std::string::npos) << e.message();
  }
  // nor is a chained-form law the default there; ls-steering, which needs no
  // chart, needs a proved LARC, which this domain-less car does not have: refused
  EXPECT_THROW(synthesize_law(a, ""), SpecError);
}

}  // namespace
}  // namespace nhgen

// Tracking (reference.outputs; synthesis/chained_tracking.h) against a
// closed-form solution derived here: on the chain x1' = u1, x2' = u2,
// x3' = x2 u1, x4' = x3 u1 (its own chained form) with the reference
// x1d = t + 0.3 (1 - cos t) (so v1d = 1 + 0.3 sin t > 0), x4d = 0, and a start
// with e1 = 0, the law keeps e1 = 0 and the errors obey, in tau = x1d(t),
// e4''' + 3 e4'' + 3 e4' + e4 = 0 (the default poles, (s + 1)^3), with e3 = e4'
// and e2 = e4'': e4 = (A + B tau + C tau^2) e^-tau, A = e4(0), B = e3(0) + A,
// C = (e2(0) + 2B - A) / 2. The digital controller holds u for dt, so the two
// agree to O(dt).
#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "sim/law_simulator.h"
#include "spec/spec_error.h"
#include "synthesis/analysed_system.h"
#include "synthesis/method.h"
#include "test_support.h"

namespace nhgen {
namespace {

std::string chain4(const std::string& x1d, const std::string& x4d) {
  return "name: chain4\nstates: [x1, x2, x3, x4]\ninputs: [u1, u2]\n"
         "dynamics: {x1: u1, x2: u2, x3: x2*u1, x4: x3*u1}\n"
         "chained_form: {generator: x1, chains: [x4]}\n"
         "reference:\n  outputs: {x1: \"" + x1d + "\", x4: \"" + x4d + "\"}\n"
         "simulation: {t_final: 12, initial_conditions: [[0, 0.5, 0.5, 0.5]]}\n";
}

TEST(Tracking, ChainErrorsFollowTheClosedFormInTheReferencesClock) {
  AnalysedSystem a = test::analyse_text(chain4("t + 0.3*(1 - cos(t))", "0"));
  ControlLaw law = synthesize_law(a, "");
  ASSERT_EQ(law.method, "chained-tracking");
  ASSERT_TRUE(law.reference);
  // x_d(0) = (0, 0, 0, 0): z_d = (x1d, x4d''/v1d..., ) all zero at t = 0 for x4d = 0
  for (double v : law.reference->initial_state) EXPECT_NEAR(v, 0.0, 1e-12);
  EXPECT_NEAR(law.reference->min_generator_speed, 0.7, 1e-3);  // min of 1 + 0.3 sin t
  ASSERT_EQ(law.certificates.size(), 1u);
  EXPECT_EQ(law.certificates[0].status, "verified") << law.certificates[0].residual;
  const double A = 0.5, B = 0.5 + A, C = (0.5 + 2 * B - A) / 2;
  for (double T : {2.0, 5.0, 10.0}) {
    LawSimOptions o;
    o.t_final = T;
    LawSimResult r = simulate_law(a.sys, &*a.chained, law, {0, 0.5, 0.5, 0.5}, o);
    const double tau = T + 0.3 * (1 - std::cos(T));
    const double e4 = (A + B * tau + C * tau * tau) * std::exp(-tau);
    const double e3 = (B - A + (2 * C - B) * tau - C * tau * tau) * std::exp(-tau);
    const double e2 = (2 * C - 2 * B + A + (B - 4 * C) * tau + C * tau * tau) * std::exp(-tau);
    // e1 stays 0 up to the hold: u1 = v1d(t_k) - k1 e1 is held while x1d moves on (O(dt |v1d'|))
    EXPECT_NEAR(r.final_state[0], tau, 2e-4) << "e1 at " << T;
    EXPECT_NEAR(r.final_state[1], e2, 2e-3) << "e2 at " << T;
    EXPECT_NEAR(r.final_state[2], e3, 2e-3) << "e3 at " << T;
    EXPECT_NEAR(r.final_state[3], e4, 2e-3) << "e4 at " << T;
    EXPECT_NEAR(r.final_reference[0], tau, 1e-9);  // x_d(T) = (x1d(T), 0, 0, 0)
    EXPECT_NEAR(r.final_norm, std::sqrt(e2 * e2 + e3 * e3 + e4 * e4), 3e-3);
  }
}

// x1d = sin t: the generator's velocity vanishes at pi/2 (inside t_final = 12),
// so the reference is not admissible; refused at the generator's output.
TEST(Tracking, AReferenceWhoseGeneratorStopsIsRefused) {
  AnalysedSystem a = test::analyse_text(chain4("sin(t)", "0"));
  try {
    synthesize_law(a, "");
    ADD_FAILURE() << "a reference with v1d = 0 was accepted";
  } catch (const SpecError& e) {
    EXPECT_EQ(e.key(), "reference.outputs.x1");
    EXPECT_NE(e.message().find("not admissible"), std::string::npos) << e.message();
    // near t = pi/2 (4000 samples over 12 s: within 3e-3 of it)
    EXPECT_NE(e.message().find("near t = 1.5"), std::string::npos) << e.message();
  }
}

TEST(Tracking, OnlyTheTrackingLawTakesAReference) {
  AnalysedSystem a = test::analyse_text(chain4("t", "0.1*sin(t)"));
  EXPECT_TRUE(find_method("chained-tracking")->tracking);
  EXPECT_FALSE(find_method("sigma-process")->tracking);
  try {
    synthesize_law(a, "sigma-process");
    ADD_FAILURE() << "the sigma-process accepted a reference";
  } catch (const SpecError& e) {
    EXPECT_EQ(e.key(), "reference");
  }
  // a state that is not a flat output
  std::string bad = chain4("t", "0");
  bad.replace(bad.find("x4: \"0\""), 7, "x3: \"0\"");
  AnalysedSystem b = test::analyse_text(bad);
  EXPECT_THROW(synthesize_law(b, ""), SpecError);
}

// The car following a sine, l = 1: it converges onto the reference from two
// starts, and the reference state is the flat parametrization's
// (theta_d = atan(y_d'), phi_d = atan(l cos^3(theta_d) y_d'') for x_d = t).
TEST(Tracking, TheCarFollowsASineFromTwoStarts) {
  AnalysedSystem a = analyse_system(test::source_path("tests/specs/car_tracking.yaml"));
  ControlLaw law = synthesize_law(a, "");
  ASSERT_EQ(law.method, "chained-tracking");
  LawSimOptions o;
  o.t_final = a.sys.simulation->t_final;
  for (const auto& ic : a.sys.simulation->initial_conditions) {
    std::vector<double> x0;
    for (const auto& e : ic) x0.push_back(GiNaC::ex_to<GiNaC::numeric>(GiNaC::evalf(e)).to_double());
    LawSimResult r = simulate_law(a.sys, &*a.chained, law, x0, o);
    EXPECT_LT(r.final_norm, a.sys.simulation->success_radius);
    const double T = o.t_final, yd1 = 0.25 * std::cos(0.5 * T), yd2 = -0.125 * std::sin(0.5 * T);
    const double th = std::atan(yd1);
    EXPECT_NEAR(r.final_reference[0], T, 1e-8);
    EXPECT_NEAR(r.final_reference[1], 0.5 * std::sin(0.5 * T), 1e-8);
    EXPECT_NEAR(r.final_reference[2], th, 1e-8);
    EXPECT_NEAR(r.final_reference[3], std::atan(std::pow(std::cos(th), 3) * yd2), 1e-8);
  }
}

// Waypoints (beyond-chained note §3.5, tagged [verified] there): the car (l = 1)
// through (0, 0), (2, 1), (4, 0), (6, 1), (8, 0) at x' = 1, quintic Hermite
// pieces with Catmull-Rom slopes. The note's numbers: max|theta_d| = 0.753,
// max|phi_d| = 0.889 rad (theta_d = atan y', phi_d = atan(cos^3 theta_d y''));
// from (x, y, theta, phi) = (0, 0.3, 0.2, 0) with k1 = 1, (s + 1)^3:
// max|e| = 0.43, 0.15, 3.9e-2, 8.8e-3 at 1, 4, 6, 7.9 s, max|u1| = 1.45,
// max|u2| = 7.5.
TEST(Tracking, WaypointsReproduceTheNotesCar) {
  const std::string spec =
      "name: car_wp\nstates: [x, y, theta, phi]\ninputs: [u1, u2]\nparameters: {l: 1}\n"
      "dynamics: {x: cos(theta)*u1, y: sin(theta)*u1, theta: tan(phi)/l*u1, phi: u2}\n"
      "domain: {theta: [-1.5, 1.5], phi: [-1.5, 1.5]}\nchained_form: {generator: x, chains: [y]}\n"
      "reference:\n  waypoints: {x: [0, 2, 4, 6, 8], y: [0, 1, 0, 1, 0]}\n  speed: 1\n"
      "simulation: {t_final: 8}\n";
  AnalysedSystem a = test::analyse_text(spec);
  ControlLaw law = synthesize_law(a, "");
  ASSERT_EQ(law.method, "chained-tracking");
  GiNaC::ex z2d, z3d;
  for (const auto& d : law.common) {
    if (d.symbol.get_name() == "z2_d") z2d = d.value;
    if (d.symbol.get_name() == "z3_d") z3d = d.value;
  }
  double th_max = 0, ph_max = 0;
  for (int k = 1; k < 8000; ++k) {  // inside (0, 8), off the knots
    const GiNaC::exmap at{{a.sys.time, GiNaC::numeric(k, 1000)}};
    const double th = std::atan(GiNaC::ex_to<GiNaC::numeric>(GiNaC::evalf(z3d.subs(at))).to_double());
    const double ph =
        std::atan(std::pow(std::cos(th), 3) * GiNaC::ex_to<GiNaC::numeric>(GiNaC::evalf(z2d.subs(at))).to_double());
    th_max = std::max(th_max, std::fabs(th));
    ph_max = std::max(ph_max, std::fabs(ph));
  }
  EXPECT_NEAR(th_max, 0.753, 1e-3);
  EXPECT_NEAR(ph_max, 0.889, 1e-3);
  const double times[] = {1, 4, 6, 7.9}, note[] = {0.43, 0.15, 3.9e-2, 8.8e-3};
  for (int i = 0; i < 4; ++i) {
    LawSimOptions o;
    o.t_final = times[i];
    LawSimResult r = simulate_law(a.sys, &*a.chained, law, {0, 0.3, 0.2, 0}, o);
    double e = 0;
    for (size_t j = 0; j < 4; ++j) e = std::max(e, std::fabs(r.final_state[j] - r.final_reference[j]));
    std::printf("t = %g: max|e| = %.3g (note %.2g)\n", times[i], e, note[i]);
    EXPECT_NEAR(e, note[i], 0.1 * note[i]) << "at " << times[i];
    if (i == 3) {
      EXPECT_NEAR(r.max_abs_input, 7.5, 0.05);
      // x_d is the flat parametrization: theta_d = atan(z3_d), phi_d = atan(cos^3 theta_d z2_d)
      const GiNaC::exmap at{{a.sys.time, GiNaC::numeric(79, 10)}};
      const double th = std::atan(GiNaC::ex_to<GiNaC::numeric>(GiNaC::evalf(z3d.subs(at))).to_double());
      EXPECT_NEAR(r.final_reference[2], th, 1e-8);
    }
  }
}

}  // namespace
}  // namespace nhgen

// Input limits (limits.<input>: [lo, hi]; synthesis/input_limits.h): the
// time-scaled sigma-process on the car, the plant's saturation, a bound too
// tight to converge, a law not designed for limits, and ls-steering's segments.
// Expectations are derived here, not read off the code: the bound itself, the
// path of the unscaled law (the same path, reached at the law's clock tau, up
// to the sampling error O(dt)), and a reachability bound for the tight case.
#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "sim/law_simulator.h"
#include "synthesis/analysed_system.h"
#include "synthesis/method.h"
#include "test_support.h"

namespace nhgen {
namespace {

std::vector<double> car_start() { return {1.0, -2.0, M_PI / 6, -M_PI / 4}; }

AnalysedSystem limited_car(const std::string& limits) {
  std::ifstream in(test::example("four_wheel_car"));
  std::stringstream car;
  car << in.rdbuf();
  return test::analyse_text(car.str() + "limits: " + limits + "\n", "car_limited.yaml");
}

TEST(InputLimits, TimeScaledSigmaProcessStaysInsideAndConverges) {
  AnalysedSystem a = limited_car("{u1: [-1, 1], u2: [-1, 2]}");
  ControlLaw law = synthesize_law(a, "");
  EXPECT_EQ(law.method, "sigma-process");
  LawSimOptions o;
  LawSimResult r = simulate_law(a.sys, &*a.chained, law, car_start(), o);
  EXPECT_TRUE(r.finite);
  EXPECT_LT(r.final_norm, a.sys.simulation->success_radius);
  EXPECT_LE(r.max_abs_input, 2.0 * (1 + 1e-9));
  EXPECT_EQ(r.time_clipped, 0.0);  // the law itself stays inside: the actuator never clips
  EXPECT_GT(r.time_at_limit, 1.0);
  // the same law without limits needs more (so the bound binds) and settles sooner
  AnalysedSystem free = analyse_system(test::example("four_wheel_car"));
  LawSimResult f = simulate_law(free.sys, &*free.chained, synthesize_law(free, ""), car_start(), o);
  EXPECT_GT(f.max_abs_input, 2.0);
  EXPECT_LT(f.settling_time(0.01, o.dt), r.settling_time(0.01, o.dt));
  bool noted = false;
  for (const auto& n : law.notes) noted = noted || n.find("time-scaled to the limits") != std::string::npos;
  EXPECT_TRUE(noted);
}

// Same path, slower: after 3 s with limits the law's clock has reached tau(3)
// < 3, and the car is where the unlimited law has it at time tau(3). The two
// controllers sample the path at different points (every dt in t, i.e. every
// lambda dt in tau), so they agree to O(dt): the gap shrinks as dt does.
TEST(InputLimits, TheScaledLoopFollowsTheUnscaledPathInTheLawsClock) {
  AnalysedSystem a = limited_car("{u1: [-1, 1], u2: [-1, 1]}");
  AnalysedSystem free = analyse_system(test::example("four_wheel_car"));
  const ControlLaw scaled = synthesize_law(a, ""), unscaled = synthesize_law(free, "");
  ASSERT_EQ(scaled.monitors.back().first, "tau");
  double gap[2];
  const double dts[2] = {2e-3, 5e-4};
  for (int k = 0; k < 2; ++k) {
    LawSimOptions o;
    o.dt = dts[k];
    o.t_final = 3;
    LawSimResult s = simulate_law(a.sys, &*a.chained, scaled, car_start(), o);
    const double tau = s.final_monitors.back();
    EXPECT_LT(tau, 2.0);  // the bound binds for most of the 3 s
    EXPECT_GT(tau, 0.1);
    LawSimOptions u = o;
    u.t_final = tau;
    u.log_every = 1;  // trajectory[j] = x((j + 1) dt)
    LawSimResult f = simulate_law(free.sys, &*free.chained, unscaled, car_start(), u);
    // x(tau) between the samples around tau
    const double j = tau / o.dt - 1;
    const size_t j0 = static_cast<size_t>(std::floor(j));
    ASSERT_LT(j0 + 1, f.trajectory.size() + 1);
    const std::vector<double>& a0 = f.trajectory[std::min(j0, f.trajectory.size() - 1)];
    const std::vector<double>& a1 = f.trajectory[std::min(j0 + 1, f.trajectory.size() - 1)];
    double g = 0;
    for (size_t i = 0; i < 4; ++i) g = std::max(g, std::fabs(s.final_state[i] - (a0[i] + (j - j0) * (a1[i] - a0[i]))));
    gap[k] = g;
    std::printf("dt %g: tau(3) = %.4f, |x_scaled(3) - x_unscaled(tau)| = %.3g\n", o.dt, tau, g);
  }
  EXPECT_LT(gap[1], 0.05);
  EXPECT_LT(gap[1], 0.6 * gap[0]);  // shrinks with dt (first order: 1/4 of it ideally)
}

// |u1| <= 0.02: the rear axle moves at most 0.02 * 20 s = 0.4 in the plane,
// and it starts sqrt(1 + 4) = 2.24 from the target, so no law can converge.
// The time-scaled law stays inside its bound the whole run and says it did not
// settle, rather than clipping.
TEST(InputLimits, ABoundTooTightToReachTheTargetIsNotConverged) {
  AnalysedSystem a = limited_car("{u1: [-0.02, 0.02], u2: [-1, 1]}");
  ControlLaw law = synthesize_law(a, "");
  LawSimOptions o;
  LawSimResult r = simulate_law(a.sys, &*a.chained, law, car_start(), o);
  EXPECT_TRUE(r.finite);
  EXPECT_GT(r.final_norm, 2.24 - 0.4 - 1e-9);  // the reachability bound (theta, phi only add to it)
  EXPECT_LT(r.settling_time(0.01, o.dt), 0);   // not settled
  EXPECT_EQ(r.time_clipped, 0.0);
  EXPECT_GT(r.time_at_limit, 0.9 * o.t_final);
}

// A law not designed for limits (the thesis' Method-2 here) runs unmodified:
// the plant clips, the law says it claims nothing, and time_clipped measures it.
TEST(InputLimits, ALawNotDesignedForLimitsSaysSoAndThePlantClips) {
  AnalysedSystem a = limited_car("{u1: [-1, 1], u2: [-1, 1]}");
  ControlLaw law = synthesize_law(a, "thesis-chain");
  bool said = false;
  for (const auto& n : law.notes) said = said || n.find("is not designed for input limits") != std::string::npos;
  EXPECT_TRUE(said);
  LawSimOptions o;
  o.t_final = 5;
  LawSimResult r = simulate_law(a.sys, &*a.chained, law, car_start(), o);
  EXPECT_LE(r.max_abs_input, 1.0);  // what reached the plant
  EXPECT_GT(r.time_clipped, 0.0);
}

// ls-steering: segments run one input at |u| = the smallest range in both
// directions (min(1, 3, 0.5) here), so the plant never sees more.
TEST(InputLimits, LsSteeringSegmentsRunInsideEveryRange) {
  const std::string spec =
      "name: brockett\nstates: [x1, x2, x3]\ninputs: [u1, u2]\n"
      "dynamics: {x1: u1, x2: u2, x3: x1*u2 - x2*u1}\n"
      "limits: {u1: [-1, 3], u2: [-0.5, 0.5]}\n"
      "simulation: {t_final: 30, initial_conditions: [[0.3, -0.2, 0.4]]}\n";
  AnalysedSystem a = test::analyse_text(spec, "brockett_limited.yaml");
  ControlLaw law = synthesize_law(a, "");
  ASSERT_EQ(law.method, "ls-steering");
  ASSERT_TRUE(law.steering);
  EXPECT_DOUBLE_EQ(law.steering->max_input, 0.5);
  LawSimOptions o;
  o.t_final = 30;
  LawSimResult r = simulate_law(a.sys, nullptr, law, {0.3, -0.2, 0.4}, o);
  EXPECT_LE(r.max_abs_input, 0.5 * (1 + 1e-12));
  EXPECT_EQ(r.time_clipped, 0.0);
  EXPECT_LT(r.final_norm, 0.01);
}

TEST(InputLimits, MethodListSaysHowEachMethodMeetsLimits) {
  EXPECT_STREQ(to_string(find_method("sigma-process")->limits), "time-scaled");
  EXPECT_STREQ(to_string(find_method("ls-steering")->limits), "planned");
  EXPECT_STREQ(to_string(find_method("sigma-process-p")->limits), "saturates only");  // drift: scaling is not exact
  EXPECT_STREQ(to_string(find_method("surface-vessel")->limits), "saturates only");
  EXPECT_STREQ(to_string(find_method("thesis-chain")->limits), "saturates only");
}

}  // namespace
}  // namespace nhgen

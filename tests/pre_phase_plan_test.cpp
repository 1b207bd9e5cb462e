// The sigma-process' planned pre-phase (synthesis/control_law.h, LatchPlan):
// the candidates are the spec's pre-phase, then forward, backward, far forward
// and far backward; the supervisor runs the first whose prediction on the
// nominal model stays in the chart. The expectation is derived by a second
// route: one law per candidate with the planner off and the candidate's gains
// given in the spec, each simulated by itself.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <string>
#include <vector>

#include "sim/law_simulator.h"
#include "synthesis/analysed_system.h"
#include "synthesis/method.h"
#include "test_support.h"

namespace nhgen {
namespace {

AnalysedSystem with_gains(const std::string& path, const std::map<std::string, double>& gains) {
  AnalysedSystem a = analyse_system(path);
  ControllerSpec c = a.sys.controller ? *a.sys.controller : ControllerSpec{};
  c.gains.clear();
  for (const auto& [k, v] : gains) c.gains[k] = v;
  a.sys.controller = c;
  return a;
}

std::vector<std::string> candidate_names(const ControlLaw& law) {
  std::vector<std::string> names;
  for (const auto& c : law.plan->candidates) names.push_back(c.name);
  return names;
}

// The documented ladder with the default gains (pre_dir 0, c_min 1, kappa 2,
// m_pre 3; c_far 10, m_far 20), as spec gains.
const std::vector<std::map<std::string, double>> kLadder = {
    {{"pre_dir", 0}, {"c_min", 1}, {"kappa", 2}, {"m_pre", 3}},
    {{"pre_dir", 1}, {"c_min", 1}, {"kappa", 2}, {"m_pre", 3}},
    {{"pre_dir", -1}, {"c_min", 1}, {"kappa", 2}, {"m_pre", 3}},
    {{"pre_dir", 1}, {"c_min", 10}, {"kappa", 0}, {"m_pre", 20}},
    {{"pre_dir", -1}, {"c_min", 10}, {"kappa", 0}, {"m_pre", 20}},
};

// car_trailer's domain: |phi| < 1.2, |theta0|, |theta1| < 0.7 (states x, y, phi, theta0, theta1)
bool in_chart(const std::vector<double>& x) {
  return std::fabs(x[2]) < 1.2 && std::fabs(x[3]) < 0.7 && std::fabs(x[4]) < 0.7;
}

TEST(PrePhasePlan, CandidatesAreTheSpecsThenForwardBackwardAndFar) {
  const std::string spec = test::example("car_trailer");
  const ControlLaw def = synthesize_law(with_gains(spec, {}), "sigma-process");
  ASSERT_TRUE(def.plan.has_value());
  EXPECT_EQ(candidate_names(def), (std::vector<std::string>{"the spec's gains", "forward", "backward", "far forward",
                                                            "far backward"}));
  EXPECT_EQ(def.plan->horizon, 5.0) << "T_ol + 4/k";
  EXPECT_EQ(def.plan->settled_mode, "hold");
  // a forward spec pre-phase is not tried twice
  const ControlLaw fwd = synthesize_law(with_gains(spec, {{"pre_dir", 1}}), "sigma-process");
  EXPECT_EQ(candidate_names(fwd), (std::vector<std::string>{"the spec's gains", "backward", "far forward", "far backward"}));
  // the restarts are planned, the pre-phase's own switches are not
  for (const auto& md : def.modes)
    for (const auto& tr : md.transitions) EXPECT_EQ(tr.planned, tr.target == "open-loop") << md.name << " -> " << tr.target;
  const ControlLaw off = synthesize_law(with_gains(spec, {{"plan", 0}}), "sigma-process");
  EXPECT_FALSE(off.plan.has_value());
  ASSERT_EQ(off.monitors.size(), 1u) << "plan: 0 logs rho only, no pre_phase";
  for (const auto& md : off.modes)
    for (const auto& tr : md.transitions) EXPECT_FALSE(tr.planned && off.plan) << md.name << " -> " << tr.target;
}

TEST(PrePhasePlan, RunsTheFirstCandidateWhosePredictionStaysInTheChart) {
  const std::string spec = test::example("car_trailer");
  // a start of the box from which the default pre-phase leaves the chart (sweep seed 1, sample 0)
  const std::vector<double> x0 = {0.1331231503445618, 0.49156351452540226, 0.4710027535867962, -0.05564078294422792,
                                  -0.05573529917364195};
  const double horizon = 5.0;
  int expected = -1;
  for (size_t q = 0; q < kLadder.size() && expected < 0; ++q) {
    std::map<std::string, double> g = kLadder[q];
    g["plan"] = 0;
    const AnalysedSystem a = with_gains(spec, g);
    const ControlLaw law = synthesize_law(a, "sigma-process");
    LawSimOptions o;
    o.t_final = horizon;
    o.perturbed = false;
    o.log_every = 1;
    const LawSimResult r = simulate_law(a.sys, &*a.chained, law, x0, o);
    int restarts = 0;
    for (const auto& m : r.modes_visited) restarts += m == "open-loop";
    ASSERT_EQ(restarts, 1) << "candidate " << q << " re-plans within the horizon: the prediction would stop there";
    bool stays = r.finite;
    for (const auto& x : r.trajectory) stays = stays && in_chart(x);
    if (stays) expected = static_cast<int>(q);
  }
  ASSERT_GT(expected, 0) << "the spec's pre-phase should leave the chart from this start";

  const AnalysedSystem a = with_gains(spec, {});
  const ControlLaw law = synthesize_law(a, "sigma-process");
  size_t choice = 0;
  while (law.monitors[choice].first != "pre_phase") ++choice;
  LawSimOptions first;
  first.t_final = 0.01;
  const LawSimResult start = simulate_law(a.sys, &*a.chained, law, x0, first);
  EXPECT_EQ(start.final_monitors.at(choice), expected);

  LawSimOptions full;
  full.t_final = 30;
  full.log_every = 1;
  const LawSimResult run = simulate_law(a.sys, &*a.chained, law, x0, full);
  bool stays = run.finite;
  for (const auto& x : run.trajectory) stays = stays && in_chart(x);
  EXPECT_TRUE(stays);
  EXPECT_LT(run.final_norm, 1e-3);
}

TEST(PrePhasePlan, ASpecPrePhaseThatStaysRunsUnchanged) {
  const std::string spec = test::example("four_wheel_car");
  const AnalysedSystem planned = analyse_system(spec);
  AnalysedSystem fixed = analyse_system(spec);
  ControllerSpec c = fixed.sys.controller ? *fixed.sys.controller : ControllerSpec{};
  c.gains["plan"] = 0;
  fixed.sys.controller = c;
  const ControlLaw lp = synthesize_law(planned, "sigma-process"), lf = synthesize_law(fixed, "sigma-process");
  ASSERT_TRUE(lp.plan.has_value());
  ASSERT_FALSE(lf.plan.has_value());
  LawSimOptions o;
  o.t_final = 20;
  const std::vector<double> x0 = {0.5, -0.4, 0.3, -0.2};
  const LawSimResult rp = simulate_law(planned.sys, &*planned.chained, lp, x0, o);
  const LawSimResult rf = simulate_law(fixed.sys, &*fixed.chained, lf, x0, o);
  ASSERT_EQ(rp.final_state.size(), rf.final_state.size());
  for (size_t i = 0; i < rp.final_state.size(); ++i) EXPECT_EQ(rp.final_state[i], rf.final_state[i]) << i;
  EXPECT_EQ(rp.modes_visited, rf.modes_visited);
  EXPECT_LT(rp.final_norm, 1e-3);
}

}  // namespace
}  // namespace nhgen

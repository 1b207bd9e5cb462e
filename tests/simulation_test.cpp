// Closed loops on the real plant: the default method converges on every
// first-order example (the spec's initial conditions and seeded random ones),
// and the generated simulator (`nhgen run` / `sweep`) agrees with the
// reference simulation of the same law; a second run does not recompile.
#include <gtest/gtest.h>
#include <fmt/format.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>
#include <set>
#include <sstream>
#include <unistd.h>

#include "synthesis/analysed_system.h"
#include "sim/law_simulator.h"
#include "test_support.h"

namespace nhgen {
namespace {

namespace fs = std::filesystem;

std::vector<double> numbers(const std::vector<GiNaC::ex>& v) {
  std::vector<double> out;
  for (const auto& e : v) out.push_back(GiNaC::ex_to<GiNaC::numeric>(GiNaC::evalf(e)).to_double());
  return out;
}

TEST(DefaultMethod, ConvergesOnEveryFirstOrderExample) {
  for (const char* name : {"four_wheel_car", "fire_truck", "underwater_vehicle", "underwater_vehicle_case2"}) {
    AnalysedSystem p = analyse_system(test::example(name));
    if (p.sys.controller) p.sys.controller->method.clear();  // the default, not the spec's thesis method
    ControlLaw law = synthesize_law(p, "");
    const SimulationSpec& sim = *p.sys.simulation;
    std::vector<std::vector<double>> ics;
    for (const auto& ic : sim.initial_conditions) ics.push_back(numbers(ic));
    // seeded random starts: the sweep box when the spec has one, else +-0.25 around the origin
    // (from +-0.5 the fire truck's sigma phase can leave the chart |angle| < pi/2 and settle on
    // an angle of 2 pi; docs/simulation.md has the sweep numbers)
    std::mt19937_64 rng(7);
    for (int k = 0; k < 10; ++k) {
      std::vector<double> x;
      for (const auto& n : p.sys.state_names) {
        double lo = -0.25, hi = 0.25;
        if (sim.sweep && sim.sweep->box.count(n)) std::tie(lo, hi) = sim.sweep->box.at(n);
        x.push_back(std::uniform_real_distribution<double>(lo, hi)(rng));
      }
      ics.push_back(x);
    }
    LawSimOptions o;
    o.t_final = sim.t_final;
    for (const auto& x0 : ics) {
      LawSimResult r = simulate_law(p.sys, &*p.chained, law, x0, o);
      EXPECT_TRUE(r.finite && r.final_norm < sim.success_radius)
          << name << " (" << law.method << ") from " << fmt::format("{}", fmt::join(x0, ", ")) << ": |x(T)| = "
          << r.final_norm;
    }
  }
}

// Order p: the order-p sigma-process from the specs' own starts (the thesis'),
// on the real plant. The PPR arm's first start (jerk 3rd order, all jets
// nonzero) needs most of the 20 s and peaks at |u| ~ 3e5: checked over 25 s.
TEST(DefaultMethod, ConvergesOnTheOrderPExamples) {
  for (const char* name : {"manipulator_3dof", "ppr_planar", "ppr_jerk"}) {
    AnalysedSystem p = analyse_system(test::example(name));
    ControlLaw law = synthesize_law(p, "");
    EXPECT_EQ(law.method, "sigma-process-p");
    const SimulationSpec& sim = *p.sys.simulation;
    for (size_t k = 0; k < sim.initial_conditions.size(); ++k) {
      LawSimOptions o;
      o.t_final = std::string(name) == "ppr_jerk" && k == 0 ? 25 : sim.t_final;
      LawSimResult r = simulate_law(p.sys, &*p.chained, law, numbers(sim.initial_conditions[k]), o);
      EXPECT_TRUE(r.finite && r.final_norm < sim.success_radius) << name << " start " << k << ": " << r.final_norm;
    }
  }
}

nlohmann::json read_json(const fs::path& p) {
  std::ifstream in(p);
  return nlohmann::json::parse(in);
}

// The generated simulator against the reference simulation of the same law,
// run by run: the car's default (modes, latches), the car with PUOL (latched
// linear solves at every period) and the underwater vehicle case 2 with its
// default (ISM integrals, super-twisting states, adaptive estimates).
// name: an example, or a path to a spec
void expect_run_matches_reference(const std::string& name, const std::string& method, const fs::path& out) {
  const std::string spec = name.find('/') == std::string::npos ? test::example(name) : name;
  auto r = test::run_nhgen(fmt::format("run {} --out {} --quiet{}", spec, out.string(),
                                       method.empty() ? "" : " --method " + method));
  ASSERT_EQ(r.status, 0) << r.err;
  nlohmann::json s = read_json(out / "summary.json");
  AnalysedSystem p = analyse_system(spec);
  ControlLaw law = synthesize_law(p, method);
  EXPECT_EQ(s["method"], law.method);
  LawSimOptions o;
  o.t_final = p.sys.simulation->t_final;
  ASSERT_EQ(s["runs"].size(), p.sys.simulation->initial_conditions.size());
  for (size_t k = 0; k < s["runs"].size(); ++k) {
    const auto& run = s["runs"][k];
    LawSimResult ref = simulate_law(p.sys, p.chained ? &*p.chained : nullptr, law, numbers(p.sys.simulation->initial_conditions[k]), o);
    EXPECT_TRUE(run["converged"].get<bool>()) << name << " " << law.method << " run " << k;
    for (size_t i = 0; i < ref.final_state.size(); ++i)
      EXPECT_NEAR(run["final_state"][i].get<double>(), ref.final_state[i], 1e-6) << name << " state " << i;
    EXPECT_NEAR(run["settling_time"].get<double>(), ref.settling_time(p.sys.simulation->success_radius, o.dt), 2e-3);
    EXPECT_NEAR(run["control_effort"].get<double>(), ref.control_effort, 1e-6 * ref.control_effort);
    EXPECT_NEAR(run["max_abs_input"].get<double>(), ref.max_abs_input, 1e-6 * ref.max_abs_input);
    EXPECT_NEAR(run["chattering"].get<double>(), ref.chattering, 1e-6 * ref.chattering);
    EXPECT_NEAR(run["time_at_limit"].get<double>(), ref.time_at_limit, 1e-9 + 2 * o.dt);
    EXPECT_NEAR(run["time_clipped"].get<double>(), ref.time_clipped, 1e-9 + 2 * o.dt);
  }
}

TEST(Simulator, RunAgreesWithReferenceAndIsCached) {
  const fs::path out = fs::temp_directory_path() / fmt::format("nhgen_sim_test_car_{}", ::getpid());
  fs::remove_all(out);
  const std::string spec = test::example("four_wheel_car");
  auto first = test::run_nhgen(fmt::format("run {} --out {}", spec, out.string()));
  ASSERT_EQ(first.status, 0) << first.err;
  EXPECT_NE(first.err.find("compiling"), std::string::npos);
  auto second = test::run_nhgen(fmt::format("run {} --out {}", spec, out.string()));
  ASSERT_EQ(second.status, 0) << second.err;
  EXPECT_EQ(second.err.find("compiling"), std::string::npos) << second.err;
  EXPECT_NE(second.err.find("up to date"), std::string::npos);
  nlohmann::json s = read_json(out / "summary.json");
  ASSERT_EQ(s["runs"].size(), 1u);
  EXPECT_EQ(s["system"], "four_wheel_car");
  EXPECT_EQ(s["method"], "sigma-process");
  EXPECT_TRUE(fs::exists(out / "run_0.csv"));
  {  // one column per signal: t, state, chained state, inputs, monitors, mode; no name twice
    std::ifstream csv(out / "run_0.csv");
    std::string header, cell;
    std::getline(csv, header);
    std::stringstream ss(header);
    std::set<std::string> names;
    size_t columns = 0;
    while (std::getline(ss, cell, ',')) names.insert(cell), ++columns;
    EXPECT_EQ(names.size(), columns) << header;
    EXPECT_EQ(header.rfind("t,x,y,theta,phi,z1,z2,z3,z4,u1,u2,", 0), 0u) << header;
  }
  // the equations and the plot beside the metrics
  std::ifstream law_text(out / "law.txt");
  std::string law_line;
  std::getline(law_text, law_line);
  EXPECT_EQ(law_line, "control law for four_wheel_car: sigma-process");
  std::ifstream svg(out / "run_0.svg");
  std::string svg_text((std::istreambuf_iterator<char>(svg)), std::istreambuf_iterator<char>());
  size_t polylines = 0;
  for (size_t at = svg_text.find("<polyline"); at != std::string::npos; at = svg_text.find("<polyline", at + 1))
    ++polylines;
  EXPECT_EQ(polylines, 4u + 1u + 2u);  // states, |x|, inputs
  EXPECT_NE(svg_text.find("</svg>"), std::string::npos);
  expect_run_matches_reference("four_wheel_car", "", out);
  // a sweep over the spec's box: the default converges from all of it (300/300 measured)
  auto sw = test::run_nhgen(fmt::format("sweep {} --out {} --samples 40 --threads 2 --quiet", spec, out.string()));
  ASSERT_EQ(sw.status, 0) << sw.err;
  nlohmann::json j = read_json(out / "sweep.json");
  EXPECT_EQ(j["samples"], 40);
  EXPECT_EQ(j["success_rate"].get<double>(), 1.0);
  EXPECT_GT(j["ci95"][0].get<double>(), 0.9);
  EXPECT_EQ(j["ci95"][1].get<double>(), 1.0);
  EXPECT_TRUE(j["failures"].empty());
  fs::remove_all(out);
}

TEST(Simulator, PuolWithPlansAgreesWithReference) {
  const fs::path out = fs::temp_directory_path() / fmt::format("nhgen_sim_test_puol_{}", ::getpid());
  fs::remove_all(out);
  expect_run_matches_reference("four_wheel_car", "puol", out);
  fs::remove_all(out);
}

TEST(Simulator, AdaptiveIsmAgreesWithReference) {
  const fs::path out = fs::temp_directory_path() / fmt::format("nhgen_sim_test_uv2_{}", ::getpid());
  fs::remove_all(out);
  expect_run_matches_reference("underwater_vehicle_case2", "", out);
  fs::remove_all(out);
}

// The surface vessel's stabilizer: generated simulator against the reference.
// Input limits: the generated meta carries them, the generated simulator
// saturates at them and reports the time at a bound like the reference; the
// time-scaled law never asks for more than a bound.
TEST(Simulator, LimitedCarRunAgreesWithReference) {
  const fs::path out = fs::temp_directory_path() / fmt::format("nhgen_sim_test_limited_{}", ::getpid());
  fs::remove_all(out);
  expect_run_matches_reference(test::source_path("tests/specs/car_limited.yaml"), "", out);
  nlohmann::json s = read_json(out / "summary.json");
  EXPECT_EQ(s["input_limits"]["lo"], nlohmann::json::parse("[-1, -1]"));
  EXPECT_EQ(s["input_limits"]["hi"], nlohmann::json::parse("[1, 2]"));
  const auto& run = s["runs"][0];
  EXPECT_LE(run["max_abs_input"].get<double>(), 2.0 * (1 + 1e-9));
  EXPECT_GT(run["time_at_limit"].get<double>(), 1.0);
  EXPECT_EQ(run["time_clipped"].get<double>(), 0.0);
  fs::remove_all(out);
}

// A chained-form law re-centred at simulation.target: generated = reference,
// both at the target, every norm measured from it.
TEST(Simulator, CarTargetRunAgreesWithReference) {
  const fs::path out = fs::temp_directory_path() / fmt::format("nhgen_sim_test_car_target_{}", ::getpid());
  fs::remove_all(out);
  expect_run_matches_reference(test::source_path("tests/specs/car_target.yaml"), "", out);
  nlohmann::json s = read_json(out / "summary.json");
  EXPECT_EQ(s["method"], "sigma-process");
  EXPECT_EQ(s["target"], nlohmann::json::parse("[2, 1, 0.4, 0.2]"));
  for (const auto& run : s["runs"]) EXPECT_LT(run["final_norm"].get<double>(), 1e-2);
  fs::remove_all(out);
}

// A tracking law: the generated simulator integrates the same reference state
// x_d(t) beside the plant (reference.hpp) and reports the same error to it.
TEST(Simulator, CarTrackingRunAgreesWithReference) {
  const fs::path out = fs::temp_directory_path() / fmt::format("nhgen_sim_test_car_tracking_{}", ::getpid());
  fs::remove_all(out);
  const std::string spec = test::source_path("tests/specs/car_tracking.yaml");
  expect_run_matches_reference(spec, "", out);
  nlohmann::json s = read_json(out / "summary.json");
  EXPECT_EQ(s["method"], "chained-tracking");
  EXPECT_TRUE(fs::exists(out / "code" / "reference.hpp"));
  AnalysedSystem p = analyse_system(spec);
  ControlLaw law = synthesize_law(p, "");
  LawSimOptions o;
  o.t_final = p.sys.simulation->t_final;
  for (size_t k = 0; k < s["runs"].size(); ++k) {
    const auto& tr = s["runs"][k]["tracking"];
    ASSERT_TRUE(tr.is_object());
    LawSimResult ref = simulate_law(p.sys, &*p.chained, law, numbers(p.sys.simulation->initial_conditions[k]), o);
    for (size_t i = 0; i < 4; ++i) EXPECT_NEAR(tr["final_reference"][i].get<double>(), ref.final_reference[i], 1e-9);
    double sum = 0;
    for (double e : ref.norm_history) sum += e * e;
    EXPECT_NEAR(tr["rms"].get<double>(), std::sqrt(sum / ref.norm_history.size()), 1e-6);
    EXPECT_LE(tr["max_after_transient"].get<double>(), p.sys.simulation->success_radius);
    EXPECT_EQ(tr["transient_time"], s["runs"][k]["settling_time"]);
  }
  fs::remove_all(out);
}

TEST(Simulator, SurfaceVesselRunAgreesWithReference) {
  const fs::path out = fs::temp_directory_path() / fmt::format("nhgen_sim_test_vessel_{}", ::getpid());
  fs::remove_all(out);
  expect_run_matches_reference("surface_vessel", "", out);
  fs::remove_all(out);
}

// The thesis' methods, simulated on the real plant by the generated simulator:
// their true outcome (not converged), confirmed by the reference simulation.
TEST(Simulator, ThesisMethodsTrueOutcome) {
  for (const char* name : {"hopping_robot", "fire_truck"}) {
    const fs::path out = fs::temp_directory_path() / fmt::format("nhgen_sim_test_{}_{}", name, ::getpid());
    fs::remove_all(out);
    const std::string spec = test::example(name);
    // named: the hopping robot's default is ls-steering now
    auto r = test::run_nhgen(fmt::format("run {} --out {} --quiet --method thesis-extended", spec, out.string()));
    ASSERT_EQ(r.status, 0) << r.err;
    nlohmann::json s = read_json(out / "summary.json");
    EXPECT_EQ(s["method"], "thesis-extended");
    AnalysedSystem p = analyse_system(spec);
    ControlLaw law = synthesize_law(p, "thesis-extended");
    ASSERT_TRUE(law.thesis_reproduction);
    ASSERT_EQ(s["runs"].size(), p.sys.simulation->initial_conditions.size()) << name;  // no run: nothing checked
    LawSimOptions o;
    o.t_final = p.sys.simulation->t_final;
    for (size_t k = 0; k < s["runs"].size(); ++k) {
      const auto& run = s["runs"][k];
      LawSimResult ref = simulate_law(p.sys, p.chained ? &*p.chained : nullptr, law,
                                      numbers(p.sys.simulation->initial_conditions[k]), o);
      EXPECT_FALSE(run["converged"].get<bool>()) << name;
      EXPECT_GT(ref.final_norm, p.sys.simulation->success_radius) << name;
      if (ref.finite && run["t_end"].get<double>() >= o.t_final - 1e-9)  // both ran to the end
        for (size_t i = 0; i < ref.final_state.size(); ++i)
          EXPECT_NEAR(run["final_state"][i].get<double>(), ref.final_state[i],
                      1e-6 * std::max(1.0, std::fabs(ref.final_state[i])))
              << name << " state " << i;
      std::printf("%s run %zu: generated sim |x(T)| = %.4g (%s), reference |x(T)| = %.4g\n", name, k,
                  run["final_norm"].get<double>(), run["reason"].is_null() ? "ran to the end" :
                  run["reason"].get<std::string>().c_str(), ref.final_norm);
    }
    fs::remove_all(out);
  }
}

TEST(Simulator, SweepWithoutABoxIsASpecError) {
  const fs::path out = fs::temp_directory_path() / fmt::format("nhgen_sim_test_nobox_{}", ::getpid());
  fs::remove_all(out);
  auto r = test::run_nhgen(fmt::format("sweep {} --out {} --samples 5", test::example("ppr_jerk"), out.string()));
  EXPECT_EQ(r.status, 2);
  // at the simulation block (its first key: line 29, column 3 of the example)
  EXPECT_NE(r.err.find("ppr_jerk.yaml:29:3: error: simulation.sweep.box: a sweep needs simulation.sweep.box"),
            std::string::npos)
      << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_FALSE(fs::exists(out));
}

TEST(Simulator, BadSpecWritesNothing) {
  const fs::path out = fs::temp_directory_path() / fmt::format("nhgen_sim_test_bad_{}", ::getpid());
  fs::remove_all(out);
  // a system no method applies to (first order, with drift, no chained form)
  const std::string spec = test::source_path("tests/synthesis_errors/no_controller_block.yaml");
  auto r = test::run_nhgen(fmt::format("run {} --out {}", spec, out.string()));
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("no_controller_block.yaml:1:1: error: controller.method"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out));
}

}  // namespace
}  // namespace nhgen

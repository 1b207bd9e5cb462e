// `nhgen run --no-compile` (sim/interpreted_run.h: the law evaluated in
// process) against `nhgen run` of the same spec (generated code, compiled): the
// same files, the same outcomes, events, modes and CSV columns, every number
// within 1e-9 relative. The compiled simulator is the independent side: it
// shares no evaluation code with the in-process one.
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "test_support.h"

namespace nhgen {
namespace {

namespace fs = std::filesystem;

nlohmann::json read_json(const fs::path& p) {
  std::ifstream in(p);
  return nlohmann::json::parse(in);
}

// Equal structure, equal strings, booleans, integers and nulls; doubles within tol relative.
void expect_close(const nlohmann::json& a, const nlohmann::json& b, double tol, const std::string& where) {
  if (a.is_number_float() || b.is_number_float()) {
    ASSERT_TRUE(a.is_number() && b.is_number()) << where << ": " << a << " vs " << b;
    const double x = a.get<double>(), y = b.get<double>();
    if (x == y) return;  // also equal infinities
    EXPECT_LE(std::fabs(x - y), tol * std::max({1.0, std::fabs(x), std::fabs(y)})) << where << ": " << x << " vs " << y;
    return;
  }
  ASSERT_EQ(a.type(), b.type()) << where << ": " << a << " vs " << b;
  if (a.is_object()) {
    std::set<std::string> ka, kb;
    for (auto it = a.begin(); it != a.end(); ++it) ka.insert(it.key());
    for (auto it = b.begin(); it != b.end(); ++it) kb.insert(it.key());
    ASSERT_EQ(ka, kb) << where;
    for (const auto& k : ka) expect_close(a[k], b[k], tol, where + "." + k);
  } else if (a.is_array()) {
    ASSERT_EQ(a.size(), b.size()) << where;
    for (size_t i = 0; i < a.size(); ++i) expect_close(a[i], b[i], tol, fmt::format("{}[{}]", where, i));
  } else {
    EXPECT_EQ(a, b) << where;
  }
}

std::vector<std::string> lines_of(const fs::path& p) {
  std::ifstream in(p);
  std::vector<std::string> v;
  for (std::string l; std::getline(in, l);) v.push_back(l);
  return v;
}

// The same header and rows; each field equal as text or within tol as a number.
void expect_same_csv(const fs::path& a, const fs::path& b, double tol) {
  const auto la = lines_of(a), lb = lines_of(b);
  ASSERT_EQ(la.size(), lb.size()) << a;
  ASSERT_FALSE(la.empty());
  EXPECT_EQ(la[0], lb[0]) << "header of " << a;
  int off = 0;
  for (size_t r = 1; r < la.size() && off < 5; ++r) {
    std::stringstream sa(la[r]), sb(lb[r]);
    for (std::string fa, fb; std::getline(sa, fa, ',');) {
      ASSERT_TRUE(static_cast<bool>(std::getline(sb, fb, ','))) << a << " row " << r;
      if (fa == fb) continue;
      const double x = std::stod(fa), y = std::stod(fb);
      if (std::fabs(x - y) > tol * std::max({1.0, std::fabs(x), std::fabs(y)})) {
        ADD_FAILURE() << a << " row " << r << ": " << fa << " vs " << fb;
        ++off;
      }
    }
  }
}

std::set<std::string> files_in(const fs::path& dir) {
  std::set<std::string> s;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    const std::string rel = fs::relative(e.path(), dir).generic_string();
    if (rel.rfind("code/sim-", 0) != 0) s.insert(rel);  // the compiled simulator itself
  }
  return s;
}

void expect_same_run(const std::string& spec, const std::string& label, double tol = 1e-9) {
  const fs::path base = fs::temp_directory_path() / fmt::format("nhgen_nocompile_{}_{}", label, ::getpid());
  const fs::path compiled = base / "compiled", interpreted = base / "interpreted";
  fs::remove_all(base);
  fs::create_directories(base);
  auto a = test::run_nhgen(fmt::format("run {} --out {} --quiet", spec, compiled.string()));
  ASSERT_EQ(a.status, 0) << a.err;
  auto b = test::run_nhgen(fmt::format("run {} --out {} --quiet --no-compile", spec, interpreted.string()));
  ASSERT_EQ(b.status, 0) << b.err;
  if (tol <= 1e-9) EXPECT_EQ(a.out, b.out) << label << ": the run lines (3 digits)";
  EXPECT_EQ(files_in(compiled), files_in(interpreted)) << label;
  expect_close(read_json(compiled / "summary.json"), read_json(interpreted / "summary.json"), tol, label);
  for (const auto& f : files_in(compiled))
    if (f.size() > 4 && f.compare(f.size() - 4, 4, ".csv") == 0) expect_same_csv(compiled / f, interpreted / f, tol);
  for (const char* f : {"law.txt", "code/controller.hpp", "code/plant.hpp"})
    EXPECT_EQ(lines_of(compiled / f), lines_of(interpreted / f)) << label << " " << f;
  fs::remove_all(base);
}

// The sigma-process with its open-loop pre-phase, latches and hold; a second run
// that leaves a narrowed domain (left_domain at the same sample); the car with
// input limits; a tracking law; adaptive ISM (internal states); a pre-phase
// chosen by prediction; a steering planner.
TEST(NoCompile, WritesWhatTheCompiledRunWrites) {
  expect_same_run(test::example("four_wheel_car"), "car");
  {
    std::ifstream in(test::example("four_wheel_car"));
    std::stringstream ss;
    ss << in.rdbuf();
    std::string text = ss.str();
    auto replace = [&](const std::string& from, const std::string& to) {
      const size_t at = text.find(from);
      ASSERT_NE(at, std::string::npos) << from;
      text.replace(at, from.size(), to);
    };
    replace("  phi: [-pi/2, pi/2]", "  phi: [-0.9, 0.9]");
    replace("    - [1, -2, pi/6, -pi/4]", "    - [1, -2, pi/6, -pi/4]\n    - [0.3, 1.5, 0.2, 0.8]");
    replace("phi: [-1, 1]}", "phi: [-0.5, 0.5]}");
    // the spec's pre-phase only: a planned one would keep the second run inside
    replace("simulation:", "controller:\n  gains: {plan: 0}\nsimulation:");
    const fs::path spec = fs::temp_directory_path() / fmt::format("nhgen_nocompile_tight_{}.yaml", ::getpid());
    std::ofstream(spec) << text;
    expect_same_run(spec.string(), "tight");
    const fs::path out = fs::temp_directory_path() / fmt::format("nhgen_nocompile_tight_out_{}", ::getpid());
    auto r = test::run_nhgen(fmt::format("run {} --out {} --quiet --no-compile", spec.string(), out.string()));
    ASSERT_EQ(r.status, 0) << r.err;
    const auto runs = read_json(out / "summary.json")["runs"];
    ASSERT_EQ(runs.size(), 2u);
    EXPECT_EQ(runs[1]["reason"], "left_domain");
    fs::remove_all(out);
    fs::remove(spec);
  }
  expect_same_run(test::source_path("tests/specs/car_limited.yaml"), "limited");
  expect_same_run(test::example("car_waypoints"), "tracking");
  expect_same_run(test::example("underwater_vehicle_case2"), "adaptive_ism");
  // the planned pre-phase: both runs predict and choose "far forward" (the
  // pre_phase column), not the spec's pre-phase
  expect_same_run(test::example("car_trailer"), "planned");
  expect_same_run(test::example("hopping_robot"), "steering");
  // a system outside examples/ with parameters that are not 1 (r = 0.3): its
  // sigma phase divides by z1^2 -> 0, so that a rounding apart grows to a
  // different switch into the hold (15.795 s against 15.801 s when the
  // parameters were folded into the expressions and the definitions substituted)
  expect_same_run(test::source_path("tests/specs/rolling_disk.yaml"), "disk");
}

TEST(NoCompile, RefusesTheAdaptiveIntegratorAndWritesNothing) {
  const fs::path out = fs::temp_directory_path() / fmt::format("nhgen_nocompile_adaptive_{}", ::getpid());
  fs::remove_all(out);
  auto r = test::run_nhgen(
      fmt::format("run {} --out {} --no-compile --integrator adaptive", test::example("four_wheel_car"), out.string()));
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("--integrator"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("rk4 only"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out));
}

}  // namespace
}  // namespace nhgen

// Every emitted unit agrees with the symbolic expressions, evaluated exactly
// by GiNaC (40 digits at exact rational points), at 100 seeded random points:
// the real plant, the transformation and both input maps, and the controller
// (reset, mode logic, inputs). The code is compiled with -Wall -Wextra
// -Wshadow -Wconversion -Werror -pedantic.
#include <gtest/gtest.h>
#include <fmt/format.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <sstream>

#include "synthesis/analysed_system.h"
#include "emit/units.h"
#include "transform/plant_model.h"
#include "algebra/nonsmooth.h"
#include "test_support.h"

namespace nhgen {
namespace {

using namespace GiNaC;
namespace fs = std::filesystem;

numeric exact(double d) {
  int e = 0;
  double m = std::frexp(d, &e);
  return numeric(static_cast<long long>(std::ldexp(m, 53))) * ex_to<numeric>(pow(numeric(2), e - 53));
}

double value(const ex& e, const exmap& at) {
  Digits = 40;
  ex v = evalf(e.subs(at));
  if (!is_a<numeric>(v) || !ex_to<numeric>(v).is_real()) return NAN;
  return ex_to<numeric>(v).to_double();
}

// The reference controller step: the hybrid semantics of control_law.h, exactly.
struct ReferenceStep {
  std::vector<double> u;
  int mode = -1;
};
// candidate: with a LatchPlan, the candidate the controller reports it chose at
// reset (its latches replace the initial values; the choice itself is the
// NoCompile and PrePhasePlan tests' business)
ReferenceStep reference_step(const Spec& sys, const ControlLaw& law, const std::vector<numeric>& x, const numeric& t,
                             int candidate = -1) {
  exmap at = sys.parameter_values();
  for (size_t i = 0; i < sys.n(); ++i) at[sys.state[i]] = x[i];
  at[law.time] = t;
  auto flat = [&](const std::vector<Definition>& defs, exmap m) {
    for (const auto& d : defs) m[d.symbol] = d.value.subs(m);
    return m;
  };
  exmap common = flat(law.common, {});
  auto val = [&](const ex& e, const exmap& defs) {
    Digits = 40;
    return evalf(e.subs(defs).subs(at));
  };
  for (const auto& v : law.internal) at[v.symbol] = val(v.initial, common);
  for (const auto& v : law.latched) at[v.symbol] = val(v.initial, common);
  if (law.plan && candidate >= 0) {
    std::vector<std::pair<symbol, ex>> chosen;
    for (const auto& [idx, e] : law.plan->candidates.at(static_cast<size_t>(candidate)).latches)
      chosen.push_back({law.latched[idx].symbol, val(e, common)});
    for (const auto& [s, v] : chosen) at[s] = v;
  }
  int mode = law.mode_index(law.initial_mode);
  for (int hop = 0; hop < law.max_transitions_per_step; ++hop) {
    const Mode& md = law.modes[mode];
    exmap defs = flat(md.definitions, common);
    bool fired = false;
    for (const auto& tr : md.transitions) {
      ex g = val(tr.guard, defs);
      if (!(is_a<numeric>(g) && ex_to<numeric>(g) >= 0)) continue;
      std::vector<std::pair<symbol, ex>> next;
      for (const auto& [idx, e] : tr.latches) next.push_back({law.latched[idx].symbol, val(e, defs)});
      for (const auto& s : tr.solves) {
        const unsigned K = s.rhs.size();
        matrix M(K, K), b(K, 1);
        for (unsigned r = 0; r < K; ++r) {
          b(r, 0) = val(s.rhs[r], defs);
          for (unsigned c = 0; c < K; ++c) M(r, c) = val(s.matrix[r * K + c], defs);
        }
        matrix xs = ex_to<matrix>(M.inverse()).mul(b);
        for (unsigned r = 0; r < K; ++r) next.push_back({law.latched[s.targets[r]].symbol, xs(r, 0)});
      }
      for (const auto& [s, v] : next) at[s] = v;
      mode = law.mode_index(tr.target);
      fired = true;
      break;
    }
    if (!fired) break;
  }
  ReferenceStep r;
  r.mode = mode;
  exmap defs = flat(law.modes[mode].definitions, common);
  for (const ex& e : law.modes[mode].inputs) r.u.push_back(value(e.subs(defs), at));
  return r;
}

std::string driver_source(size_t nx, size_t nu, size_t nz) {
  return fmt::format(R"(#include <cstdio>
#include "model.hpp"
#include "nhgen/model.hpp"
using M = nhgen_gen::SYSTEM::model;
// the controller's margin from its step, -1 when it has none (a template: the
// discarded branch is not compiled)
template <class C>
double controller_margin(const C& c) {{
  if constexpr (nhgen::has_controller_margin<C>::value) return c.singular_margin();
  else return -1;
}}
int main() {{
  double x[{0}], u[{1}], v[{1}], t, dx[{0}], z[{2} + 1], vm[{1}], um[{1}], uc[{1}];
  while (true) {{
    for (auto& a : x) if (std::scanf("%lf", &a) != 1) return 0;
    for (auto& a : u) if (std::scanf("%lf", &a) != 1) return 1;
    for (auto& a : v) if (std::scanf("%lf", &a) != 1) return 1;
    if (std::scanf("%lf", &t) != 1) return 1;
    M::plant::rhs(t, x, u, dx);
    M::transform::to_chained(x, z);
    M::transform::chained_inputs(x, u, vm);
    M::transform::physical_inputs(x, v, um);
    double zj[{2} + 1], vj[{1}];  // the one-pass z and v
    M::transform::to_chained_with_inputs(x, u, zj, vj);
    M::controller c;
    c.reset(t, x);
    c.step(t, x, uc);
    for (double a : dx) std::printf("%.17g ", a);
    for (int i = 0; i < {2}; ++i) std::printf("%.17g ", z[i]);
    for (double a : vm) std::printf("%.17g ", a);
    for (double a : um) std::printf("%.17g ", a);
    for (int i = 0; i < {2}; ++i) std::printf("%.17g ", zj[i]);
    for (double a : vj) std::printf("%.17g ", a);
    for (double a : uc) std::printf("%.17g ", a);
    // the singular margin: the plant's, and the controller's from its step (-1: it has none)
    std::printf("%.17g %.17g ", M::plant::singular_margin(x), controller_margin(c));
    for (int i = 0; i < M::meta::nmon; ++i) std::printf("%.17g ", c.monitors()[i]);
    std::printf("%d\n", c.mode());
  }}
}}
)",
                     nx, nu, nz);
}

bool close(double a, double b, double tol = 1e-12) {
  if (std::isnan(a) || std::isnan(b)) return std::isnan(a) && std::isnan(b);
  return std::fabs(a - b) <= tol * std::max(1.0, std::fabs(b));
}

// The example's emitted files and the driver, compiled with every warning an error.
void emit_and_compile(const AnalysedSystem& p, const ChainedForm* cf, const ControlLaw& law, const std::string& name,
                      const fs::path& dir) {
  fs::create_directories(dir);
  EmitOptions o;
  o.templates_dir = test::source_path("templates");
  o.runtime_dir = test::source_path("runtime");
  o.spec_text = name;
  o.spec_name = name + ".yaml";
  for (const auto& f : emit_system(p.sys, cf, law, o)) std::ofstream(dir / f.name) << f.text;
  const size_t nx = p.sys.n(), nu = p.sys.m(), nz = cf ? cf->coordinates.size() : 0;
  std::string src = driver_source(nx, nu, nz);
  src.replace(src.find("SYSTEM"), 6, system_namespace(p.sys.name));
  std::ofstream(dir / "driver.cpp") << src;
  const std::string cmd =
      fmt::format("c++ -std=c++17 -O1 -Wall -Wextra -Wshadow -Wconversion -Werror -pedantic -I{} -I{} {} -o {} 2>&1",
                  dir.string(), test::source_path("runtime"), (dir / "driver.cpp").string(), (dir / "driver").string());
  test::forbid_in_unit_tier("the C++ compiler");
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
}

// 100 points: the state in the domain, inputs and chained inputs in [-2, 2],
// t in [0, 10]; `input` gets them as the driver reads them.
std::vector<std::vector<double>> sample_points(const Spec& sys, size_t nu, std::string& input) {
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> uni(-2, 2), tt(0, 10);
  std::vector<std::vector<double>> pts;
  for (int k = 0; k < 100; ++k) {
    std::vector<double> pt = test::random_point_in_domain(sys, 1000 + k);
    for (size_t j = 0; j < 2 * nu; ++j) pt.push_back(uni(rng));
    pt.push_back(tt(rng));
    for (double a : pt) input += fmt::format("{:.17g} ", a);
    input += "\n";
    pts.push_back(pt);
  }
  return pts;
}

void check_example(const std::string& name, const std::string& method = "", const std::string& robust = "") {
  AnalysedSystem p = analyse_system(test::example(name));
  if (!robust.empty()) {
    if (!p.sys.controller) p.sys.controller = ControllerSpec{};
    p.sys.controller->robust = robust;
  }
  ControlLaw law = synthesize_law(p, method);
  const ChainedForm* cf = p.chained ? &*p.chained : nullptr;
  const fs::path dir = fs::temp_directory_path() / fmt::format("nhgen_gen_{}_{}_{}", name, law.method, ::getpid());
  emit_and_compile(p, cf, law, name, dir);
  if (::testing::Test::HasFatalFailure()) return;
  const size_t nx = p.sys.n(), nu = p.sys.m(), nz = cf ? cf->coordinates.size() : 0;
  std::string input;
  const std::vector<std::vector<double>> pts = sample_points(p.sys, nu, input);
  std::ofstream(dir / "points.txt") << input;
  FILE* out = popen(fmt::format("{} < {}", (dir / "driver").string(), (dir / "points.txt").string()).c_str(), "r");
  ASSERT_NE(out, nullptr);
  PlantModel pm = plant_model(p.sys, cf);
  int compared = 0;
  std::map<int, int> chosen;  // how often each candidate was chosen at reset
  for (const auto& pt : pts) {
    std::vector<double> got(nx + nz + 3 * nu + nz + nu);
    for (double& g : got) ASSERT_EQ(std::fscanf(out, "%lf", &g), 1);
    double plant_margin = 0, controller_margin = 0;
    ASSERT_EQ(std::fscanf(out, "%lf %lf", &plant_margin, &controller_margin), 2);
    std::vector<double> monitors(law.monitors.size());
    for (double& v : monitors) ASSERT_EQ(std::fscanf(out, "%lf", &v), 1);
    int candidate = -1;
    for (size_t i = 0; i < law.monitors.size() && law.plan; ++i)
      if (law.monitors[i].first == "pre_phase") candidate = static_cast<int>(monitors[i]);
    if (law.plan) {
      ASSERT_GE(candidate, 0) << name << ": a planned law reports its choice";
      ASSERT_LT(candidate, static_cast<int>(law.plan->candidates.size())) << name;
      ++chosen[candidate];
    }
    int mode = -1;
    ASSERT_EQ(std::fscanf(out, "%d", &mode), 1);
    exmap at = p.sys.parameter_values();
    std::vector<numeric> xs;
    for (size_t i = 0; i < nx; ++i) {
      xs.push_back(exact(pt[i]));
      at[p.sys.state[i]] = xs.back();
    }
    for (size_t j = 0; j < nu; ++j) at[p.sys.inputs[j]] = exact(pt[nx + j]);
    if (cf)
      for (size_t r = 0; r < nu; ++r) at[cf->v[r]] = exact(pt[nx + nu + r]);
    const numeric t = exact(pt[nx + 2 * nu]);
    at[p.sys.time] = t;
    size_t k = 0;
    for (size_t i = 0; i < nx; ++i, ++k) EXPECT_TRUE(close(got[k], value(pm.rhs[i], at))) << name << " dx" << i;
    for (size_t i = 0; i < nz; ++i, ++k) EXPECT_TRUE(close(got[k], value(cf->coordinates[i], at))) << name << " z" << i;
    for (size_t r = 0; r < nu; ++r, ++k)
      if (cf) EXPECT_TRUE(close(got[k], value(cf->inputs[r], at))) << name << " v" << r;
    for (size_t j = 0; j < nu; ++j, ++k)
      if (cf) EXPECT_TRUE(close(got[k], value(cf->inverse_inputs[j], at))) << name << " u(v)" << j;
    for (size_t i = 0; i < nz; ++i, ++k) EXPECT_TRUE(close(got[k], value(cf->coordinates[i], at))) << name << " z" << i << " (one pass)";
    for (size_t r = 0; r < nu; ++r, ++k)
      if (cf) EXPECT_TRUE(close(got[k], value(cf->inputs[r], at))) << name << " v" << r << " (one pass)";
    // min |factor| of the singular set, exactly; the controller shares its trigonometry
    double margin = INFINITY;
    if (cf)
      for (const auto& f : cf->singular) margin = std::min(margin, std::fabs(value(f.readable, at)));
    EXPECT_TRUE(close(plant_margin, margin)) << name << " plant margin " << plant_margin << " vs " << margin;
    if (cf && !cf->singular.empty())
      EXPECT_TRUE(close(controller_margin, margin)) << name << " controller margin " << controller_margin << " vs " << margin;
    else
      EXPECT_EQ(controller_margin, -1) << name << ": a controller margin without singular factors";
    ReferenceStep ref = reference_step(p.sys, law, xs, t, candidate);
    EXPECT_EQ(mode, ref.mode) << name;
    if (mode == ref.mode)
      for (size_t j = 0; j < nu; ++j, ++k) EXPECT_TRUE(close(got[k], ref.u[j], 1e-10)) << name << " u" << j << ": " << got[k] << " vs " << ref.u[j];
    ++compared;
  }
  pclose(out);
  EXPECT_EQ(compared, 100);
  for (const auto& [q, count] : chosen) std::printf("%s: candidate %d chosen at %d points\n", name.c_str(), q, count);
  fs::remove_all(dir);
}

TEST(GeneratedCode, FourWheelCar) { check_example("four_wheel_car"); }
TEST(GeneratedCode, FourWheelCarPuol) { check_example("four_wheel_car", "puol"); }
TEST(GeneratedCode, FireTruck) { check_example("fire_truck", "sigma-process"); }
TEST(GeneratedCode, UnderwaterVehicleWithIsm) { check_example("underwater_vehicle", "sigma-process", "ism"); }
TEST(GeneratedCode, UnderwaterVehicleCase2Adaptive) { check_example("underwater_vehicle_case2", "puol", "ism"); }
TEST(GeneratedCode, Manipulator3dof) { check_example("manipulator_3dof", "sigma-process-p"); }
TEST(GeneratedCode, PprPlanar) { check_example("ppr_planar", "sigma-process-p"); }
TEST(GeneratedCode, PprJerk) { check_example("ppr_jerk", "sigma-process-p"); }

}  // namespace
}  // namespace nhgen

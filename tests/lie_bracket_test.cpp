// Brackets of every example against an independent derivation: central
// differences of the fields (each bracket from its two children), plus closed
// forms derived by hand.
#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "algebra/expr_printer.h"
#include "algebra/lie.h"
#include "analysis/larc.h"
#include "spec/expression_parser.h"
#include "spec/spec_loader.h"
#include "test_support.h"

using namespace nhgen;
using namespace GiNaC;

namespace {

Spec load(const std::string& path) {
  Spec s = load_system(path);
  return s;
}

VectorField original(const NamedField& f, const LarcReport&) { return f.readable; }

void check_brackets_numerically(const std::string& path) {
  Spec sys = load(path);
  LarcOptions opt;
  opt.samples = 10;
  LarcReport rep = check_larc(sys, opt);
  std::map<std::string, VectorField> by_name;
  for (const auto& g : rep.generators) by_name[g.name] = original(g, rep);
  for (const auto& b : rep.brackets) by_name[b.name] = original(b, rep);
  int checked = 0;
  for (const auto& b : rep.brackets) {
    ASSERT_TRUE(by_name.count(b.left) && by_name.count(b.right)) << b.name;
    for (unsigned seed = 1; seed <= 3; ++seed) {
      std::vector<double> x = test::random_point_in_domain(sys, seed * 7 + checked);
      std::vector<double> fd = test::bracket_by_differences(by_name[b.left], by_name[b.right], sys, x);
      std::vector<double> sym = test::evaluate(by_name[b.name], sys, x);
      double scale = 1;
      for (double v : fd) scale = std::max(scale, std::fabs(v));
      for (size_t i = 0; i < sys.n(); ++i)
        EXPECT_NEAR(sym[i], fd[i], 1e-5 * scale) << path << " " << b.name << " component " << i;
    }
    ++checked;
  }
  EXPECT_GT(checked, 0) << path;
}

// the components of a named bracket minus the expected closed form vanish
void expect_bracket(const LarcReport& rep, const std::string& name, const std::vector<std::string>& expected,
                    const Spec& sys) {
  NameTable t;
  t.description = "test";
  for (size_t i = 0; i < sys.n(); ++i) t.names[sys.state_names[i]] = sys.state[i];
  for (const auto& p : sys.parameters) t.names[p.name] = p.symbol;
  TrigForm trig;
  for (const auto& b : rep.brackets) {
    if (b.name != name) continue;
    ASSERT_EQ(b.readable.size(), expected.size());
    for (size_t i = 0; i < expected.size(); ++i) {
      ex want = parse_expression(expected[i], t, {"test", 0, 0}, "expected");
      EXPECT_TRUE(trig.is_zero(trig.to_sc(b.readable[i] - want)).zero)
          << name << "[" << i << "] = " << to_spec_string(b.readable[i]) << ", expected " << expected[i];
    }
    return;
  }
  ADD_FAILURE() << "bracket " << name << " not computed";
}

}  // namespace

class EveryExample : public ::testing::TestWithParam<std::string> {};

TEST_P(EveryExample, BracketsAgreeWithFiniteDifferences) { check_brackets_numerically(test::example(GetParam())); }

INSTANTIATE_TEST_SUITE_P(Examples, EveryExample,
                         ::testing::Values("hopping_robot", "fire_truck", "four_wheel_car", "underwater_vehicle",
                                           "manipulator_3dof", "ppr_planar", "ppr_jerk", "surface_vessel"));

TEST(Brackets, NegativeAndConstraintSystemsAgreeWithFiniteDifferences) {
  check_brackets_numerically(test::source_path("tests/data/car_constraints.yaml"));
  check_brackets_numerically(test::source_path("tests/data/unicycle_constraints.yaml"));
}

// Hand derivation, model sign x3' = -x2^2/(1+x2^2) u1 (errata):
// [Y1,Y2] = -dY1/dx2 = (0, 0, 2 x2/(1+x2^2)^2),
// [Y2,[Y1,Y2]] = d/dx2 of that = (0, 0, (2 - 6 x2^2)/(1+x2^2)^3).
TEST(Brackets, HoppingRobotClosedForms) {
  Spec sys = load(test::example("hopping_robot"));
  LarcOptions opt;
  opt.samples = 10;
  LarcReport rep = check_larc(sys, opt);
  expect_bracket(rep, "[g1,g2]", {"0", "0", "2*x2/(1+x2^2)^2"}, sys);
  expect_bracket(rep, "[g2,[g1,g2]]", {"0", "0", "(2-6*x2^2)/(1+x2^2)^3"}, sys);
}

// Car: [g1,g2] = -dg1/dphi = (0, 0, -sec^2(phi)/l, 0);
// [g1,[g1,g2]] = -Dg1 [g1,g2] = (-sin(theta) sec^2(phi)/l, cos(theta) sec^2(phi)/l, 0, 0).
TEST(Brackets, FourWheelCarClosedForms) {
  Spec sys = load(test::example("four_wheel_car"));
  LarcOptions opt;
  opt.samples = 10;
  LarcReport rep = check_larc(sys, opt);
  expect_bracket(rep, "[g1,g2]", {"0", "0", "-sec(phi)^2/l", "0"}, sys);
  expect_bracket(rep, "[g1,[g1,g2]]", {"-sin(theta)*sec(phi)^2/l", "cos(theta)*sec(phi)^2/l", "0", "0"}, sys);
}

// Fire truck, fifth entry of [Y1,Y3] = -dY1_5/dx3 with Y1_5 = -sin(x3-x4+x5) sec x3 sec x4:
// sec x3 sec x4 (cos(x3-x4+x5) + sin(x3-x4+x5) tan x3) = sec^2 x3 sec x4 cos(x4 - x5).
TEST(Brackets, FireTruckY1Y3) {
  Spec sys = load(test::example("fire_truck"));
  LarcOptions opt;
  opt.samples = 10;
  LarcReport rep = check_larc(sys, opt);
  expect_bracket(rep, "[g1,g3]", {"0", "0", "0", "0", "sec(x3)^2*sec(x4)*cos(x4-x5)", "0"}, sys);
}

// Underwater vehicle (4.28): [g1,g3] = -Dg1 g3 with g1 = (cos psi cos th, sin psi cos th, -sin th, 0, 0, 0):
// derived by hand from g3 = (0,0,0, sin phi tan th, cos phi, sin phi sec th).
TEST(Brackets, UnderwaterVehicleG1G3) {
  Spec sys = load(test::example("underwater_vehicle"));
  LarcOptions opt;
  opt.samples = 10;
  LarcReport rep = check_larc(sys, opt);
  // d g1/d theta * cos(phi) + d g1/d psi * sin(phi) sec(theta), negated
  expect_bracket(rep, "[g1,g3]",
                 {"cos(psi)*sin(theta)*cos(phi) + sin(psi)*sin(phi)",
                  "sin(psi)*sin(theta)*cos(phi) - cos(psi)*sin(phi)", "cos(theta)*cos(phi)", "0", "0", "0"},
                 sys);
}

TEST(Brackets, AdjointIteratesAndAntisymmetry) {
  Spec sys = load(test::example("four_wheel_car"));
  TrigForm trig;
  FieldCalculus calc(trig, sys.state);
  VectorField g1 = calc.to_sc(sys.input_fields[0]), g2 = calc.to_sc(sys.input_fields[1]);
  VectorField a = calc.ad(g1, g2, 2), b = calc.bracket(g1, calc.bracket(g1, g2));
  VectorField c = calc.bracket(g2, g1), d = calc.bracket(g1, g2);
  for (size_t i = 0; i < a.size(); ++i) {
    EXPECT_TRUE(trig.is_zero(a[i] - b[i]).zero);
    EXPECT_TRUE(trig.is_zero(c[i] + d[i]).zero);
  }
  // L_g1 x = cos(theta)
  EXPECT_TRUE(trig.is_zero(calc.lie_derivative(sys.state[0], g1) - trig.to_sc(cos(sys.state[2]))).zero);
}

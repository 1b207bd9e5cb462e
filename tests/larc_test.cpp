// LARC / accessibility verdicts, depths, bases and singular sets of the
// examples; systems that must fail.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

#include "algebra/determinant.h"
#include "algebra/expr_printer.h"
#include "algebra/lie.h"
#include "analysis/larc.h"
#include "spec/expression_parser.h"
#include "spec/spec_loader.h"
#include "test_support.h"

using namespace nhgen;
using namespace GiNaC;

namespace {

LarcReport analyze(const std::string& path, Spec* out = nullptr) {
  Spec s = load_system(path);
  LarcOptions opt;
  opt.samples = 200;
  LarcReport r = check_larc(s, opt);
  if (out) *out = s;
  return r;
}

const SingularFactor* find_factor(const LarcReport& r, const std::string& printed) {
  for (const auto& f : r.singular)
    if (to_spec_string(f.readable) == printed) return &f;
  return nullptr;
}

std::string factor_list(const LarcReport& r) {
  std::string s;
  for (const auto& f : r.singular) s += to_spec_string(f.readable) + "; ";
  return s;
}

// The symbolic determinant agrees with the determinant of the numerically
// evaluated basis matrix at random points.
void expect_determinant_consistent(const Spec& sys, const LarcReport& r) {
  ASSERT_TRUE(r.has_determinant);
  std::vector<VectorField> basis;
  for (const auto& name : r.basis) {
    for (const auto& g : r.generators)
      if (g.name == name) basis.push_back(g.readable);
    for (const auto& b : r.brackets)
      if (b.name == name) basis.push_back(b.readable);
  }
  ASSERT_EQ(basis.size(), sys.n());
  for (unsigned seed = 1; seed <= 5; ++seed) {
    std::vector<double> x = test::random_point_in_domain(sys, seed);
    Eigen::MatrixXd M(sys.n(), sys.n());
    for (size_t j = 0; j < sys.n(); ++j) {
      std::vector<double> v = test::evaluate(basis[j], sys, x);
      for (size_t i = 0; i < sys.n(); ++i) M(i, j) = v[i];
    }
    double det = test::evaluate({r.determinant}, sys, x)[0];
    EXPECT_NEAR(det, M.determinant(), 1e-9 * std::max(1.0, std::fabs(det))) << sys.name;
  }
}

}  // namespace

TEST(Larc, FourWheelCar) {
  Spec sys;
  LarcReport r = analyze(test::example("four_wheel_car"), &sys);
  EXPECT_TRUE(r.holds);
  EXPECT_EQ(r.generic_rank, 4u);
  EXPECT_EQ(r.depth, 3);
  EXPECT_EQ(r.basis, (std::vector<std::string>{"g1", "g2", "[g1,g2]", "[g1,[g1,g2]]"}));
  EXPECT_TRUE(r.rank_exact);
  expect_determinant_consistent(sys, r);
  // det = 1/(l^2 cos^4 phi): a pole at cos(phi) = 0, outside |phi| < pi/2
  const SingularFactor* f = find_factor(r, "cos(phi)");
  ASSERT_NE(f, nullptr) << factor_list(r);
  EXPECT_EQ(f->kind, SingularFactor::Kind::kPole);
  EXPECT_EQ(f->in_domain, false);
  EXPECT_EQ(r.samples.rank_deficient, 0);
  EXPECT_GT(r.samples.min_singular_value, 0.1);
}

TEST(Larc, HoppingRobotSingularFactorRestoredByDepthThreeBracket) {
  Spec sys;
  LarcReport r = analyze(test::example("hopping_robot"), &sys);
  EXPECT_TRUE(r.holds);
  EXPECT_EQ(r.depth, 2);
  EXPECT_EQ(r.basis, (std::vector<std::string>{"g1", "g2", "[g1,g2]"}));
  expect_determinant_consistent(sys, r);
  // det[g1, g2, [g1,g2]] = 2 x2/(1+x2^2)^2 vanishes at x2 = 0; [g2,[g1,g2]] = 2 there
  const SingularFactor* f = find_factor(r, "x2");
  ASSERT_NE(f, nullptr) << factor_list(r);
  EXPECT_EQ(f->kind, SingularFactor::Kind::kZero);
  EXPECT_EQ(f->in_domain, true);
  EXPECT_TRUE(f->resolved);
  EXPECT_EQ(f->how, "symbolic");
  EXPECT_EQ(f->restored_by, (std::vector<std::string>{"[g2,[g1,g2]]"}));
  // 1 + x2^2 has no real zero: proved outside the domain
  const SingularFactor* p = find_factor(r, "x2^2 + 1");
  ASSERT_NE(p, nullptr) << factor_list(r);
  EXPECT_EQ(p->in_domain, false);
}

// The thesis' extended matrix G = [Y1, Y2, [Y2,[Y1,Y2]]]: its determinant is
// (2 - 6 x2^2)/(1 + x2^2)^3, zero at x2 = +-1/sqrt(3) (errata).
TEST(Larc, HoppingRobotThesisExtendedMatrixIsSingularAtOneOverSqrt3) {
  Spec sys = load_system(test::example("hopping_robot"));
  TrigForm trig;
  FieldCalculus calc(trig, sys.state);
  VectorField y1 = calc.to_sc(sys.input_fields[0]), y2 = calc.to_sc(sys.input_fields[1]);
  VectorField y3 = calc.bracket(y2, calc.bracket(y1, y2));
  FactoredDeterminant d = factored_determinant({y1, y2, y3}, trig);
  const symbol& x2 = sys.state[1];
  ex expected = (2 - 6 * pow(x2, 2)) / pow(1 + pow(x2, 2), 3);
  EXPECT_TRUE(trig.is_zero(d.value() - expected).zero);
  bool found = false;
  for (const auto& [g, k] : d.factors)
    if (k > 0 && (normal(g - (3 * pow(x2, 2) - 1)).is_zero() || normal(g + (3 * pow(x2, 2) - 1)).is_zero())) found = true;
  EXPECT_TRUE(found);
  EXPECT_TRUE(normal(d.value().subs(x2 == 1 / sqrt(ex(3)))).is_zero());
  EXPECT_TRUE(normal(d.value().subs(x2 == -1 / sqrt(ex(3)))).is_zero());
}

TEST(Larc, FireTruckFactorCosX4MinusX5MeetsTheDomainAndIsResolved) {
  Spec sys;
  LarcReport r = analyze(test::example("fire_truck"), &sys);
  EXPECT_EQ(r.generic_rank, 6u);
  EXPECT_EQ(r.depth, 3);
  expect_determinant_consistent(sys, r);
  const SingularFactor* f = find_factor(r, "cos(x4 - x5)");
  ASSERT_NE(f, nullptr) << factor_list(r);
  EXPECT_EQ(f->kind, SingularFactor::Kind::kZero);
  EXPECT_EQ(f->in_domain, true);  // the thesis' manifold does not exclude it
  EXPECT_TRUE(f->resolved);
  EXPECT_FALSE(f->restored_by.empty());
  EXPECT_TRUE(r.holds);
}

TEST(Larc, UnderwaterVehicleDepthTwo) {
  Spec sys;
  LarcReport r = analyze(test::example("underwater_vehicle"), &sys);
  EXPECT_TRUE(r.holds);
  EXPECT_EQ(r.depth, 2);
  EXPECT_EQ(r.generic_rank, 6u);
  expect_determinant_consistent(sys, r);
  EXPECT_NE(find_factor(r, "cos(theta)"), nullptr) << factor_list(r);
}

TEST(Larc, SecondOrderSystemsAreAccessible) {
  for (const char* name : {"manipulator_3dof", "ppr_planar", "surface_vessel"}) {
    Spec sys;
    LarcReport r = analyze(test::example(name), &sys);
    EXPECT_TRUE(r.with_drift) << name;
    EXPECT_EQ(r.generic_rank, 6u) << name;
    EXPECT_TRUE(r.holds) << name << ": " << factor_list(r);
    expect_determinant_consistent(sys, r);
  }
}

TEST(Larc, ThirdOrderPprSpansNineDimensions) {
  Spec sys;
  LarcReport r = analyze(test::example("ppr_jerk"), &sys);
  EXPECT_EQ(sys.n(), 9u);
  EXPECT_EQ(r.generic_rank, 9u);
  EXPECT_TRUE(r.with_drift);
  EXPECT_TRUE(r.holds) << factor_list(r);
  expect_determinant_consistent(sys, r);
}

TEST(Larc, IntegrablePairFails) {
  LarcReport r = analyze(test::source_path("tests/data/integrable_pair.yaml"));
  EXPECT_FALSE(r.holds);
  EXPECT_EQ(r.generic_rank, 2u);
  EXPECT_FALSE(r.vanishing.empty());  // [g1,g2] = 0
}

TEST(Larc, IntegrableConstraintFails) {
  LarcReport r = analyze(test::source_path("tests/data/integrable_constraint.yaml"));
  EXPECT_FALSE(r.holds);
  EXPECT_EQ(r.generic_rank, 2u);
}

TEST(Larc, UnicycleFromConstraintsHolds) {
  LarcReport r = analyze(test::source_path("tests/data/unicycle_constraints.yaml"));
  EXPECT_TRUE(r.holds);
  EXPECT_EQ(r.depth, 2);
}

TEST(Larc, TwoTrailerDeterminantIsAProductOfCosines) {
  Spec sys = parse_system(R"(name: ntrailer_2
states: [x, y, phi, theta0, theta1, theta2]
inputs: [u1, u2]
parameters: {L: 1.0, d1: 1.0, d2: 1.0}
dynamics:
  x: cos(theta2)*cos(theta1 - theta2)*cos(theta0 - theta1)*u1
  y: sin(theta2)*cos(theta1 - theta2)*cos(theta0 - theta1)*u1
  phi: u2
  theta0: tan(phi)/L*u1
  theta1: sin(theta0 - theta1)/d1*u1
  theta2: sin(theta1 - theta2)/d2*cos(theta0 - theta1)*u1
domain:
  phi: [-1.2, 1.2]
  theta2: [-0.7, 0.7]
  theta0: [-0.7, 0.7]
  theta1: [-0.7, 0.7]
)",
                            "ntrailer_2.yaml");
  LarcOptions opt;
  opt.samples = 100;
  LarcReport r = check_larc(sys, opt);
  EXPECT_TRUE(r.holds);
  EXPECT_EQ(r.depth, 5);
  expect_determinant_consistent(sys, r);
  const SingularFactor* f = find_factor(r, "cos(theta0 - theta1)");
  ASSERT_NE(f, nullptr) << factor_list(r);
  EXPECT_EQ(f->in_domain, false);  // |theta0 - theta1| < 1.4 < pi/2: proved by intervals
}

// A field undefined at one sample point (a pole hit by chance) must not shrink
// the basis: every seed gives the same verdict and basis size.
TEST(Larc, VerdictDoesNotDependOnTheSeed) {
  Spec sys = load_system(test::example("four_wheel_car"));
  for (uint64_t seed = 1; seed <= 60; ++seed) {
    LarcOptions opt;
    opt.samples = 5;
    opt.seed = seed;
    LarcReport r = check_larc(sys, opt);
    EXPECT_TRUE(r.holds) << "seed " << seed;
    EXPECT_EQ(r.basis.size(), 4u) << "seed " << seed;
  }
}

// The car's rolling constraints: the admissible fields are cleared of common
// factors that only sin^2 + cos^2 = 1 reveals, so no spurious singular set.
TEST(Larc, CarFromRollingConstraintsHasDeterminantLSquared) {
  Spec sys;
  LarcReport r = analyze(test::source_path("tests/data/car_constraints.yaml"), &sys);
  EXPECT_TRUE(r.holds) << factor_list(r);
  ASSERT_TRUE(r.has_determinant);
  TrigForm trig;
  ex l = sys.parameters[0].symbol;
  EXPECT_TRUE(trig.is_zero(trig.to_sc(r.determinant) - pow(l, 2)).zero || trig.is_zero(trig.to_sc(r.determinant) + pow(l, 2)).zero)
      << to_spec_string(r.determinant);
}

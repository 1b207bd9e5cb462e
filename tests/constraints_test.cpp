// Pfaffian constraints: Frobenius integrability, exactness (thesis 3.9) and the
// admissible fields A(q) g = 0.
#include <gtest/gtest.h>

#include "algebra/trig_form.h"
#include "analysis/constraints.h"
#include "spec/spec_loader.h"
#include "test_support.h"

using namespace nhgen;
using namespace GiNaC;

namespace {
void expect_admissible(const Spec& sys) {
  TrigForm trig;
  for (const auto& c : sys.constraints)
    for (const auto& g : sys.input_fields) {
      ex dot = 0;
      for (size_t j = 0; j < sys.n(); ++j) dot += c.covector[j] * g[j];
      EXPECT_TRUE(trig.is_zero(trig.to_sc(dot)).zero) << c.text;
    }
}
}  // namespace

TEST(Constraints, CarRollingConstraintsAreNonholonomic) {
  Spec sys = load_system(test::source_path("tests/data/car_constraints.yaml"));
  EXPECT_EQ(sys.input_fields.size(), 2u);
  expect_admissible(sys);
  ConstraintReport r = check_constraints(sys);
  ASSERT_EQ(r.each.size(), 2u);
  for (const auto& c : r.each) {
    EXPECT_FALSE(c.integrable) << c.text;
    EXPECT_FALSE(c.exact) << c.text;
    EXPECT_FALSE(c.witness.empty());
  }
  EXPECT_FALSE(r.set_integrable);
  EXPECT_EQ(r.distribution_rank, 3u);
  // the distribution's rank points come from the seed's own stream: another seed, the same rank
  const ConstraintReport other = check_constraints(sys, 987654321);
  EXPECT_EQ(other.distribution_rank, 3u);
  EXPECT_FALSE(other.set_integrable);
}

TEST(Constraints, IntegrableButNotExact) {
  Spec sys = load_system(test::source_path("tests/data/integrable_constraint.yaml"));
  expect_admissible(sys);
  ConstraintReport r = check_constraints(sys);
  ASSERT_EQ(r.each.size(), 1u);
  EXPECT_TRUE(r.each[0].integrable);
  EXPECT_FALSE(r.each[0].exact);
  EXPECT_TRUE(r.set_integrable);
}

TEST(Constraints, ExactConstraintIsIntegrable) {
  // y dx + x dy = d(x y): exact, hence integrable
  Spec sys = parse_system("name: exact\nstates: [x, y, z]\nconstraints:\n  - y*x_dot + x*y_dot\n", "exact.yaml");
  ConstraintReport r = check_constraints(sys);
  EXPECT_TRUE(r.each[0].exact);
  EXPECT_TRUE(r.each[0].integrable);
  EXPECT_TRUE(r.set_integrable);
  EXPECT_EQ(sys.input_fields.size(), 2u);
}

TEST(Constraints, UnicycleFieldsAreCleared) {
  Spec sys = load_system(test::source_path("tests/data/unicycle_constraints.yaml"));
  expect_admissible(sys);
  ASSERT_EQ(sys.input_fields.size(), 2u);
  // no denominators left in the admissible fields
  for (const auto& g : sys.input_fields)
    for (const ex& c : g) EXPECT_TRUE(is_a<numeric>(normal(TrigForm().to_sc(c)).denom())) << c;
}

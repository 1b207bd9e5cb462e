// Tri-state LARC verdicts (issue 9, "wrong verdicts"): "fails" only with a
// proof, "undecided up to depth D" at the bound, the depth raised on a
// singular factor and at equilibria. Every expectation is derived by hand in
// the spec's comment or below, or by the SymPy scripts in tests/specs/.
#include <gtest/gtest.h>

#include <algorithm>

#include <nlohmann/json.hpp>

#include "algebra/expr_printer.h"
#include "analysis/larc.h"
#include "spec/spec_loader.h"
#include "test_support.h"

using namespace nhgen;
using nlohmann::json;

namespace {

LarcReport analyze(const std::string& spec, int max_depth = 0, Spec* out = nullptr) {
  Spec s = load_system(test::source_path("tests/specs/" + spec + ".yaml"));
  LarcOptions opt;
  opt.samples = 50;
  opt.max_depth = max_depth;
  LarcReport r = check_larc(s, opt);
  if (out) *out = s;
  return r;
}

const SingularFactor* factor(const LarcReport& r, const std::string& printed) {
  for (const auto& f : r.singular)
    if (to_spec_string(f.readable) == printed) return &f;
  return nullptr;
}

}  // namespace

// g1 = (x, 0), g2 = (0, x): L_g1 x = x, L_g2 x = 0, both zero on x = 0.
TEST(Verdict, FieldsTangentToTheFactorFailWithAProof) {
  LarcReport r = analyze("tangent_fields");
  EXPECT_EQ(r.generic_rank, 2u);
  EXPECT_EQ(r.verdict, Verdict::kFails);
  EXPECT_FALSE(r.holds);
  const SingularFactor* f = factor(r, "x");
  ASSERT_NE(f, nullptr);
  EXPECT_EQ(f->kind, SingularFactor::Kind::kZero);
  EXPECT_EQ(f->multiplicity, 2);  // det = x^2
  EXPECT_EQ(f->in_domain, true);
  EXPECT_TRUE(f->invariant);
  EXPECT_FALSE(f->resolved);
  EXPECT_NE(r.reason.find("tangent to x = 0"), std::string::npos) << r.reason;
}

// g2 = (0, x^3): ad_g1^3 g2 = (0, 6) restores the rank on x = 0 at depth 4,
// beyond the default maximum depth n = 2 (bound n + 4 = 6).
TEST(Verdict, DepthIsRaisedOnAFactorUntilResolved) {
  LarcReport r = analyze("deep_factor_x3");
  EXPECT_EQ(r.max_depth, 2);
  EXPECT_EQ(r.depth_bound, 6);
  EXPECT_EQ(r.verdict, Verdict::kHolds);
  const SingularFactor* f = factor(r, "x");
  ASSERT_NE(f, nullptr);
  EXPECT_EQ(f->multiplicity, 3);
  EXPECT_TRUE(f->resolved);
  EXPECT_FALSE(f->invariant);
  EXPECT_EQ(f->resolved_depth, 4);
  EXPECT_EQ(f->how, "symbolic");
  EXPECT_EQ(f->restored_by, (std::vector<std::string>{"[g1,[g1,[g1,g2]]]"}));
}

// g2 = (0, x^7) needs depth 8 on x = 0: undecided at the default bound 6,
// holds when the bound is 8 (--depth 8).
TEST(Verdict, UnresolvedAtTheBoundIsUndecidedNotFails) {
  LarcReport r = analyze("deep_factor_x7");
  EXPECT_EQ(r.verdict, Verdict::kUndecided);
  EXPECT_FALSE(r.holds);
  const SingularFactor* f = factor(r, "x");
  ASSERT_NE(f, nullptr);
  EXPECT_FALSE(f->resolved);
  EXPECT_FALSE(f->invariant);  // L_g1 x = 1
  EXPECT_EQ(f->depth_reached, 6);
  EXPECT_NE(f->detail.find("rank 1 up to depth 6"), std::string::npos) << f->detail;
  LarcReport deep = analyze("deep_factor_x7", 8);
  EXPECT_EQ(deep.verdict, Verdict::kHolds);
  const SingularFactor* g = factor(deep, "x");
  ASSERT_NE(g, nullptr);
  EXPECT_EQ(g->resolved_depth, 8);
}

// The deepening's soft budget ends it with "undecided" and says which budget.
TEST(Verdict, DeepeningBudgetEndsWithUndecided) {
  Spec s = load_system(test::source_path("tests/specs/deep_factor_x7.yaml"));
  LarcOptions opt;
  opt.samples = 10;
  opt.max_depth = 8;  // the bound alone would resolve it (above)
  opt.max_brackets = 5;
  LarcReport r = check_larc(s, opt);
  EXPECT_EQ(r.verdict, Verdict::kUndecided);
  const SingularFactor* f = factor(r, "x");
  ASSERT_NE(f, nullptr);
  EXPECT_FALSE(f->resolved);
  EXPECT_LT(f->depth_reached, 8);
  EXPECT_NE(f->detail.find("the budget of 5 Hall elements was spent"), std::string::npos) << f->detail;
}

TEST(Verdict, CliSaysUndecidedWithHoldsNullAndExitZero) {
  test::CommandResult r = test::run_nhgen("analyze '" + test::source_path("tests/specs/deep_factor_x7.yaml") + "' --samples 10");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("verdict: LARC undecided up to depth 6: on x = 0 the rank is not full up to depth 6"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("UNDECIDED: no bracket up to depth 6 restores full rank there"), std::string::npos) << r.out;
  test::CommandResult j = test::run_nhgen("analyze '" + test::source_path("tests/specs/deep_factor_x7.yaml") + "' --json --samples 10");
  ASSERT_EQ(j.status, 0) << j.err;
  json L = json::parse(j.out)["larc"];
  EXPECT_TRUE(L["holds"].is_null());
  EXPECT_EQ(L["verdict"], "undecided");
  EXPECT_EQ(L["depth_bound"], 6);
  EXPECT_EQ(L["unresolved"], json::array({"x"}));
  test::CommandResult t = test::run_nhgen("analyze '" + test::source_path("tests/specs/tangent_fields.yaml") + "' --json --samples 10");
  ASSERT_EQ(t.status, 0) << t.err;
  json T = json::parse(t.out)["larc"];
  EXPECT_EQ(T["holds"], false);
  EXPECT_EQ(T["verdict"], "fails");
  EXPECT_EQ(T["singular_factors"][0]["status"], "fails");
}

// fuzz/findings.md F2: E = exp nested 10 deep overflows CLN at every sampled
// theta. The system is controllable (det(g1, g2, [g1, g2]) = -(E' cos + E sin),
// see the spec), so the only honest answers are "undecided" or a work limit:
// before the fix the overflow escaped as exit 3, and treating it as a pole gave
// a false "fails".
TEST(Verdict, FieldsThatOverflowAtEverySampleAreNoEvidence) {
  LarcReport r = analyze("exp_tower_unicycle");
  EXPECT_EQ(r.verdict, Verdict::kUndecided) << r.reason;
  EXPECT_FALSE(r.generic_closed);
  EXPECT_GT(r.overflowed_evaluations, 0);
  EXPECT_NE(r.reason.find("left the floating-point range"), std::string::npos) << r.reason;
  const std::string spec = "'" + test::source_path("tests/specs/exp_tower_unicycle.yaml") + "'";
  test::CommandResult a = test::run_nhgen("analyze " + spec + " --json --samples 10");
  ASSERT_EQ(a.status, 0) << a.err;
  EXPECT_TRUE(json::parse(a.out)["larc"]["holds"].is_null());
  // the chained-form search cannot decide the candidates whose rank tests
  // overflow: they are marked undecided, never "no", and the search goes on
  test::CommandResult c = test::run_nhgen("analyze " + spec + " --find-chained --json --samples 10");
  ASSERT_EQ(c.status, 0) << c.err;
  json cands = json::parse(c.out)["chained_candidates"];
  int undecided = 0;
  for (const auto& k : cands) {
    EXPECT_EQ(k["works"], false);
    if (k["undecided"] == true) {
      ++undecided;
      EXPECT_NE(k["reason"].get<std::string>().find("floating-point range"), std::string::npos) << k.dump();
    }
  }
  // (x | y) and (y | x) need the rank of {g1, g2, [g1, g2]}, which overflows;
  // the other four fail by counting coordinates, which needs no evaluation
  EXPECT_EQ(undecided, 2) << cands.dump();
  test::CommandResult t = test::run_nhgen("analyze " + spec + " --find-chained --samples 10");
  EXPECT_NE(t.out.find("no candidate proved; 2 undecided"), std::string::npos) << t.out;
}

// z1' = u1, z2' = u2, z_k' = z_(k-1) u1 (n = 5): ad_g1^k g2 = +-e_(k+2), so the
// rank is d + 1 at depth d and 5 at depth 4. With --depth 3 the rank is 4 and
// [g1, ad_g1^2 g2] = +-e5 leaves the span: not closed, hence undecided.
TEST(Verdict, GenericRankShortWithinAnExplicitDepthIsUndecided) {
  Spec s = parse_system(R"(name: chain5
order: 1
states: [z1, z2, z3, z4, z5]
inputs: [u1, u2]
dynamics:
  z1: u1
  z2: u2
  z3: z2*u1
  z4: z3*u1
  z5: z4*u1
)",
                          "chain5.yaml");
  LarcOptions opt;
  opt.samples = 10;
  opt.max_depth = 3;
  LarcReport r = check_larc(s, opt);
  EXPECT_EQ(r.generic_rank, 4u);
  EXPECT_FALSE(r.generic_closed);
  EXPECT_EQ(r.verdict, Verdict::kUndecided);
  opt.max_depth = 0;
  LarcReport full = check_larc(s, opt);
  EXPECT_EQ(full.verdict, Verdict::kHolds);
  EXPECT_EQ(full.depth, 4);
}

// [g1, g2] = 0 for g1 = (1, 0, x2), g2 = (0, 1, x1): a closed distribution of rank 2.
TEST(Verdict, CommutingPairFailsWithTheClosureProof) {
  Spec s = load_system(test::source_path("tests/data/integrable_pair.yaml"));
  LarcOptions opt;
  opt.samples = 10;
  LarcReport r = check_larc(s, opt);
  EXPECT_EQ(r.verdict, Verdict::kFails);
  EXPECT_TRUE(r.generic_closed);
  EXPECT_EQ(r.generic_rank, 2u);
}

// Car with three on-axle trailers over a domain meeting theta0 - theta1 = +-pi/2
// (|theta0| < 1.2, |theta1| < 0.7): controllable everywhere (Laumond 1993);
// on that factor the rank is 6 up to depth 7 and 7 at depth 8 (Jean 1996;
// tests/specs/ntrailer_3_rank.py recomputes it in other coordinates).
TEST(Verdict, ThreeTrailerCarHoldsResolvedAtDepthEight) {
  LarcReport r = analyze("ntrailer_3_wide");
  EXPECT_EQ(r.max_depth, 7);
  EXPECT_EQ(r.generic_rank, 7u);
  EXPECT_EQ(r.verdict, Verdict::kHolds) << r.reason;
  const SingularFactor* f = factor(r, "cos(theta0 - theta1)");
  ASSERT_NE(f, nullptr);
  EXPECT_EQ(f->in_domain, true);
  EXPECT_TRUE(f->resolved);
  EXPECT_EQ(f->resolved_depth, 8);
  EXPECT_EQ(f->how, "symbolic");  // exact points on both branches sin = +-1
  LarcReport seven = analyze("ntrailer_3_wide", 7);
  EXPECT_EQ(seven.verdict, Verdict::kUndecided);
  const SingularFactor* g = factor(seven, "cos(theta0 - theta1)");
  ASSERT_NE(g, nullptr);
  EXPECT_FALSE(g->resolved);
  EXPECT_NE(g->detail.find("rank 6 up to depth 7"), std::string::npos) << g->detail;
}

// Six-state vessel at rest (u = v = r = 0, drift 0): g1 = e_u/m11, g2 = e_r/m33;
// [f, g] = -Df g gives e_x and e_psi (rank 4 at depth 2); [g1, [f, g2]] =
// e_v/(m22 m33) (rank 5 at depth 3); [f, [g1, [f, g2]]] has the e_y component
// -cos(psi)/(m22 m33) (rank 6 at depth 4). Cross-check: tests/specs/surface_vessel_6_rank.py.
TEST(Verdict, VesselEquilibriumNeedsDepthFour) {
  LarcReport r = analyze("surface_vessel_6");
  EXPECT_TRUE(r.with_drift);
  EXPECT_EQ(r.verdict, Verdict::kHolds) << r.reason;
  ASSERT_EQ(r.equilibria.size(), 1u);
  const PointCheck& e = r.equilibria[0];
  EXPECT_EQ(e.label, "the origin");
  EXPECT_TRUE(e.full());
  EXPECT_TRUE(e.exact);
  EXPECT_EQ(e.depth, 4);
  EXPECT_EQ(e.rank_by_depth, (std::vector<std::pair<int, size_t>>{{1, 2}, {2, 4}, {3, 5}, {4, 6}}));
  // bounded at depth 3: rank 5 at the origin, undecided
  LarcReport three = analyze("surface_vessel_6", 3);
  EXPECT_EQ(three.verdict, Verdict::kUndecided);
  ASSERT_EQ(three.equilibria.size(), 1u);
  EXPECT_EQ(three.equilibria[0].rank, 5u);
  EXPECT_FALSE(three.equilibria[0].full());
  test::CommandResult t = test::run_nhgen("analyze '" + test::source_path("tests/specs/surface_vessel_6.yaml") + "' --samples 10");
  ASSERT_EQ(t.status, 0) << t.err;
  EXPECT_NE(t.out.find("at the origin (x = 0, y = 0, psi = 0, u = 0, v = 0, r = 0): rank 6 at depth 4 (exact over Q)"),
            std::string::npos) << t.out;
}

// h = x^2 + y^2 - 1 cannot be solved for one state: the invariance proof is the
// exact division L_g2 h = 2 (x^2 + y^2) h (and L_g1 h = 0).
TEST(Verdict, InvariantCircleFailsByExactDivision) {
  LarcReport r = analyze("invariant_circle");
  EXPECT_EQ(r.verdict, Verdict::kFails);
  const SingularFactor* f = factor(r, "x^2 + y^2 - 1");
  ASSERT_NE(f, nullptr);
  EXPECT_EQ(f->in_domain, true);
  EXPECT_TRUE(f->invariant);
  EXPECT_NE(f->proof.find("exact polynomial division"), std::string::npos) << f->proof;
}

// 1 - cos(x): every L_g h vanishes on x = 0 only because dh does; no false
// proof of failure, and [g1, [g1, g2]] = (0, 1) there resolves it at depth 3.
TEST(Verdict, FactorWithVanishingDifferentialIsNotAFalseProof) {
  LarcReport r = analyze("one_minus_cos");
  EXPECT_EQ(r.verdict, Verdict::kHolds) << r.reason;
  ASSERT_EQ(r.singular.size(), 1u);
  const SingularFactor& f = r.singular[0];
  EXPECT_FALSE(f.invariant);
  EXPECT_TRUE(f.resolved);
  EXPECT_EQ(f.resolved_depth, 3);
  EXPECT_EQ(f.restored_by, (std::vector<std::string>{"[g1,[g1,g2]]"}));
}

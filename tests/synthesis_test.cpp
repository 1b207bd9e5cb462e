// Synthesis: certificates of the working stabilizers on every example, the
// sigma identity, and the reference numbers of the stabilizers note (7.2)
// reproduced by simulating the same law, gains and initial state.
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <Eigen/Dense>
#include <unsupported/Eigen/KroneckerProduct>
#include <cmath>

#include "synthesis/analysed_system.h"
#include "sim/law_simulator.h"
#include "spec/spec_error.h"
#include "synthesis/linear_design.h"
#include "synthesis/method.h"
#include "test_support.h"

namespace nhgen {
namespace {

struct Measured {
  LawSimResult sim;
  double settle = 0;
};

AnalysedSystem pipeline(const std::string& path, const std::map<std::string, double>& gains = {},
                  const std::vector<double>& poles = {}) {
  AnalysedSystem p = analyse_system(path);
  ControllerSpec c = p.sys.controller ? *p.sys.controller : ControllerSpec{};
  for (const auto& [k, v] : gains) c.gains[k] = v;
  if (!poles.empty()) c.poles = poles;
  p.sys.controller = c;
  return p;
}

Measured run(const AnalysedSystem& p, const std::string& method, const std::vector<double>& x0, double t_final,
             double radius = 1e-3) {
  ControlLaw law = synthesize_law(p, method);
  LawSimOptions o;
  o.t_final = t_final;
  Measured m;
  m.sim = simulate_law(p.sys, p.chained ? &*p.chained : nullptr, law, x0, o);
  m.settle = m.sim.settling_time(radius, o.dt);
  return m;
}

std::string data(const std::string& name) { return test::source_path("tests/data/chained/" + name + ".yaml"); }

void print(const std::string& what, const Measured& m) {
  std::printf("%s: settle %.3f s, max|u| %.4g, effort %.4g, TV %.4g, final |x| %.3g\n", what.c_str(), m.settle,
              m.sim.max_abs_input, m.sim.control_effort, m.sim.chattering, m.sim.final_norm);
}

TEST(SigmaProcessReference, ChainedN3) {
  // note 7.2: k = 1, poles -2, -2.5, from (1,1,1): 6.9 s, max|u| 5.0, effort 3.8, TV 8.7
  Measured m = run(pipeline(data("chained_n3"), {{"kappa", 0}}, {-2, -2.5}), "sigma-process", {1, 1, 1}, 20);
  print("n3", m);
  EXPECT_NEAR(m.settle, 6.9, 0.35);
  EXPECT_NEAR(m.sim.max_abs_input, 5.0, 0.25);
  EXPECT_NEAR(m.sim.control_effort, 3.8, 0.2);
  EXPECT_NEAR(m.sim.chattering, 8.7, 0.45);
}

TEST(SigmaProcessReference, ChainedN4) {
  // note 7.2: poles -2, -2.5, -3 from (1,1,1,1): 7.0 s, 52, 220, 89
  Measured m = run(pipeline(data("chained_n4"), {{"kappa", 0}}, {-2, -2.5, -3}), "sigma-process", {1, 1, 1, 1}, 20);
  print("n4", m);
  EXPECT_NEAR(m.settle, 7.0, 0.35);
  EXPECT_NEAR(m.sim.max_abs_input, 52, 2.6);
  EXPECT_NEAR(m.sim.control_effort, 220, 11);
  EXPECT_NEAR(m.sim.chattering, 89, 4.5);
}


TEST(SigmaProcessReference, ChainedN4FromZeroWithPrePhase) {
  // note 7.2: x1(0) = 0, pre-phase 1 s, from (0, .5, .5, .5): 8.0 s, 70, 402, 191
  // (the note's pre-phase holds the heads: m_pre = 0)
  Measured m = run(pipeline(data("chained_n4"), {{"kappa", 0}, {"m_pre", 0}}, {-2, -2.5, -3}), "sigma-process",
                   {0, .5, .5, .5}, 20);
  print("n4 pre-phase", m);
  EXPECT_EQ(m.sim.modes_visited.front(), "open-loop");
  EXPECT_NEAR(m.settle, 8.0, 0.4);
  EXPECT_NEAR(m.sim.max_abs_input, 70, 3.5);
  EXPECT_NEAR(m.sim.control_effort, 402, 20);
  EXPECT_NEAR(m.sim.chattering, 191, 9.5);
}

TEST(SigmaProcessReference, ChainedN5FastPoles) {
  // note 7.2: 8.1 s, 614, 2.6e4, 1.3e3
  Measured m =
      run(pipeline(data("chained_n5"), {{"kappa", 0}}, {-2, -2.5, -3, -3.5}), "sigma-process", {1, 1, 1, 1, 1}, 20);
  print("n5", m);
  EXPECT_NEAR(m.settle, 8.1, 0.4);
  EXPECT_NEAR(m.sim.max_abs_input, 614, 31);
  EXPECT_NEAR(m.sim.control_effort, 2.6e4, 1.3e3);
  EXPECT_NEAR(m.sim.chattering, 1.3e3, 65);
}

TEST(SigmaProcessReference, Multichain) {
  // note 7.2: chains 3 and 2 from (1, .5, -.4, .3, .6, -.2): 6.9 s, 52, 201, 85
  Measured m = run(pipeline(data("multichain"), {{"kappa", 0}}, {-2, -2.5, -3}), "sigma-process",
                   {1, .5, -.4, .3, .6, -.2}, 20);
  print("multichain", m);
  EXPECT_NEAR(m.settle, 6.9, 0.35);
  EXPECT_NEAR(m.sim.max_abs_input, 52, 2.6);
  EXPECT_NEAR(m.sim.control_effort, 201, 10);
  EXPECT_NEAR(m.sim.chattering, 85, 4.3);
}

TEST(SigmaProcessReference, UnicycleSideways) {
  // note 7.2: unicycle from (x, y, theta) = (0, 1, 0), z1 = 0: 7.9 s, 9.5, 12.4, 24 (the real plant)
  Measured m = run(pipeline(data("unicycle"), {{"kappa", 0}}, {-2, -2.5}), "sigma-process", {0, 1, 0}, 20);
  print("unicycle", m);
  EXPECT_NEAR(m.settle, 7.9, 0.4);
  EXPECT_NEAR(m.sim.max_abs_input, 9.5, 0.5);
  EXPECT_NEAR(m.sim.control_effort, 12.4, 0.6);
  EXPECT_NEAR(m.sim.chattering, 24, 1.2);
}

TEST(SigmaProcessReference, Car) {
  // note 7.2: car l = 1 from (x, y, phi, theta) = (1, .5, 0, .3): 6.9 s, 26, 22, 36; our state is (x, y, theta, phi)
  Measured m = run(pipeline(test::example("four_wheel_car"), {{"kappa", 0}}, {-2, -2.5, -3}), "sigma-process",
                   {1, .5, .3, 0}, 20);
  print("car", m);
  EXPECT_NEAR(m.settle, 6.9, 0.35);
  EXPECT_NEAR(m.sim.max_abs_input, 26, 1.3);
  EXPECT_NEAR(m.sim.control_effort, 22, 1.1);
  EXPECT_NEAR(m.sim.chattering, 36, 1.8);
}

TEST(SigmaProcessReference, SecondOrderChained) {
  // note 3.1 / 7.2: p = 2, n = 3 from y = (0.6, -0.4, 1.0), y1' = 0.3: 14.7 s, 6.9, 15.9, 33
  Measured m = run(pipeline(data("chained_p2_n3")), "sigma-process-p", {.6, -.4, 1.0, .3, 0, 0}, 30);
  print("p2", m);
  EXPECT_NEAR(m.settle, 14.7, 0.7);
  EXPECT_NEAR(m.sim.max_abs_input, 6.9, 0.35);
  EXPECT_NEAR(m.sim.control_effort, 15.9, 0.8);
  EXPECT_NEAR(m.sim.chattering, 33, 1.7);
}

TEST(SigmaProcessReference, PprJerkInOriginalCoordinates) {
  // note 4.2 / 7.2: p = 3, (x, theta, y) = (.5, .3, -.4) at rest: 17.8 s, 84, 693, 357
  Measured m = run(pipeline(test::example("ppr_jerk")), "sigma-process-p", {.5, .3, -.4, 0, 0, 0, 0, 0, 0}, 30);
  print("ppr jerk", m);
  EXPECT_NEAR(m.settle, 17.8, 0.9);
  EXPECT_NEAR(m.sim.max_abs_input, 84, 4.2);
  EXPECT_NEAR(m.sim.control_effort, 693, 35);
  EXPECT_NEAR(m.sim.chattering, 357, 18);
}

// The pre-phase straightens each chain along z1: with s' = dir*z1 the chained
// form gives dz_head/ds' = v_head/(dir v1) and dz_(i+1)/ds' = dir*z_i (the
// chained form's own relations, written here), so the chain is linear in s'
// under the law's pre-phase input; its characteristic polynomial must be
// x (x + m_pre/c)^(L-1): the upper part at -m_pre/c, the last follower riding.
TEST(SigmaProcessPrePhase, ChainPolesAreMinusMOverCAlongTheTravel) {
  for (const auto& [spec, m_pre] : std::vector<std::pair<std::string, double>>{
           {test::example("four_wheel_car"), 3.0}, {test::source_path("tests/data/ntrailer_1.yaml"), 5.0}}) {
    const AnalysedSystem a = pipeline(spec, {{"m_pre", m_pre}});
    const ControlLaw law = synthesize_law(a, "sigma-process");
    const Mode& open = law.mode("open-loop");
    auto named = [&](const std::string& n) -> GiNaC::symbol {
      for (const auto& d : law.common)
        if (d.symbol.get_name() == n) return d.symbol;
      for (const auto& v : law.latched)
        if (v.symbol.get_name() == n) return v.symbol;
      ADD_FAILURE() << "no symbol " << n;
      return GiNaC::symbol(n);
    };
    const size_t n = a.sys.n(), L = n - 1;  // one chain z2 -> ... -> zn
    const GiNaC::symbol c = named("c"), dir = named("dir"), travel = named("travel"), mp = named("m_pre"), x("x");
    // the spec's pre-phase (direction 0) latches travel = c and m_pre
    const auto& spec_latches = law.plan->candidates.at(0).latches;
    GiNaC::exmap latched;
    for (const auto& [idx, e] : spec_latches) latched[law.latched[idx].symbol] = e;
    EXPECT_TRUE(latched.at(mp).is_equal(GiNaC::numeric(static_cast<long>(m_pre))));
    EXPECT_TRUE(latched.at(travel).is_equal(latched.at(c)));
    std::vector<GiNaC::symbol> z;
    for (size_t i = 2; i <= n; ++i) z.push_back(named(fmt::format("z{}", i)));
    for (int d : {1, -1}) {
      const GiNaC::exmap at{{dir, d}, {travel, c}, {mp, GiNaC::numeric(static_cast<long>(m_pre))}};
      const GiNaC::ex v1 = open.chained_inputs[0].subs(at), v2 = open.chained_inputs[1].subs(at);
      EXPECT_TRUE(GiNaC::normal(v1 - d * c).is_zero()) << spec << ": v1 = dir c / T_ol, T_ol = 1";
      std::vector<GiNaC::ex> rate(L);  // d/ds' of z2..zn
      rate[0] = GiNaC::normal(v2 / (d * v1));
      for (size_t i = 1; i < L; ++i) rate[i] = d * z[i - 1];
      GiNaC::matrix M(L, L);
      for (size_t r = 0; r < L; ++r)
        for (size_t q = 0; q < L; ++q) M(r, q) = rate[r].diff(z[q]);
      GiNaC::matrix xI(L, L);
      for (size_t r = 0; r < L; ++r) xI(r, r) = x;
      const GiNaC::ex charpoly = GiNaC::expand(GiNaC::normal(xI.sub(M).determinant()));
      const GiNaC::ex expected = GiNaC::expand(x * GiNaC::pow(x + GiNaC::numeric(static_cast<long>(m_pre)) / c, L - 1));
      EXPECT_TRUE(GiNaC::normal(charpoly - expected).is_zero())
          << spec << ", dir = " << d << ": det(x I - M) = " << charpoly << ", expected " << expected;
    }
  }
}

// A fixed direction (pre_dir: 1) travels from z1s to dir*c: poles at
// -m_pre/(c - dir*z1s), and the sigma phase starts at dir*z1 = c, never near
// z1 = 0 (from x = -0.95 a travel of c would stop at z1 = 0.05, where the sigma
// coordinates z/z1^i blow up, and the car left the domain at t = 1).
TEST(SigmaProcessPrePhase, FixedDirectionTravelsToDirTimesC) {
  const AnalysedSystem a = pipeline(test::example("four_wheel_car"), {{"pre_dir", 1}, {"kappa", 0}, {"plan", 0}});
  const ControlLaw law = synthesize_law(a, "sigma-process");
  EXPECT_FALSE(law.plan.has_value()) << "plan: 0";
  const Mode& open = law.mode("open-loop");
  GiNaC::symbol c, travel, mp, dir, z1, z2, z3, x("x");
  GiNaC::ex travel_latched;
  for (const auto& v : law.latched) {
    if (v.symbol.get_name() == "c") c = v.symbol;
    if (v.symbol.get_name() == "dir") dir = v.symbol;
    if (v.symbol.get_name() == "m_pre") mp = v.symbol;
    if (v.symbol.get_name() == "travel") {
      travel = v.symbol;
      travel_latched = v.initial;
    }
  }
  for (const auto& d : law.common) {
    if (d.symbol.get_name() == "z1") z1 = d.symbol;
    if (d.symbol.get_name() == "z2") z2 = d.symbol;
    if (d.symbol.get_name() == "z3") z3 = d.symbol;
  }
  ASSERT_EQ(travel.get_name(), "travel");
  // the travel from z1(t0) to dir*c = 1: c - z1 (kappa 0: c = c_min = 1)
  EXPECT_TRUE(GiNaC::normal(travel_latched - (1 - z1)).is_zero()) << travel_latched;
  const GiNaC::exmap at{{dir, 1}, {mp, 3}};
  const GiNaC::ex v1 = open.chained_inputs[0].subs(at), v2 = open.chained_inputs[1].subs(at);
  EXPECT_TRUE(GiNaC::normal(v1 - travel).is_zero()) << v1;
  GiNaC::matrix M(2, 2);  // d/dz1 of (z2, z3) for the upper part of the car's chain z2 -> z3 -> z4
  const GiNaC::ex w = GiNaC::normal(v2 / v1);
  M(0, 0) = w.diff(z2), M(0, 1) = w.diff(z3), M(1, 0) = 1, M(1, 1) = 0;
  GiNaC::matrix xI(2, 2);
  xI(0, 0) = x, xI(1, 1) = x;
  const GiNaC::ex lambda = GiNaC::numeric(3) / travel;
  EXPECT_TRUE(GiNaC::normal(xI.sub(M).determinant() - GiNaC::pow(x + lambda, 2)).is_zero());
  // the run the old travel lost: now the sigma phase starts at z1 = c = 1 and converges
  LawSimOptions o;
  o.t_final = 20;
  const LawSimResult r = simulate_law(a.sys, &*a.chained, law, {-0.95, 0.43, 0, 0}, o);
  EXPECT_TRUE(r.finite);
  EXPECT_LT(r.final_norm, 1e-2);
}

// pre_dir: the direction of the pre-phase, latched at every (re)start: sign(z1)
// by default, or the spec's fixed one.
TEST(SigmaProcessPrePhase, DirectionIsSignOfZ1OrTheSpecs) {
  for (const auto& [given, expect_fixed] : std::vector<std::pair<double, int>>{{0, 0}, {1, 1}, {-1, -1}}) {
    const AnalysedSystem a = pipeline(test::example("four_wheel_car"), {{"pre_dir", given}});
    const ControlLaw law = synthesize_law(a, "sigma-process");
    const LawVariable* dir = nullptr;
    for (const auto& v : law.latched)
      if (v.symbol.get_name() == "dir") dir = &v;
    ASSERT_NE(dir, nullptr);
    if (expect_fixed != 0) {
      EXPECT_TRUE(dir->initial.is_equal(expect_fixed)) << dir->initial;
      continue;
    }
    // sign(z1) with +1 at z1 = 0: evaluate at x = -2, 0, 3 (z1 = x for the car)
    const GiNaC::symbol& x = a.sys.state[0];
    GiNaC::exmap z1;
    for (const auto& d : law.common)
      if (d.symbol.get_name() == "z1") z1[d.symbol] = d.value;
    for (const auto& [xv, sign] : std::vector<std::pair<int, int>>{{-2, -1}, {0, 1}, {3, 1}})
      EXPECT_TRUE(GiNaC::evalf(dir->initial.subs(z1).subs(x == xv)).is_equal(GiNaC::evalf(GiNaC::ex(sign))))
          << "x = " << xv << ": " << dir->initial;
  }
}

TEST(SigmaProcessLqr, GainSolvesTheRiccatiEquationAndConverges) {
  // A of a 3-state chain in sigma coordinates (k = 1), b = e1: K = b^T P / r with
  // A^T P + P A - P b b^T P / r + q I = 0, P from the closed loop's Lyapunov equation
  GiNaC::matrix A(3, 3), b(3, 1);
  b(0, 0) = 1;
  A(1, 0) = -1, A(1, 1) = 1, A(2, 1) = -1, A(2, 2) = 2;
  GiNaC::matrix K0 = ackermann(A, b, {GiNaC::numeric(-1), GiNaC::numeric(-2), GiNaC::numeric(-3)});
  GiNaC::matrix K = lqr_gain(A, b, K0, 2.0, 0.5);
  HurwitzCheck h = check_hurwitz(A.sub(b.mul(K)));
  ASSERT_TRUE(h.hurwitz);
  // P of the LQR: the Lyapunov solution for A_cl with Q + K^T R K
  GiNaC::matrix Acl = A.sub(b.mul(K));
  Eigen::Matrix3d Ac, Ad, C;
  Eigen::Vector3d bd(1, 0, 0), Kd;
  for (int i = 0; i < 3; ++i) {
    Kd(i) = GiNaC::ex_to<GiNaC::numeric>(K(0, i)).to_double();
    for (int j = 0; j < 3; ++j) {
      Ac(i, j) = GiNaC::ex_to<GiNaC::numeric>(GiNaC::evalf(Acl(i, j))).to_double();
      Ad(i, j) = GiNaC::ex_to<GiNaC::numeric>(GiNaC::evalf(A(i, j))).to_double();
    }
  }
  C = 2.0 * Eigen::Matrix3d::Identity() + 0.5 * Kd * Kd.transpose();
  Eigen::Matrix<double, 9, 9> M = Eigen::kroneckerProduct(Eigen::Matrix3d::Identity(), Ac.transpose()).eval() +
                                  Eigen::kroneckerProduct(Ac.transpose(), Eigen::Matrix3d::Identity()).eval();
  Eigen::Matrix<double, 9, 1> c = Eigen::Map<Eigen::Matrix<double, 9, 1>>(C.data());
  Eigen::Matrix<double, 9, 1> x = M.partialPivLu().solve(-c);
  Eigen::Matrix3d P = Eigen::Map<Eigen::Matrix3d>(x.data());
  Eigen::Matrix3d riccati = Ad.transpose() * P + P * Ad - P * bd * bd.transpose() * P / 0.5 + 2.0 * Eigen::Matrix3d::Identity();
  EXPECT_LT(riccati.norm(), 1e-4 * P.norm());
  EXPECT_LT((Kd - P * bd / 0.5).norm(), 1e-4 * Kd.norm());  // K = R^-1 b^T P
  // and the law with LQR gains converges on the n = 5 chain
  Measured m = run(pipeline(data("chained_n5"), {{"kappa", 0}, {"lqr", 1}}), "sigma-process", {1, 1, 1, 1, 1}, 30);
  print("n5 lqr", m);
  EXPECT_TRUE(m.sim.finite);
  EXPECT_GT(m.settle, 0);
}

TEST(PuolReference, ChainsOfThreeFourFive) {
  // note 7.2: T = 2 from (0, .7, ...): 3.4 / 4.0 / 6.0 s, max|u| 4.8 / 7.6 / 10.5, effort 25 / 65 / 135, TV 26 / 54 / 113.
  // The note's harness planned in continuous time (its numbers match that plan to three digits): zoh = 0.
  const double settle[] = {3.4, 4.0, 6.0}, peak[] = {4.8, 7.6, 10.5}, effort[] = {25, 65, 135}, tv[] = {26, 54, 113};
  for (int n = 3; n <= 5; ++n) {
    std::vector<double> x0(n, 0.7);
    x0[0] = 0;
    Measured m = run(pipeline(data(fmt::format("chained_n{}", n)), {{"zoh", 0}}), "puol", x0, 20);
    print(fmt::format("puol n{}", n), m);
    EXPECT_NEAR(m.settle, settle[n - 3], 0.05 * settle[n - 3]);
    EXPECT_NEAR(m.sim.max_abs_input, peak[n - 3], 0.05 * peak[n - 3]);
    EXPECT_NEAR(m.sim.control_effort, effort[n - 3], 0.05 * effort[n - 3]);
    EXPECT_NEAR(m.sim.chattering, tv[n - 3], 0.05 * tv[n - 3]);
    EXPECT_LT(m.sim.final_norm, 1e-9);  // deadbeat up to the hold discretization
  }
}

TEST(PuolReference, HoldExactPlanIsDeadbeat) {
  // planned for the held input, the chained form reaches the origin at the end of the first period
  // up to rounding; the continuous-time plan leaves an O(dt) residual (5.8e-7 .. 8.2e-6 here)
  for (int n = 3; n <= 5; ++n) {
    std::vector<double> x0(n, 0.7);
    x0[0] = 0;
    Measured zoh = run(pipeline(data(fmt::format("chained_n{}", n))), "puol", x0, 2.5);
    Measured cont = run(pipeline(data(fmt::format("chained_n{}", n)), {{"zoh", 0}}), "puol", x0, 2.5);
    std::printf("puol n%d: |x(T)| hold-exact %.3g, continuous %.3g\n", n, zoh.sim.norm_history[2000],
                cont.sim.norm_history[2000]);
    EXPECT_LT(zoh.sim.norm_history[2000], 1e-11);
    EXPECT_GT(cont.sim.norm_history[2000], 1e-7);
  }
}

TEST(PuolReference, Unicycle) {
  // note 7.2: unicycle from (0, 1, 0): 3.2 s, 3.1, 13.4, 20 (continuous-time plan, as the note's harness)
  Measured m = run(pipeline(data("unicycle"), {{"zoh", 0}}), "puol", {0, 1, 0}, 20);
  print("puol unicycle", m);
  EXPECT_NEAR(m.settle, 3.2, 0.16);
  EXPECT_NEAR(m.sim.max_abs_input, 3.1, 0.16);
  EXPECT_NEAR(m.sim.control_effort, 13.4, 0.7);
  EXPECT_NEAR(m.sim.chattering, 20, 1.0);
}

TEST(MccloskeyMurrayReference, ThreeStateChain) {
  // note 7.2: k_z = 1 from (1,1,1): rho 1.3 -> 7e-3 in 40 s, max|u| 1.0, effort 1.6, TV 6.4
  Measured m = run(pipeline(data("chained_n3"), {{"k_z", 1}}), "mccloskey-murray", {1, 1, 1}, 40);
  const auto& x = m.sim.final_state;
  const double rho = std::pow(std::pow(x[0], 4) + std::pow(x[1], 4) + x[2] * x[2], 0.25);
  std::printf("mcm: rho(40) = %.3g, max|u| %.3g, effort %.3g, TV %.3g\n", rho, m.sim.max_abs_input,
              m.sim.control_effort, m.sim.chattering);
  EXPECT_NEAR(rho, 7e-3, 1e-3);
  EXPECT_NEAR(m.sim.max_abs_input, 1.0, 0.05);
  EXPECT_NEAR(m.sim.control_effort, 1.6, 0.08);
  EXPECT_NEAR(m.sim.chattering, 6.4, 0.32);
}

TEST(MccloskeyMurrayReference, FiniteAtAndNearTheOrigin) {
  // rho is floored so that u = 0 (not 0/0) at the origin, and rho^3 stays a normal double
  for (const std::vector<double>& x0 : {std::vector<double>{0, 0, 0}, std::vector<double>{1e-120, 0, 1e-240}}) {
    Measured m = run(pipeline(data("chained_n3")), "mccloskey-murray", x0, 1);
    EXPECT_TRUE(m.sim.finite);
    EXPECT_LT(m.sim.max_abs_input, 1e-100);
  }
}

TEST(MccloskeyMurrayReference, WrongSignDiverges) {
  // note 2.2: with x3' = x2 u1 the u2 term needs '+'; the same law with '-' diverges
  AnalysedSystem p = pipeline(data("chained_n3"), {{"k_z", 1}});
  ControlLaw law = synthesize_law(p, "mccloskey-murray");
  ControlLaw flipped = law;
  GiNaC::symbol t = p.sys.time;
  flipped.modes[0].inputs[1] = law.modes[0].inputs[1].subs(GiNaC::sin(t) == -GiNaC::sin(t));
  ASSERT_NE(flipped.modes[0].inputs[1], law.modes[0].inputs[1]);
  LawSimOptions o;
  o.t_final = 40;
  LawSimResult good = simulate_law(p.sys, &*p.chained, law, {0, 0, 1}, o);
  LawSimResult bad = simulate_law(p.sys, &*p.chained, flipped, {0, 0, 1}, o);
  std::printf("mcm from (0,0,1): '+' ends at %.3g, '-' at %.3g\n", good.final_norm, bad.final_norm);
  EXPECT_LT(good.final_norm, 0.1);
  EXPECT_GT(bad.final_norm, 10 * good.final_norm);
  EXPECT_GT(bad.final_norm, 1.0);
}
// note 5.7: matched d = (0.15 + 0.1 sin 2t, -0.2 + 0.3 cos 3t), n = 4, from (1,1,1,1), 30 s
struct IsmCase {
  LawSimResult sim;
  double sup_tail = 0;  // sup |x| on [20, 30]
};
IsmCase run_ism(const std::string& method, const std::string& robust, const std::string& switching,
                const std::map<std::string, double>& gains = {}, const std::string& spec = "chained_n4_matched") {
  AnalysedSystem p = pipeline(data(spec), gains);
  p.sys.controller->robust = robust;
  p.sys.controller->robust_given = true;
  p.sys.controller->switching = switching;
  p.sys.controller->switching_eps = 0.01;
  ControlLaw law = synthesize_law(p, method);
  for (const auto& c : law.certificates) EXPECT_NE(c.status, "residual") << law.method << ": " << c.name;
  LawSimOptions o;
  o.t_final = 30;
  IsmCase r;
  r.sim = simulate_law(p.sys, &*p.chained, law, {1, 1, 1, 1}, o);
  for (size_t k = 20000; k < r.sim.norm_history.size(); ++k) r.sup_tail = std::max(r.sup_tail, r.sim.norm_history[k]);
  std::printf("%s + %s/%s: finite %d, sup|x| on [20,30] %.3g, final %.3g, TV %.4g\n", method.c_str(), robust.c_str(),
              switching.c_str(), r.sim.finite, r.sup_tail, r.sim.final_norm, r.sim.chattering);
  return r;
}

TEST(IsmHarness, SigmaProcessWithoutIsmDoesNotConverge) {
  IsmCase r = run_ism("sigma-process", "none", "sign");
  EXPECT_GT(r.sup_tail, 0.3);  // note: 1.5 (x1 -> d1/k)
}

TEST(IsmHarness, SigmaProcessIsmWithoutSupervisorBlowsUp) {
  // the sigma coordinates divide by z1, which ends at the sliding error
  IsmCase r = run_ism("sigma-process", "ism", "sign", {{"r_stop", 0}, {"x1_floor", 0}});
  EXPECT_TRUE(!r.sim.finite || r.sim.final_norm > 1e3);
}

TEST(IsmHarness, SigmaProcessIsmWithHoldLatch) {
  IsmCase sgn = run_ism("sigma-process", "ism", "sign");
  EXPECT_TRUE(sgn.sim.finite);
  EXPECT_LT(sgn.sup_tail, 1e-2);         // note: 7.9e-3
  EXPECT_GT(sgn.sim.chattering, 1e4);    // note: 4.3e4 (chattering)
  IsmCase st = run_ism("sigma-process", "ism", "super-twisting");
  EXPECT_LT(st.sup_tail, 1e-2);          // note: 6.5e-3
  EXPECT_LT(st.sim.chattering, 1e3);     // note: 185
}

TEST(IsmHarness, PuolWithSuperTwistingIsBest) {
  IsmCase st = run_ism("puol", "ism", "super-twisting");
  EXPECT_LT(st.sup_tail, 1e-3);          // note: 4.8e-5 (continuous plan; the hold-exact one is used here)
  EXPECT_LT(st.sim.final_norm, 1e-4);    // note: 1.1e-6
  IsmCase bl = run_ism("puol", "ism", "saturation");
  EXPECT_LT(bl.sup_tail, 0.2);           // note: 0.10 (practical, coarse)
  EXPECT_GT(bl.sup_tail, st.sup_tail);
}

TEST(IsmHarness, AdaptiveEstimatesTheta) {
  // d = Phi(x, t) theta with theta = (0.15, -0.2), unknown to the controller
  IsmCase r = run_ism("puol", "ism", "sign", {}, "chained_n4_regressor");
  ASSERT_TRUE(r.sim.finite);
  const auto& mon = r.sim.final_monitors;  // rho, s1, s2, theta_hat1, theta_hat2
  ASSERT_EQ(mon.size(), 5u);
  EXPECT_NEAR(mon[3], 0.15, 0.05);
  EXPECT_NEAR(mon[4], -0.2, 0.05);
  EXPECT_LT(r.sup_tail, 0.2);
}

// Every working method on every example where it applies: the certificates hold.
TEST(Certificates, EveryWorkingMethodOnEveryExample) {
  int checked = 0;
  for (const char* name : {"four_wheel_car", "fire_truck", "underwater_vehicle", "underwater_vehicle_case2",
                           "manipulator_3dof", "ppr_planar", "ppr_jerk"}) {
    AnalysedSystem p = pipeline(test::example(name));
    p.sys.controller->method.clear();
    for (const std::string robust : {"none", "ism"}) {
      p.sys.controller->robust = robust;
      p.sys.controller->gains.clear();
      SynthesisInput in{p.sys, p.larc, &*p.chained, *p.sys.controller};
      for (const auto& m : methods()) {
        if (m.thesis || !m.applies(in).applies) continue;
        ControlLaw law = synthesize(in, m.name);
        ASSERT_FALSE(law.certificates.empty()) << name << " " << m.name;
        for (const auto& c : law.certificates) {
          EXPECT_NE(c.status, "residual") << name << " " << law.method << ": " << c.name;
          if (m.name.rfind("sigma-process", 0) == 0 && c.name.rfind("sigma", 0) == 0)
            EXPECT_EQ(c.status, "verified") << name;
          ++checked;
        }
      }
    }
  }
  EXPECT_GT(checked, 20);
}

TEST(Certificates, DefaultMethods) {
  auto default_for = [](const char* name) {
    AnalysedSystem p = analyse_system(test::example(name));
    SynthesisInput in{p.sys, p.larc, p.chained ? &*p.chained : nullptr, ControllerSpec{}};
    return default_method(in);
  };
  EXPECT_EQ(default_for("four_wheel_car"), "sigma-process");
  EXPECT_EQ(default_for("fire_truck"), "sigma-process");
  EXPECT_EQ(default_for("ppr_jerk"), "sigma-process-p");
  EXPECT_EQ(default_for("hopping_robot"), "ls-steering");  // no chained form: steering along the Hall fields
  EXPECT_EQ(default_for("brockett_3"), "ls-steering");
  EXPECT_EQ(default_for("surface_vessel"), "surface-vessel");  // its own chained structure with an integrator
}

TEST(SynthesisErrors, UnknownMethodGainAndPoleCount) {
  AnalysedSystem p = pipeline(data("chained_n3"));
  EXPECT_THROW(synthesize_law(p, "no-such-method"), SpecError);
  EXPECT_THROW(synthesize_law(p, "sigma-process-p"), SpecError);  // does not apply to first order
  AnalysedSystem g = pipeline(data("chained_n3"), {{"no_such_gain", 1}});
  EXPECT_THROW(synthesize_law(g, "sigma-process"), SpecError);
  AnalysedSystem q = pipeline(data("chained_n3"), {}, {-1, -2, -3});
  EXPECT_THROW(synthesize_law(q, "sigma-process"), SpecError);
}

}  // namespace
}  // namespace nhgen

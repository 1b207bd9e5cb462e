#include "synthesis/sigma_process.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "spec/spec_error.h"
#include "synthesis/certificate.h"
#include "synthesis/chained_coordinates.h"
#include "synthesis/gains.h"
#include "synthesis/linear_design.h"
#include "algebra/nonsmooth.h"

using namespace GiNaC;

namespace nhgen {

Applicability sigma_process_applies(const SynthesisInput& in) {
  if (!in.chained) return {false, "needs a chained form (the spec has no chained_form)"};
  if (in.chained->order != 1) return {false, "first-order chained forms only (use sigma-process-p for order p)"};
  return {true, fmt::format("first-order chained form with {} chain(s)", in.chained->chains.size())};
}

namespace {

// Poles for one chain of length L: the spec's (per chain, or one list reused
// for every chain), else the "mirror" rule -(j k + sigma)(1 + 0.02 j).
std::vector<numeric> chain_poles(const ControllerSpec& spec, size_t chain, size_t L, size_t offset, size_t total,
                                 size_t longest, const numeric& k, const numeric& sigma) {
  std::vector<numeric> p;
  if (!spec.poles.empty()) {
    if (spec.poles.size() == total) {
      for (size_t i = 0; i < L; ++i) p.push_back(to_rational(spec.poles[offset + i]));
    } else if (spec.poles.size() == longest) {
      for (size_t i = 0; i < L; ++i) p.push_back(to_rational(spec.poles[i]));
    } else {
      throw SpecError(spec.poles_where, "controller.poles",
                      total == longest
                          ? fmt::format("expected {} poles (one per chain state), got {}", total, spec.poles.size())
                          : fmt::format("expected {} poles (one per chain state) or {} (reused for every chain), got {}",
                                        total, longest, spec.poles.size()));
    }
    (void)chain;
    return p;
  }
  for (size_t j = 0; j < L; ++j) p.push_back(-(numeric(j) * k + sigma) * (1 + numeric(j) / 50));
  return p;
}

}  // namespace

namespace {

// The gains, read and checked once (docs/synthesis.md lists them).
struct SigmaGains {
  numeric k, sigma;
  double c_min, kappa, T_ol, pre_dir, m_pre, r_stop, x1_floor, kappa_r;
  bool lqr;
  double lqr_q, lqr_r;
  bool plan;
  double c_far, m_far, horizon;
};

SigmaGains read_gains(GainReader& g, const ChainedCoordinates& f, bool ism) {
  SigmaGains s;
  s.k = to_rational(g.positive("k", 1.0, "u1 = -k z1: rate of the generator coordinate"));
  s.sigma = to_rational(g.positive("sigma", s.k.to_double(), "mirror-pole offset: poles -(j k + sigma)(1 + 0.02 j)"));
  s.c_min = g.positive("c_min", 1.0, "smallest |z1| at which the sigma phase may start");
  s.kappa = g.get("kappa", 2.0, "c = max(c_min, kappa * max |z_ji|^(1/i)): homogeneous start rule");
  s.T_ol = g.positive("T_ol", 1.0, "duration of the open-loop pre-phase (s)");
  s.pre_dir = g.get("pre_dir", 0.0, "pre-phase direction: 0 away from z1 = 0 (sign z1), 1 towards +z1 "
                                    "(a vehicle's forward), -1 towards -z1");
  if (s.pre_dir != 0 && s.pre_dir != 1 && s.pre_dir != -1) g.reject("pre_dir", "expected 0, 1 or -1");
  s.m_pre = g.get("m_pre", 3.0, "pre-phase: the chains' upper parts decay with poles -m_pre/c along z1's "
                                "travel (0: heads held, v = 0)");
  if (s.m_pre < 0) g.reject("m_pre", "expected m_pre >= 0 (0: heads held)");
  // At a target the coordinates are known to f.offset_floor only, and the sigma
  // coordinates divide the i-th follower by z1^i: hold before that noise reaches
  // 1e-9 in them (the heads' gains and the growth of 1/z1^i amplify it), at
  // |z1| = (floor * 1e9)^(1/i) for the longest chain.
  size_t followers = 0;
  for (const auto& c : f.chains) followers = std::max(followers, c.size() - 1);
  const double r_floor = f.offset_floor > 0 && followers > 0
                             ? std::pow(f.offset_floor * 1e9, 1.0 / static_cast<double>(followers)) : 0.0;
  s.r_stop = g.get("r_stop", std::max(ism ? 5e-3 : 1e-6, r_floor),
                   r_floor > 0 ? "hold latch: nominal input 0 once the homogeneous norm is below this (at "
                                 "a target: above the coordinates' rounding floor)"
                               : "hold latch: nominal input 0 once the homogeneous norm is below this");
  s.x1_floor = g.get("x1_floor", ism ? 1e-3 : 1e-9, "re-excite (pre-phase) when |z1| falls below this");
  s.kappa_r = g.get("kappa_r", 2.0, "re-excite only while the chain norm exceeds kappa_r * r_stop");
  s.lqr = g.get("lqr", 0.0, "1: heads' gains by LQR (Newton-Kleinman from the pole-placement gain) instead of "
                            "pole placement") != 0;
  s.lqr_q = s.lqr ? g.positive("lqr_q", 1.0, "LQR state weight (q I)") : 0;
  s.lqr_r = s.lqr ? g.positive("lqr_r", 1.0, "LQR input weight") : 0;
  s.plan = g.get("plan", 1.0, "1: the supervisor chooses each pre-phase by predicting it on the model "
                              "(the spec's pre-phase first, then forward, backward, and far forward and backward); "
                              "0: the spec's pre-phase only") != 0;
  s.c_far = s.plan ? g.positive("c_far", 10.0, "planned far pre-phases travel to c_far * c_min (kappa 0)") : 0;
  s.m_far = s.plan ? g.get("m_far", 20.0, "planned far pre-phases straighten with poles -m_far/c") : 0;
  if (s.m_far < 0) g.reject("m_far", "expected m_far >= 0");
  s.horizon = s.plan ? g.positive("plan_horizon", s.T_ol + 4 / s.k.to_double(),
                                  "how far each planned pre-phase is predicted (s): the pre-phase and the "
                                  "start of the sigma phase")
                     : 0;
  return s;
}

// A pre-phase is (direction, c_min, kappa, m_pre): it travels z1 towards
// dir*c with c = max(c_min, kappa * max |z_ji|^(1/i)). Direction 0 is away
// from z1 = 0 (sign z1, +1 at 0), travelling c; a fixed direction may point
// back across z1 = 0, and travels from z1 to dir*c (c - dir*z1), so that the
// sigma phase starts at |z1| = c, never near z1 = 0, where xi = z / z1^i is
// unbounded. Its values are latched: the supervisor may choose among several.
struct PrePhase {
  double dir, c_min, kappa, m;
  std::string name;
};

// The spec's pre-phase, then (with plan) forward, backward, far forward and
// far backward, without repeats.
std::vector<PrePhase> pre_phases(const SigmaGains& g) {
  std::vector<PrePhase> pre = {{g.pre_dir, g.c_min, g.kappa, g.m_pre, "the spec's gains"}};
  if (!g.plan) return pre;
  for (const PrePhase& alt : {PrePhase{1, g.c_min, g.kappa, g.m_pre, "forward"},
                              PrePhase{-1, g.c_min, g.kappa, g.m_pre, "backward"},
                              PrePhase{1, g.c_far * g.c_min, 0, g.m_far, "far forward"},
                              PrePhase{-1, g.c_far * g.c_min, 0, g.m_far, "far backward"}}) {
    auto same = [&](const PrePhase& p) {
      return p.dir == alt.dir && p.c_min == alt.c_min && p.kappa == alt.kappa && p.m == alt.m;
    };
    if (std::none_of(pre.begin(), pre.end(), same)) pre.push_back(alt);
  }
  return pre;
}

// The latched values of pre-phase q: t0, c, dir, travel, m_pre, its index.
std::vector<std::pair<int, ex>> pre_phase_latches(const PrePhase& p, size_t q, const ex& t, const ex& z1,
                                                  const ex& c_rule) {
  const ex c_q = p.kappa != 0 ? max2(to_rational(p.c_min), to_rational(p.kappa) * c_rule) : ex(to_rational(p.c_min));
  const ex dir_q = p.dir != 0 ? ex(to_rational(p.dir)) : ex(sgn(z1) + 1 - pow(sgn(z1), 2));
  const ex travel_q = p.dir != 0 ? c_q - dir_q * z1 : c_q;
  return {{0, t}, {1, c_q}, {2, dir_q}, {3, travel_q}, {4, to_rational(p.m)}, {5, numeric(static_cast<long>(q))}};
}

// One chain's sigma-phase design: its sigma coordinates xi_i = z_i / z1^i, the
// head's input -K xi (pole placement or LQR, exact over Q), the checks, and
// its part of the Lyapunov function.
struct ChainDesign {
  std::vector<Definition> xi_defs;
  ex v;                      // the head's chained input in the sigma phase
  std::vector<std::string> checks;
  ex V = 0, claimed = 0;     // xi^T P xi and -|xi|^2 (zero when P is not positive)
};

ChainDesign design_chain(const SynthesisInput& in, const ChainedCoordinates& f, const SigmaGains& g, size_t j,
                         size_t offset, size_t total, size_t longest) {
  const auto& chain = f.chains[j];
  const size_t L = chain.size();
  const ex z1 = f.jet(0, 0);
  const numeric& k = g.k;
  ChainDesign d;
  std::vector<ex> xi;
  for (size_t i = 0; i < L; ++i) {
    symbol xs(fmt::format("xi{}_{}", j + 1, i + 1));
    ex val = f.jet(chain[i], 0) / pow(z1, i);
    d.xi_defs.push_back({xs, val, fmt::format("sigma coordinate z{}/z1^{}", chain[i] + 1, i)});
    xi.push_back(val);
  }
  matrix A(L, L), b(L, 1);
  b(0, 0) = 1;
  for (size_t i = 1; i < L; ++i) {
    A(i, i) = numeric(i) * k;
    A(i, i - 1) = -k;
  }
  auto poles = chain_poles(in.controller, j, L, offset, total, longest, k, g.sigma);
  matrix K = ackermann(A, b, poles);
  if (g.lqr) K = lqr_gain(A, b, K, g.lqr_q, g.lqr_r);
  d.v = 0;
  for (size_t i = 0; i < L; ++i) d.v -= K(0, i) * d.xi_defs[i].symbol;
  PolePlacementCheck pc;
  if (g.lqr) {
    HurwitzCheck hc = check_hurwitz(A.sub(b.mul(K)));
    pc.lyapunov_positive = hc.hurwitz;
    pc.P = hc.P;
    d.checks.push_back(fmt::format("chain {}: LQR gain (q = {:g}, r = {:g}, rounded to rationals); {}", j + 1, g.lqr_q,
                                   g.lqr_r, hc.summary));
  } else {
    pc = check_pole_placement(A, b, K, poles);
    d.checks.push_back(fmt::format("chain {}: {}", j + 1, pc.summary));
  }
  // the sigma identity: along v1 = -k z1, d/dt xi = A xi + b v_{j+1} exactly
  symbol w("w");
  std::vector<ex> vv(in.sys.m(), 0);
  vv[0] = -k * z1;
  vv[j + 1] = w;
  std::vector<ex> rates = f.canonical_rates(vv);
  bool identity = true;
  for (size_t i = 0; i < L; ++i) {
    ex dxi = 0;
    for (size_t q = 0; q < f.z.size(); ++q) dxi += xi[i].diff(f.z[q]) * rates[q];
    ex model = (i == 0 ? ex(w) : ex(0));
    for (size_t q = 0; q < L; ++q) model += A(i, q) * xi[q];
    identity = identity && identically_zero(dxi - model).zero;
  }
  d.checks.push_back(fmt::format("chain {}: sigma identity d/dt xi = A xi + e1 v{} along v1 = -k z1: {}", j + 1, j + 2,
                                 identity ? "exact (symbolic)" : "FAILS"));
  NHGEN_ASSERT(identity, "sigma-process: the sigma identity failed");
  if (pc.lyapunov_positive) {
    for (size_t a = 0; a < L; ++a)
      for (size_t bq = 0; bq < L; ++bq) d.V += xi[a] * pc.P(a, bq) * xi[bq];
    for (size_t a = 0; a < L; ++a) d.claimed -= xi[a] * xi[a];
  }
  return d;
}

// Pre-phase: z1 travels dir*travel in T_ol. Along z1 each chain is linear:
// with s' = dir*z1 and y_i = dir^i z_ji, dy_0/ds' = dir*w, dy_i/ds' = y_(i-1),
// where w = v_(j+1)/v1. With m_pre > 0 the pre-phase straightens the chain's
// upper part (the head and the followers but the last: on a vehicle the
// steering and the angles) with w = -dir sum_(i < L-1) C(L-1, i+1)
// lambda^(i+1) y_i, every pole at -lambda = -m_pre/travel, and lets the last
// follower ride (a chain of one state: the head alone, at -lambda); with the
// heads held (v = 0) the followers grow by z_ji * travel over the travel.
Mode open_loop_mode(const ChainedCoordinates& f, size_t m, double T_ol, const ex& t, const ex& t0, const ex& c,
                    const ex& dir, const ex& travel, const ex& mp) {
  Mode open = make_mode("open-loop", "pre-phase: z1 moves by dir*travel in T_ol while the chains' upper parts "
                                     "straighten along z1 (poles -m_pre/travel; m_pre 0: heads held, v = 0)");
  std::vector<ex> v_open(m, 0);
  v_open[0] = dir * travel / T_ol;
  const ex lambda = mp / travel;
  for (size_t j = 0; j < f.chains.size(); ++j) {
    const auto& chain = f.chains[j];
    const size_t upper = chain.size() > 1 ? chain.size() - 1 : 1;
    ex w = 0;
    for (size_t i = 0; i < upper; ++i)
      w -= binomial(numeric(upper), numeric(i + 1)) * pow(lambda, i + 1) * pow(dir, i + 1) * f.jet(chain[i], 0);
    v_open[j + 1] = v_open[0] * w;
  }
  open.chained_inputs = v_open;
  open.inputs = f.physical_inputs(v_open);
  const ex z1 = f.jet(0, 0);
  open.transitions.push_back({"sigma", dir * z1 - c, "dir z1 >= c", {}, {}});
  open.transitions.push_back({"sigma", t - t0 - T_ol, "pre-phase over (t - t0 >= T_ol)", {}, {}});
  return open;
}

// The sigma phase: v1 = -k z1, each head -K xi on its chain's sigma
// coordinates, and its certificate V = z1^2/2 + sum xi^T P xi with
// V' = -k z1^2 - |xi|^2 along the chained form.
struct SigmaPhase {
  std::vector<Definition> xi_defs;
  std::vector<ex> v_sigma;
  Certificate cert;
};

SigmaPhase sigma_phase(const SynthesisInput& in, const ChainedCoordinates& f, const SigmaGains& g) {
  const numeric& k = g.k;
  const ex z1 = f.jet(0, 0);
  const Spec& sys = in.sys;
  std::vector<Definition> xi_defs;
  std::vector<ex> v_sigma(sys.m());
  v_sigma[0] = -k * z1;
  size_t total = 0, longest = 0;
  for (const auto& ch : f.chains) total += ch.size(), longest = std::max(longest, ch.size());
  std::vector<std::string> checks;
  ex V = z1 * z1 / 2, claimed = -k * z1 * z1;
  for (size_t j = 0, offset = 0; j < f.chains.size(); offset += f.chains[j].size(), ++j) {
    ChainDesign d = design_chain(in, f, g, j, offset, total, longest);
    xi_defs.insert(xi_defs.end(), d.xi_defs.begin(), d.xi_defs.end());
    v_sigma[j + 1] = d.v;
    checks.insert(checks.end(), d.checks.begin(), d.checks.end());
    V += d.V;
    claimed += d.claimed;
  }

  // certificate: V = z1^2/2 + sum xi^T P xi, V' = -k z1^2 - |xi|^2 in the sigma phase
  std::vector<ex> rates_sigma = f.canonical_rates([&] {
    std::vector<ex> v = v_sigma;
    exmap defs;
    for (const auto& d : xi_defs) defs[d.symbol] = d.value;
    for (auto& e : v) e = e.subs(defs);
    return v;
  }());
  Certificate cert = lyapunov_certificate(
      "sigma phase: z1 and the sigma coordinates", V, f.z, rates_sigma, claimed,
      "the chained form in the sigma phase (v1 = -k z1, heads = -K xi), valid where z1 != 0",
      "covers the sigma phase on z1 != 0: z1 = z1(0) e^(-kt), xi -> 0 exponentially, hence every chained "
      "coordinate z_ji = xi_ji z1^(i-1) -> 0; the pre-phase (bounded, finite time) and the hold latch are not covered; "
      "the plant follows the chained form while x stays where the transformation is valid (the simulator monitors "
      "the domain and the singular set)");
  cert.checks = checks;
  return {xi_defs, v_sigma, cert};
}

// When the sigma phase starts, and how the supervisor picks the pre-phase.
void add_sigma_notes(ControlLaw& law, const SigmaGains& g, const std::vector<PrePhase>& pre) {
  law.notes.push_back(fmt::format("sigma phase starts when dir z1 >= c = max(c_min, kappa * max |z_ji|^(1/i)) = "
                                  "max({}, {} * ...); pre-phase v1 = dir travel / T_ol for T_ol = {} s (direction {}: {})",
                                  g.c_min, g.kappa, g.T_ol, g.pre_dir,
                                  g.pre_dir != 0 ? "z1 travels from z1(t0) to dir c" : "away from z1 = 0, by c"));
  if (g.plan) {
    std::string names;
    for (const auto& p : pre) names += (names.empty() ? "" : ", ") + p.name;
    law.notes.push_back(fmt::format(
        "the supervisor plans every pre-phase: it predicts {} on the nominal model for {:g} s each and runs the first "
        "that stays in the domain and away from the singular set (or the one that stayed longest); the monitor "
        "pre_phase says which (plan: 0 turns this off)", names, g.horizon));
  }
}

}  // namespace

ControlLaw sigma_process(const SynthesisInput& in) {
  const Spec& sys = in.sys;
  ChainedCoordinates f = chained_coordinates(sys, *in.chained);
  GainReader reader(in.controller);
  const SigmaGains g = read_gains(reader, f, in.controller.robust == "ism");
  reader.reject_unknown("sigma-process");

  ControlLaw law;
  law.method = "sigma-process";
  law.title = "Astolfi sigma-process with supervisor (open loop, sigma phase, hold)";
  law.claim = "exponential convergence of the chained state in the sigma phase (z1 != 0); supervisor avoids z1 = 0";
  law.state = sys.state;
  law.time = sys.time;
  law.common = f.definitions;
  if (!f.origin_note.empty()) law.notes.push_back(f.origin_note);
  law.gains = reader.used();
  const symbol& t = sys.time;
  const ex z1 = f.jet(0, 0);

  // homogeneous norm with chained weights: head weight 1, i-th follower weight i+1
  ex rho_chain = 0, c_rule = 0;
  for (const ex& term : f.homogeneous_terms()) {
    rho_chain += term;
    c_rule = c_rule.is_zero() ? term : max2(c_rule, term);
  }
  const ex rho = abs(z1) + rho_chain;

  // the pre-phases and their latched values; with plan, the supervisor's choice
  const std::vector<PrePhase> pre = pre_phases(g);
  symbol t0("t0"), c("c"), dir("dir"), travel("travel"), mp("m_pre"), choice("pre_phase");
  law.latched = {{t0, t, "start of the current pre-phase"},
                 {c, 0, "pre-phase goal: the sigma phase starts at dir z1 >= c"},
                 {dir, 0, "direction of the pre-phase"},
                 {travel, 0, "distance z1 travels in the pre-phase"},
                 {mp, 0, "the pre-phase's straightening: poles -m_pre/travel along z1"},
                 {choice, 0, "which pre-phase runs (0: the spec's gains; with plan, the first predicted to stay in the chart)"}};
  const std::vector<std::pair<int, ex>> restart = pre_phase_latches(pre[0], 0, t, z1, c_rule);
  for (const auto& [idx, value] : restart) law.latched[idx].initial = value;
  if (g.plan) {
    LatchPlan lp;
    for (size_t q = 0; q < pre.size(); ++q) lp.candidates.push_back({pre[q].name, pre_phase_latches(pre[q], q, t, z1, c_rule)});
    lp.horizon = g.horizon;
    lp.settled_mode = "hold";
    law.plan = lp;
  }

  // sigma coordinates and the LTI model per chain
  const SigmaPhase phase = sigma_phase(in, f, g);
  const std::vector<Definition>& xi_defs = phase.xi_defs;
  const std::vector<ex>& v_sigma = phase.v_sigma;

  // modes
  Mode open = open_loop_mode(f, sys.m(), g.T_ol, t, t0, c, dir, travel, mp);
  Mode sig = make_mode("sigma", "u1 = -k z1, heads = -K xi (exact LTI in the sigma coordinates)", xi_defs);
  sig.chained_inputs = v_sigma;
  sig.inputs = f.physical_inputs(v_sigma);
  sig.transitions.push_back({"hold", g.r_stop - rho, "homogeneous norm below r_stop", {}, {}});
  sig.transitions.push_back({"open-loop", min2(g.x1_floor - abs(z1), rho_chain - g.kappa_r * g.r_stop),
                             "|z1| below the floor while the chains are not settled: re-excite", restart, {}, g.plan});

  Mode hold = make_mode("hold", "terminal hold: nominal input 0");
  std::vector<ex> v_zero(sys.m(), 0);
  hold.chained_inputs = v_zero;
  hold.inputs = f.physical_inputs(v_zero);
  hold.transitions.push_back(
      {"open-loop", rho - 10 * g.r_stop, "pushed away from the origin: start again", restart, {}, g.plan});
  law.modes = {open, sig, hold};
  law.initial_mode = "open-loop";
  law.monitors = {{"rho", rho}};  // z1 is logged with the chained state already
  if (g.plan) law.monitors.push_back({"pre_phase", choice});

  law.certificates.push_back(phase.cert);
  add_sigma_notes(law, g, pre);
  return law;
}

}  // namespace nhgen

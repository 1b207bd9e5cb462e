#include "synthesis/thesis_chain.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <utility>

#include "algebra/expr_printer.h"
#include "synthesis/certificate.h"
#include "synthesis/chained_coordinates.h"
#include "synthesis/gains.h"
#include "synthesis/linear_design.h"
#include "algebra/nonsmooth.h"

using namespace GiNaC;

namespace nhgen {

namespace thesis {

ex switching(const ControllerSpec& c, const ex& s) {
  if (c.switching == "saturation") return sat(s / to_rational(c.switching_eps));
  return sgn(s);
}

std::string switching_problem(const ControllerSpec& c) {
  if (c.switching == "sign" || c.switching == "saturation") return "";
  return fmt::format("the thesis' laws switch with sgn (or its saturation), not '{}'", c.switching);
}

std::vector<numeric> binomial(size_t degree) {
  std::vector<numeric> c;
  for (size_t a = 0; a <= degree; ++a) c.push_back(GiNaC::binomial(numeric(degree), numeric(a)));
  return c;
}

std::vector<numeric> surface_coefficients(const ControllerSpec& c, size_t degree,
                                          const std::vector<numeric>& fallback) {
  if (c.poles.empty()) return fallback;
  NHGEN_ASSERT(c.poles.size() == degree, "surface_coefficients: pole count checked by the method's applies");
  symbol lambda("lambda");
  ex poly = 1;
  for (double p : c.poles) poly *= lambda - to_rational(p);
  poly = expand(poly);
  std::vector<numeric> coeffs;
  for (size_t a = 0; a <= degree; ++a) coeffs.push_back(ex_to<numeric>(poly.coeff(lambda, a)));
  return coeffs;
}

std::string poles_problem(const ControllerSpec& c, size_t degree) {
  if (c.poles.empty() || c.poles.size() == degree) return "";
  return fmt::format("controller.poles gives {} poles; this sliding surface is a polynomial of degree {}",
                     c.poles.size(), degree);
}

ex flatten(const ex& e, const std::vector<Definition>& defs) {
  exmap m;
  for (const auto& d : defs) m[d.symbol] = d.value.subs(m);
  return e.subs(m);
}

exmap reset_values(const Spec& sys, const std::vector<Definition>& common, const std::vector<LawVariable>& internal) {
  if (!sys.simulation || sys.simulation->initial_conditions.empty()) return {};
  const auto& ic = sys.simulation->initial_conditions.front();
  // exact values (pi/6, not 0.5236): S = S0 + R with R(0) = -S0 must cancel to
  // an exact 0, not to a rounding residue whose sign (and so sgn(S)) would
  // follow GiNaC's address-dependent term order
  exmap v = sys.parameter_values();
  for (size_t i = 0; i < sys.n(); ++i) v[sys.state[i]] = ic[i].subs(v);
  v[sys.time] = 0;
  for (const auto& d : common) v[d.symbol] = d.value.subs(v);
  for (const auto& w : internal) v[w.symbol] = flatten(w.initial, common).subs(v);
  return v;
}

std::string true_loop_residual(const Spec& sys, const ex& residual, const exmap& values, const std::string& why) {
  const std::string what = "along the true closed loop (" + why + ")";
  if (values.empty()) return what + ": V' - claimed is not identically zero; no initial condition to evaluate it at";
  ex r = residual.subs(values).subs(sys.parameter_values()).evalf();
  if (!is_a<numeric>(r)) return what + ": V' - claimed could not be evaluated at the reset";
  const double x = ex_to<numeric>(r).to_double();
  if (std::fabs(x) > 1e-12)
    return fmt::format("{}: V' - claimed = {:.6g} at the reset from the first initial condition (nonzero: the claimed "
                       "identity fails on the real plant)",
                       what, x);
  // zero at rest (e.g. all velocities 0): decide the identity symbolically
  return fmt::format("{}: V' - claimed vanishes at the reset from the first initial condition but is {}", what,
                     identically_zero(residual).zero ? "identically zero" : "not identically zero (symbolic test)");
}

}  // namespace thesis

namespace {

// The thesis' chain of integrators through every chained state (Step 1 of
// every Method-2 section): the generator's jets, then each chain's head and
// followers, except that the last chain lists its followers before its head,
// whose top jet the design input drives. v1 and the other heads' inputs are
// set equal to the next state, so X_a' = X_(a+1) everywhere except at a
// follower's top jet, where X_a' = X_(a+1) + F_a.
// Car: (z1, z3, z4, z2), v1 = z3; underwater vehicle: (z1, .., z6), v1 = z2,
// v2 = z3, v3 = z5; order 2: (y1, y1', y3, y3', y2, y2'), v1 = y3.
struct IntegratorChain {
  std::vector<symbol> X;       // N = n p states, thesis' x1..xN
  std::vector<size_t> index;   // X[a] = frame.z[index[a]]
  std::vector<int> prev;       // follower's top jet: the predecessor coordinate; else -1
  std::vector<ex> v_set;       // per chained input: the state it is set to (design input: unused)
  size_t design = 0;           // the input left to the surface design (the last)
};

IntegratorChain integrator_chain(const ChainedCoordinates& f) {
  std::vector<int> coords = {0};
  for (size_t r = 0; r < f.chains.size(); ++r) {
    const auto& c = f.chains[r];
    if (r + 1 < f.chains.size()) {
      coords.insert(coords.end(), c.begin(), c.end());
    } else {
      coords.insert(coords.end(), c.begin() + 1, c.end());
      coords.push_back(c.front());
    }
  }
  std::vector<int> predecessor(f.n, -1);
  for (const auto& c : f.chains)
    for (size_t j = 1; j < c.size(); ++j) predecessor[c[j]] = c[j - 1];
  IntegratorChain ic;
  const int p = f.order;
  for (int i : coords)
    for (int k = 0; k < p; ++k) {
      ic.X.push_back(f.jet(i, k));
      ic.index.push_back(k * f.n + i);
      ic.prev.push_back(k == p - 1 ? predecessor[i] : -1);
    }
  ic.v_set.assign(f.v.size(), 0);
  ic.v_set[0] = ic.X[p];
  ic.design = f.v.size() - 1;
  for (size_t r = 0; r + 1 < f.chains.size(); ++r) {
    const size_t pos = std::find(coords.begin(), coords.end(), f.chains[r].front()) - coords.begin();
    ic.v_set[r + 1] = ic.X[pos * p + p];
  }
  return ic;
}

// The spec's symbols named like chained coordinates, as the frame's symbols.
ex in_frame(const ex& e, const ChainedCoordinates& f) {
  exmap m;
  for (const_preorder_iterator it = e.preorder_begin(); it != e.preorder_end(); ++it) {
    if (!is_a<symbol>(*it)) continue;
    for (const symbol& z : f.z)
      if (ex_to<symbol>(*it).get_name() == z.get_name() && !it->is_equal(z)) m[*it] = z;
  }
  return e.subs(m);
}

// A perturbation on a chained input, as the thesis models it: a known
// regressor times an unknown constant (estimated, 4.4.6, 5.4.2.1, 6.2.2.1) and
// an unknown bounded term Delta (switching gain, 4.4.5).
struct ChainPerturbation {
  size_t input = 0;
  ex regressor;  // 0 when none
  numeric theta;
  symbol delta;
  bool has_delta = false;
  ex delta_expr;  // the simulated value (for the true-loop evaluation)
};

std::vector<ChainPerturbation> chain_perturbations(const Spec& sys, const ChainedCoordinates& f) {
  std::vector<ChainPerturbation> out;
  for (const auto& p : sys.perturbations) {
    if (p.input[0] != 'v') continue;
    ChainPerturbation c;
    c.input = std::stoul(p.input.substr(1)) - 1;
    c.regressor = p.regressor ? in_frame(*p.regressor, f) : ex(0);
    c.theta = to_rational(p.theta.value_or(0.0));
    c.has_delta = p.expr.has_value();
    c.delta = symbol(fmt::format("Delta{}", c.input + 1));
    c.delta_expr = p.expr ? in_frame(*p.expr, f) : ex(0);
    out.push_back(c);
  }
  return out;
}

std::string section(int p, bool bounded, bool estimated) {
  if (p == 1) return estimated ? "4.4.6" : bounded ? "4.4.5" : "4.3.4";
  if (p == 2) return bounded || estimated ? "5.4.2.1" : "5.3.3.2";
  return bounded || estimated ? "6.2.2.1" : "6.1.5";
}

// Everything the thesis' Method-2 design derives before the law is
// assembled: the chain, the gains, the surface, the remainder terms and the
// inputs, and the adaptation of the regressor estimates.
struct ChainDesign {
  // members in creation order: GiNaC orders terms by symbol creation, so the
  // frame's symbols come first, then s0, s, zeta, v0, v, as the design reads
  explicit ChainDesign(const SynthesisInput& in)
      : sys(&in.sys),
        f(chained_coordinates(in.sys, *in.chained)),
        p(f.order),
        ch(integrator_chain(f)),
        N(ch.X.size()),
        m(f.v.size()),
        pert(chain_perturbations(in.sys, f)),
        spec(in.controller) {}
  ChainDesign(const ChainDesign&) = delete;  // est points into pert
  ChainDesign& operator=(const ChainDesign&) = delete;
  const Spec* sys;
  ChainedCoordinates f;
  int p;
  IntegratorChain ch;
  size_t N, m;
  std::vector<ChainPerturbation> pert;
  bool bounded = false, estimated = false;
  std::vector<Gain> gains;
  numeric k, eta, kF, l;
  ControllerSpec spec;
  std::vector<numeric> c;  // surface coefficients
  symbol s0{"s0"}, s{"s"}, zeta{"zeta"}, v0{"v0"}, vd{"v"};
  ex s0_val, chain_rate;  // chain_rate: the nominal s0' without v0
  std::vector<Definition> defs;
  std::vector<size_t> Fpos;   // chain positions with a remainder term
  std::vector<symbol> F, Fhat;
  std::vector<symbol> w;      // placeholders of the chained inputs
  std::vector<ex> rates_w;    // the chained rates in w
  std::vector<ex> v_applied;  // the chained inputs applied
  std::vector<symbol> theta_hat;
  std::vector<ex> theta_rates;
  std::vector<const ChainPerturbation*> est;

  // d s / d v_r along the chained form (linear in v): the coefficient of
  // whatever enters input r in s'
  ex ds_dv(size_t r) const {
    ex d = 0;
    for (size_t a = 0; a < N; ++a) d += c[a] * rates_w[ch.index[a]].diff(w[r]);
    return d;
  }
};

// The surface s0 = sum c_a x_a, s = s0 + zeta, the remainder terms F_a, the
// nominal input v0 and the design input v = v0 + v_s, and the adaptive
// theta^ of regressor perturbations (thesis sections 4.3.4 to 6.2.2.1).
void design_chain(ChainDesign& d, const SynthesisInput& in) {
  const Spec& sys = in.sys;
  const ChainedCoordinates& f = d.f;
  const int p = d.p;
  const IntegratorChain& ch = d.ch;
  const size_t N = d.N, m = d.m;
  const std::vector<ChainPerturbation>& pert = d.pert;
  bool& bounded = d.bounded;
  bool& estimated = d.estimated;
  double bound_sum = 0;
  for (const auto& c : sys.perturbations)
    if (c.input[0] == 'v' && c.expr) bound_sum += c.bound.value_or(0.0);
  for (const auto& c : pert) {
    bounded = bounded || c.has_delta;
    estimated = estimated || !c.regressor.is_zero();
  }

  GainReader g(in.controller);
  const numeric k = d.k = to_rational(g.get("k", 1.0, "nominal gain: v0 = -sum c_a x_(a+1) - k s0"));
  const numeric eta = d.eta = to_rational(g.get("eta", 0.5 + bound_sum,
                                        "switching gain: v_s = -sum c_a F^_a - eta sgn(s); default 0.5 plus the "
                                        "spec's perturbation bounds (the thesis needs eta > M)"));
  const numeric kF = d.kF = to_rational(g.get("kF", 1.0, "leakage of the remainder estimates: F~' = -c s - kF F~"));
  const numeric l = d.l =
      estimated ? to_rational(g.get("l", 1.0, "leakage of the parameter estimates: theta~' = -b s - l theta~")) : 0;
  g.reject_unknown("thesis-chain");
  d.gains = g.used();
  d.c = thesis::surface_coefficients(in.controller, N - 1, thesis::binomial(N - 1));
  const std::vector<numeric>& c = d.c;
  const ControllerSpec& spec = d.spec;

  // sliding surface, remainder terms, nominal and compensating inputs
  const symbol &s0 = d.s0, &s = d.s, &zeta = d.zeta, &v0 = d.v0, &vd = d.vd;
  ex &s0_val = d.s0_val, &chain_rate = d.chain_rate;
  s0_val = chain_rate = 0;
  for (size_t a = 0; a < N; ++a) s0_val += c[a] * ch.X[a];
  for (size_t a = 0; a + 1 < N; ++a) chain_rate += c[a] * ch.X[a + 1];
  // 6.1.5 prints -k sgn(s0) in the unperturbed third-order v0; 6.2.2.1 and every other section -k s0
  const ex nominal_term = p == 3 && pert.empty() ? thesis::switching(spec, s0) : ex(s0);
  std::vector<Definition>& defs = d.defs;
  defs = {{s0, s0_val, "nominal sliding surface s0 = sum c_a x_a"}, {s, s0 + zeta, "sliding variable s = s0 + zeta"}};
  std::vector<size_t>& Fpos = d.Fpos;
  std::vector<symbol> &F = d.F, &Fhat = d.Fhat;
  for (size_t a = 0; a < N; ++a) {
    if (ch.prev[a] < 0) continue;
    Fpos.push_back(a);
    // named after the chained state whose rate it completes (the thesis' F3 of 4.18 is F_z3)
    F.emplace_back("F_" + ch.X[a].get_name());
    Fhat.emplace_back(F.back().get_name() + "_hat");
    defs.push_back({F.back(), f.jet(ch.prev[a], 0) * ch.X[p] - ch.X[a + 1],
                    fmt::format("remainder {}' - {} (a known function of the state)", ch.X[a].get_name(),
                                ch.X[a + 1].get_name())});
  }
  ex compensation = -eta * thesis::switching(spec, s);
  for (size_t i = 0; i < Fpos.size(); ++i) compensation -= c[Fpos[i]] * Fhat[i];
  defs.push_back({v0, -chain_rate - k * nominal_term, "nominal input: s0' = -k s0 on the nominal chain"});
  defs.push_back({vd, v0 + compensation, "design input v = v0 + v_s"});

  for (size_t r = 0; r < m; ++r) d.w.emplace_back(fmt::format("w{}", r + 1));
  d.rates_w = f.canonical_rates(std::vector<ex>(d.w.begin(), d.w.end()));

  std::vector<ex>& v_applied = d.v_applied;
  v_applied.resize(m);
  for (size_t r = 0; r < m; ++r) v_applied[r] = r == ch.design ? ex(vd) : ch.v_set[r];
  std::vector<symbol>& theta_hat = d.theta_hat;
  std::vector<ex>& theta_rates = d.theta_rates;
  std::vector<const ChainPerturbation*>& est = d.est;
  for (const auto& c_p : pert) {
    if (c_p.regressor.is_zero()) continue;
    est.push_back(&c_p);
    theta_hat.emplace_back(fmt::format("theta{}_hat", c_p.input + 1));
    v_applied[c_p.input] -= c_p.regressor * theta_hat.back();
    // theta~' = -b s - l theta~ with b the coefficient of theta~ in s'; theta^' = -theta~'
    theta_rates.push_back(c_p.regressor * d.ds_dv(c_p.input) * s + l * (c_p.theta - theta_hat.back()));
  }
}

// The law: its internal states, the one mode with its inputs and rates, the
// monitors.
ControlLaw chain_law(const ChainDesign& d) {
  const Spec& sys = *d.sys;
  const ChainedCoordinates& f = d.f;
  const std::vector<size_t>& Fpos = d.Fpos;
  const std::vector<symbol> &F = d.F, &Fhat = d.Fhat, &theta_hat = d.theta_hat;
  const auto& est = d.est;
  const symbol &zeta = d.zeta, &v0 = d.v0;
  const auto& c = d.c;
  ControlLaw law;
  law.method = "thesis-chain";
  law.title = fmt::format("thesis Method-2 (section {}): adaptive integral sliding mode on a chain of integrators",
                          section(d.p, d.bounded, d.estimated));
  law.thesis_reproduction = true;
  law.claim = "thesis: s -> 0 and F~ -> 0, hence x -> 0; the last step is false (Brockett; v1 is set to a state)";
  law.order = d.p;
  law.state = sys.state;
  law.time = sys.time;
  law.common = f.definitions;
  if (!f.origin_note.empty()) law.notes.push_back(f.origin_note);
  law.internal.push_back({zeta, -d.s0_val, "integral term, zeta(0) = -s0(x(0)) so that s(0) = 0"});
  for (size_t i = 0; i < Fpos.size(); ++i)
    law.internal.push_back({Fhat[i], 0, "estimate of " + F[i].get_name() + " (a filter of that known signal)"});
  for (size_t i = 0; i < est.size(); ++i)
    law.internal.push_back({theta_hat[i], 0, fmt::format("estimate of theta{}", est[i]->input + 1)});

  Mode mode = make_mode("aismc", "v1 and the heads set to states, v = v0 + v_s on the last input, adaptive F^ and theta^",
                        d.defs);
  mode.chained_inputs = d.v_applied;
  mode.inputs = f.physical_inputs(d.v_applied);
  mode.internal_rates.push_back(-d.chain_rate - v0);  // zeta' = -sum c_a x_(a+1) - v0, as printed
  for (size_t i = 0; i < Fpos.size(); ++i) mode.internal_rates.push_back(c[Fpos[i]] * d.s + d.kF * (F[i] - Fhat[i]));
  for (const ex& r : d.theta_rates) mode.internal_rates.push_back(r);
  law.modes = {mode};
  law.initial_mode = mode.name;
  law.gains = d.gains;
  law.monitors.push_back({"s", d.s});
  for (size_t i = 0; i < Fpos.size(); ++i) {
    law.monitors.push_back({F[i].get_name(), F[i]});
    law.monitors.push_back({Fhat[i].get_name(), Fhat[i]});
  }
  for (size_t i = 0; i < est.size(); ++i) law.monitors.push_back({theta_hat[i].get_name(), theta_hat[i]});
  return law;
}

// The real plant's chained rates under the law, regressor and Delta terms
// included, and s times what Delta adds to s'.
std::pair<std::vector<ex>, ex> perturbed_plant(const ChainDesign& d) {
  std::vector<ex> v_plant(d.m);
  for (size_t r = 0; r < d.m; ++r) v_plant[r] = thesis::flatten(d.v_applied[r], d.defs);
  ex drive = 0;
  for (const auto& c_p : d.pert) {
    v_plant[c_p.input] += c_p.regressor * c_p.theta;
    if (c_p.has_delta) {
      v_plant[c_p.input] += c_p.delta;
      drive += d.ds_dv(c_p.input) * c_p.delta;
    }
  }
  return {d.f.canonical_rates(v_plant), drive};
}

// s' along the real plant, no assumption: sum c_a F~_a + sum b_k theta~_k
// + Delta terms - eta sgn(s); asserted, since the design guarantees it.
std::string exact_sdot_check(const ChainDesign& d, const Mode& mode, const ex& s_x, const ex& sw_x, const ex& drive,
                             const std::vector<ex>& true_rates, const std::vector<ex>& F_x) {
  const auto& est = d.est;
  ex sdot = s_x.diff(d.zeta) * thesis::flatten(mode.internal_rates[0], d.defs), expected = -d.eta * sw_x + drive;
  for (size_t q = 0; q < d.f.z.size(); ++q) sdot += s_x.diff(d.f.z[q]) * true_rates[q];
  for (size_t i = 0; i < d.Fpos.size(); ++i) expected += d.c[d.Fpos[i]] * (F_x[i] - d.Fhat[i]);
  for (size_t i = 0; i < est.size(); ++i)
    expected += est[i]->regressor * d.ds_dv(est[i]->input) * (est[i]->theta - d.theta_hat[i]);
  const bool exact = identically_zero(sdot - expected).zero;
  NHGEN_ASSERT(exact, "thesis-chain: s' along the plant differs from the design");
  return "s' = sum c_a F~_a + sum b_k theta~_k (+ Delta terms) - eta sgn(s) along the real plant: "
         "exact; only F~' = -F^' needs the assumption F_a' = 0";
}

// How each bounded perturbation Delta enters s', and whether eta dominates its bound.
std::vector<std::string> delta_checks(const ChainDesign& d) {
  const numeric& eta = d.eta;
  std::vector<std::string> checks;
  for (const auto& c_p : d.pert) {
    if (!c_p.has_delta) continue;
    const ex D = d.ds_dv(c_p.input);
    const auto& sp = d.sys->perturbations;
    auto it = std::find_if(sp.begin(), sp.end(), [&](const Perturbation& q) {
      return q.input == fmt::format("v{}", c_p.input + 1) && q.expr;
    });
    std::string cond;
    if (!is_a<numeric>(D)) {
      cond = fmt::format("its coefficient {} depends on the state: eta > sup |coefficient| M is not checked",
                         to_spec_string(D));
    } else if (it->bound) {
      const double M = *it->bound * std::fabs(ex_to<numeric>(D).to_double());
      cond = fmt::format("|Delta{}| < M = {} gives V' <= -(eta - M)|s| - ...: eta = {} {} M", c_p.input + 1, M,
                         eta.to_double(), eta.to_double() > M ? ">" : "<= (NOT satisfied)");
    } else {
      cond = "the spec gives no bound M: eta > M is not checked";
    }
    checks.push_back(fmt::format("Delta{} enters s' as {} * Delta{}; {}{}", c_p.input + 1, to_spec_string(D),
                                 c_p.input + 1, cond,
                                 d.spec.switching == "saturation" ? " (outside the boundary layer only)" : ""));
  }
  return checks;
}

// V = s^2/2 + sum F~^2/2 + sum theta~^2/2 along the thesis' model (F_a
// unknown constants, Delta exogenous), derived from the law, with the checks
// of what holds along the real plant.
Certificate chain_certificate(const ChainDesign& d, const ControlLaw& law) {
  const Spec& sys = *d.sys;
  const ChainedCoordinates& f = d.f;
  const IntegratorChain& ch = d.ch;
  const size_t N = d.N;
  const auto& pert = d.pert;
  const auto& c = d.c;
  const ControllerSpec& spec = d.spec;
  const std::vector<size_t>& Fpos = d.Fpos;
  const std::vector<symbol> &F = d.F, &Fhat = d.Fhat, &theta_hat = d.theta_hat;
  const auto& est = d.est;
  const auto& defs = d.defs;
  const symbol &s = d.s, &zeta = d.zeta;
  const numeric &eta = d.eta, &kF = d.kF, &l = d.l;
  const Mode& mode = law.modes.front();
  std::vector<symbol> vars(f.z.begin(), f.z.end());
  vars.push_back(zeta);
  vars.insert(vars.end(), Fhat.begin(), Fhat.end());
  vars.insert(vars.end(), theta_hat.begin(), theta_hat.end());
  const auto [true_rates, drive] = perturbed_plant(d);
  const ex s_x = thesis::flatten(s, defs), sw_x = thesis::flatten(thesis::switching(spec, s), defs);
  std::vector<symbol> Fc;
  std::vector<ex> F_x;
  for (size_t i = 0; i < Fpos.size(); ++i) {
    Fc.emplace_back(F[i].get_name());
    F_x.push_back(thesis::flatten(F[i], defs));
  }
  // V, its rates and the claimed V' for remainder values `Fv` (constants or the true F(x))
  auto build = [&](const std::vector<ex>& Fv, ex& V, std::vector<ex>& rates, ex& claimed) {
    rates = true_rates;
    for (size_t i = 0; i < Fpos.size(); ++i) rates[ch.index[Fpos[i]]] += Fv[i] - F_x[i];
    exmap Fm;
    for (size_t i = 0; i < Fpos.size(); ++i) Fm[F[i]] = Fv[i];
    for (const ex& r : mode.internal_rates) rates.push_back(thesis::flatten(r.subs(Fm), defs));
    V = s_x * s_x / 2;
    claimed = -eta * s_x * sw_x + s_x * drive;
    for (size_t i = 0; i < Fpos.size(); ++i) {
      V += pow(Fv[i] - Fhat[i], 2) / 2;
      claimed -= kF * pow(Fv[i] - Fhat[i], 2);
    }
    for (size_t i = 0; i < est.size(); ++i) {
      V += pow(est[i]->theta - theta_hat[i], 2) / 2;
      claimed -= l * pow(est[i]->theta - theta_hat[i], 2);
    }
  };
  ex V, claimed;
  std::vector<ex> rates;
  build(std::vector<ex>(Fc.begin(), Fc.end()), V, rates, claimed);
  std::string dynamics = "the thesis' model: x_a' = x_(a+1) (+ F_a at a follower's top jet, F_a an unknown constant)";
  if (d.estimated) dynamics += ", regressor terms on the perturbed inputs with constant theta";
  if (d.bounded) dynamics += ", Delta an exogenous disturbance";
  Certificate cert = lyapunov_certificate(
      "sliding variable and estimation errors", V, vars, rates, claimed, dynamics,
      "covers s and the estimation errors F~ = F - F^ (and theta~ = theta - theta^) under the thesis' assumption "
      "F_a' = 0; it says nothing about the plant state: s -> 0 and F~ -> 0 do not imply x -> 0 (the thesis' last step; "
      "false by Brockett's condition, see docs/thesis-methods.md)");
  std::string cs;
  for (size_t a = 0; a < N; ++a) cs += (a ? ", " : "") + to_spec_string(c[a]);
  cert.checks.push_back(fmt::format("surface coefficients ({}) of {}: Hurwitz", cs,
                                    spec.poles.empty() ? fmt::format("(1 + lambda)^{}", N - 1)
                                                       : std::string("prod (lambda - p_i) over controller.poles")));
  cert.checks.push_back(exact_sdot_check(d, mode, s_x, sw_x, drive, true_rates, F_x));
  if (d.estimated) cert.checks.push_back("theta~' = -theta^' exactly: theta is constant (no assumption needed there)");
  for (const std::string& check : delta_checks(d)) cert.checks.push_back(check);
  {
    ex Vt, claimed_t;
    std::vector<ex> rates_t;
    build(F_x, Vt, rates_t, claimed_t);
    ex residual = -claimed_t;
    for (size_t i = 0; i < vars.size(); ++i) residual += Vt.diff(vars[i]) * rates_t[i];
    exmap at = thesis::reset_values(sys, law.common, law.internal);
    for (const auto& c_p : pert)
      if (c_p.has_delta && !at.empty()) at[c_p.delta] = c_p.delta_expr.subs(at);
    cert.checks.push_back(thesis::true_loop_residual(sys, residual, at, "the F_a are functions of the state") +
                          "; the difference is sum F~_a F_a'");
  }
  return cert;
}

// What the law's reader needs beside the equations: the chain, the known
// remainder terms, what the thesis leaves open, why the plant does not converge.
void add_chain_notes(const ChainDesign& d, ControlLaw& law) {
  const Spec& sys = *d.sys;
  const ChainedCoordinates& f = d.f;
  const IntegratorChain& ch = d.ch;
  const size_t N = d.N, m = d.m;
  const int p = d.p;
  const auto& c = d.c;
  const std::vector<size_t>& Fpos = d.Fpos;
  const std::vector<symbol>& F = d.F;
  const auto& est = d.est;
  std::vector<ex> F_x;
  for (size_t i = 0; i < Fpos.size(); ++i) F_x.push_back(thesis::flatten(F[i], d.defs));
  std::string chain, sets;
  for (size_t a = 0; a < N; ++a) chain += (a ? ", " : "") + ch.X[a].get_name();
  for (size_t r = 0; r < m; ++r)
    sets += (r ? ", " : "") + f.v[r].get_name() + " = " +
            (r == ch.design ? d.vd.get_name() : to_spec_string(ch.v_set[r]));
  law.notes.push_back(fmt::format("integrator chain x1..x{} = ({}); {} (the thesis' Step 1)", N, chain, sets));
  for (size_t i = 0; i < Fpos.size(); ++i)
    law.notes.push_back(fmt::format("{0} = {1} is a known function of the state: the 'estimate' {0}_hat' = {2} s + kF "
                                    "({0} - {0}_hat) is a first-order filter of a known signal",
                                    F[i].get_name(), to_spec_string(F_x[i]), to_spec_string(c[Fpos[i]])));
  if (p > 1)
    law.notes.push_back("function approximation F = w^T phi (" + section(p, d.bounded, d.estimated) +
                        "): the thesis leaves the basis phi open; read as phi = 1, so w^ = F^");
  if (!est.empty())
    law.notes.push_back("theta^' = b s + l (theta - theta^) as printed (theta^' = -theta~'): the leakage term uses the "
                        "true theta (the spec's value), which no adaptive law can know; l = 0 removes it");
  for (const auto& q : sys.perturbations)
    if (q.input[0] == 'u')
      law.notes.push_back(fmt::format("the perturbation on {} is not in the thesis' Method-2 model: not compensated, "
                                      "not in the certificate",
                                      q.input));
  law.notes.push_back(fmt::format("with v1 = {} the chain moves only while {} != 0, and no time-invariant feedback "
                                  "stabilizes a chained form (Brockett): expect the plant to stop away from the origin",
                                  ch.X[p].get_name(), ch.X[p].get_name()));
}

}  // namespace

Applicability thesis_chain_applies(const SynthesisInput& in) {
  if (!in.chained) return {false, "needs a chained form (the spec has no chained_form)"};
  if (!in.chained->verified) return {false, "the chained form is not verified"};
  const int p = in.chained->order;
  if (p < 1 || p > 3) return {false, fmt::format("the thesis gives Method-2 for orders 1 to 3, not {}", p)};
  bool follower = false;
  for (const auto& c : in.chained->chains) follower = follower || c.size() > 1;
  if (!follower) return {false, "no chain has a follower: nothing nonholonomic to reproduce"};
  std::string why = thesis::switching_problem(in.controller);
  if (why.empty()) why = thesis::poles_problem(in.controller, in.chained->coordinates.size() - 1);
  if (!why.empty()) return {false, why};
  return {true, fmt::format("chained form of order {} with {} chain(s): the thesis' integrator chain applies", p,
                            in.chained->chains.size())};
}

ControlLaw thesis_chain(const SynthesisInput& in) {
  ChainDesign d(in);
  design_chain(d, in);
  ControlLaw law = chain_law(d);
  law.certificates.push_back(chain_certificate(d, law));
  add_chain_notes(d, law);
  return law;
}

}  // namespace nhgen

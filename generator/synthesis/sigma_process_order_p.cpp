// The order-p sigma-process (stabilizers note 3.1, 4.1): y1 is put on the pure
// exponential mode y1 = c e^(-lambda t) by a Hermite pre-phase and kept there
// by v1 = -sum alpha_k y1^(k) with (s + lambda)(s + mu)^(p-1); then
// xi_i = y_i / y1^(i-2) obeys the exact LTI model
//   (D - (i-2) lambda)^p xi_i = (-lambda)^p xi_{i-1},   xi_2 = y2,  y2^(p) = v2,
// stabilized by v2 = -K Xi (pole placement over Q).
#include <fmt/format.h>

#include "spec/spec_error.h"
#include "synthesis/certificate.h"
#include "synthesis/chained_coordinates.h"
#include "synthesis/gains.h"
#include "synthesis/linear_design.h"
#include "algebra/nonsmooth.h"
#include "synthesis/sigma_process.h"

using namespace GiNaC;

namespace nhgen {

Applicability sigma_process_order_p_applies(const SynthesisInput& in) {
  if (!in.chained) return {false, "needs a chained form (the spec has no chained_form)"};
  const ChainedForm& cf = *in.chained;
  if (cf.order < 2) return {false, "order p >= 2 only (use sigma-process for first order)"};
  const size_t n = cf.coordinates.size() / cf.order;
  if (cf.chains.size() != 1) return {false, "a single chain (two inputs) only"};
  if (n != 3)
    return {false, fmt::format("n = {} with p = {}: outside what the method is known to handle (it is verified for "
                               "n = 3; for n >= 4 and p >= 2 the note measured peaks of 1e3 to 1e7)",
                               n, cf.order)};
  return {true, fmt::format("order-{} chained form, n = 3", cf.order)};
}

namespace {

numeric binomial_coefficient(int p, int k) { return binomial(numeric(p), numeric(k)); }

}  // namespace

namespace {

struct OrderPGains {
  numeric lambda, mu, sigma;
  double c_min, T0, r_stop;
};

OrderPGains read_gains(GainReader& g, const ControllerSpec& c) {
  OrderPGains s;
  s.lambda = to_rational(g.positive("lambda", 1.0, "rate of the exponential mode y1 = c e^(-lambda t)"));
  s.mu = to_rational(g.positive("mu", 3.0, "v1 = -sum alpha_k y1^(k), (s + lambda)(s + mu)^(p-1): mu > lambda"));
  s.sigma = to_rational(g.positive("sigma", 1.0, "mirror poles -(b lambda + sigma)(1 + 0.05 k)"));
  s.c_min = g.positive("c_min", 2.0, "smallest |c| of the mode y1 = c e^(-lambda t)");
  s.T0 = g.positive("T0", 3.0, "duration of the Hermite pre-phase (s)");
  s.r_stop = g.get("r_stop", c.robust == "ism" ? 5e-3 : 1e-9, "hold latch: damp only, once the jet norm is below this");
  g.reject_unknown("sigma-process-p");
  if (!(s.mu > s.lambda)) g.reject("mu", "must be > lambda (deviations from the mode decay faster than the mode)");
  return s;
}

// The sigma model: Xi = (y2 jets, xi3 jets, ...) as expressions and as the
// law's definitions, and the exact LTI model Xi' = A Xi + B v2 on the mode.
struct SigmaModel {
  std::vector<ex> Xi;
  std::vector<Definition> xi_defs;
  matrix A, B;
};

SigmaModel sigma_model(const ChainedCoordinates& f, const numeric& lambda) {
  const int p = f.order;
  const size_t n = f.n;
  // D: time derivative on the jets below the top one (what xi^(k), k < p, needs)
  auto D = [&](const ex& e) {
    ex d = 0;
    for (size_t i = 0; i < n; ++i)
      for (int k = 0; k + 1 < p; ++k) d += e.diff(f.jet(i, k)) * f.jet(i, k + 1);
    return d;
  };
  const unsigned N = static_cast<unsigned>((n - 1) * p);
  SigmaModel m{{}, {}, matrix(N, N), matrix(N, 1)};
  for (size_t b = 0; b + 1 < n; ++b) {
    ex xi = f.jet(b + 1, 0) / pow(f.jet(0, 0), b);
    for (int k = 0; k < p; ++k) {
      symbol xs(fmt::format("xi{}_d{}", b + 2, k));
      m.xi_defs.push_back({xs, xi, fmt::format("sigma coordinate: d^{}/dt^{} (z{}/z1^{})", k, k, b + 2, b)});
      m.Xi.push_back(xi);
      xi = D(xi);
    }
  }
  m.B(p - 1, 0) = 1;
  for (size_t b = 0; b + 1 < n; ++b) {
    const unsigned base = static_cast<unsigned>(b * p);
    for (int k = 0; k + 1 < p; ++k) m.A(base + k, base + k + 1) = 1;
    if (b == 0) continue;
    const numeric a = numeric(static_cast<long>(b)) * lambda;
    const unsigned last = base + p - 1;
    m.A(last, base - p) = pow(-lambda, p);
    for (int k = 0; k < p; ++k) m.A(last, base + k) = -binomial_coefficient(p, k) * pow(-a, p - k);
  }
  return m;
}

// The spec's poles, else the mirror rule -(b lambda + sigma)(1 + k/20).
std::vector<numeric> sigma_poles(const ControllerSpec& c, const OrderPGains& g, size_t n, int p) {
  const unsigned N = static_cast<unsigned>((n - 1) * p);
  std::vector<numeric> poles;
  if (!c.poles.empty()) {
    if (c.poles.size() != N)
      throw SpecError(c.poles_where, "controller.poles",
                      fmt::format("expected {} poles for the sigma model (n - 1) p, got {}", N, c.poles.size()));
    for (double pv : c.poles) poles.push_back(to_rational(pv));
    return poles;
  }
  for (size_t b = 0; b + 1 < n; ++b)
    for (int k = 0; k < p; ++k)
      poles.push_back(-(numeric(static_cast<long>(b)) * g.lambda + g.sigma) * (1 + numeric(k) / 20));
  return poles;
}

// The certificate on the eigen-line {y1^(k) = (-lambda)^k y1}: the sigma
// identity, the line's invariance under v1, and V = Xi^T P Xi.
Certificate order_p_certificate(const ChainedCoordinates& f, const SigmaModel& m, const numeric& lambda,
                                const ex& v1, const ex& v2, const PolePlacementCheck& pc) {
  const int p = f.order;
  const unsigned N = static_cast<unsigned>(m.Xi.size());
  exmap line;
  for (int k = 1; k < p; ++k) line[f.jet(0, k)] = pow(-lambda, k) * f.jet(0, 0);
  symbol w("w");
  std::vector<ex> rates_w = f.canonical_rates({v1, w});
  auto Dt = [&](const ex& e, const std::vector<ex>& rates) {
    ex d = 0;
    for (size_t qi = 0; qi < f.z.size(); ++qi) d += e.diff(f.z[qi]) * rates[qi];
    return d;
  };
  bool identity = true;
  for (unsigned r = 0; r < N; ++r) {
    ex model = r == unsigned(p - 1) ? ex(w) : ex(0);
    for (unsigned c = 0; c < N; ++c) model += m.A(r, c) * m.Xi[c];
    identity = identity && identically_zero((Dt(m.Xi[r], rates_w) - model).subs(line)).zero;
  }
  NHGEN_ASSERT(identity, "sigma-process-p: the sigma identity failed");
  // the eigen-line is invariant under v1 and attracts at rate mu
  bool invariant = true;
  for (int k = 0; k + 1 < p; ++k) {
    ex e = f.jet(0, k + 1) + lambda * f.jet(0, k);  // zero on the line
    invariant = invariant && identically_zero(Dt(e, rates_w).subs(line)).zero;
  }
  ex V = 0, claimed = 0, Vdot = 0;
  exmap xi_values;
  for (size_t i = 0; i < m.xi_defs.size(); ++i) xi_values[m.xi_defs[i].symbol] = m.Xi[i];
  std::vector<ex> rates_cl = f.canonical_rates({v1, v2.subs(xi_values)});
  Certificate cert;
  if (pc.lyapunov_positive) {
    for (unsigned a = 0; a < N; ++a) {
      for (unsigned b = 0; b < N; ++b) V += m.Xi[a] * pc.P(a, b) * m.Xi[b];
      claimed -= m.Xi[a] * m.Xi[a];
    }
    Vdot = Dt(V, rates_cl);
    ZeroTest zt = identically_zero((Vdot - claimed).subs(line));
    cert.status = zt.zero ? "verified" : "residual";
    cert.exact = zt.exact;
    cert.residual = zt.zero ? ex(0) : normal((Vdot - claimed).subs(line));
  } else {
    cert.status = "residual";
  }
  cert.name = "sigma phase: the sigma coordinates Xi on the exponential mode of y1";
  cert.V = V.subs(line);
  cert.V_dot = Vdot.subs(line);
  cert.claimed = claimed.subs(line);
  cert.dynamics = "the order-p chained form with v1 = -sum alpha_k y1^(k), v2 = -K Xi, on the invariant line "
                  "y1^(k) = (-lambda)^k y1 (y1 != 0)";
  cert.scope = "covers the sigma phase once y1 is on its exponential mode: Xi -> 0 and y_i = xi_i y1^(i-2) -> 0; "
               "off the line the y1 jets converge to it at rate mu (checked: the line is invariant), but the coupling "
               "during that transient and the Hermite pre-phase are not covered";
  cert.checks = {pc.summary,
                 fmt::format("sigma identity (D - (i-2) lambda)^p xi_i = (-lambda)^p xi_(i-1) on the line: {}",
                             identity ? "exact (symbolic)" : "FAILS"),
                 fmt::format("line y1^(k) = (-lambda)^k y1 invariant under v1: {}", invariant ? "yes" : "NO")};
  return cert;
}

// The Hermite pre-phase's v1 = P^(p)(t - t0): P of degree 2p-1 from the y1
// jet latched at t0 (a0) to c (-lambda)^k at T0.
ex hermite_input(int p, const numeric& lambda, double T0, const std::vector<symbol>& a0, const symbol& c,
                 const symbol& t0, const ex& t) {
  symbol tau("tau");
  std::vector<symbol> h;
  ex P = 0;
  for (int j = 0; j < 2 * p; ++j) {
    h.emplace_back(fmt::format("h{}", j));
    P += h.back() * pow(tau, j);
  }
  lst eqs, unknowns;
  const numeric T0r = to_rational(T0);
  for (int k = 0; k < p; ++k) {
    eqs.append(P.diff(tau, k).subs(tau == 0) == a0[k]);
    eqs.append(P.diff(tau, k).subs(tau == T0r) == c * pow(-lambda, k));
  }
  for (const auto& hs : h) unknowns.append(hs);
  ex sol = lsolve(eqs, unknowns);
  return P.diff(tau, p).subs(ex_to<lst>(sol)).subs(tau == t - t0);
}

}  // namespace

ControlLaw sigma_process_order_p(const SynthesisInput& in) {
  const Spec& sys = in.sys;
  ChainedCoordinates f = chained_coordinates(sys, *in.chained);
  const int p = f.order;
  const size_t n = f.n;
  GainReader reader(in.controller);
  const OrderPGains g = read_gains(reader, in.controller);
  const numeric& lambda = g.lambda;

  ControlLaw law;
  law.method = "sigma-process-p";
  law.title = fmt::format("order-{} sigma-process with Hermite pre-phase", p);
  law.claim = "exponential convergence on the mode y1 = c e^(-lambda t) (exact LTI sigma model)";
  law.order = p;
  law.state = sys.state;
  law.time = sys.time;
  law.common = f.definitions;
  if (!f.origin_note.empty()) law.notes.push_back(f.origin_note);
  law.gains = reader.used();
  const symbol& t = sys.time;
  auto y = [&](size_t i, int k) -> ex { return f.jet(i, k); };

  // y1 law: s^p + sum alpha_k s^k = (s + lambda)(s + mu)^(p-1)
  symbol s("s");
  ex q = expand((s + lambda) * pow(s + g.mu, p - 1));
  ex v1 = 0;
  for (int k = 0; k < p; ++k) v1 -= q.coeff(s, k) * y(0, k);

  // the sigma model and its gain
  const SigmaModel model = sigma_model(f, lambda);
  const std::vector<numeric> poles = sigma_poles(in.controller, g, n, p);
  matrix K = ackermann(model.A, model.B, poles);
  ex v2 = 0;
  for (unsigned i = 0; i < model.Xi.size(); ++i) v2 -= K(0, i) * model.xi_defs[i].symbol;
  PolePlacementCheck pc = check_pole_placement(model.A, model.B, K, poles);
  law.certificates.push_back(order_p_certificate(f, model, lambda, v1, v2, pc));

  // Hermite pre-phase: from the measured y1 jet to c (-lambda)^k at T0
  std::vector<symbol> a0;
  for (int k = 0; k < p; ++k) a0.emplace_back(fmt::format("y1_start_d{}", k));
  symbol c("c"), t0("t0");
  ex v1_pre = hermite_input(p, lambda, g.T0, a0, c, t0, t);
  ex v2_pre = 0;
  for (int k = 0; k < p; ++k) v2_pre -= binomial_coefficient(p, k) * y(1, k);

  law.latched.push_back({t0, t, "start of the pre-phase"});
  for (int k = 0; k < p; ++k) law.latched.push_back({a0[k], y(0, k), fmt::format("y1 jet {} at the start", k)});
  const ex y1 = y(0, 0);
  law.latched.push_back({c, (sgn(y1) + 1 - pow(sgn(y1), 2)) * max2(abs(y1), g.c_min), "amplitude of the mode"});

  ex rho = 0;
  for (size_t i = 0; i < n; ++i)
    for (int k = 0; k < p; ++k) rho += i < 2 ? abs(y(i, k)) : pow(abs(y(i, k)), numeric(1, i));
  Mode pre = make_mode("pre-phase", "v1 = P^(p)(t - t0), the Hermite path onto the mode; v2 damps y2 with (s + 1)^p");
  pre.chained_inputs = {v1_pre, v2_pre};
  pre.inputs = f.physical_inputs(pre.chained_inputs);
  pre.transitions.push_back({"sigma", t - t0 - g.T0, "pre-phase over (t - t0 >= T0)", {}, {}});
  Mode sig = make_mode("sigma", "v1 keeps y1 on its mode, v2 = -K Xi", model.xi_defs);
  sig.chained_inputs = {v1, v2};
  sig.inputs = f.physical_inputs(sig.chained_inputs);
  sig.transitions.push_back({"hold", g.r_stop - rho, "jet norm below r_stop", {}, {}});
  Mode hold = make_mode("hold", "terminal hold: y1 and y2 damped with (s + 1)^p");
  ex v1_hold = 0;
  for (int k = 0; k < p; ++k) v1_hold -= binomial_coefficient(p, k) * y(0, k);
  hold.chained_inputs = {v1_hold, v2_pre};
  hold.inputs = f.physical_inputs(hold.chained_inputs);
  law.modes = {pre, sig, hold};
  law.initial_mode = "pre-phase";
  law.monitors = {{"rho", rho}};
  law.notes.push_back(fmt::format("pre-phase of T0 = {} s onto y1 = c e^(-lambda t) with |c| = max(|y1(0)|, {}); the "
                                  "method is verified for n = 3 (stabilizers note 3.1, 4.1)",
                                  g.T0, g.c_min));
  return law;
}

}  // namespace nhgen

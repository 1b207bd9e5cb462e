#include "synthesis/surface_vessel.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <optional>

#include "algebra/expr_printer.h"
#include "algebra/internal_error.h"
#include "algebra/nonsmooth.h"
#include "synthesis/certificate.h"
#include "synthesis/gains.h"
#include "synthesis/linear_design.h"

using namespace GiNaC;

namespace nhgen {

namespace {

// The spec's variables in the vessel's roles, and alpha, beta.
struct VesselForm {
  size_t psi = 0, xi = 0, eta = 0;  // configuration indices
  size_t u_yaw = 0, u_surge = 0;    // input indices: psi'' = u_yaw, xi'' = u_surge
  ex alpha, beta;                   // in the spec's parameters
};

// The acceleration of configuration i: drift + sum_j g_j u_j (rows of q_dot).
ex acceleration(const Spec& sys, size_t i) {
  const size_t nc = sys.config_names.size();
  ex a = sys.drift.empty() ? ex(0) : sys.drift[nc + i];
  for (size_t j = 0; j < sys.m(); ++j) a += sys.input_fields[j][nc + i] * sys.inputs[j];
  return a;
}

bool vanishes(const ex& e) { return identically_zero(e).zero; }

bool depends_on_state(const Spec& sys, const ex& e) {
  for (const auto& s : sys.state)
    if (e.has(s)) return true;
  for (const auto& u : sys.inputs)
    if (e.has(u)) return true;
  return false;
}

// psi'' = u_a, xi'' = u_b and eta'' of the form (3.18) for constants alpha, beta != 0.
std::optional<VesselForm> vessel_form(const Spec& sys, std::string& why) {
  why = "the vessel model in the thesis' form (3.18): order 2, three configurations, two inputs";
  if (sys.order != 2 || sys.config_names.size() != 3 || sys.m() != 2) return std::nullopt;
  std::array<size_t, 3> perm = {0, 1, 2};
  do {
    for (size_t a = 0; a < 2; ++a) {
      VesselForm f{perm[0], perm[1], perm[2], a, 1 - a, 0, 0};
      if (!vanishes(acceleration(sys, f.psi) - sys.inputs[f.u_yaw]) ||
          !vanishes(acceleration(sys, f.xi) - sys.inputs[f.u_surge]))
        continue;
      const size_t nc = 3;
      const ex psi = sys.state[f.psi], xi = sys.state[f.xi], eta = sys.state[f.eta];
      const ex r = sys.state[nc + f.psi], xid = sys.state[nc + f.xi], etad = sys.state[nc + f.eta];
      const ex acc = acceleration(sys, f.eta).expand();
      f.alpha = -acc.diff(ex_to<symbol>(etad));
      f.beta = acc.diff(ex_to<symbol>(r), 2).diff(ex_to<symbol>(eta)) / 2;
      if (depends_on_state(sys, f.alpha) || depends_on_state(sys, f.beta)) continue;
      const ex form = -xi * sys.inputs[f.u_yaw] - f.alpha * (etad + r * xi) - (1 + f.beta) * r * xid +
                      f.beta * pow(r, 2) * eta;
      if (!vanishes(acc - form)) continue;
      const ex av = evalf(f.alpha.subs(sys.parameter_values())), bv = evalf(f.beta.subs(sys.parameter_values()));
      if (!is_a<numeric>(av) || !is_a<numeric>(bv) || !(ex_to<numeric>(av).to_double() > 0) ||
          !(ex_to<numeric>(bv).to_double() > 0)) {
        why = "the vessel form needs alpha = d22/m22 > 0 and beta = m11/m22 > 0";
        return std::nullopt;
      }
      return f;
    }
  } while (std::next_permutation(perm.begin(), perm.end()));
  return std::nullopt;
}

}  // namespace

Applicability surface_vessel_applies(const SynthesisInput& in) {
  std::string why;
  if (!vessel_form(in.sys, why)) return {false, "needs " + why};
  return {true, "the underactuated surface vessel (3.18): (psi, p, -q) is a chained form with an integrator"};
}

namespace {

struct VesselGains {
  numeric k, mu, l1, l2;
  double c_min, T0, psi_stop;
};

VesselGains read_gains(GainReader& g) {
  VesselGains s;
  s.k = to_rational(g.positive("k", 0.2, "rate of the heading mode psi' = -k psi"));
  s.mu = to_rational(g.positive("mu", 0.5, "u1 = -(k + mu) psi' - k mu psi: attraction to the mode (mu > k)"));
  s.l1 = to_rational(g.positive("lambda1", 0.3, "first pole -lambda1 of (p, xis)"));
  s.l2 = to_rational(g.positive("lambda2", 0.35, "second pole -lambda2 of (p, xis)"));
  s.c_min = g.positive("c_min", 0.5, "smallest |psi| at the end of the pre-phase");
  s.T0 = g.positive("T0", 10, "duration of the Hermite pre-phase (s)");
  s.psi_stop = g.positive("psi_stop", 1e-6, "hold latch: below this |psi|, damp p alone");
  g.reject_unknown("surface-vessel");
  if (!(s.mu > s.k)) g.reject("mu", "must be > k (the heading reaches its mode faster than the mode decays)");
  return s;
}

// The cubic Hermite heading psi_d(t) from (psi0, r0) at t0 to (c, -k c) at t0 + T0.
ex hermite_heading(const numeric& k, double T0, const symbol& psi0, const symbol& r0, const symbol& c,
                   const symbol& t0, const ex& t) {
  symbol tau("tau"), h0("h0"), h1("h1"), h2("h2"), h3("h3");
  const numeric T0r = to_rational(T0);
  const ex P = h0 + h1 * tau + h2 * pow(tau, 2) + h3 * pow(tau, 3);
  lst eqs = {P.subs(tau == 0) == psi0, P.diff(tau).subs(tau == 0) == r0, P.subs(tau == T0r) == c,
             P.diff(tau).subs(tau == T0r) == -k * c};
  const ex hs = lsolve(eqs, lst{h0, h1, h2, h3});
  return P.subs(ex_to<lst>(hs)).subs(tau == t - t0);
}

// d/dt of e(x) along the spec's dynamics under the inputs u (spec order).
ex rate_along(const Spec& sys, const ex& e, const std::vector<ex>& u) {
  const size_t nc = 3;
  exmap in_u = {{sys.inputs[0], u[0]}, {sys.inputs[1], u[1]}};
  ex d = 0;
  for (size_t i = 0; i < nc; ++i) {
    d += e.diff(sys.state[i]) * sys.state[nc + i];
    d += e.diff(sys.state[nc + i]) * acceleration(sys, i).subs(in_u);
  }
  return d;
}

// The surge input that gives p' = nu: p' = xi' + (beta/alpha)(u2 - u1 eta - psi' eta').
ex surge_input(const Spec& sys, const VesselForm& f, const ex& u1, const ex& nu) {
  const size_t nc = 3;
  const symbol &eta = sys.state[f.eta], &r = sys.state[nc + f.psi], &xid = sys.state[nc + f.xi],
           &etad = sys.state[nc + f.eta];
  return (nu - xid) / (f.beta / f.alpha) + u1 * eta + r * etad;
}

// The inputs (u_yaw, u_surge) in the spec's order.
std::vector<ex> in_spec_order(const VesselForm& f, const ex& u_yaw, const ex& u_surge) {
  return f.u_yaw == 0 ? std::vector<ex>{u_yaw, u_surge} : std::vector<ex>{u_surge, u_yaw};
}

// V = X^T P X on the line psi' = -k psi, X = (p, xis), along the plant under
// the sigma mode's inputs.
Certificate vessel_certificate(const Spec& sys, const VesselForm& f, const numeric& k, const matrix& K,
                               const PolePlacementCheck& pc, const ex& p_x, const ex& xis_x, const ex& u1_sigma,
                               const ZeroTest& structure) {
  const symbol &psi = sys.state[f.psi], &r = sys.state[3 + f.psi];
  const exmap line = {{r, -k * psi}};
  const std::vector<ex> X = {p_x, xis_x};
  const ex nu_x = -K(0, 0) * p_x - K(0, 1) * xis_x;
  const std::vector<ex> u_cl = in_spec_order(f, u1_sigma, surge_input(sys, f, u1_sigma, nu_x));
  ex V = 0, claimed = 0;
  for (size_t a = 0; a < 2; ++a) {
    for (size_t b = 0; b < 2; ++b) V += X[a] * pc.P(a, b) * X[b];
    claimed -= X[a] * X[a];
  }
  const ex Vdot = rate_along(sys, V, u_cl);
  const ZeroTest zt = identically_zero((Vdot - claimed).subs(line));
  const ZeroTest invariant = identically_zero(rate_along(sys, r + k * psi, u_cl).subs(line));
  Certificate cert;
  cert.name = "sigma phase: (p, xis) on the heading mode psi' = -k psi";
  cert.V = V.subs(line);
  cert.V_dot = Vdot.subs(line);
  cert.claimed = claimed.subs(line);
  cert.status = zt.zero && pc.lyapunov_positive ? "verified" : "residual";
  cert.exact = zt.exact;
  cert.residual = zt.zero ? ex(0) : (Vdot - claimed).subs(line);
  cert.dynamics = "the spec's vessel dynamics with u1 = -(k + mu) psi' - k mu psi and nu = -K (p, xis), on the "
                  "invariant line psi' = -k psi (psi != 0)";
  cert.scope = "covers the sigma phase on the heading mode: p, xis -> 0, so q = -psi xis -> 0 and psi -> 0; the "
               "surge and sway then decay by the vessel's own damping (not certified here), and the Hermite "
               "pre-phase and the hold mode are not covered";
  cert.checks = {pc.summary,
                 fmt::format("q' = -psi' p for every input (the chained structure): {}",
                             structure.exact ? "exact (symbolic)" : "by sampling"),
                 fmt::format("line psi' = -k psi invariant under u1: {}", invariant.zero ? "yes" : "NO")};
  return cert;
}

}  // namespace

ControlLaw surface_vessel(const SynthesisInput& in) {
  const Spec& sys = in.sys;
  std::string why;
  const VesselForm f = *vessel_form(sys, why);
  GainReader reader(in.controller);
  const VesselGains gains = read_gains(reader);
  const numeric &k = gains.k, &mu = gains.mu;
  const size_t nc = 3;
  const symbol &psi = sys.state[f.psi], &xi = sys.state[f.xi], &eta = sys.state[f.eta];
  const symbol &r = sys.state[nc + f.psi], &xid = sys.state[nc + f.xi], &etad = sys.state[nc + f.eta];
  const symbol& t = sys.time;
  const ex ratio = f.beta / f.alpha;

  // p, q and the structure identity q' = -psi' p along the spec's dynamics
  symbol us("surge_velocity"), vs("sway_velocity"), p("p"), q("q");
  const ex us_x = xid - r * eta, vs_x = etad + r * xi;
  const ex p_x = xi + ratio * us_x, q_x = eta + vs_x / f.alpha;
  symbol a1("a1"), a2("a2");  // any inputs
  const ZeroTest structure = identically_zero(rate_along(sys, q_x, {a1, a2}) + r * p_x);
  NHGEN_ASSERT(structure.zero, "surface-vessel: q' = -psi' p fails on a system vessel_form accepted");

  // the (p, xis) model on the line psi' = -k psi: p' = nu, xis' = -k p + k xis
  matrix A = {{0, 0}, {-k, k}}, B = {{1}, {0}};
  const std::vector<numeric> poles = {-gains.l1, -gains.l2};
  matrix K = ackermann(A, B, poles);
  PolePlacementCheck pc = check_pole_placement(A, B, K, poles);
  const ex xis_x = -q_x / psi;
  const ex u1_sigma = -(k + mu) * r - k * mu * psi;

  ControlLaw law;
  law.method = "surface-vessel";
  law.title = "sigma-process stabilizer of the underactuated surface vessel (chained form with an integrator)";
  law.claim = "exponential convergence of (psi, p, xis) after the pre-phase; the surge and sway then decay at the "
              "sway damping alpha";
  law.order = 2;
  law.state = sys.state;
  law.time = t;
  law.gains = reader.used();
  law.common = {{us, us_x, "surge velocity u = xi' - psi' eta"},
                {vs, vs_x, "sway velocity v = eta' + psi' xi"},
                {p, xi + ratio * us, "p = xi + (beta/alpha) u (chained coordinate)"},
                {q, eta + vs / f.alpha, "q = eta + v/alpha, q' = -psi' p (chained coordinate)"}};
  symbol xis("xis");
  const ex nu_sig = -K(0, 0) * p - K(0, 1) * xis;

  // pre-phase: track the cubic Hermite psi_d from (psi0, r0) to (c, -k c) over T0
  symbol t0("t0"), psi0("psi_start"), r0("psi_dot_start"), c("c");
  const numeric T0r = to_rational(gains.T0);
  const ex psi_d = hermite_heading(k, gains.T0, psi0, r0, c, t0, t);
  const ex u1_pre = psi_d.diff(t, 2) - 4 * (r - psi_d.diff(t)) - 4 * (psi - psi_d);
  law.latched = {{t0, t, "start of the pre-phase"},
                 {psi0, psi, "heading at the start"},
                 {r0, r, "yaw rate at the start"},
                 {c, (sgn(psi) + 1 - pow(sgn(psi), 2)) * max2(abs(psi), gains.c_min), "heading at the end of the pre-phase"}};

  Mode pre = make_mode("pre-phase", "u1 tracks the Hermite path onto (c, -k c); nu = -p");
  pre.inputs = in_spec_order(f, u1_pre, surge_input(sys, f, u1_pre, -p));
  pre.transitions.push_back({"sigma", t - t0 - T0r, "pre-phase over (t - t0 >= T0)", {}, {}});
  Mode sig = make_mode("sigma", "u1 keeps psi on psi' = -k psi; nu = -K (p, xis), xis = -q/psi",
                       {{xis, -q / psi, "sigma coordinate xis = -q/psi"}});
  sig.inputs = in_spec_order(f, u1_sigma, surge_input(sys, f, u1_sigma, nu_sig));
  sig.transitions.push_back({"hold", gains.psi_stop - abs(psi), "|psi| below psi_stop", {}, {}});
  Mode hold = make_mode("hold", "terminal hold: the heading as in sigma, nu = -g1 p");
  hold.inputs = in_spec_order(f, u1_sigma, surge_input(sys, f, u1_sigma, -K(0, 0) * p));
  law.modes = {pre, sig, hold};
  law.initial_mode = "pre-phase";
  law.monitors = {{"p", p}, {"q", q}};

  law.certificates.push_back(vessel_certificate(sys, f, k, K, pc, p_x, xis_x, u1_sigma, structure));
  law.notes.push_back(fmt::format("alpha = {}, beta = {} read from the spec's eta equation; pre-phase of T0 = {} s "
                                  "onto psi = c e^(-k t), |c| = max(|psi(0)|, {})",
                                  to_spec_string(f.alpha), to_spec_string(f.beta), gains.T0, gains.c_min));
  return law;
}

}  // namespace nhgen

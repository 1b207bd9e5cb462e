#include "synthesis/chained_tracking.h"

#include <fmt/format.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>

#include "algebra/expr_printer.h"
#include "algebra/internal_error.h"
#include "eval/compiled_expr.h"
#include "spec/spec_error.h"
#include "synthesis/certificate.h"
#include "synthesis/chained_coordinates.h"
#include "synthesis/gains.h"
#include "synthesis/linear_design.h"
#include "synthesis/waypoint_path.h"

using namespace GiNaC;

namespace nhgen {

Applicability chained_tracking_applies(const SynthesisInput& in) {
  if (!in.sys.reference) return {false, "needs reference.outputs (a trajectory to track)"};
  if (!in.chained) return {false, "needs a chained form (the spec has no chained_form)"};
  if (in.chained->order != 1 || in.sys.has_drift()) return {false, "first-order driftless chained forms only"};
  if (in.chained->method.find("power") != std::string::npos)
    return {false, "the chained form, not the power form (chained_form.target: power)"};
  return {true, "first-order chained form; tracks the flat outputs of reference.outputs"};
}

namespace {

// The state a chained coordinate is, up to a constant (the generator, a chain
// end), or -1.
int state_of(const ex& value, const Spec& sys) {
  for (size_t i = 0; i < sys.n(); ++i) {
    const ex d = value - sys.state[i];
    bool constant = true;
    for (const auto& x : sys.state) constant = constant && !d.has(x);
    if (constant) return static_cast<int>(i);
  }
  return -1;
}

// x = Phi^-1(z) by damped Newton (each step halved until the residual falls),
// from the x given; returns the final residual |Phi(x) - z|.
struct PhiInverse {
  const CompiledExprs& phi;
  const CompiledExprs& jac;  // dPhi/dx, row-major n x n
  size_t n;
  double solve(const double* z, std::vector<double>& x, int iterations) const {
    std::vector<double> F(n), J(n * n), trial(n);
    auto residual_at = [&](const std::vector<double>& at) {
      phi.eval(at.data(), F.data());
      double r = 0;
      for (size_t i = 0; i < n; ++i) r += (F[i] - z[i]) * (F[i] - z[i]);
      return std::sqrt(r);
    };
    double residual = residual_at(x);
    for (int it = 0; it < iterations && residual > 1e-13 && std::isfinite(residual); ++it) {
      jac.eval(x.data(), J.data());
      Eigen::MatrixXd M(n, n);
      Eigen::VectorXd r(n);
      for (size_t i = 0; i < n; ++i) {
        r(i) = F[i] - z[i];
        for (size_t j = 0; j < n; ++j) M(i, j) = J[i * n + j];
      }
      const Eigen::VectorXd dx = M.fullPivLu().solve(r);
      bool fell = false;
      for (double step = 1; step > 1e-9 && !fell; step /= 2) {
        for (size_t j = 0; j < n; ++j) trial[j] = x[j] - step * dx(j);
        const double rt = residual_at(trial);
        if (std::isfinite(rt) && rt < residual) x = trial, residual = rt, fell = true;
      }
      if (!fell) break;
      phi.eval(x.data(), F.data());
    }
    return residual;
  }
};

// "" when x is inside the spec's domain, else which state is outside it.
std::string outside_domain(const Spec& sys, const std::vector<double>& x) {
  for (size_t i = 0; i < sys.n(); ++i) {
    auto d = sys.domain.find(sys.state_names[i]);
    if (d != sys.domain.end() && !(x[i] > d->second.lo_value && x[i] < d->second.hi_value))
      return fmt::format("{} = {:.4g} outside ({:g}, {:g})", sys.state_names[i], x[i], d->second.lo_value,
                         d->second.hi_value);
  }
  return "";
}

}  // namespace

namespace {

// The flat outputs the spec gives: the generator and the chain ends, each a
// state, as functions of t (from reference.outputs, or a path through
// reference.waypoints with the generator at constant speed).
struct FlatOutputs {
  int gen = -1;
  std::vector<int> ends;
  std::string list_key;  // reference.outputs or reference.waypoints
  std::map<int, ex> y;   // state index -> its reference in t
};

FlatOutputs flat_outputs(const Spec& sys, const ChainedCoordinates& f) {
  const ReferenceSpec& ref = *sys.reference;
  const symbol& t = sys.time;
  FlatOutputs o;
  o.gen = state_of(f.definitions[0].value, sys);
  for (const auto& c : f.chains) o.ends.push_back(state_of(f.definitions[c.back()].value, sys));
  const int gen = o.gen;
  const std::vector<int>& ends = o.ends;
  if (gen < 0 || std::find(ends.begin(), ends.end(), -1) != ends.end())
    throw SpecError(ref.block, "reference.outputs",
                    "the chained form's generator and chain ends are not states, so they cannot be given as flat "
                    "outputs in t");
  std::string expected_text = sys.state_names[gen];
  for (int i : ends) expected_text += ", " + sys.state_names[i];
  std::vector<int> wanted = ends;
  wanted.push_back(gen);
  std::vector<int> given;
  for (const auto& [i, e] : ref.outputs) o.y[i] = e.subs(sys.parameter_values()), given.push_back(i);
  for (const auto& [i, v] : ref.waypoints) given.push_back(i);
  o.list_key = ref.waypoints.empty() ? "reference.outputs" : "reference.waypoints";
  for (int i : given)
    if (std::find(wanted.begin(), wanted.end(), i) == wanted.end())
      throw SpecError(ref.where.at(i), o.list_key + "." + sys.state_names[i],
                      fmt::format("'{}' is not a flat output of this chained form (expected exactly: {})",
                                  sys.state_names[i], expected_text));
  for (int i : wanted)
    if (std::find(given.begin(), given.end(), i) == given.end())
      throw SpecError(ref.block, o.list_key,
                      fmt::format("missing '{}' (the flat outputs are exactly: {})", sys.state_names[i], expected_text));
  if (!ref.waypoints.empty()) {  // a path through them, the generator at constant speed
    std::map<int, std::vector<double>> w(ref.waypoints.begin(), ref.waypoints.end());
    const std::vector<double>& knots = w[gen];
    const double dir = knots.back() > knots.front() ? 1 : -1;
    for (size_t j = 0; j + 1 < knots.size(); ++j)
      if (!((knots[j + 1] - knots[j]) * dir > 0))
        throw SpecError(ref.where.at(gen), "reference.waypoints." + sys.state_names[gen],
                        fmt::format("expected strictly {} values: the generator moves one way along the path (split "
                                    "it where it reverses), got {} then {}",
                                    dir > 0 ? "increasing" : "decreasing", knots[j], knots[j + 1]));
    const symbol s("s");
    const ex s_of_t = to_rational(knots.front()) + to_rational(dir * ref.speed) * t;
    o.y[gen] = s_of_t;
    for (size_t j = 0; j < f.chains.size(); ++j)
      o.y[ends[j]] = hermite_path(s, knots, w[ends[j]], static_cast<int>(f.chains[j].size()) - 1).subs(exmap{{s, s_of_t}});
  }
  return o;
}

// Flatness: the reference chained state z_d(t) and chained inputs v_d(t).
void flat_reference(const Spec& sys, const ChainedCoordinates& f, const FlatOutputs& o, std::vector<ex>& zd,
                    std::vector<ex>& vd) {
  const symbol& t = sys.time;
  const exmap params = sys.parameter_values();
  zd.assign(f.z.size(), 0);
  vd.assign(sys.m(), 0);
  zd[0] = f.definitions[0].value.subs(params).subs(exmap{{sys.state[o.gen], o.y.at(o.gen)}});
  vd[0] = zd[0].diff(t);
  for (size_t j = 0; j < f.chains.size(); ++j) {
    const auto& c = f.chains[j];
    zd[c.back()] = f.definitions[c.back()].value.subs(params).subs(exmap{{sys.state[o.ends[j]], o.y.at(o.ends[j])}});
    for (size_t l = c.size() - 1; l > 0; --l) zd[c[l - 1]] = normal(zd[c[l]].diff(t) / vd[0]);
    vd[j + 1] = zd[c[0]].diff(t);
  }
}

// What the admissibility checks found: the generator speed's sign and least
// |v1d| on [0, t_final], x_d(0) = Phi^-1(z_d(0)) and Phi (parameters substituted).
struct Admissible {
  double sign = 0, vmin = 0;
  std::vector<double> x0;
  std::vector<ex> phi;
};

// v1d of one sign, away from 0, everything finite on [0, t_final] (4001
// samples), and x_d(t) = Phi^-1(z_d(t)) inside the domain all along.
Admissible check_admissible(const Spec& sys, const ChainedCoordinates& f, const FlatOutputs& o,
                            const std::vector<ex>& zd, const std::vector<ex>& vd) {
  const ReferenceSpec& ref = *sys.reference;
  const symbol& t = sys.time;
  const exmap params = sys.parameter_values();
  const size_t nz = f.z.size();
  const std::string& list_key = o.list_key;
  const int gen = o.gen;
  Admissible adm;
  const double T = sys.simulation ? sys.simulation->t_final : 20.0;
  std::vector<ex> sampled(zd);
  sampled.insert(sampled.end(), vd.begin(), vd.end());
  CompiledExprs eval(sampled, {t});
  const SourceLocation gen_where = ref.where.at(gen);
  const std::string gen_key = list_key + "." + sys.state_names[gen];
  double vmin = std::numeric_limits<double>::infinity(), sign = 0;
  const int samples = 4000;
  for (int k = 0; k <= samples; ++k) {
    const double tk = T * k / samples;
    std::vector<double> v(sampled.size());
    eval.eval(&tk, v.data());
    for (size_t i = 0; i < v.size(); ++i)
      if (!std::isfinite(v[i]))
        throw SpecError(ref.block, list_key,
                        fmt::format("the reference's {} is not finite at t = {:.6g}: not admissible",
                                    i < nz ? f.z[i].get_name() + "_d" : "feed-forward v" + std::to_string(i - nz + 1),
                                    tk));
    const double v1 = v[nz];
    if (sign == 0) sign = v1 > 0 ? 1 : -1;
    if (!(v1 * sign > 1e-6))
      throw SpecError(gen_where, gen_key,
                      fmt::format("the generator's velocity d/dt {}(t) = {} {} near t = {:.6g}: the reference is not "
                                  "admissible for chained-form tracking (it needs one sign, away from zero, on "
                                  "[0, t_final]; a reference that stops or reverses needs a stabilizer or point-to-point "
                                  "steering there)",
                                  sys.state_names[gen], to_spec_string(vd[0]),
                                  v1 * sign > 0 ? "comes within 1e-6 of zero" : "changes sign", tk));
    vmin = std::min(vmin, std::fabs(v1));
  }

  // x_d(0) = Phi^-1(z_d(0)), Newton from the outputs (the other states at 0)
  std::vector<ex> phi;
  for (const auto& d : f.definitions) phi.push_back(d.value.subs(params));
  std::vector<ex> jac;
  for (const auto& p : phi)
    for (const auto& x : sys.state) jac.push_back(p.diff(x));
  std::vector<symbol> xs(sys.state.begin(), sys.state.end());
  CompiledExprs phi_eval(phi, xs), jac_eval(jac, xs);
  const size_t n = sys.n();
  const PhiInverse inverse{phi_eval, jac_eval, n};
  std::vector<double> values(sampled.size()), x(n, 0.0);
  for (const auto& [i, e] : o.y) x[i] = ex_to<numeric>(evalf(e.subs(exmap{{t, 0}}))).to_double();
  double t0 = 0;
  eval.eval(&t0, values.data());
  if (!(inverse.solve(values.data(), x, 100) <= 1e-10) || !outside_domain(sys, x).empty())
    throw SpecError(ref.block, list_key,
                    "no reference state in the domain at t = 0: Phi(x) = z_d(0) has no solution the Newton iteration "
                    "finds there (the reference leaves the chart)");
  // and along [0, t_final]: x_d(t_k) by Newton from x_d(t_(k-1)) at every sample, inside the domain
  std::vector<double> xd = x;
  for (int k = 1; k <= samples; ++k) {
    const double tk = T * k / samples;
    eval.eval(&tk, values.data());  // z_d first
    const bool solved = inverse.solve(values.data(), xd, 30) <= 1e-9;
    const std::string out = solved ? outside_domain(sys, xd) : "";
    if (!solved || !out.empty())
      throw SpecError(ref.block, list_key,
                      fmt::format("the reference state leaves the domain at t = {:.6g} ({}): not admissible (x_d = "
                                  "Phi^-1(z_d(t)) must stay inside it on [0, t_final])",
                                  tk, solved ? out : "Phi(x) = z_d(t) has no solution nearby"));
  }

  adm.sign = sign;
  adm.vmin = vmin;
  adm.x0 = x;
  adm.phi = phi;
  return adm;
}

// The chained inputs v1 = v1d - k1 e1, v_(j+1) = v_(j+1)d - a K_j (sigma^l e)
// (each chain's integrators in tau, K by Ackermann), and the certificate:
// V = e1^2/2 + sum xi^T P xi with V' = -k1 e1^2 - a |xi|^2 on e1 = 0.
struct TrackingFeedback {
  std::vector<ex> v;
  Certificate cert;
};

TrackingFeedback tracking_feedback(const ChainedCoordinates& f, const std::vector<symbol>& e,
                                   const std::vector<ex>& vd, const symbol& a, const numeric& k1,
                                   const numeric& pole, const numeric& sigma, double vmin) {
  const size_t nz = f.z.size();
  std::vector<ex> v(f.chains.size() + 1);
  v[0] = vd[0] - k1 * e[0];
  ex V = e[0] * e[0] / 2, claimed = -k1 * e[0] * e[0];
  symbol as("a"), w("w");
  std::vector<symbol> E;
  for (size_t i = 0; i < nz; ++i) E.emplace_back("E" + std::to_string(i + 1));
  std::vector<ex> Edot(nz, 0);  // the error dynamics on e1 = 0, in symbols, with v1d = sigma a
  std::vector<std::string> checks;
  bool all_ok = true;
  for (size_t j = 0; j < f.chains.size(); ++j) {
    const auto& c = f.chains[j];
    const size_t L = c.size();
    matrix A(L, L), b(L, 1);
    b(0, 0) = 1;
    for (size_t l = 1; l < L; ++l) A(l, l - 1) = 1;
    matrix K = ackermann(A, b, std::vector<numeric>(L, -pole));
    ex feedback = 0, feedback_sym = 0;
    for (size_t l = 0; l < L; ++l) {
      feedback += K(0, l) * pow(sigma, l) * e[c[l]];
      feedback_sym += K(0, l) * pow(sigma, l) * E[c[l]];
    }
    v[j + 1] = vd[j + 1] - a * feedback;
    PolePlacementCheck pc = check_pole_placement(A, b, K, std::vector<numeric>(L, -pole));
    checks.push_back(fmt::format("chain {}: {} (in tau)", j + 1, pc.summary));
    Edot[c[0]] = -as * feedback_sym;
    for (size_t l = 1; l < L; ++l) Edot[c[l]] = E[c[l - 1]] * sigma * as;
    if (!pc.lyapunov_positive) {
      all_ok = false;
      continue;
    }
    for (size_t p = 0; p < L; ++p)
      for (size_t q = 0; q < L; ++q) V += pow(sigma, p + 2) * E[c[p]] * pc.P(p, q) * pow(sigma, q + 2) * E[c[q]];
    for (size_t p = 0; p < L; ++p) claimed -= as * E[c[p]] * E[c[p]];
  }
  Edot[0] = -k1 * E[0];
  // V and V' in the error symbols (e1 included: its own term, and e1 = 0 in the chains' dynamics)
  ex V_E = V.subs(exmap{{e[0], E[0]}}), claimed_E = claimed.subs(exmap{{e[0], E[0]}});
  ex Vdot = 0;
  for (size_t i = 0; i < nz; ++i) Vdot += V_E.diff(E[i]) * Edot[i];
  ZeroTest zt = identically_zero(Vdot - claimed_E);
  Certificate cert;
  cert.name = "tracking error, chains in tau";
  cert.V = V_E;
  cert.V_dot = Vdot;
  cert.claimed = claimed_E;
  cert.residual = normal(Vdot - claimed_E);
  cert.status = zt.zero && all_ok ? "verified" : "residual";
  cert.exact = zt.exact;
  cert.dynamics = "the chained error system with v1 = v1d - k1 e1, taking the chains on e1 = 0 (a = |v1d|)";
  cert.scope = fmt::format(
      "V' = -k1 e1^2 - a |xi|^2 with a = |v1d| >= {:.4g} on [0, t_final] (sampled): the chains' errors decay "
      "exponentially in tau = integral of a, hence in t, once e1 = 0; e1 itself decays as e^(-k1 t) and enters the "
      "chains as -k1 e1 z_(i-1), an exponentially vanishing input (cascade): local exponential tracking, not a global "
      "claim; the plant follows the chained form while x stays where the transformation is valid",
      vmin);
  cert.checks = checks;
  return {v, cert};
}

}  // namespace

ControlLaw chained_tracking(const SynthesisInput& in) {
  const Spec& sys = in.sys;
  const symbol& t = sys.time;
  ChainedCoordinates f = chained_coordinates(sys, *in.chained);
  GainReader g(in.controller);
  const numeric k1 = to_rational(g.positive("k1", 1.0, "v1 = v1d - k1 e1: rate of the generator's error"));
  const numeric pole = to_rational(g.positive("pole", 1.0, "each chain's error in tau: poles at -pole, (s + pole)^L"));
  g.reject_unknown("chained-tracking");

  const FlatOutputs outputs = flat_outputs(sys, f);
  std::vector<ex> zd, vd;
  flat_reference(sys, f, outputs, zd, vd);
  const Admissible adm = check_admissible(sys, f, outputs, zd, vd);
  const double vmin = adm.vmin, sign = adm.sign;
  const double T = sys.simulation ? sys.simulation->t_final : 20.0;
  const numeric sigma(static_cast<int>(sign));
  const size_t nz = f.z.size();

  ControlLaw law;
  law.method = "chained-tracking";
  law.title = "tracking of the flat outputs in chained form (backstepping in the time tau' = |v1d|)";
  law.claim = "exponential tracking of the reference chained state while |v1d| >= a_min > 0 (local: a cascade through e1)";
  law.state = sys.state;
  law.time = t;
  law.common = f.definitions;
  std::vector<symbol> e;
  for (size_t i = 0; i < nz; ++i) {
    symbol d(f.z[i].get_name() + "_d"), ei("e" + std::to_string(i + 1));
    law.common.push_back({d, zd[i], "reference chained coordinate"});
    law.common.push_back({ei, f.z[i] - d, "tracking error"});
    e.push_back(ei);
  }
  symbol a("a_d");
  law.common.push_back({a, sigma * vd[0], "|v1d|, the reference's generator speed"});

  // per chain: A, b of the integrator chain in tau, K by Ackermann, the Lyapunov check
  const TrackingFeedback fb = tracking_feedback(f, e, vd, a, k1, pole, sigma, vmin);
  const std::vector<ex>& v = fb.v;
  law.certificates.push_back(fb.cert);

  Mode track = make_mode("track", "follow the reference: feed-forward plus the error feedback");
  track.chained_inputs = v;
  track.inputs = f.physical_inputs(v);
  law.modes = {track};
  law.initial_mode = "track";
  ex err2 = 0;
  for (const auto& ei : e) err2 += ei * ei;
  law.monitors = {{"chained_error", sqrt(err2)}, {"v1d", vd[0]}};
  law.gains = g.used();
  law.notes.push_back(fmt::format("the reference's generator speed |v1d| stays in [{:.4g}, ...) on [0, {:g}] (4001 "
                                  "samples), sign {}",
                                  vmin, T, sign > 0 ? "+" : "-"));
  law.notes.push_back("the reference state is x_d(t) = Phi^-1(z_d(t)): the simulators solve Phi(x_d) = z_d(t) by "
                      "Newton at every sample (from the previous x_d) and measure |x - x_d(t)|");

  LawReference r;
  r.chained = zd;
  r.coordinates = adm.phi;
  r.feedforward = f.physical_inputs(vd);
  r.initial_state = adm.x0;
  r.min_generator_speed = vmin;
  law.reference = r;
  return law;
}

}  // namespace nhgen

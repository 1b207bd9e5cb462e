#include "synthesis/ism.h"

#include <fmt/format.h>

#include "algebra/expr_printer.h"
#include "transform/plant_model.h"
#include "spec/spec_error.h"
#include "synthesis/certificate.h"
#include "synthesis/chained_coordinates.h"
#include "synthesis/gains.h"
#include "synthesis/linear_design.h"
#include "algebra/nonsmooth.h"

using namespace GiNaC;

namespace nhgen {

namespace {

// Perturbation d = sum over channels, mapped into the chained inputs v.
struct ChannelModel {
  std::vector<ex> bound;                    // per v channel, state-dependent when via B(x)
  std::vector<std::vector<ex>> regressor;   // [theta index][v channel]
  std::vector<std::string> theta_names;
  std::vector<double> theta_true;          // for the report only (the law never uses it)
};

ChannelModel channel_model(const Spec& sys, const ChainedForm& cf) {
  const size_t m = sys.m();
  ChannelModel cm;
  cm.bound.assign(m, 0);
  for (const auto& p : sys.perturbations) {
    const int k = std::stoi(p.input.substr(1)) - 1;
    std::vector<ex> col(m, 0);  // how a unit perturbation on this input enters v
    if (p.input[0] == 'v') col[k] = 1;
    else
      for (size_t r = 0; r < m; ++r) col[r] = cf.inputs[r].diff(sys.inputs[k]);
    if (p.expr) {
      const double b = p.bound ? *p.bound : 0.0;
      for (size_t r = 0; r < m; ++r) cm.bound[r] += abs(col[r]) * to_rational(b);
    }
    if (p.regressor) {
      Perturbation only = p;
      only.expr.reset();
      only.theta = 1.0;
      ex phi = perturbation_value(sys, &cf, only);
      std::vector<ex> colphi(m);
      for (size_t r = 0; r < m; ++r) colphi[r] = col[r] * phi;
      cm.regressor.push_back(colphi);
      cm.theta_names.push_back(fmt::format("theta{}", cm.regressor.size()));
      cm.theta_true.push_back(p.theta ? *p.theta : 0.0);
    }
  }
  return cm;
}

// Gains enter the certificates, which are checked exactly: read them as rationals.
ex exact(double v) { return to_rational(v); }

}  // namespace

namespace {

// The wrapper's gains (the nominal method consumed its own from the same map).
struct IsmGains {
  std::string sw;  // sign, saturation or super-twisting
  bool adaptive = false, adaptive_eta = false;
  ex margin, eta_min, eps, L, k1, k2, Kp, gamma, theta_max, gamma_eta;
};

IsmGains read_ism_gains(GainReader& g, const ControllerSpec& c, bool adaptive) {
  IsmGains s;
  s.sw = c.switching;
  s.adaptive = adaptive;
  s.margin = exact(g.get("eta_margin", 0.2, "switching gain eta = (1 + margin) * bound + eta_min per channel"));
  s.eta_min = exact(g.positive("eta_min", 0.05, "switching gain floor (no perturbation bound given)"));
  s.eps = exact(c.switching_eps);
  const bool st = s.sw == "super-twisting";
  s.L = exact(st ? g.positive("L", 5.0, "super-twisting: bound on |d'| of the perturbation") : 0);
  s.k1 = exact(st ? g.positive("k1", 1.5, "super-twisting proportional gain (Levant)") : 0);
  s.k2 = exact(st ? g.positive("k2", 1.1, "super-twisting integral gain (Levant)") : 0);
  s.Kp = exact(adaptive ? g.positive("Kp", 1.0, "adaptive ISM: proportional term on s") : 0);
  s.gamma = exact(adaptive ? g.positive("gamma_theta", 5.0, "adaptation gain for theta") : 0);
  s.theta_max = exact(adaptive ? g.positive("theta_max", 10.0, "projection box |theta_hat| <= theta_max") : 0);
  s.adaptive_eta = g.get("adaptive_eta", 0.0, "1: adapt the switching gain, eta' = gamma_eta |s_delta|") != 0;
  s.gamma_eta = exact(s.adaptive_eta ? g.positive("gamma_eta", 1.0, "switching-gain adaptation rate") : 0);
  if (!(g.get("eta_margin", 0.2, "") >= 0)) g.reject("eta_margin", "must be >= 0");
  g.reject_unused_ism(fmt::format("{} switching{}", s.sw, adaptive ? " and regressor perturbations" : " and no regressor perturbation"));
  return s;
}

// The sliding variables s = s0(z) + zeta per channel, the switching term v_ism
// and the internal states they need (zeta, super-twisting w, theta_hat,
// eta_hat), added to the law's common definitions, internal states and monitors.
struct IsmTerms {
  std::vector<ex> s0, s_val, eta, s_delta, v_ism;
  std::vector<symbol> zeta, s_sym, th;
  std::vector<ex> other_rates;  // the rates of the internal states after zeta
};

IsmTerms ism_terms(const ChainedCoordinates& f, const ChannelModel& cm, const IsmGains& g, size_t m, ControlLaw& law) {
  IsmTerms t;
  const int p = f.order;
  for (size_t r = 0; r < m; ++r) t.s0.push_back(f.jet(f.actuated[r], p - 1));
  for (size_t r = 0; r < m; ++r) {
    t.zeta.emplace_back(fmt::format("zeta{}", r + 1));
    law.internal.push_back({t.zeta.back(), -t.s0[r], fmt::format("ISM integral term of channel v{}", r + 1)});
  }
  for (size_t r = 0; r < m; ++r) {
    t.s_sym.emplace_back(fmt::format("s{}", r + 1));
    t.s_val.push_back(t.s0[r] + t.zeta[r]);
    law.common.push_back({t.s_sym[r], t.s_val[r], fmt::format("sliding variable of v{}", r + 1)});
    law.monitors.push_back({t.s_sym[r].get_name(), t.s_sym[r]});
  }
  t.eta.resize(m);
  for (size_t r = 0; r < m; ++r) t.eta[r] = (1 + g.margin) * cm.bound[r] + g.eta_min;
  t.s_delta.resize(m);
  t.v_ism.resize(m);
  for (size_t r = 0; r < m; ++r) t.s_delta[r] = t.s_sym[r] - g.eps * sat(t.s_sym[r] / g.eps);
  if (g.adaptive_eta)
    for (size_t r = 0; r < m; ++r) {
      symbol eta_hat(fmt::format("eta_hat{}", r + 1));
      law.internal.push_back({eta_hat, t.eta[r], fmt::format("adapted switching gain of v{}", r + 1)});
      t.other_rates.push_back(g.gamma_eta * abs(t.s_delta[r]));
      t.eta[r] = eta_hat;
      law.monitors.push_back({eta_hat.get_name(), eta_hat});
    }
  std::vector<symbol> w;
  for (size_t r = 0; r < m; ++r) {
    if (g.sw == "sign") t.v_ism[r] = -t.eta[r] * sgn(t.s_sym[r]);
    else if (g.sw == "saturation") t.v_ism[r] = -t.eta[r] * sat(t.s_sym[r] / g.eps);
    else {
      w.emplace_back(fmt::format("w{}", r + 1));
      law.internal.push_back({w.back(), 0, fmt::format("super-twisting integral of v{}", r + 1)});
      t.v_ism[r] = -g.k1 * sqrt(g.L) * sqrt(abs(t.s_sym[r])) * sgn(t.s_sym[r]) + w.back();
    }
  }
  if (!w.empty())
    for (size_t r = 0; r < m; ++r) t.other_rates.push_back(-g.k2 * g.L * sgn(t.s_sym[r]));
  if (g.adaptive) {
    for (size_t i = 0; i < cm.regressor.size(); ++i) {
      t.th.emplace_back(fmt::format("theta_hat{}", i + 1));
      law.internal.push_back({t.th.back(), 0, fmt::format("estimate of {} (true value is the simulation's)", cm.theta_names[i])});
      law.monitors.push_back({t.th.back().get_name(), t.th.back()});
      ex upd = 0;
      for (size_t r = 0; r < m; ++r) upd += g.gamma * cm.regressor[i][r] * t.s_delta[r];
      // projection onto |theta_hat| <= theta_max: stop where the update pushes outward
      ex outward = (1 + sgn(abs(t.th.back()) - g.theta_max)) / 2 * (1 + sgn(upd * t.th.back())) / 2;
      t.other_rates.push_back(upd * (1 - outward));
    }
    for (size_t r = 0; r < m; ++r) {
      ex est = 0;
      for (size_t i = 0; i < t.th.size(); ++i) est += cm.regressor[i][r] * t.th[i];
      t.v_ism[r] = -est - g.Kp * t.s_sym[r] + (g.sw == "sign" ? -t.eta[r] * sat(t.s_sym[r] / g.eps) : t.v_ism[r]);
    }
  }
  return t;
}

// Every mode: v = v0 + v_ism, zeta' = -v0, then the other internal rates.
void add_to_modes(ControlLaw& law, const ChainedCoordinates& f, const IsmTerms& t, const IsmGains& g, size_t m) {
  for (auto& md : law.modes) {
    std::vector<ex> v(m);
    for (size_t r = 0; r < m; ++r) v[r] = md.chained_inputs[r] + t.v_ism[r];
    md.inputs = f.physical_inputs(v);
    std::vector<ex> rates;
    for (size_t r = 0; r < m; ++r) rates.push_back(-md.chained_inputs[r]);
    md.nominal_chained_inputs = md.chained_inputs;
    md.chained_inputs = v;
    rates.insert(rates.end(), t.other_rates.begin(), t.other_rates.end());
    md.internal_rates.insert(md.internal_rates.begin(), rates.begin(), rates.end());
    md.description += fmt::format(" + ISM ({})", g.adaptive ? "adaptive, " + g.sw : g.sw);
  }
}

// The certificate's shared pieces: the nominal inputs v0 and matched d as
// symbols, the sliding variables in the state and zeta.
struct CertificateFrame {
  std::vector<symbol> v0s, delta;
  exmap s_in;  // s symbols -> s0(z) + zeta
};

CertificateFrame certificate_frame(const IsmTerms& t, size_t m) {
  CertificateFrame c;
  for (size_t r = 0; r < m; ++r) {
    c.v0s.emplace_back(fmt::format("v0_{}", r + 1));
    c.delta.emplace_back(fmt::format("d{}", r + 1));
    c.s_in[t.s_sym[r]] = t.s_val[r];
  }
  return c;
}

// sign, saturation and super-twisting: V = |s|^2/2 along v = v0 + v_ism + d
Certificate sliding_certificate(const ChainedCoordinates& f, const IsmTerms& t, const IsmGains& g,
                                const CertificateFrame& c, size_t m) {
  std::vector<ex> v_total(m);
  for (size_t r = 0; r < m; ++r) v_total[r] = c.v0s[r] + t.v_ism[r].subs(c.s_in) + c.delta[r];
  std::vector<symbol> vars(f.z.begin(), f.z.end());
  std::vector<ex> rates = f.canonical_rates(v_total);
  for (size_t r = 0; r < m; ++r) {
    vars.push_back(t.zeta[r]);
    rates.push_back(-c.v0s[r]);
  }
  ex V = 0, claimed = 0;
  for (size_t r = 0; r < m; ++r) {
    V += pow(t.s_val[r], 2) / 2;
    claimed += t.s_val[r] * (c.delta[r] + t.v_ism[r].subs(c.s_in));
  }
  std::string name, scope;
  if (g.sw == "super-twisting") {
    // s' = -k1 sqrt(L) |s|^(1/2) sgn(s) + w + d; the Lyapunov function of
    // Moreno-Osorio is not rebuilt here: the certificate checks s' only
    name = g.adaptive ? "sliding dynamics s' = v_ism + d (super-twisting with adaptive theta)"
                      : "sliding dynamics s' = v_ism + d (super-twisting)";
    scope = "proves s' = -k1 sqrt(L)|s|^(1/2) sgn(s) + w + d exactly (the nominal closed loop is untouched); "
            "finite-time convergence of the super-twisting loop for |d'| <= L is Levant's result [lit], no "
            "Lyapunov function is checked";
  } else {
    name = "sliding variable: V = |s|^2/2";
    scope = "covers the sliding variables only: with s(0) = 0 and eta > |d| per channel, V' <= -(eta - |d|)|s| "
            "keeps s = 0, so the plant follows the nominal closed loop exactly (matched d); it says nothing about "
            "the nominal law itself";
  }
  return lyapunov_certificate(name, V, vars, rates, claimed,
                              "the chained form with v = v0 + v_ism + d: any nominal v0, matched d", scope);
}

// adaptive ISM with sign or saturation switching: outside the boundary layer
// (|s_r| > eps) sat = sgn(s) = sigma_r and s_delta = s - eps sigma_r
Certificate adaptive_certificate(const ChainedCoordinates& f, const ChannelModel& cm, const IsmTerms& t,
                                 const IsmGains& g, const CertificateFrame& c, size_t m) {
  std::vector<symbol> sig, theta;
  for (size_t r = 0; r < m; ++r) sig.emplace_back(fmt::format("sgn_s{}", r + 1));
  for (size_t i = 0; i < t.th.size(); ++i) theta.emplace_back(fmt::format("theta{}", i + 1));
  std::vector<ex> v_adapt(m);
  for (size_t r = 0; r < m; ++r) {
    ex est = 0, dtrue = c.delta[r];
    for (size_t i = 0; i < t.th.size(); ++i) {
      est += cm.regressor[i][r] * t.th[i];
      dtrue += cm.regressor[i][r] * theta[i];
    }
    v_adapt[r] = -est - g.Kp * t.s_val[r] - t.eta[r] * sig[r] + dtrue;
  }
  std::vector<symbol> avars(f.z.begin(), f.z.end());
  std::vector<ex> arates = f.canonical_rates([&] {
    std::vector<ex> v(m);
    for (size_t r = 0; r < m; ++r) v[r] = c.v0s[r] + v_adapt[r];
    return v;
  }());
  for (size_t r = 0; r < m; ++r) {
    avars.push_back(t.zeta[r]);
    arates.push_back(-c.v0s[r]);
  }
  for (size_t i = 0; i < t.th.size(); ++i) {
    avars.push_back(t.th[i]);
    ex upd = 0;
    for (size_t r = 0; r < m; ++r) upd += g.gamma * cm.regressor[i][r] * (t.s_val[r] - g.eps * sig[r]);
    arates.push_back(upd);  // inside the projection box
  }
  ex V = 0, claimed = 0;
  for (size_t r = 0; r < m; ++r) {
    ex sd = t.s_val[r] - g.eps * sig[r];
    V += sd * sd / 2;
    claimed += sd * (-g.Kp * t.s_val[r] - t.eta[r] * sig[r] + c.delta[r]);
  }
  for (size_t i = 0; i < t.th.size(); ++i) V += pow(theta[i] - t.th[i], 2) / (2 * g.gamma);
  return lyapunov_certificate(
      "adaptive ISM: V = |s_delta|^2/2 + |theta - theta_hat|^2/(2 gamma)", V, avars, arates, claimed,
      "the chained form with v = v0 - Phi theta_hat - Kp s - eta sgn(s) + Phi theta + d, outside the boundary layer "
      "(|s| > eps, where sat(s/eps) = sgn(s)) and inside the projection box",
      "covers the dead-zone sliding variables and the estimation errors: V' = sum s_delta (-Kp s - eta sgn s + d) "
      "<= -Kp |s_delta|^2 when eta >= |d|, so |s| -> [0, eps] and theta_hat stays bounded; theta_hat -> theta only "
      "under persistent excitation; says nothing about the nominal law");
}

// Gamma = ds0/dz B = I: d/dt s0 equals the chained input exactly
bool gamma_is_identity(const ChainedCoordinates& f, const IsmTerms& t, const CertificateFrame& c, size_t m) {
  std::vector<ex> rv = f.canonical_rates(std::vector<ex>(c.v0s.begin(), c.v0s.end()));
  for (size_t r = 0; r < m; ++r) {
    ex d = 0;
    for (size_t q = 0; q < f.z.size(); ++q) d += t.s0[r].diff(f.z[q]) * rv[q];
    if (!identically_zero(d - c.v0s[r]).zero) return false;
  }
  return true;
}

}  // namespace

ControlLaw with_ism(const SynthesisInput& in, ControlLaw law) {
  const Spec& sys = in.sys;
  if (!in.chained) throw SpecError(in.controller.where, "controller.robust", "ism needs a chained form");
  for (const auto& md : law.modes)
    if (md.chained_inputs.empty())
      throw SpecError(in.controller.where, "controller.robust",
                      fmt::format("method '{}' is not designed in chained inputs; the ism wrapper does not apply",
                                  law.method));
  ChainedCoordinates f = chained_coordinates(sys, *in.chained, law);
  const size_t m = sys.m();
  ChannelModel cm = channel_model(sys, *in.chained);
  GainReader reader(in.controller);
  const IsmGains g = read_ism_gains(reader, in.controller, !cm.regressor.empty());
  for (const auto& gn : reader.used()) law.gains.push_back(gn);

  const IsmTerms t = ism_terms(f, cm, g, m, law);
  add_to_modes(law, f, t, g, m);
  law.method += "+ism";
  law.title += fmt::format(", with integral sliding mode ({} switching{})", g.sw, g.adaptive ? ", adaptive theta" : "");

  // certificate: along the chained form with v = v0 + v_ism + delta (any nominal v0, any matched delta)
  const CertificateFrame frame = certificate_frame(t, m);
  Certificate cert = !g.adaptive || g.sw == "super-twisting" ? sliding_certificate(f, t, g, frame, m)
                                                              : adaptive_certificate(f, cm, t, g, frame, m);
  cert.checks.push_back(fmt::format("d/dt s0 = v exactly (Gamma = ds0/dz B = I): {}",
                                    gamma_is_identity(f, t, frame, m) ? "yes" : "NO"));
  for (size_t r = 0; r < m; ++r)
    cert.checks.push_back(fmt::format("channel v{}: eta = {} for the bound {} of the spec", r + 1,
                                      to_spec_string(t.eta[r]), to_spec_string(cm.bound[r])));
  law.certificates.push_back(cert);
  law.notes.push_back("ISM rejects matched perturbations only (those entering the input channels); every perturbation "
                      "a spec can state enters an input channel, so this spec's are matched");
  return law;
}

}  // namespace nhgen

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

ChannelModel channel_model(const System& sys, const ChainedForm& cf) {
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

ControlLaw with_ism(const SynthesisInput& in, ControlLaw law) {
  const System& sys = in.sys;
  if (!in.chained) throw SpecError(in.controller.where, "controller.robust", "ism needs a chained form");
  for (const auto& md : law.modes)
    if (md.chained_inputs.empty())
      throw SpecError(in.controller.where, "controller.robust",
                      fmt::format("method '{}' is not designed in chained inputs; the ism wrapper does not apply",
                                  law.method));
  ChainedCoordinates f = chained_coordinates(sys, *in.chained, law);
  const size_t m = sys.m();
  const int p = f.order;
  ChannelModel cm = channel_model(sys, *in.chained);
  GainReader g(in.controller);
  // the nominal method consumed its gains already; read ours from the same map
  const ex margin = exact(g.get("eta_margin", 0.2, "switching gain eta = (1 + margin) * bound + eta_min per channel"));
  const ex eta_min = exact(g.positive("eta_min", 0.05, "switching gain floor (no perturbation bound given)"));
  const std::string sw = in.controller.switching;
  const ex eps = exact(in.controller.switching_eps);
  const ex L = exact(sw == "super-twisting" ? g.positive("L", 5.0, "super-twisting: bound on |d'| of the perturbation") : 0);
  const ex k1 = exact(sw == "super-twisting" ? g.positive("k1", 1.5, "super-twisting proportional gain (Levant)") : 0);
  const ex k2 = exact(sw == "super-twisting" ? g.positive("k2", 1.1, "super-twisting integral gain (Levant)") : 0);
  const bool adaptive = !cm.regressor.empty();
  const ex Kp = exact(adaptive ? g.positive("Kp", 1.0, "adaptive ISM: proportional term on s") : 0);
  const ex gamma = exact(adaptive ? g.positive("gamma_theta", 5.0, "adaptation gain for theta") : 0);
  const ex theta_max = exact(adaptive ? g.positive("theta_max", 10.0, "projection box |theta_hat| <= theta_max") : 0);
  const bool adaptive_eta = g.get("adaptive_eta", 0.0, "1: adapt the switching gain, eta' = gamma_eta |s_delta|") != 0;
  const ex gamma_eta = exact(adaptive_eta ? g.positive("gamma_eta", 1.0, "switching-gain adaptation rate") : 0);
  if (!(g.get("eta_margin", 0.2, "") >= 0)) g.reject("eta_margin", "must be >= 0");
  g.reject_unused_ism(fmt::format("{} switching{}", sw, adaptive ? " and regressor perturbations" : " and no regressor perturbation"));
  for (const auto& gn : g.used()) law.gains.push_back(gn);

  std::vector<ex> s0;
  for (size_t r = 0; r < m; ++r) s0.push_back(f.jet(f.actuated[r], p - 1));
  // internal states: zeta per channel, then super-twisting w, theta_hat, eta_hat
  std::vector<symbol> zeta, w, th, eta_hat;
  for (size_t r = 0; r < m; ++r) {
    zeta.emplace_back(fmt::format("zeta{}", r + 1));
    law.internal.push_back({zeta.back(), -s0[r], fmt::format("ISM integral term of channel v{}", r + 1)});
  }
  std::vector<symbol> s_sym;
  std::vector<ex> s_val;
  for (size_t r = 0; r < m; ++r) {
    s_sym.emplace_back(fmt::format("s{}", r + 1));
    s_val.push_back(s0[r] + zeta[r]);
    law.common.push_back({s_sym[r], s_val[r], fmt::format("sliding variable of v{}", r + 1)});
    law.monitors.push_back({s_sym[r].get_name(), s_sym[r]});
  }
  std::vector<ex> eta(m);
  for (size_t r = 0; r < m; ++r) eta[r] = (1 + margin) * cm.bound[r] + eta_min;
  std::vector<ex> s_delta(m), v_ism(m), other_rates;
  for (size_t r = 0; r < m; ++r) s_delta[r] = s_sym[r] - eps * sat(s_sym[r] / eps);
  if (adaptive_eta)
    for (size_t r = 0; r < m; ++r) {
      eta_hat.emplace_back(fmt::format("eta_hat{}", r + 1));
      law.internal.push_back({eta_hat.back(), eta[r], fmt::format("adapted switching gain of v{}", r + 1)});
      other_rates.push_back(gamma_eta * abs(s_delta[r]));
      eta[r] = eta_hat.back();
      law.monitors.push_back({eta_hat.back().get_name(), eta_hat.back()});
    }
  for (size_t r = 0; r < m; ++r) {
    if (sw == "sign") v_ism[r] = -eta[r] * sgn(s_sym[r]);
    else if (sw == "saturation") v_ism[r] = -eta[r] * sat(s_sym[r] / eps);
    else {
      w.emplace_back(fmt::format("w{}", r + 1));
      law.internal.push_back({w.back(), 0, fmt::format("super-twisting integral of v{}", r + 1)});
      v_ism[r] = -k1 * sqrt(L) * sqrt(abs(s_sym[r])) * sgn(s_sym[r]) + w.back();
    }
  }
  if (!w.empty())
    for (size_t r = 0; r < m; ++r) other_rates.push_back(-k2 * L * sgn(s_sym[r]));
  if (adaptive) {
    for (size_t i = 0; i < cm.regressor.size(); ++i) {
      th.emplace_back(fmt::format("theta_hat{}", i + 1));
      law.internal.push_back({th.back(), 0, fmt::format("estimate of {} (true value is the simulation's)", cm.theta_names[i])});
      law.monitors.push_back({th.back().get_name(), th.back()});
      ex upd = 0;
      for (size_t r = 0; r < m; ++r) upd += gamma * cm.regressor[i][r] * s_delta[r];
      // projection onto |theta_hat| <= theta_max: stop where the update pushes outward
      ex outward = (1 + sgn(abs(th.back()) - theta_max)) / 2 * (1 + sgn(upd * th.back())) / 2;
      other_rates.push_back(upd * (1 - outward));
    }
    for (size_t r = 0; r < m; ++r) {
      ex est = 0;
      for (size_t i = 0; i < th.size(); ++i) est += cm.regressor[i][r] * th[i];
      v_ism[r] = -est - Kp * s_sym[r] + (sw == "sign" ? -eta[r] * sat(s_sym[r] / eps) : v_ism[r]);
    }
  }
  // rewrite every mode: v = v0 + v_ism, zeta' = -v0
  for (auto& md : law.modes) {
    std::vector<ex> v(m);
    for (size_t r = 0; r < m; ++r) v[r] = md.chained_inputs[r] + v_ism[r];
    md.inputs = f.physical_inputs(v);
    std::vector<ex> rates;
    for (size_t r = 0; r < m; ++r) rates.push_back(-md.chained_inputs[r]);
    md.nominal_chained_inputs = md.chained_inputs;
    md.chained_inputs = v;
    rates.insert(rates.end(), other_rates.begin(), other_rates.end());
    md.internal_rates.insert(md.internal_rates.begin(), rates.begin(), rates.end());
    md.description += fmt::format(" + ISM ({})", adaptive ? "adaptive, " + sw : sw);
  }
  law.method += "+ism";
  law.title += fmt::format(", with integral sliding mode ({} switching{})", sw, adaptive ? ", adaptive theta" : "");

  // certificate: along the chained form with v = v0 + v_ism + delta (any nominal v0, any matched delta)
  std::vector<symbol> v0s, delta;
  for (size_t r = 0; r < m; ++r) {
    v0s.emplace_back(fmt::format("v0_{}", r + 1));
    delta.emplace_back(fmt::format("d{}", r + 1));
  }
  exmap s_in;  // s symbols -> s0(z) + zeta
  for (size_t r = 0; r < m; ++r) s_in[s_sym[r]] = s_val[r];
  std::vector<ex> v_total(m);
  for (size_t r = 0; r < m; ++r) v_total[r] = v0s[r] + v_ism[r].subs(s_in) + delta[r];
  std::vector<symbol> vars(f.z.begin(), f.z.end());
  std::vector<ex> rates = f.canonical_rates(v_total);
  for (size_t r = 0; r < m; ++r) {
    vars.push_back(zeta[r]);
    rates.push_back(-v0s[r]);
  }
  // Gamma = ds0/dz B = I: d/dt s0 equals the chained input exactly
  bool gamma_identity = true;
  {
    std::vector<ex> rv = f.canonical_rates(std::vector<ex>(v0s.begin(), v0s.end()));
    for (size_t r = 0; r < m; ++r) {
      ex d = 0;
      for (size_t q = 0; q < f.z.size(); ++q) d += s0[r].diff(f.z[q]) * rv[q];
      gamma_identity = gamma_identity && identically_zero(d - v0s[r]).zero;
    }
  }
  ex V = 0, claimed = 0;
  std::string name, scope, dyn = "the chained form with v = v0 + v_ism + d: any nominal v0, matched d";
  Certificate cert;
  if (!adaptive || sw == "super-twisting") {
    for (size_t r = 0; r < m; ++r) {
      V += pow(s_val[r], 2) / 2;
      claimed += s_val[r] * (delta[r] + v_ism[r].subs(s_in));
    }
    if (sw == "super-twisting") {
      // s' = -k1 sqrt(L) |s|^(1/2) sgn(s) + w + d; the Lyapunov function of
      // Moreno-Osorio is not rebuilt here: the certificate checks s' only
      name = adaptive ? "sliding dynamics s' = v_ism + d (super-twisting with adaptive theta)"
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
    cert = lyapunov_certificate(name, V, vars, rates, claimed, dyn, scope);
    if (sw == "super-twisting") cert.status = cert.status == "verified" ? "verified" : cert.status;
  } else {
    // outside the boundary layer (|s_r| > eps): sat = sgn(s) = sigma_r, s_delta = s - eps sigma_r
    std::vector<symbol> sig, theta;
    exmap region;
    for (size_t r = 0; r < m; ++r) sig.emplace_back(fmt::format("sgn_s{}", r + 1));
    for (size_t i = 0; i < th.size(); ++i) theta.emplace_back(fmt::format("theta{}", i + 1));
    std::vector<ex> v_adapt(m);
    for (size_t r = 0; r < m; ++r) {
      ex est = 0, dtrue = delta[r];
      for (size_t i = 0; i < th.size(); ++i) {
        est += cm.regressor[i][r] * th[i];
        dtrue += cm.regressor[i][r] * theta[i];
      }
      v_adapt[r] = -est - Kp * s_val[r] - eta[r] * sig[r] + dtrue;
    }
    std::vector<symbol> avars(f.z.begin(), f.z.end());
    std::vector<ex> arates = f.canonical_rates([&] {
      std::vector<ex> v(m);
      for (size_t r = 0; r < m; ++r) v[r] = v0s[r] + v_adapt[r];
      return v;
    }());
    for (size_t r = 0; r < m; ++r) {
      avars.push_back(zeta[r]);
      arates.push_back(-v0s[r]);
    }
    for (size_t i = 0; i < th.size(); ++i) {
      avars.push_back(th[i]);
      ex upd = 0;
      for (size_t r = 0; r < m; ++r) upd += gamma * cm.regressor[i][r] * (s_val[r] - eps * sig[r]);
      arates.push_back(upd);  // inside the projection box
    }
    for (size_t r = 0; r < m; ++r) {
      ex sd = s_val[r] - eps * sig[r];
      V += sd * sd / 2;
      claimed += sd * (-Kp * s_val[r] - eta[r] * sig[r] + delta[r]);
    }
    for (size_t i = 0; i < th.size(); ++i) V += pow(theta[i] - th[i], 2) / (2 * gamma);
    cert = lyapunov_certificate(
        "adaptive ISM: V = |s_delta|^2/2 + |theta - theta_hat|^2/(2 gamma)", V, avars, arates, claimed,
        "the chained form with v = v0 - Phi theta_hat - Kp s - eta sgn(s) + Phi theta + d, outside the boundary layer "
        "(|s| > eps, where sat(s/eps) = sgn(s)) and inside the projection box",
        "covers the dead-zone sliding variables and the estimation errors: V' = sum s_delta (-Kp s - eta sgn s + d) "
        "<= -Kp |s_delta|^2 when eta >= |d|, so |s| -> [0, eps] and theta_hat stays bounded; theta_hat -> theta only "
        "under persistent excitation; says nothing about the nominal law");
  }
  cert.checks.push_back(fmt::format("d/dt s0 = v exactly (Gamma = ds0/dz B = I): {}", gamma_identity ? "yes" : "NO"));
  for (size_t r = 0; r < m; ++r)
    cert.checks.push_back(fmt::format("channel v{}: eta = {} for the bound {} of the spec", r + 1,
                                      to_spec_string(eta[r]), to_spec_string(cm.bound[r])));
  law.certificates.push_back(cert);
  law.notes.push_back("ISM rejects matched perturbations only (those entering the input channels); every perturbation "
                      "a spec can state enters an input channel, so this spec's are matched");
  return law;
}

}  // namespace nhgen

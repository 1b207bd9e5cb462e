#include "synthesis/thesis_extended.h"

#include <fmt/format.h>

#include <map>
#include <optional>

#include "algebra/determinant.h"
#include "algebra/expr_printer.h"
#include "algebra/lie.h"
#include "algebra/readable.h"
#include "synthesis/certificate.h"
#include "synthesis/chained_coordinates.h"
#include "synthesis/gains.h"
#include "synthesis/linear_design.h"
#include "algebra/nonsmooth.h"
#include "synthesis/thesis_chain.h"

using namespace GiNaC;

namespace nhgen {

namespace {

// The analysis' fields by name, recomputed exactly in sc form.
class FieldsByName {
 public:
  FieldsByName(const Spec& sys, const LarcReport& larc, TrigForm& trig) : larc_(larc), calc_(trig, sys.state) {
    std::vector<ex> all;
    for (const auto& g : sys.input_fields) all.insert(all.end(), g.begin(), g.end());
    trig.declare_angles(all);
    const std::vector<std::string> names = generator_names(sys);
    for (size_t i = 0; i < sys.input_fields.size(); ++i) known_[names[i]] = calc_.to_sc(sys.input_fields[i]);
  }
  VectorField get(const std::string& name) {
    auto it = known_.find(name);
    if (it != known_.end()) return it->second;
    for (const auto& b : larc_.brackets)
      if (b.name == name) {
        VectorField f = calc_.bracket(get(b.left), get(b.right));
        known_[name] = f;
        return f;
      }
    NHGEN_ASSERT(false, "thesis-extended: no field named " + name);
    return {};
  }

 private:
  const LarcReport& larc_;
  FieldCalculus calc_;
  std::map<std::string, VectorField> known_;
};

// Order p: G of the chained form on the configuration coordinates Y (jets 0):
// g1 = e_gen + sum y_prev e_follower, g_(r+1) = e_head, then ad_g1^k g_(r+1)
// along each chain (constant columns +-e_follower).
void chained_columns(const ChainedCoordinates& f, TrigForm& trig, std::vector<std::string>& names,
                     std::vector<VectorField>& cols) {
  std::vector<symbol> Y;
  for (size_t i = 0; i < f.n; ++i) Y.push_back(f.jet(i, 0));
  FieldCalculus calc(trig, Y);
  VectorField g1(f.n, 0);
  g1[0] = 1;
  for (const auto& c : f.chains)
    for (size_t j = 1; j < c.size(); ++j) g1[c[j]] = Y[c[j - 1]];
  names.push_back("g1");
  cols.push_back(g1);
  std::vector<VectorField> heads;
  for (size_t r = 0; r < f.chains.size(); ++r) {
    VectorField h(f.n, 0);
    h[f.chains[r].front()] = 1;
    heads.push_back(h);
    names.push_back(fmt::format("g{}", r + 2));
    cols.push_back(h);
  }
  for (size_t r = 0; r < f.chains.size(); ++r)
    for (size_t k = 1; k < f.chains[r].size(); ++k) {
      std::string name = fmt::format("g{}", r + 2);
      for (size_t q = 0; q < k; ++q) name = "[g1," + name + "]";
      names.push_back(name);
      cols.push_back(calc.ad(g1, heads[r], static_cast<int>(k)));
    }
}

ExtendedMatrix describe(const std::vector<std::string>& names, const std::vector<VectorField>& cols, TrigForm& trig,
                        const Spec& sys, bool in_state) {
  ExtendedMatrix e;
  e.names = names;
  for (const auto& c : cols) {
    VectorField r;
    for (const ex& x : c) r.push_back(readable(x, trig));
    e.columns.push_back(r);
  }
  FactoredDeterminant det = factored_determinant(cols, trig);
  ex shown = det.constant;
  for (const auto& [g, k] : det.factors) shown *= pow(readable_factor(g, trig), k);
  e.det = shown;
  for (auto& f : singular_factors(det, trig)) {
    if (f.kind != SingularFactor::Kind::kZero) continue;
    if (in_state) classify_in_domain(f, sys, trig);
    if (f.in_domain != false) e.zeros.push_back(f);
  }
  return e;
}

std::string zero_list(const ExtendedMatrix& e) {
  std::string s;
  for (const auto& z : e.zeros) s += (s.empty() ? "" : ", ") + to_spec_string(z.readable) + " = 0";
  return s;
}

std::string name_list(const std::vector<std::string>& names) {
  std::string s;
  for (const auto& n : names) s += (s.empty() ? "" : ", ") + n;
  return "[" + s + "]";
}

// Derivatives of sat (none registered) held at zero: exact outside its
// boundary layer; sgn's derivative is zero almost everywhere anyway.
struct DropDerivatives : public map_function {
  ex operator()(const ex& e) override { return is_a<fderivative>(e) ? ex(0) : e.map(*this); }
};

}  // namespace

std::vector<ExtendedMatrix> extended_matrices(const SynthesisInput& in) {
  const Spec& sys = in.sys;
  TrigForm trig;
  std::vector<ExtendedMatrix> out;
  if (sys.order > 1) {
    std::vector<std::string> names;
    std::vector<VectorField> cols;
    chained_columns(chained_coordinates(sys, *in.chained), trig, names, cols);
    out.push_back(describe(names, cols, trig, sys, false));
    return out;
  }
  FieldsByName fields(sys, in.larc, trig);
  std::vector<VectorField> cols;
  for (const auto& n : in.larc.basis) cols.push_back(fields.get(n));
  out.push_back(describe(in.larc.basis, cols, trig, sys, true));
  const size_t m = sys.m();
  for (const auto& f : in.larc.singular)
    for (const auto& alt : f.restored_by) {
      // swap it for the last bracket column that leaves G generically invertible
      for (size_t j = cols.size(); j-- > m;) {
        std::vector<std::string> names = in.larc.basis;
        std::vector<VectorField> c = cols;
        names[j] = alt;
        c[j] = fields.get(alt);
        if (factored_determinant(c, trig).constant.is_zero()) continue;
        out.push_back(describe(names, c, trig, sys, true));
        break;
      }
    }
  return out;
}

Applicability thesis_extended_applies(const SynthesisInput& in) {
  const Spec& sys = in.sys;
  const int p = sys.order;
  std::string why = thesis::switching_problem(in.controller);
  if (!why.empty()) return {false, why};
  if (p == 1) {
    if (sys.has_drift()) return {false, "first-order Method-1 is for driftless systems (4.1)"};
    if (!in.larc.holds)
      return {false, in.larc.verdict == Verdict::kUndecided
                         ? "the Lie algebra rank condition is undecided (Assumption 4.2 needs it to hold)"
                         : "the Lie algebra rank condition does not hold (Assumption 4.2)"};
    if (!in.larc.has_determinant || in.larc.basis.size() != sys.n())
      return {false, "the analysis found no basis of n fields for G"};
    if (!in.controller.poles.empty()) return {false, "first-order Method-1 has S0 = x: no surface poles to place"};
    return {true, fmt::format("driftless, LARC holds: G = {}", name_list(in.larc.basis))};
  }
  if (p > 3) return {false, fmt::format("the thesis gives Method-1 for orders 1 to 3, not {}", p)};
  if (!in.chained || in.chained->order != p)
    return {false, fmt::format("order {} Method-1 works on the chained form of order {} (the spec has none)", p, p)};
  why = thesis::poles_problem(in.controller, p - 1);
  if (!why.empty()) return {false, why};
  return {true, fmt::format("chained form of order {}: G from the chained fields and their brackets", p)};
}

namespace {

// G: the input fields and the brackets completing them (order 1: the LARC
// basis; order p: the chained fields), its exact inverse (sc form, checked
// G G^-1 = I), both in the law's variables.
struct ExtendedDesign {
  TrigForm trig;
  std::vector<std::string> names;
  std::vector<VectorField> cols;
  std::optional<ChainedCoordinates> frame;  // order p only
  std::vector<std::vector<ex>> G, Gi;
};

ExtendedDesign extended_design(const SynthesisInput& in) {
  const Spec& sys = in.sys;
  const int p = sys.order;
  ExtendedDesign d;
  TrigForm& trig = d.trig;
  std::vector<std::string>& names = d.names;
  std::vector<VectorField>& cols = d.cols;
  std::optional<ChainedCoordinates>& frame = d.frame;
  if (p == 1) {
    FieldsByName fields(sys, in.larc, trig);
    names = in.larc.basis;
    for (const auto& nm : names) cols.push_back(fields.get(nm));
  } else {
    frame = chained_coordinates(sys, *in.chained);
    chained_columns(*frame, trig, names, cols);
  }
  const size_t n = cols.size();
  matrix Gs(n, n);
  for (size_t i = 0; i < n; ++i)
    for (size_t j = 0; j < n; ++j) Gs(i, j) = cols[j][i];
  const matrix Gis = Gs.inverse();
  const matrix I = Gs.mul(Gis);
  for (size_t i = 0; i < n; ++i)
    for (size_t j = 0; j < n; ++j)
      NHGEN_ASSERT(normal(I(i, j) - (i == j ? 1 : 0)).is_zero(), "thesis-extended: G G^-1 != I");
  d.G.assign(n, std::vector<ex>(n));
  d.Gi.assign(n, std::vector<ex>(n));
  for (size_t i = 0; i < n; ++i)
    for (size_t j = 0; j < n; ++j) {
      d.G[i][j] = readable(Gs(i, j), trig);
      d.Gi[i][j] = readable(trig.canonical(Gis(i, j)), trig);
    }

  return d;
}

// Which G, where it is singular, what the plant receives, the thesis' errata.
void add_extended_notes(ControlLaw& law, const SynthesisInput& in, const std::vector<VectorField>& cols) {
  const Spec& sys = in.sys;
  const int p = sys.order;
  const size_t n = cols.size(), m = sys.m();
  const std::vector<ExtendedMatrix> Gs_all = extended_matrices(in);
  const ExtendedMatrix& used = Gs_all.front();
  law.notes.push_back(fmt::format("G = {}, det G = {}{}", name_list(used.names), to_spec_string(used.det),
                                  used.zeros.empty() ? ": no zero in the domain"
                                                     : "; w = G^-1(...) is undefined where " + zero_list(used) +
                                                           " (meets the domain)"));
  bool all_singular = !used.zeros.empty();
  for (size_t a = 1; a < Gs_all.size(); ++a) {
    const ExtendedMatrix& e = Gs_all[a];
    all_singular = all_singular && !e.zeros.empty();
    law.notes.push_back(fmt::format("the other choice G = {} has det G = {}{}", name_list(e.names),
                                    to_spec_string(e.det),
                                    e.zeros.empty() ? ": no zero in the domain"
                                                    : ", zero where " + zero_list(e) + " (meets the domain)"));
  }
  if (all_singular && Gs_all.size() > 1)
    law.notes.push_back("no choice of G among these is invertible on the whole domain, although the rank condition "
                        "holds everywhere");
  law.notes.push_back(fmt::format("the plant receives u = w1..w{} only{}; {} that no input produces: the thesis' "
                                  "'unknown' v (vb) is computed from them, and v^' = (v - v^) - S/gamma is a filter of "
                                  "that known signal",
                                  m, p == 1 ? "" : " (as chained inputs v1..vm)",
                                  n == m + 1 ? fmt::format("w{} multiplies a bracket direction", n)
                                             : fmt::format("w{}..w{} multiply bracket directions", m + 1, n)));
  if (p == 2)
    law.notes.push_back("5.3.3.1 prints S0 = 2Y' + Y'' but uses S0 = 2Y + Y' (errata): S0 = c0 Y + Y'");
  if (p > 1)
    law.notes.push_back(fmt::format("in chained coordinates the bracket columns are constant (the tool's sign: "
                                    "[g1,g2] = {}){}; the thesis prints V' = -k S^T S, the law gives -eta S^T sgn(S)",
                                    [&] {
                                      std::string t;
                                      for (const ex& x : cols[m]) t += (t.empty() ? "(" : ", ") + to_spec_string(x);
                                      return t + ")";
                                    }(),
                                    p == 3 ? "; 6.1.4's replacement of sec^2(x2) e3 by e3 is not needed here" : ""));
  for (const auto& q : sys.perturbations)
    law.notes.push_back(fmt::format("the perturbation on {} is not in the thesis' Method-1 (it gives no perturbed "
                                    "Method-1): not compensated, not in the certificate",
                                    q.input));
}

// Y^(j) of design coordinate i: the state itself at order 1, else the chained jet.
ex design_jet(const SynthesisInput& in, const ExtendedDesign& design, size_t i, int j) {
  return in.sys.order == 1 ? ex(in.sys.state[i]) : ex(design.frame->jet(i, j));
}

// The law's symbols and definitions: S = S0 + R, w = G^-1 (...), vb = the
// bracket columns times their w.
struct ExtendedTerms {
  std::vector<numeric> c;  // surface coefficients, c_(p-1) = 1
  std::vector<symbol> S, R, vhat, w, vb;
  std::vector<ex> S0, nominal, Rrate;
  std::vector<Definition> defs;
};

ExtendedTerms extended_terms(const SynthesisInput& in, const ExtendedDesign& design, const numeric& k,
                             const numeric& eta) {
  const ControllerSpec& spec = in.controller;
  const int p = in.sys.order;
  const size_t n = design.cols.size(), m = in.sys.m();
  ExtendedTerms t;
  // S0 = sum_(j<p) c_j Y^(j), c_(p-1) = 1: 4.2.5 (S0 = x), 5.3.3.1 (2Y + Y'), 6.1.4 (Y + 2Y' + Y'')
  const std::vector<numeric> fallback = p == 1 ? std::vector<numeric>{1} : p == 2 ? std::vector<numeric>{2, 1}
                                                                                   : std::vector<numeric>{1, 2, 1};
  t.c = thesis::surface_coefficients(spec, p - 1, fallback);
  for (size_t i = 0; i < n; ++i) {
    t.S.emplace_back(fmt::format("S{}", i + 1));
    t.R.emplace_back(fmt::format("R{}", i + 1));
    t.vhat.emplace_back(fmt::format("v{}_hat", i + 1));
    t.w.emplace_back(fmt::format("w{}", i + 1));
    t.vb.emplace_back(fmt::format("vb{}", i + 1));
  }
  t.S0.resize(n);
  t.nominal.resize(n);
  t.Rrate.resize(n);
  for (size_t i = 0; i < n; ++i) {
    for (int j = 0; j < p; ++j) t.S0[i] += t.c[j] * design_jet(in, design, i, j);
    for (int j = 0; j + 1 < p; ++j) t.nominal[i] += t.c[j] * design_jet(in, design, i, j + 1);
    // 6.1.4 adds k sgn(S0) to the nominal S0' (w0 of (6.16)); R' = -nominal - G w0 = k S0 (+ k sgn(S0))
    t.Rrate[i] = k * t.S0[i] + (p == 3 ? k * thesis::switching(spec, t.S0[i]) : ex(0));
  }
  for (size_t i = 0; i < n; ++i)
    t.defs.push_back({t.S[i], t.S0[i] + t.R[i], fmt::format("sliding variable S{} = S0 + R", i + 1)});
  for (size_t j = 0; j < n; ++j) {
    // w = w0 + w_s = G^-1 (-nominal - k S0 (- k sgn S0) + v^ - eta sgn(S))
    ex e = 0;
    for (size_t i = 0; i < n; ++i)
      e += design.Gi[j][i] * (-t.nominal[i] - t.Rrate[i] + t.vhat[i] - eta * thesis::switching(spec, t.S[i]));
    t.defs.push_back({t.w[j], e, j < m ? fmt::format("extended input w{} (applied)", j + 1)
                                       : fmt::format("extended input w{} (bracket direction: never applied)", j + 1)});
  }
  for (size_t i = 0; i < n; ++i) {
    ex e = 0;
    for (size_t j = m; j < n; ++j) e += design.G[i][j] * t.w[j];
    t.defs.push_back({t.vb[i], e, "the thesis' 'unknown' v = sum of the bracket columns times their w"});
  }
  return t;
}

// The law: one mode, the integral terms and the estimates as internal states.
ControlLaw extended_law(const SynthesisInput& in, const ExtendedDesign& design, const ExtendedTerms& t,
                        const numeric& gamma) {
  const Spec& sys = in.sys;
  const int p = sys.order;
  const size_t n = design.cols.size(), m = sys.m();
  ControlLaw law;
  law.method = "thesis-extended";
  law.title = fmt::format("thesis Method-1 (section {}): adaptive integral sliding mode on the Lie-bracket extended "
                          "system",
                          p == 1 ? "4.2.5" : p == 2 ? "5.3.3.1" : "6.1.4");
  law.thesis_reproduction = true;
  law.claim = "thesis: S -> 0 and v~ -> 0, hence x -> 0; false for the plant, which receives only w1..wm (Brockett)";
  law.order = p;
  law.state = sys.state;
  law.time = sys.time;
  if (p > 1) law.common = design.frame->definitions;
  for (size_t i = 0; i < n; ++i)
    law.internal.push_back({t.R[i], -t.S0[i], "integral term, R(0) = -S0(x(0)): S(0) = 0"});
  for (size_t i = 0; i < n; ++i) law.internal.push_back({t.vhat[i], 0, fmt::format("estimate of v{}", i + 1)});
  Mode mode = make_mode("aismc", "w = G^-1 (nominal + v^ - eta sgn S); the plant receives w1..wm", t.defs);
  std::vector<ex> applied(t.w.begin(), t.w.begin() + m);
  if (p == 1) {
    mode.inputs = applied;
  } else {
    mode.chained_inputs = applied;
    mode.inputs = design.frame->physical_inputs(applied);
  }
  for (size_t i = 0; i < n; ++i) mode.internal_rates.push_back(t.Rrate[i]);
  // v~' = Gamma^-1 (S - Gamma v~), v^' = -v~' = (v - v^) - S / gamma, as printed
  for (size_t i = 0; i < n; ++i) mode.internal_rates.push_back(t.vb[i] - t.vhat[i] - t.S[i] / gamma);
  law.modes = {mode};
  law.initial_mode = mode.name;
  for (size_t i = 0; i < n; ++i) law.monitors.push_back({t.S[i].get_name(), t.S[i]});
  for (size_t i = 0; i < n; ++i) law.monitors.push_back({t.vhat[i].get_name(), t.vhat[i]});
  for (size_t i = 0; i < n; ++i) law.monitors.push_back({t.vb[i].get_name(), t.vb[i]});
  return law;
}

// Rates of the design coordinates under w = wx: every column of G acts,
// minus v (the thesis' extended model, `v` given), or only the m inputs (the
// real plant, `v` null).
std::vector<ex> design_rates(const SynthesisInput& in, const ExtendedDesign& design, const std::vector<ex>& wx,
                             const std::vector<symbol>* v) {
  const int p = in.sys.order;
  const size_t n = design.cols.size();
  std::vector<ex> top(n);
  for (size_t i = 0; i < n; ++i)
    for (size_t j = 0; j < (v ? n : in.sys.m()); ++j) top[i] += design.G[i][j] * wx[j];
  if (v)
    for (size_t i = 0; i < n; ++i) top[i] -= (*v)[i];
  if (p == 1) return top;
  std::vector<ex> r(design.frame->z.size());
  for (size_t i = 0; i < n; ++i) {
    for (int j = 0; j + 1 < p; ++j) r[j * n + i] = design.frame->jet(i, j + 1);
    r[(p - 1) * n + i] = top[i];
  }
  return r;
}

// V = S^T S / 2 + v~^T Gamma v~ / 2 along the thesis' model Y^(p) = G w - v
// with v an unknown constant (4.5, 4.6), and what holds along the real plant.
Certificate extended_certificate(const SynthesisInput& in, const ExtendedDesign& design, const ExtendedTerms& t,
                                 const ControlLaw& law, const numeric& eta, const numeric& gamma) {
  const Spec& sys = in.sys;
  const ControllerSpec& spec = in.controller;
  const int p = sys.order;
  const size_t n = design.cols.size();
  const std::vector<Definition>& defs = t.defs;
  std::vector<symbol> X = p == 1 ? sys.state : design.frame->z;
  std::vector<symbol> vars = X;
  vars.insert(vars.end(), t.R.begin(), t.R.end());
  vars.insert(vars.end(), t.vhat.begin(), t.vhat.end());
  std::vector<ex> wx(n), vbx(n), Sx(n), swx(n);
  for (size_t j = 0; j < n; ++j) wx[j] = thesis::flatten(t.w[j], defs);
  for (size_t i = 0; i < n; ++i) {
    vbx[i] = thesis::flatten(t.vb[i], defs);
    Sx[i] = thesis::flatten(t.S[i], defs);
    swx[i] = thesis::flatten(thesis::switching(spec, t.S[i]), defs);
  }
  std::vector<symbol> vc;
  for (size_t i = 0; i < n; ++i) vc.emplace_back(fmt::format("v{}", i + 1));
  auto plant = [&](bool extended) { return design_rates(in, design, wx, extended ? &vc : nullptr); };
  auto build = [&](const std::vector<ex>& v, bool extended, ex& V, std::vector<ex>& rates, ex& claimed) {
    rates = plant(extended);
    for (size_t i = 0; i < n; ++i) rates.push_back(thesis::flatten(t.Rrate[i], defs));
    for (size_t i = 0; i < n; ++i) rates.push_back(v[i] - t.vhat[i] - Sx[i] / gamma);
    V = 0;
    claimed = 0;
    for (size_t i = 0; i < n; ++i) {
      V += Sx[i] * Sx[i] / 2 + gamma * pow(v[i] - t.vhat[i], 2) / 2;
      claimed += -eta * Sx[i] * swx[i] - gamma * pow(v[i] - t.vhat[i], 2);
    }
  };
  ex V, claimed;
  std::vector<ex> rates;
  build(std::vector<ex>(vc.begin(), vc.end()), true, V, rates, claimed);
  Certificate cert = lyapunov_certificate(
      "sliding variables and estimation errors", V, vars, rates, claimed,
      fmt::format("the thesis' model {} = G w - v ({}) with v an unknown constant, w from the law",
                  p == 1 ? "x'" : fmt::format("Y^({})", p), p == 1 ? "4.6" : p == 2 ? "5.5" : "6.14"),
      "covers S and v~ = v - v^ under the thesis' assumption v' = 0; not the plant state: the plant receives only "
      "w1..wm, the bracket components of w act on no input direction, so S -> 0 and v~ -> 0 do not give x -> 0 "
      "(docs/thesis-methods.md, stabilizers.md 1.5)");
  cert.checks.push_back(fmt::format("G = {}: G G^-1 = I exactly", name_list(design.names)));
  if (p > 1) {
    std::string cs;
    for (int j = 0; j < p; ++j) cs += (j ? ", " : "") + to_spec_string(t.c[j]);
    cert.checks.push_back(fmt::format("surface coefficients ({}) (c_{} = 1): Hurwitz", cs, p - 1));
  }
  ex Vt, claimed_t;
  std::vector<ex> rates_t;
  build(vbx, false, Vt, rates_t, claimed_t);
  ex residual = -claimed_t;
  for (size_t i = 0; i < vars.size(); ++i) residual += DropDerivatives{}(Vt.diff(vars[i])) * rates_t[i];
  cert.checks.push_back(thesis::true_loop_residual(sys, residual, thesis::reset_values(sys, law.common, law.internal),
                                                   "v depends on the state and on v^ through w"));
  // S' along the real plant, no assumption: the plant lacks exactly G_b w_b = v
  const std::vector<ex> real = plant(false);
  bool exact = true;
  for (size_t i = 0; i < n; ++i) {
    ex sdot = Sx[i].diff(t.R[i]) * thesis::flatten(t.Rrate[i], defs);
    for (size_t q = 0; q < X.size(); ++q) sdot += Sx[i].diff(X[q]) * real[q];
    exact = exact && identically_zero(sdot + eta * swx[i] + vbx[i] - t.vhat[i]).zero;
  }
  NHGEN_ASSERT(exact, "thesis-extended: S' along the plant differs from the design");
  cert.checks.push_back("S' = -eta sgn(S) - (v - v^) along the real plant: exact; only v~' = -v^' needs the "
                        "assumption v' = 0");
  return cert;
}

}  // namespace

ControlLaw thesis_extended(const SynthesisInput& in) {
  GainReader g(in.controller);
  const numeric k = to_rational(g.get("k", 1.0, "nominal gain: w0 = -G^-1 (... + k S0)"));
  const numeric eta = to_rational(g.get("eta", 0.5, "switching gain: w_s = G^-1 (v^ - eta sgn(S))"));
  const numeric gamma = to_rational(g.get("gamma", 1.0, "Gamma = gamma I in V = S^T S / 2 + v~^T Gamma v~ / 2"));
  g.reject_unknown("thesis-extended");

  const ExtendedDesign design = extended_design(in);  // G and its exact inverse (sc form), in the law's variables
  const ExtendedTerms terms = extended_terms(in, design, k, eta);
  ControlLaw law = extended_law(in, design, terms, gamma);
  law.gains = g.used();
  law.certificates.push_back(extended_certificate(in, design, terms, law, eta, gamma));
  add_extended_notes(law, in, design.cols);
  return law;
}

}  // namespace nhgen

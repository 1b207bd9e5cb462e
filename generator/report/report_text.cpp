#include <fmt/format.h>

#include "algebra/expr_printer.h"
#include "report/analysis_report.h"

namespace nhgen {

namespace {

std::string field_text(const VectorField& f) {
  std::string s = "(";
  for (size_t i = 0; i < f.size(); ++i) s += (i ? ", " : "") + to_spec_string(f[i]);
  return s + ")";
}

std::string factor_line(const SingularFactor& f) {
  std::string where = !f.in_domain.has_value() ? "domain: undecided" : (*f.in_domain ? "meets the domain" : "outside the domain");
  std::string kind = f.kind == SingularFactor::Kind::kZero ? "zero" : "pole";
  std::string s = fmt::format("  {} = 0   [{}{}; {}]\n", to_spec_string(f.readable), kind,
                              f.multiplicity > 1 ? fmt::format(", multiplicity {}", f.multiplicity) : "", where);
  s += fmt::format("      {}\n", f.domain_evidence);
  if (f.kind == SingularFactor::Kind::kPole && f.in_domain != false)
    s += "      the fields are undefined there: no bracket can restore the rank\n";
  if (f.kind == SingularFactor::Kind::kZero && f.in_domain != false) {
    if (f.resolved) {
      std::string by;
      for (const auto& b : f.restored_by) by += (by.empty() ? "" : ", ") + b;
      s += fmt::format("      resolved ({}) at depth {}: full rank restored there by {}\n", f.how, f.resolved_depth,
                       by.empty() ? "the basis itself" : by);
    } else if (f.invariant) {
      s += fmt::format("      FAILS there (proof): {}\n", f.proof);
    } else {
      s += fmt::format("      UNDECIDED: no bracket up to depth {} restores full rank there\n", f.depth_reached);
    }
    if (!f.detail.empty()) s += fmt::format("      {}\n", f.detail);
  }
  return s;
}

}  // namespace

std::string text_chained(const Spec& sys, const ChainedForm& c) {
  bool power = c.method.find("+power") != std::string::npos;
  std::string out = fmt::format("\nchained form ({}, order {}, from {}{})\n", c.verified ? "verified" : "NOT verified",
                                c.order, c.method.rfind("generator", 0) == 0 ? "generator and chain ends" : "explicit coordinates",
                                power ? "; target: power form xi1' = v1, xi2' = v2, xi_k' = xi1^(k-2)/(k-2)! v2" : "");
  for (size_t i = 0; i < c.coordinates.size(); ++i)
    out += fmt::format("  {} = {}\n", c.state_names[i], to_spec_string(c.coordinates[i]));
  std::string chains;
  for (const auto& ch : c.chains) {
    std::string s;
    for (int k : ch) s += (s.empty() ? "" : " -> ") + fmt::format("z{}", k);
    chains += (chains.empty() ? "" : "; ") + s;
  }
  out += fmt::format("  generator z1, chains: {}\n", chains);
  if (!c.recombination.empty()) out += fmt::format("  {}\n", c.recombination);
  for (size_t i = 0; i < c.inputs.size(); ++i) out += fmt::format("  {} = {}\n", c.input_names[i], to_spec_string(c.inputs[i]));
  for (size_t j = 0; j < c.inverse_inputs.size(); ++j)
    out += fmt::format("  {} = {}\n", sys.input_names[j], to_spec_string(c.inverse_inputs[j]));
  out += fmt::format("  proof: {} chain relation(s) z_k{} - z_(k-1)*v1 substituted and simplified to 0; B*B^-1 = I; "
                     "dPhi/dx of full rank{}\n",
                     c.relations_checked, c.order == 1 ? "'" : fmt::format("^({})", c.order),
                     c.order > 1 ? "; the lower derivatives are jets by construction" : "");
  out += "  singular set of the transformation\n";
  if (c.singular.empty()) out += "    none\n";
  for (const auto& f : c.singular) {
    std::string where = !f.in_domain ? "domain: undecided" : (*f.in_domain ? "MEETS the domain" : "outside the domain");
    out += fmt::format("    {} = 0   [{}; {}]\n", to_spec_string(f.readable),
                       f.kind == SingularFactor::Kind::kZero ? "rank loss" : "pole", where);
  }
  if (c.determinants_sampled) out += fmt::format("    {}\n", c.sampling_note);
  out += fmt::format("  valid on the whole domain: {}{}\n", c.valid_in_domain ? "yes" : "no",
                     c.determinants_sampled && c.valid_in_domain ? " (det B and det dPhi/dx by sampling only)" : "");
  if (c.conditions.applies) {
    const auto& m = c.conditions;
    auto yn = [](bool b) { return b ? "yes" : "no"; };
    out += fmt::format("  Murray-Sastry: Delta0 full rank {}, Delta1 involutive {}, Delta2 involutive {}, "
                       "dh1.Delta1 = 0 {}, dh2.Delta2 = 0 {}, dh1, dh2 independent {}\n",
                       yn(m.delta0_full_rank), yn(m.delta1_involutive), yn(m.delta2_involutive),
                       yn(m.h1_annihilates_delta1), yn(m.h2_annihilates_delta2), yn(m.h1_h2_independent));
  }
  return out;
}

namespace {

std::string constraints_text(const ConstraintReport& constraints) {
  std::string out;
  out += "\nconstraints\n";
  for (const auto& c : constraints.each) {
    out += fmt::format("  {} = 0: {}integrable (Frobenius w ^ dw {}), {}exact (test 3.9)\n", c.text,
                       c.integrable ? "" : "not ", c.integrable ? "= 0" : "!= 0", c.exact ? "" : "not ");
    if (!c.witness.empty()) out += fmt::format("      {}\n", c.witness);
  }
  out += fmt::format("  the set: admissible distribution of dimension {}, {} (rank with first brackets {})\n",
                     constraints.admissible_dimension,
                     constraints.set_integrable ? "involutive: the constraints are holonomic" : "not involutive: nonholonomic",
                     constraints.distribution_rank);
  out += "  admissible fields (A(q) g = 0), used as the input fields below\n";
  return out;
}

std::string equilibria_text(const Spec& sys, const LarcReport& L) {
  std::string out;
  if (L.equilibria.empty()) return out;
  out += "\nequilibria (rest points named by the spec; every bracket evaluated there)\n";
  for (const auto& e : L.equilibria) {
    std::string pt;
    for (size_t i = 0; i < e.point.size(); ++i) pt += (i ? ", " : "") + sys.state_names[i] + " = " + to_spec_string(e.point[i]);
    std::string basis, by_depth;
    for (const auto& b : e.basis) basis += (basis.empty() ? "" : ", ") + b;
    for (const auto& [d, rk] : e.rank_by_depth) by_depth += fmt::format("{}{}", by_depth.empty() ? "" : ", ", rk);
    if (e.full())
      out += fmt::format("  at {} ({}): rank {} at depth {} ({})\n      rank by depth {}; by {}\n", e.label, pt, e.rank,
                         e.depth, e.exact ? "exact over Q" : "40-digit floats", by_depth, basis);
    else
      out += fmt::format("  at {} ({}): UNDECIDED: rank {} < {} up to depth {}{}\n      rank by depth {}; by {}\n", e.label,
                         pt, e.rank, e.point.size(), e.depth_reached, e.stopped.empty() ? "" : " (" + e.stopped + ")",
                         by_depth, basis);
  }
  return out;
}

std::string candidates_text(const std::vector<ChainedCandidate>& candidates) {
  std::string out;
  out += "\nchained-form candidates (generator, chain ends)\n";
  if (candidates.empty()) out += "  none tried: --find-chained needs a first-order driftless system with m >= 2\n";
  bool any = false;
  int undecided = 0;
  for (const auto& c : candidates) {
    std::string ch;
    for (const auto& s : c.chains) ch += (ch.empty() ? "" : ", ") + s;
    const char* mark = c.works ? (c.valid_in_domain ? "OK  " : "ok* ") : c.undecided ? "??  " : "no  ";
    out += fmt::format("  {} generator {}, chains [{}]: {}\n", mark, c.generator, ch, c.reason);
    any = any || c.works;
    undecided += c.undecided;
  }
  if (!candidates.empty() && !any)
    out += undecided ? fmt::format("  no candidate proved; {} undecided (marked ?? above)\n", undecided)
                     : "  no candidate among the states works\n";
  return out;
}

}  // namespace

std::string text_report(const Spec& sys, const AnalysisReport& r) {
  const LarcReport& L = r.larc;
  std::string out;
  out += fmt::format("system {}{}\n", sys.name, sys.title.empty() ? "" : " -- " + sys.title);
  std::string state;
  for (size_t i = 0; i < sys.n(); ++i) state += (i ? ", " : "") + sys.state_names[i];
  out += fmt::format("  order {}, n = {}, m = {}, state ({})\n", sys.order, sys.n(), sys.m(), state);
  if (!sys.parameters.empty()) {
    std::string ps;
    for (const auto& p : sys.parameters) ps += (ps.empty() ? "" : ", ") + p.name + " = " + to_spec_string(p.value);
    out += fmt::format("  parameters (symbolic in the analysis): {}\n", ps);
  }
  if (r.constraints) out += constraints_text(*r.constraints);
  out += "\nfields\n";
  for (const auto& g : L.generators) out += fmt::format("  {} = {}\n", g.name, field_text(g.readable));
  out += "\nbrackets (Philip Hall basis)\n";
  for (const auto& b : L.brackets) out += fmt::format("  {} = {}\n", b.name, field_text(b.readable));
  if (!L.vanishing.empty()) {
    std::string v;
    for (const auto& s : L.vanishing) v += (v.empty() ? "" : ", ") + s;
    out += fmt::format("  identically zero: {}\n", v);
  }
  out += fmt::format("\nrank by depth ({} sample points, {}, seed {})\n", L.rank_points,
                     L.rank_exact ? "exact over Q" : "40-digit floats", L.seed);
  for (const auto& [d, rk] : L.rank_by_depth) out += fmt::format("  depth {}: rank {}\n", d, rk);
  out += fmt::format("  generic rank {} of {} at depth {}{}\n", L.generic_rank, L.n, L.depth,
                     L.with_drift ? " (accessibility: the drift f is a generator)" : "");
  std::string basis;
  for (const auto& b : L.basis) basis += (basis.empty() ? "" : ", ") + b;
  out += fmt::format("  basis: {}\n", basis);
  if (L.has_determinant) out += fmt::format("  det = {}\n", to_spec_string(L.determinant));
  out += "\nsingular set\n";
  if (L.singular.empty()) out += "  none: the basis is regular wherever the fields are defined\n";
  for (const auto& f : L.singular) out += factor_line(f);
  const auto& S = L.samples;
  if (S.count > 0)
    out += fmt::format("\nnumerical backing: {} samples of the domain box (seed {}): min singular value {:.3e}, "
                       "{} rank-deficient, {} undefined\n",
                       S.count, S.seed, S.min_singular_value, S.rank_deficient, S.undefined);
  else
    out += "\nnumerical backing: none (--samples 0)\n";
  out += equilibria_text(sys, L);
  for (const auto& note : L.notes) out += fmt::format("note: {}\n", note);
  if (r.chained) out += text_chained(sys, *r.chained);
  if (r.candidates) out += candidates_text(*r.candidates);
  if (L.verdict == Verdict::kHolds)
    out += fmt::format("\nverdict: LARC holds (the system is {} on the domain)\n", L.with_drift ? "accessible" : "controllable");
  else if (L.verdict == Verdict::kFails)
    out += fmt::format("\nverdict: LARC FAILS: {}\n", L.reason);
  else
    out += fmt::format("\nverdict: LARC undecided up to depth {}: {}\n", L.depth_reached, L.reason);
  return out;
}

}  // namespace nhgen

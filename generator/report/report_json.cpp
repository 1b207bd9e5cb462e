#include <nlohmann/json.hpp>

#include "algebra/expr_printer.h"
#include "report/analysis_report.h"

namespace nhgen {

using nlohmann::json;

namespace {
json field_json(const NamedField& f) {
  json c = json::array();
  for (const auto& e : f.readable) c.push_back(to_spec_string(e));
  return {{"name", f.name}, {"depth", f.depth}, {"components", c}};
}
json chained_json_object(const ChainedForm& c) {
    
    auto strings = [](const std::vector<GiNaC::ex>& v) {
      std::vector<std::string> s;
      for (const auto& e : v) s.push_back(to_spec_string(e));
      return s;
    };
    json sing = json::array(), details = json::array();
    for (const auto& f : c.singular) {
      sing.push_back(to_spec_string(f.readable));
      details.push_back({{"factor", to_spec_string(f.readable)},
                         {"kind", f.kind == SingularFactor::Kind::kZero ? "zero" : "pole"},
                         {"in_domain", f.in_domain ? json(*f.in_domain) : json(nullptr)}});
    }
    json cond = json::object();
    if (c.conditions.applies)
      cond = {{"murray_sastry", c.conditions.all()},
              {"delta0_full_rank", c.conditions.delta0_full_rank},
              {"delta1_involutive", c.conditions.delta1_involutive},
              {"delta2_involutive", c.conditions.delta2_involutive},
              {"h1_annihilates_delta1", c.conditions.h1_annihilates_delta1},
              {"h2_annihilates_delta2", c.conditions.h2_annihilates_delta2},
              {"h1_h2_independent", c.conditions.h1_h2_independent}};
    return {{"method", c.method},
                         {"order", c.order},
                         {"coordinates", strings(c.coordinates)},
                         {"state_names", c.state_names},
                         {"input_names", c.input_names},
                         {"inputs", strings(c.inputs)},
                         {"inverse_inputs", strings(c.inverse_inputs)},
                         {"chains", c.chains},
                         {"verified", c.verified},
                         {"singular_set", sing},
                         {"singular_factors", details},
                         {"valid_in_domain", c.valid_in_domain},
                         {"determinant_check", c.determinants_sampled ? json(c.sampling_note) : json("det B and det dPhi/dx factored exactly")},
                         {"conditions", cond},
                         {"recombination", c.recombination}};
  }
}  // namespace

std::string json_chained(const Spec& sys, const ChainedForm& c) {
  json j = {{"system", sys.name}, {"chained_form", chained_json_object(c)}};
  return j.dump(2) + "\n";
}

namespace {

// The singular set: each factor, where it lies, and what resolves it.
void add_singular_set(const LarcReport& L, json& larc) {
  json singular = json::array(), resolved = json::array(), unresolved = json::array(), outside = json::array();
  json details = json::array();
  for (const auto& f : L.singular) {
    std::string fx = to_spec_string(f.readable);
    singular.push_back(fx);
    bool zero = f.kind == SingularFactor::Kind::kZero;
    json d = {{"factor", fx},
              {"kind", zero ? "zero" : "pole"},
              {"multiplicity", f.multiplicity},
              {"in_domain", f.in_domain ? json(*f.in_domain) : json(nullptr)},
              {"evidence", f.domain_evidence}};
    if (!f.witness.empty() && f.in_domain == true) d["witness"] = f.witness;
    if (zero && f.in_domain != false) {
      d["status"] = f.resolved ? "resolved" : (f.invariant ? "fails" : "undecided");
      d["depth_reached"] = f.depth_reached;
      if (f.resolved) d["resolved_depth"] = f.resolved_depth;
      if (f.invariant) d["proof"] = f.proof;
    }
    if (f.in_domain == false) {
      outside.push_back(fx);
    } else if (zero && f.resolved) {
      resolved.push_back({{"factor", fx}, {"restored_by", f.restored_by}, {"how", f.how}, {"detail", f.detail},
                          {"depth", f.resolved_depth}});
    } else {
      unresolved.push_back(fx);
    }
    details.push_back(d);
  }
  larc["singular_set"] = singular;
  larc["resolved"] = resolved;
  larc["unresolved"] = unresolved;
  larc["outside_domain"] = outside;
  larc["singular_factors"] = details;
}

// The rest points' ranks, depth by depth.
json equilibria_json(const Spec& sys, const LarcReport& L) {
  json eq = json::array();
  for (const auto& e : L.equilibria) {
    json pt = json::object();
    for (size_t i = 0; i < e.point.size() && i < sys.state_names.size(); ++i) pt[sys.state_names[i]] = to_spec_string(e.point[i]);
    json rbd_e = json::array();
    for (const auto& [d, rk] : e.rank_by_depth) rbd_e.push_back({{"depth", d}, {"rank", rk}});
    eq.push_back({{"label", e.label},
                  {"rank_by_depth", rbd_e},
                  {"point", pt},
                  {"rank", e.rank},
                  {"full_rank", e.full()},
                  {"depth", e.depth},
                  {"depth_reached", e.depth_reached},
                  {"basis", e.basis},
                  {"exact", e.exact},
                  {"stopped", e.stopped}});
  }
  return eq;
}

// The verdict with its evidence: brackets, ranks, singular set, samples, rest points.
json larc_json(const Spec& sys, const LarcReport& L) {
  json brackets = json::array();
  for (const auto& b : L.brackets) brackets.push_back(field_json(b));
  json larc;
  larc["holds"] = L.verdict == Verdict::kUndecided ? json(nullptr) : json(L.verdict == Verdict::kHolds);
  larc["verdict"] = verdict_name(L.verdict);
  larc["reason"] = L.reason;
  larc["depth_bound"] = L.depth_bound;
  larc["depth_reached"] = L.depth_reached;
  larc["generic_closed"] = L.generic_closed;
  larc["generic_rank"] = L.generic_rank;
  larc["depth"] = L.depth;
  larc["max_depth"] = L.max_depth;
  larc["accessibility"] = L.with_drift;
  larc["basis"] = L.basis;
  larc["determinant"] = L.has_determinant ? json(to_spec_string(L.determinant)) : json(nullptr);
  json rbd = json::array();
  for (const auto& [d, rk] : L.rank_by_depth) rbd.push_back({{"depth", d}, {"rank", rk}});
  larc["rank_by_depth"] = rbd;
  larc["brackets"] = brackets;
  larc["vanishing"] = L.vanishing;
  add_singular_set(L, larc);
  larc["rank_exact"] = L.rank_exact;
  larc["rank_points"] = L.rank_points;
  larc["rank_seed"] = L.seed;
  json box = json::object();
  for (size_t i = 0; i < sys.n() && i < L.samples.box.size(); ++i)
    box[sys.state_names[i]] = {L.samples.box[i].first, L.samples.box[i].second};
  larc["samples"] = {{"seed", L.samples.seed},
                     {"count", L.samples.count},
                     {"min_singular_value", L.samples.min_singular_value},
                     {"rank_deficient", L.samples.rank_deficient},
                     {"undefined", L.samples.undefined},
                     {"box", box}};
  larc["equilibria"] = equilibria_json(sys, L);
  larc["notes"] = L.notes;
  return larc;
}

}  // namespace

std::string json_report(const Spec& sys, const AnalysisReport& r) {
  const LarcReport& L = r.larc;
  json j;
  j["system"] = sys.name;
  j["n"] = sys.n();
  j["order"] = sys.order;
  j["state"] = sys.state_names;
  j["inputs"] = sys.input_names;
  json fields = json::array();
  for (const auto& g : L.generators) fields.push_back(field_json(g));
  j["fields"] = fields;
  j["larc"] = larc_json(sys, L);
  json cons = json::array();
  if (r.constraints) {
    for (const auto& c : r.constraints->each)
      cons.push_back({{"expr", c.text}, {"integrable", c.integrable}, {"exact", c.exact}});
    j["constraint_set"] = {{"integrable", r.constraints->set_integrable},
                           {"admissible_dimension", r.constraints->admissible_dimension},
                           {"distribution_rank", r.constraints->distribution_rank}};
  }
  j["constraints"] = cons;
  if (r.chained) j["chained_form"] = chained_json_object(*r.chained);
  if (r.candidates) {
    json cands = json::array();
    for (const auto& c : *r.candidates)
      cands.push_back({{"generator", c.generator}, {"chains", c.chains}, {"works", c.works},
                       {"valid_in_domain", c.valid_in_domain}, {"undecided", c.undecided}, {"reason", c.reason}});
    j["chained_candidates"] = cands;
  }
  return j.dump(2) + "\n";
}

}  // namespace nhgen

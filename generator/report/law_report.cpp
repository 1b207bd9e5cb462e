#include "report/law_report.h"

#include <fmt/format.h>

#include "algebra/expr_printer.h"

using namespace GiNaC;
using nlohmann::json;

namespace nhgen {

namespace {

std::string show(const ex& e) { return to_spec_string(e); }

// What a mode applies: the chained inputs when the law has them (the physical
// inputs then follow from the chained form's input map), else u.
std::vector<std::pair<std::string, ex>> mode_inputs(const Spec& sys, const Mode& md) {
  std::vector<std::pair<std::string, ex>> out;
  if (!md.chained_inputs.empty()) {
    for (size_t r = 0; r < md.nominal_chained_inputs.size(); ++r)
      out.push_back({fmt::format("v0_{} (nominal)", r + 1), md.nominal_chained_inputs[r]});
    for (size_t r = 0; r < md.chained_inputs.size(); ++r) out.push_back({fmt::format("v{}", r + 1), md.chained_inputs[r]});
  } else {
    for (size_t j = 0; j < md.inputs.size(); ++j) out.push_back({sys.input_names[j], md.inputs[j]});
  }
  return out;
}

}  // namespace

std::string law_text(const Spec& sys, const ControlLaw& law) {
  std::string s;
  s += fmt::format("control law for {}: {}\n", sys.name, law.method);
  s += fmt::format("  {}\n", law.title);
  if (law.thesis_reproduction)
    s += "  a faithful reproduction of the thesis: it is NOT claimed to stabilize the real plant\n";
  s += fmt::format("  claim: {}\n", law.claim);
  s += "gains:\n";
  for (const auto& g : law.gains)
    s += fmt::format("  {} = {:g}{}  ({})\n", g.name, g.value, g.from_spec ? "" : " (default)", g.meaning);
  if (!law.common.empty()) {
    s += "definitions:\n";
    for (const auto& d : law.common) s += fmt::format("  {} = {}   [{}]\n", d.symbol.get_name(), show(d.value), d.meaning);
  }
  if (!law.internal.empty()) {
    s += "internal states (Euler at the controller step):\n";
    for (const auto& v : law.internal)
      s += fmt::format("  {}(0) = {}   [{}]\n", v.symbol.get_name(), show(v.initial), v.meaning);
  }
  if (!law.latched.empty()) {
    s += "latched values (set at reset and at switches):\n";
    for (const auto& v : law.latched)
      s += fmt::format("  {} := {}   [{}]\n", v.symbol.get_name(), show(v.initial), v.meaning);
  }
  if (law.plan) {
    s += fmt::format("planned latches (at reset and at [planned] switches: each candidate predicted {:g} s on the "
                     "nominal model, the first that stays in the domain and away from the singular set runs):\n",
                     law.plan->horizon);
    for (size_t q = 0; q < law.plan->candidates.size(); ++q) {
      const auto& c = law.plan->candidates[q];
      std::string values;
      for (const auto& [idx, e] : c.latches)
        values += fmt::format("{}{} := {}", values.empty() ? "" : ", ", law.latched[idx].symbol.get_name(), show(e));
      s += fmt::format("  {}: {}: {}\n", q, c.name, values);
    }
  }
  s += fmt::format("modes (initial: {}):\n", law.initial_mode);
  for (const auto& md : law.modes) {
    s += fmt::format("  {}: {}\n", md.name, md.description);
    for (const auto& d : md.definitions) s += fmt::format("    {} = {}\n", d.symbol.get_name(), show(d.value));
    for (const auto& [name, e] : mode_inputs(sys, md)) s += fmt::format("    {} = {}\n", name, show(e));
    for (size_t i = 0; i < md.internal_rates.size(); ++i)
      s += fmt::format("    {}' = {}\n", law.internal[i].symbol.get_name(), show(md.internal_rates[i]));
    for (const auto& tr : md.transitions)
      s += fmt::format("    -> {} when {} >= 0   ({}){}\n", tr.target, show(tr.guard), tr.why,
                       tr.planned && law.plan ? " [planned]" : "");
  }
  s += "certificates:\n";
  for (const auto& c : law.certificates) {
    s += fmt::format("  {}: {}{}\n", c.name, c.status, c.status == "verified" && !c.exact ? " (by sampling)" : "");
    if (c.status != "not-claimed") {
      s += fmt::format("    V  = {}\n", show(c.V));
      s += fmt::format("    V' = {}\n", show(c.claimed));
      s += fmt::format("    along {}\n", c.dynamics);
      if (c.status == "residual") s += fmt::format("    residual V' - claimed = {}\n", show(c.residual));
    }
    for (const auto& ch : c.checks) s += fmt::format("    check: {}\n", ch);
    s += fmt::format("    scope: {}\n", c.scope);
  }
  for (const auto& n : law.notes) s += fmt::format("note: {}\n", n);
  return s;
}

json law_json(const Spec& sys, const ControlLaw& law) {
  json j;
  j["system"] = sys.name;
  j["method"] = law.method;
  j["title"] = law.title;
  j["thesis_reproduction"] = law.thesis_reproduction;
  j["claim"] = law.claim;
  j["gains"] = json::array();
  for (const auto& g : law.gains)
    j["gains"].push_back({{"name", g.name}, {"value", g.value}, {"default", !g.from_spec}, {"meaning", g.meaning}});
  j["definitions"] = json::array();
  for (const auto& d : law.common) j["definitions"].push_back({{"name", d.symbol.get_name()}, {"value", show(d.value)}});
  j["internal_states"] = json::array();
  for (const auto& v : law.internal)
    j["internal_states"].push_back({{"name", v.symbol.get_name()}, {"initial", show(v.initial)}, {"meaning", v.meaning}});
  j["latched"] = json::array();
  for (const auto& v : law.latched)
    j["latched"].push_back({{"name", v.symbol.get_name()}, {"initial", show(v.initial)}, {"meaning", v.meaning}});
  if (law.plan) {
    json p{{"horizon", law.plan->horizon}, {"settled_mode", law.plan->settled_mode}, {"candidates", json::array()}};
    for (const auto& c : law.plan->candidates) {
      json values = json::object();
      for (const auto& [idx, e] : c.latches) values[law.latched[idx].symbol.get_name()] = show(e);
      p["candidates"].push_back({{"name", c.name}, {"latches", values}});
    }
    j["plan"] = p;
  }
  j["initial_mode"] = law.initial_mode;
  j["modes"] = json::array();
  for (const auto& md : law.modes) {
    json m{{"name", md.name}, {"description", md.description}};
    m["definitions"] = json::array();
    for (const auto& d : md.definitions) m["definitions"].push_back({{"name", d.symbol.get_name()}, {"value", show(d.value)}});
    m["inputs"] = json::object();
    for (const auto& [name, e] : mode_inputs(sys, md)) m["inputs"][name] = show(e);
    m["internal_rates"] = json::object();
    for (size_t i = 0; i < md.internal_rates.size(); ++i)
      m["internal_rates"][law.internal[i].symbol.get_name()] = show(md.internal_rates[i]);
    m["transitions"] = json::array();
    for (const auto& tr : md.transitions)
      m["transitions"].push_back(
          {{"to", tr.target}, {"guard", show(tr.guard)}, {"why", tr.why}, {"planned", tr.planned && law.plan}});
    j["modes"].push_back(m);
  }
  j["certificates"] = json::array();
  for (const auto& c : law.certificates) {
    json cj{{"name", c.name}, {"status", c.status}, {"exact", c.exact}, {"scope", c.scope}, {"checks", c.checks}};
    if (c.status != "not-claimed") {
      cj["V"] = show(c.V);
      cj["V_dot"] = show(c.claimed);
      cj["dynamics"] = c.dynamics;
      if (c.status == "residual") cj["residual"] = show(c.residual);
    }
    j["certificates"].push_back(cj);
  }
  j["notes"] = law.notes;
  return j;
}

std::string methods_text(const SynthesisInput& in) {
  std::string def = default_method(in);
  std::string s = fmt::format("methods for {}:\n", in.sys.name);
  for (const auto& m : methods()) {
    Applicability a = m.applies(in);
    s += fmt::format("  {:<17} {:<11} {}{}\n", m.name, a.applies ? "applies" : "no", a.reason,
                     m.name == def ? "  [default]" : "");
    s += fmt::format("  {:<17} {}{}\n", "", m.summary, m.thesis ? " — not a stabilizer" : "");
    s += fmt::format("  {:<17} targets: {}; tracking: {}; limits: {}\n", "",
                     m.targets ? "yes" : "no (origin only)", m.tracking ? "yes" : "no", to_string(m.limits));
  }
  if (def.empty()) s += "no stabilizing method applies: there is no default\n";
  return s;
}

json methods_json(const SynthesisInput& in) {
  json j;
  j["system"] = in.sys.name;
  std::string def = default_method(in);
  j["default"] = def.empty() ? json(nullptr) : json(def);
  j["methods"] = json::array();
  for (const auto& m : methods()) {
    Applicability a = m.applies(in);
    j["methods"].push_back({{"name", m.name}, {"applies", a.applies}, {"reason", a.reason}, {"summary", m.summary},
                            {"thesis_reproduction", m.thesis}, {"targets", m.targets}, {"tracking", m.tracking},
                            {"limits", to_string(m.limits)}});
  }
  return j;
}

}  // namespace nhgen

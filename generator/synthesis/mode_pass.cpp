#include "synthesis/mode_pass.h"

namespace nhgen {
using namespace GiNaC;

ModePass mode_pass(const ControlLaw& law, const Mode& md, const ChainedForm* cf) {
  std::vector<ex> singular_factors;
  if (cf)
    for (const auto& f : cf->singular) singular_factors.push_back(f.readable);
  ModePass p;
  for (const auto* defs : {&law.common, &md.definitions})
    for (const Definition& d : *defs) p.definitions.push_back({d.symbol, d.value});
  for (const Definition& d : law.common) p.outputs.push_back(d.symbol);
  for (const Transition& tr : md.transitions) p.outputs.push_back(tr.guard);
  p.outputs.insert(p.outputs.end(), md.inputs.begin(), md.inputs.end());
  p.outputs.insert(p.outputs.end(), md.internal_rates.begin(), md.internal_rates.end());
  for (const auto& [name, e] : law.monitors) p.outputs.push_back(e);
  p.outputs.insert(p.outputs.end(), singular_factors.begin(), singular_factors.end());
  p.ncommon = law.common.size();
  p.nguards = md.transitions.size();
  p.ninputs = md.inputs.size();
  p.nrates = md.internal_rates.size();
  p.nmonitors = law.monitors.size();
  p.nfactors = singular_factors.size();
  return p;
}

std::vector<ex> latch_values(const Mode& md, const Transition& tr) {
  DefinitionSubstitution f;
  f.define(md.definitions);
  std::vector<ex> vals;
  for (const auto& [idx, e] : tr.latches) vals.push_back(f(e));
  for (const LatchSolve& ls : tr.solves) {
    for (const ex& e : ls.matrix) vals.push_back(f(e));
    for (const ex& e : ls.rhs) vals.push_back(f(e));
  }
  return vals;
}

}  // namespace nhgen

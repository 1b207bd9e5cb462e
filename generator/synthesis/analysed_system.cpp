#include "synthesis/analysed_system.h"

#include "algebra/work_limits.h"
#include "spec/spec_error.h"
#include "spec/spec_loader.h"
#include "synthesis/method.h"

namespace nhgen {

AnalysedSystem analyse_system(const std::string& spec_path) {
  AnalysedSystem a;
  LarcOptions opt;  // the default seed: every random choice derives from it (algebra/seeds.h)
  a.sys = load_system(spec_path);
  if (a.sys.chained_form) {
    WorkStep step("the chained form");
    a.chained = build_chained_form(a.sys, *a.sys.chained_form, opt.seed);
  }
  opt.samples = 200;
  WorkStep step("the LARC check");
  a.larc = check_larc(a.sys, opt);
  return a;
}

ControllerSpec effective_controller(const AnalysedSystem& a, const std::string& method) {
  ControllerSpec c = a.sys.controller ? *a.sys.controller : ControllerSpec{};
  if (!a.sys.controller) c.where = {a.sys.source_file, 1, 1};  // refusals point at the spec's first line
  // a perturbed spec that does not say otherwise gets the ISM wrapper: the
  // nominal stabilizers alone do not reject perturbations; super-twisting gave
  // the best sliding accuracy without chattering in the measured comparison.
  // Not for the thesis' methods, which have their own sliding mode and switching.
  const MethodEntry* named = find_method(method.empty() ? c.method : method);
  // Nor for laws that re-plan from the measured state without chained coordinates.
  if (!c.robust_given && !a.sys.perturbations.empty() && a.chained && !(named && (named->thesis || named->name == "ls-steering"))) {
    c.robust = "ism";
    if (!a.sys.controller) c.switching = "super-twisting";
  }
  return c;
}

ControlLaw synthesize_law(const AnalysedSystem& a, const std::string& method) {
  SynthesisInput in{a.sys, a.larc, a.chained ? &*a.chained : nullptr, effective_controller(a, method)};
  WorkStep step("the synthesis of the control law");
  return synthesize(in, method);
}

AllLaws synthesize_all(const AnalysedSystem& a) {
  AllLaws all;
  for (const MethodEntry& m : methods()) {
    SynthesisInput in{a.sys, a.larc, a.chained ? &*a.chained : nullptr, effective_controller(a, m.name)};
    if (!m.applies(in).applies) continue;
    try {
      all.laws.emplace_back(m.name, synthesize_law(a, m.name));
    } catch (const SpecError& e) {
      all.refused.emplace_back(m.name, e.message());
    }
  }
  return all;
}

}  // namespace nhgen

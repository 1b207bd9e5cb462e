#include "cli/pipeline.h"

#include "algebra/work_limits.h"
#include "analysis/constraints.h"
#include "spec/spec_loader.h"
#include "synthesis/method.h"

namespace nhgen {

Pipeline analyse_for_synthesis(const std::string& spec_path) {
  Pipeline p;
  LarcOptions opt;  // seed 1: every random choice derives from it (algebra/seeds.h)
  p.sys = load_system(spec_path);
  if (p.sys.from_constraints) p.sys = with_admissible_fields(p.sys, opt.seed);
  if (p.sys.chained_form) {
    WorkStep step("the chained form");
    p.chained = build_chained_form(p.sys, *p.sys.chained_form, opt.seed);
  }
  opt.samples = 200;  // the law needs the basis; the full numerical backing is `analyze`'s job
  WorkStep step("the LARC check");
  p.larc = check_larc(p.sys, opt);
  return p;
}

ControlLaw synthesize_law(const Pipeline& p, const std::string& method) {
  ControllerSpec c = p.sys.controller ? *p.sys.controller : ControllerSpec{};
  if (!p.sys.controller) c.where = {p.sys.source_file, 1, 1};  // refusals point at the spec's first line
  // a perturbed spec that does not say otherwise gets the ISM wrapper: the
  // nominal stabilizers alone do not reject perturbations (docs/synthesis.md)
  // (super-twisting: the best sliding accuracy without chattering in the measured comparison)
  // (not for the thesis' methods, which have their own sliding mode and switching)
  const MethodEntry* named = find_method(method.empty() ? c.method : method);
  if (!c.robust_given && !p.sys.perturbations.empty() && p.chained && !(named && named->thesis)) {
    c.robust = "ism";
    if (!p.sys.controller) c.switching = "super-twisting";
  }
  SynthesisInput in{p.sys, p.larc, p.chained ? &*p.chained : nullptr, c};
  WorkStep step("the synthesis of the control law");
  return synthesize(in, method);
}

}  // namespace nhgen

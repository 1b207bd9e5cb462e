// Synthesis methods behind one interface: a method takes the analysis and the
// chained form (plus the spec's perturbation model and gains) and returns a
// ControlLaw. The registry lists them; `synthesize` applies the ISM wrapper
// when the spec asks for `robust: ism`.
#pragma once
#include <functional>
#include <string>
#include <vector>

#include "analysis/larc.h"
#include "spec/spec.h"
#include "synthesis/control_law.h"
#include "transform/chained_form.h"

namespace nhgen {

struct SynthesisInput {
  const Spec& sys;
  const LarcReport& larc;
  const ChainedForm* chained = nullptr;  // null when the spec has no chained_form
  ControllerSpec controller;             // the spec's, or defaults
};

struct Applicability {
  bool applies = false;
  std::string reason;  // why it applies or why not
};

// How a method meets the spec's input limits.
enum class LimitDesign {
  none,          // it does not: the plant saturates what the law asks for, convergence is not claimed
  time_scaling,  // the driftless law is time-scaled (synthesis/input_limits.h): same path, slower
  planner,       // the run-time planner's segments run at an amplitude inside every range
};

struct MethodEntry {
  std::string name;
  std::string summary;
  bool thesis = false;  // a reproduction of the thesis
  std::function<Applicability(const SynthesisInput&)> applies;
  std::function<ControlLaw(const SynthesisInput&)> synthesize;
  bool targets = false;  // steers to simulation.target (else to the origin only)
  LimitDesign limits = LimitDesign::none;
  bool tracking = false;  // follows a reference (none does yet)
};

// "time-scaled", "planned", "saturates only": how --method list says it.
const char* to_string(LimitDesign d);

const std::vector<MethodEntry>& methods();
const MethodEntry* find_method(const std::string& name);
// The method used when the spec names none (see docs/synthesis.md for why).
std::string default_method(const SynthesisInput& in);

// Runs the named method (or the default), then the ISM wrapper if requested.
// Throws SpecError for a method that does not apply, or a gain it does not know.
ControlLaw synthesize(const SynthesisInput& in, const std::string& method);

}  // namespace nhgen

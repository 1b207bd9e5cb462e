// A system with what synthesis needs from the stages below it: the spec's
// Spec, its LARC report and its chained form (when the spec gives one).
// Commands differ only in what they print or emit from these values.
#pragma once
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "analysis/larc.h"
#include "spec/spec.h"
#include "synthesis/control_law.h"
#include "transform/chained_form.h"

namespace nhgen {

struct AnalysedSystem {
  Spec sys;
  LarcReport larc;
  std::optional<ChainedForm> chained;
};

// spec file -> Spec (constraints normalised by the loader) -> chained form
// -> LARC with the basis the laws need (200 domain samples of backing; the
// full backing is `nhgen analyze`'s job).
AnalysedSystem analyse_system(const std::string& spec_path);

// The controller settings synthesis uses: the spec's, with the ISM wrapper by
// default on a perturbed spec with a chained form (docs/synthesis.md).
ControllerSpec effective_controller(const AnalysedSystem& a, const std::string& method);

// `method` empty: the spec's, else the default.
ControlLaw synthesize_law(const AnalysedSystem& a, const std::string& method);

// `--method all`: a law from every method that applies (the `--method list`
// set), in the registry's order. One that applies but refuses this spec (a
// target, a limit, a reference it cannot meet) is listed in `refused` with its
// reason, not synthesized.
struct AllLaws {
  std::vector<std::pair<std::string, ControlLaw>> laws;       // method, law
  std::vector<std::pair<std::string, std::string>> refused;  // method, reason
};
AllLaws synthesize_all(const AnalysedSystem& a);

}  // namespace nhgen

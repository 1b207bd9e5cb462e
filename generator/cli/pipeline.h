// The stages a command runs, wired once: spec -> System -> LarcReport ->
// ChainedForm -> ControlLaw. Commands differ only in what they print or emit.
#pragma once
#include <optional>
#include <string>

#include "analysis/larc.h"
#include "spec/system.h"
#include "synthesis/control_law.h"
#include "transform/chained_form.h"

namespace nhgen {

struct Pipeline {
  System sys;
  LarcReport larc;
  std::optional<ChainedForm> chained;
};

Pipeline analyse_for_synthesis(const std::string& spec_path);
// `method` empty: the spec's, else the default.
ControlLaw synthesize_law(const Pipeline& p, const std::string& method);

}  // namespace nhgen

// What `nhgen analyze` reports: the LARC analysis plus, for constraint specs,
// the integrability checks.
#pragma once
#include <optional>
#include <string>

#include "analysis/constraints.h"
#include "analysis/larc.h"
#include "spec/spec.h"
#include "transform/chained_form.h"

namespace nhgen {

struct AnalysisReport {
  LarcReport larc;
  std::optional<ConstraintReport> constraints;
  std::optional<ChainedForm> chained;
  std::optional<std::vector<ChainedCandidate>> candidates;  // --find-chained
};

std::string text_report(const Spec& sys, const AnalysisReport& r);
std::string json_report(const Spec& sys, const AnalysisReport& r);
std::string text_chained(const Spec& sys, const ChainedForm& c);
std::string json_chained(const Spec& sys, const ChainedForm& c);

}  // namespace nhgen

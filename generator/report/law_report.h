// A ControlLaw for people (text) and for programs (JSON).
#pragma once
#include <nlohmann/json.hpp>
#include <string>

#include "spec/spec.h"
#include "synthesis/control_law.h"
#include "synthesis/method.h"

namespace nhgen {

std::string law_text(const Spec& sys, const ControlLaw& law);
nlohmann::json law_json(const Spec& sys, const ControlLaw& law);

// `--method list`: every method, whether it applies to this spec and why.
std::string methods_text(const SynthesisInput& in);
nlohmann::json methods_json(const SynthesisInput& in);

}  // namespace nhgen

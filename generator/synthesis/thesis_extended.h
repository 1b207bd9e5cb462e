// The thesis' Method-1 (Lie-bracket extended system, sections 4.2.5, 5.3.3.1,
// 6.1.4), reproduced faithfully; see docs/thesis-methods.md.
#pragma once
#include "synthesis/method.h"

namespace nhgen {

Applicability thesis_extended_applies(const SynthesisInput& in);
ControlLaw thesis_extended(const SynthesisInput& in);

}  // namespace nhgen

// The thesis' Method-2 (chain of integrators with estimated remainder terms,
// sections 4.3.4, 4.4.5, 4.4.6, 5.3.3.2, 5.4.2.1, 6.1.5, 6.2.2.1), reproduced
// faithfully; see docs/thesis-methods.md.
#pragma once
#include "synthesis/method.h"

namespace nhgen {

Applicability thesis_chain_applies(const SynthesisInput& in);
ControlLaw thesis_chain(const SynthesisInput& in);

}  // namespace nhgen

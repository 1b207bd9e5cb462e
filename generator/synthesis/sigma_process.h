// Astolfi's sigma-process (stabilizers note 2.1) for first-order single- and
// multi-chain forms, with its supervisor (open-loop pre-phase, sigma phase,
// terminal hold, re-excitation), and the order-p sigma-process (3.1, 4.1).
#pragma once
#include "synthesis/method.h"

namespace nhgen {

Applicability sigma_process_applies(const SynthesisInput& in);
ControlLaw sigma_process(const SynthesisInput& in);

Applicability sigma_process_order_p_applies(const SynthesisInput& in);
ControlLaw sigma_process_order_p(const SynthesisInput& in);

}  // namespace nhgen

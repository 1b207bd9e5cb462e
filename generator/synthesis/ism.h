// Integral sliding mode as a wrapper around a nominal law designed in chained
// coordinates (stabilizers note 5): s = s0(z) + zeta with s0 the directly
// actuated coordinates (their top jets for order p), so ds0/dt = v exactly;
// zeta' = -v0, zeta(0) = -s0(x(0)) (no reaching phase); v = v0 + v_ism with
// sign, saturation or super-twisting switching, and adaptive estimation of
// theta for regressor perturbations (projection, dead-zone) and optionally of
// the switching gain.
#pragma once
#include "synthesis/method.h"

namespace nhgen {

ControlLaw with_ism(const SynthesisInput& in, ControlLaw nominal);

}  // namespace nhgen

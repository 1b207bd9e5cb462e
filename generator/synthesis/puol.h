// Periodically updated open loop (stabilizers note 2.3): every period T the
// state is measured and an exact steering manoeuvre to the origin is planned
// (u1 = -x1/T + a rho (2 pi/T) sin(2 pi tau/T), heads = sum_l c_l cos(2 pi l tau/T)),
// solving M c = -Phi xbar per chain.
#pragma once
#include "synthesis/method.h"

namespace nhgen {

Applicability puol_applies(const SynthesisInput& in);
ControlLaw puol(const SynthesisInput& in);

}  // namespace nhgen

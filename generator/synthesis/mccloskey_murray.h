// M'Closkey-Murray homogeneous time-varying stabilizer for three-state chains
// (stabilizers note 2.2), in the convention x3' = x2 u1 with the "+" sign.
#pragma once
#include "synthesis/method.h"

namespace nhgen {

Applicability mccloskey_murray_applies(const SynthesisInput& in);
ControlLaw mccloskey_murray(const SynthesisInput& in);

}  // namespace nhgen

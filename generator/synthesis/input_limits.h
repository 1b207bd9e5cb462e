// Laws under the spec's input limits (limits.<input>: [lo, hi]).
//
// time_scaled: the common time scaling of a driftless law (beyond-chained
// note §6.1): u = lambda u_nom with lambda = 1 / max(1, max_i u_i/hi_i,
// u_i/lo_i), the largest factor in (0, 1] that brings every input into its
// range without turning the direction of G(x) u (componentwise clipping
// would, and fails). The closed loop follows the same path as without limits,
// more slowly: the law's clock tau (an internal state, dtau/dt = lambda)
// replaces t in its guards, latches, rates and time-varying terms, and every
// internal rate is multiplied by lambda, so in tau the controller is the
// unscaled one. Every V' of a certificate is multiplied by lambda > 0.
#pragma once
#include "spec/spec.h"
#include "synthesis/control_law.h"

namespace nhgen {

ControlLaw time_scaled(const Spec& sys, ControlLaw law);

// The largest |u| every bounded input allows in both directions:
// min_i min(-lo_i, hi_i) (+infinity without limits).
double symmetric_input_bound(const Spec& sys);

}  // namespace nhgen

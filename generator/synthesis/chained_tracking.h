// Tracking a reference given by the flat outputs of a first-order chained form
// (reference.outputs: the generator and chain-end states as functions of t;
// beyond-chained note §3.1, §3.3).
//
// Flatness gives the reference chained state and feed-forward: along each chain
// c = (c_0 head, ..., c_L end), z_{c_L,d} = y_d(t), z_{c_(l-1),d} =
// (d/dt z_{c_l,d}) / v1d, v1d = d/dt z1d, v_{k,d} = d/dt z_{c_0,d}. It needs
// v1d of one sign and away from zero on [0, t_final] (checked by sampling;
// otherwise the spec is refused at the generator's output).
//
// The law, with e = z - z_d, sigma = sgn v1d, a = |v1d|:
//   v1 = v1d - k1 e1,   v_{k} = v_{k,d} - a sum_l K_l sigma^l e_{c_l}
// In the time tau' = a the chain's error xi_l = sigma^(l+2) e_{c_l} is an
// integrator chain d xi / d tau = A xi + e_1 w, w = -K xi, so on e1 = 0 the
// errors decay exponentially in tau, hence in t (a >= a_min > 0); e1 decays
// as e^(-k1 t) and its coupling into the chain with it (a cascade).
#pragma once
#include "synthesis/method.h"

namespace nhgen {

Applicability chained_tracking_applies(const SynthesisInput& in);
ControlLaw chained_tracking(const SynthesisInput& in);

}  // namespace nhgen

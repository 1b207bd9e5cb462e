// A smooth flat-output path through waypoints (beyond-chained note §3.5):
// the generator s runs through its knots s_0 < ... < s_J (or the reverse) at a
// constant speed, s(t) = s_0 + sigma speed t, and each chain end is y(s), one
// Hermite polynomial per interval matching y, y', ..., y^(m) at both ends
// (degree 2m + 1; m = chain length - 1, so the chain's reference is
// continuous): slopes by Catmull-Rom, (y_{j+1} - y_{j-1}) / (s_{j+1} -
// s_{j-1}), 0 at the ends, higher derivatives 0. Past the last knot (and
// before the first) y stays at its end value, which joins to that order.
// The pieces are selected with sgn (whose derivative nhgen takes as 0 almost
// everywhere), so the path is one expression the flatness derivation
// differentiates and the emitter prints.
#pragma once
#include <ginac/ginac.h>

#include <vector>

namespace nhgen {

// y(s) through (knots[j], values[j]), matching derivatives 0..order at every knot.
// knots strictly monotone (either way), at least two.
GiNaC::ex hermite_path(const GiNaC::symbol& s, const std::vector<double>& knots, const std::vector<double>& values,
                       int order);

}  // namespace nhgen

// Nonsmooth scalar functions used by control laws, as GiNaC functions so that
// laws stay plain expressions: sgn (sgn(0) = 0), sat (clamp to [-1, 1]), and
// max2 / min2. They evaluate numerically on numeric arguments only; the
// emitter prints them as calls into the runtime (nhgen::sgn, ...).
#pragma once
#include <ginac/ginac.h>

namespace nhgen {

DECLARE_FUNCTION_1P(sgn)
DECLARE_FUNCTION_1P(sat)
DECLARE_FUNCTION_2P(max2)
DECLARE_FUNCTION_2P(min2)

// Double versions, shared by the expression compiler and the tests.
double sgn_value(double x);
double sat_value(double x);

}  // namespace nhgen

// Lyapunov certificates checked symbolically: V' is computed along the stated
// dynamics and compared with the claimed form. Nonsmooth functions (sgn, sat,
// abs, max2) are frozen into fresh symbols first, so an identity that holds
// with them as free symbols holds for every value they take.
#pragma once
#include <ginac/ginac.h>

#include <string>
#include <vector>

#include "algebra/trig_form.h"
#include "synthesis/control_law.h"

namespace nhgen {

// Whether e is identically zero (exact for rational trigonometry).
ZeroTest identically_zero(const GiNaC::ex& e);
// e with every application of sgn, sat, abs, csgn, max2, min2 replaced by a
// fresh symbol (the same application by the same symbol).
GiNaC::ex freeze_nonsmooth(const GiNaC::ex& e);

// V' = sum_i dV/dvars_i * rates_i; status "verified" when V' - claimed == 0.
Certificate lyapunov_certificate(const std::string& name, const GiNaC::ex& V, const std::vector<GiNaC::symbol>& vars,
                                 const std::vector<GiNaC::ex>& rates, const GiNaC::ex& claimed,
                                 const std::string& dynamics, const std::string& scope);

}  // namespace nhgen

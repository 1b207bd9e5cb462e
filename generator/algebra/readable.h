// Display forms: short, readable trigonometric expressions for people.
//
// Strategy: the exact sc form is kept for proofs. For display a few candidates
// are built from it: the sin/cos form after normal() (with S^2 reduced, and with
// C^2 reduced), and the factored form whose factors have angle sums recombined
// (cos a cos b + sin a sin b -> cos(a - b)). The printer writes sin/cos as
// tan and sec where that is shorter. The shortest printed candidate wins.
#pragma once
#include <ginac/ginac.h>

#include <vector>

#include "algebra/trig_form.h"

namespace nhgen {

// sc form -> the shortest readable expression in the original variables.
GiNaC::ex readable(const GiNaC::ex& sc, const TrigForm& trig);
// An expression affine in `inputs`, shown as sum coeff_j * u_j + rest with
// each coefficient made readable (input maps).
GiNaC::ex readable_affine(const GiNaC::ex& sc, const std::vector<GiNaC::symbol>& inputs, const TrigForm& trig);
// One polynomial factor in sc form -> trigonometric form with angle sums recombined.
GiNaC::ex readable_factor(const GiNaC::ex& sc_factor, const TrigForm& trig);

}  // namespace nhgen

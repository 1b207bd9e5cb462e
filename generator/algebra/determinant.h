// Determinants of sc-form matrices, returned factored.
#pragma once
#include <ginac/ginac.h>

#include <utility>
#include <vector>

#include "algebra/trig_form.h"
#include "algebra/vector_field.h"

namespace nhgen {

struct FactoredDeterminant {
  GiNaC::ex constant = 1;
  // sc-form polynomial factors; positive multiplicity: numerator (zeros),
  // negative: denominator (poles). Factors common to both are cancelled.
  std::vector<std::pair<GiNaC::ex, int>> factors;
  GiNaC::ex value() const;  // constant * prod factor^k (unexpanded)
};

// Gaussian elimination with Markowitz pivoting (fewest nonzeros, then the
// simplest entry): bracket bases are nearly triangular, so this does little
// more than collect pivots. Each pivot is factored on its own (trig_factor.h),
// which keeps every polynomial small; the determinant is the product.
FactoredDeterminant factored_determinant(const std::vector<VectorField>& columns, const TrigForm& trig);

}  // namespace nhgen

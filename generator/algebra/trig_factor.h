// Factoring polynomials in the sc form (sines and cosines of the angles).
//
// Q[S, C]/(S^2 + C^2 - 1) is not a unique factorization domain, and the circle
// reduction destroys the product structure a polynomial ring would show, so
// factors are found in half-angle coordinates: with t = tan(a/2),
// S = 2t/(1+t^2), C = (1-t^2)/(1+t^2), a degree-w polynomial in (S, C) becomes
// N(t)/(1+t^2)^w with N a true polynomial. Trigonometric atoms (sin a, cos a,
// cos(a -+ b), sin(a -+ b)) are divided out of N exactly; what remains is
// factored over the integers when it is small and mapped back to (S, C) with the
// leftover weight (a leftover (1+t^2) is the factor 1 + cos a, zero at a = pi).
// The result is verified: P - K * prod(factor^k) must be identically zero.
#pragma once
#include <ginac/ginac.h>

#include <optional>
#include <utility>
#include <vector>

#include "algebra/trig_form.h"

namespace nhgen {

struct TrigFactorization {
  GiNaC::ex constant = 1;
  std::vector<std::pair<GiNaC::ex, int>> factors;  // sc-form polynomial, multiplicity
  bool verified = false;                           // false: one factor, P itself
};

TrigFactorization factor_sc(const GiNaC::ex& polynomial, const TrigForm& trig);

// Exact division modulo sin^2 + cos^2 = 1: q with p = d * q, if there is one
// (found in half-angle coordinates, verified by the exact zero test).
std::optional<GiNaC::ex> divide_sc(const GiNaC::ex& p, const GiNaC::ex& d, const TrigForm& trig);

}  // namespace nhgen

// The thesis' Method-2 (chain of integrators with estimated remainder terms,
// sections 4.3.4, 4.4.5, 4.4.6, 5.3.3.2, 5.4.2.1, 6.1.5, 6.2.2.1), reproduced
// faithfully; see docs/thesis-methods.md.
#pragma once
#include <ginac/ginac.h>

#include <string>
#include <vector>

#include "synthesis/method.h"

namespace nhgen {

Applicability thesis_chain_applies(const SynthesisInput& in);
ControlLaw thesis_chain(const SynthesisInput& in);

// Pieces shared by both thesis methods.
namespace thesis {

// The thesis' sgn(s), or sat(s / eps) when the spec asks for saturation.
GiNaC::ex switching(const ControllerSpec& c, const GiNaC::ex& s);
// Empty when the switching type is one the thesis laws can use, else why not.
std::string switching_problem(const ControllerSpec& c);
// c_0..c_degree of a monic Hurwitz polynomial: prod (lambda - p_i) from the
// spec's poles (exactly `degree` of them), else `fallback`.
std::vector<GiNaC::numeric> surface_coefficients(const ControllerSpec& c, size_t degree,
                                                 const std::vector<GiNaC::numeric>& fallback);
// Empty when the spec gives no poles or exactly `degree`, else why not.
std::string poles_problem(const ControllerSpec& c, size_t degree);
// Binomial coefficients of (1 + lambda)^degree: the thesis' surfaces.
std::vector<GiNaC::numeric> binomial(size_t degree);
// Substitutes the definitions (in order, each may use earlier ones).
GiNaC::ex flatten(const GiNaC::ex& e, const std::vector<Definition>& defs);
// A certificate's V' - claimed along the true closed loop, evaluated at the
// law's reset from the spec's first initial condition (`values`; empty: no
// initial condition). `why` says what differs from the assumed model. Text for
// Certificate::checks.
std::string true_loop_residual(const Spec& sys, const GiNaC::ex& residual, const GiNaC::exmap& values,
                               const std::string& why);
// Values at reset: the state from the first initial condition, t = 0, the
// common definitions and the internal states' initial values. Empty when the
// spec has no initial condition.
GiNaC::exmap reset_values(const Spec& sys, const std::vector<Definition>& common,
                          const std::vector<LawVariable>& internal);

}  // namespace thesis
}  // namespace nhgen

// The real plant as expressions: x' = f(t, x, u) in the spec's own coordinates
// with the spec's perturbations applied (a perturbation on chained input v_k
// enters as u_eff = u(x, v(x, u) + d e_k); on u_k as u_k + d). This is what
// every simulation integrates, never the nominal or extended model.
#pragma once
#include <ginac/ginac.h>

#include <vector>

#include "spec/spec.h"
#include "transform/chained_form.h"

namespace nhgen {

struct PlantModel {
  std::vector<GiNaC::ex> rhs;          // in state, inputs, t and parameters
  std::vector<GiNaC::ex> nominal_rhs;  // without perturbations
  bool perturbed = false;
};

// `chained` may be null when no perturbation is on a chained input. `scale`,
// when given, multiplies every perturbation (a sweep draws its value).
PlantModel plant_model(const Spec& sys, const ChainedForm* chained, const GiNaC::symbol* scale = nullptr);

// The perturbation expression with chained coordinates z_i replaced by Phi_i(x)
// and a regressor multiplied by its true theta.
GiNaC::ex perturbation_value(const Spec& sys, const ChainedForm* chained, const Perturbation& p);

}  // namespace nhgen

#include "transform/plant_model.h"

#include "spec/spec_error.h"

using namespace GiNaC;

namespace nhgen {

ex perturbation_value(const Spec& sys, const ChainedForm* chained, const Perturbation& p) {
  ex d = p.expr ? *p.expr : ex(0);
  if (p.regressor) d += *p.regressor * (p.theta ? *p.theta : 0.0);
  if (chained) {
    // the spec may use z1..zn; they are the chained coordinates of the state
    exmap zm;
    for (auto it = d.preorder_begin(); it != d.preorder_end(); ++it) {
      if (!is_a<symbol>(*it)) continue;
      for (size_t i = 0; i < chained->state_names.size(); ++i)
        if (ex_to<symbol>(*it).get_name() == chained->state_names[i]) zm[*it] = chained->coordinates[i];
    }
    d = d.subs(zm);
  }
  (void)sys;
  return d;
}

PlantModel plant_model(const Spec& sys, const ChainedForm* chained, const symbol* scale) {
  PlantModel pm;
  const size_t n = sys.n(), m = sys.m();
  std::vector<ex> u_eff(sys.inputs.begin(), sys.inputs.end());
  for (const auto& p : sys.perturbations) {
    ex d = perturbation_value(sys, chained, p);
    if (scale) d *= *scale;
    const int k = std::stoi(p.input.substr(1)) - 1;
    if (p.input[0] == 'u') {
      u_eff[k] += d;
    } else {
      NHGEN_ASSERT(chained, "plant_model: a chained-input perturbation needs the chained form");
      // u(x, v) is affine in v: d on v_k moves u by the k-th column of B^-1
      for (size_t j = 0; j < m; ++j) u_eff[j] += chained->inverse_inputs[j].diff(chained->v[k]) * d;
    }
    pm.perturbed = true;
  }
  for (size_t i = 0; i < n; ++i) {
    ex nominal = sys.has_drift() ? sys.drift[i] : ex(0);
    ex real = nominal;
    for (size_t j = 0; j < m; ++j) {
      nominal += sys.input_fields[j][i] * sys.inputs[j];
      real += sys.input_fields[j][i] * u_eff[j];
    }
    pm.nominal_rhs.push_back(nominal);
    pm.rhs.push_back(real);
  }
  return pm;
}

}  // namespace nhgen

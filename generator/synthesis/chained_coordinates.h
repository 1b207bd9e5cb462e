// The chained coordinates as seen by a control law: symbols z (the full
// chained state, jets included for order p), their definitions z = Phi(x),
// the chained inputs v and the map back to physical inputs u = B(x)^-1 (v - .).
// Built from a ChainedForm (transform/chained_form.h), which is the verified
// transformation as reported (readable expressions, 1-based chain indices);
// here indices are 0-based positions in z.
#pragma once
#include <ginac/ginac.h>

#include <vector>

#include "spec/spec.h"
#include "synthesis/control_law.h"
#include "transform/chained_form.h"

namespace nhgen {

struct ChainedCoordinates {
  int order = 1;
  size_t n = 0;                      // configuration-level chained coordinates
  std::vector<GiNaC::symbol> z;      // n * order symbols: jet k of coordinate i at k*n + i
  std::vector<Definition> definitions;  // z = Phi(x)
  std::vector<GiNaC::symbol> v;      // chained inputs (the ChainedForm's symbols)
  std::vector<GiNaC::ex> v_of_u;     // v(x, u)
  std::vector<GiNaC::ex> u_of_v;     // u(x, v)
  std::vector<std::vector<int>> chains;  // 0-based coordinate indices, head first
  std::vector<int> actuated;         // 0-based coordinate driven by v_k (index 0: the generator)
  std::string origin_note;           // how the chained origin relates to the state's origin, if it differs
  // Re-centred at a target: the absolute rounding floor of the coordinates near
  // it (a few ulps of the largest |x*_i|, |Phi_i(x*)|): z~ = Phi(x) - shift
  // cancels there, so z~ is known only to this much, not relative to its size as
  // at the origin (0: not re-centred).
  double offset_floor = 0;

  const GiNaC::symbol& jet(size_t i, int k) const { return z[k * n + i]; }
  // Physical inputs for the given chained inputs (v substituted into u(x, v)).
  std::vector<GiNaC::ex> physical_inputs(const std::vector<GiNaC::ex>& v_values) const;
  // Chained dynamics: d/dt of every z symbol for chained inputs v_values.
  std::vector<GiNaC::ex> canonical_rates(const std::vector<GiNaC::ex>& v_values) const;
  // The chains' terms of the homogeneous norm, with chained weights (head 1,
  // i-th follower i + 1): |c_j1|, |c_j2|^(1/2), ... (first order).
  std::vector<GiNaC::ex> homogeneous_terms() const;
  // Rewrites an expression in z symbols into the state (substitutes Phi).
  GiNaC::ex in_state(const GiNaC::ex& e) const;
};

ChainedCoordinates chained_coordinates(const Spec& sys, const ChainedForm& cf);
// The frame of an existing law: the same z symbols as the law's definitions
// (so that wrappers such as ISM can add expressions in them).
ChainedCoordinates chained_coordinates(const Spec& sys, const ChainedForm& cf, const ControlLaw& law);

}  // namespace nhgen

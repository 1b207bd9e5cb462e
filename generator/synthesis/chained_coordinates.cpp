#include "synthesis/chained_coordinates.h"

#include <fmt/format.h>

#include <algorithm>
#include <cfloat>
#include <cmath>

#include "algebra/expr_printer.h"
#include "spec/spec_error.h"

using namespace GiNaC;

namespace nhgen {

void recentre_at_target(const Spec& sys, const ChainedForm& cf, ChainedCoordinates& f);

ChainedCoordinates chained_coordinates(const Spec& sys, const ChainedForm& cf) {
  NHGEN_ASSERT(cf.verified, "chained_coordinates: the chained form is not verified");
  ChainedCoordinates f;
  f.order = cf.order;
  f.n = cf.coordinates.size() / cf.order;
  // The target is the origin of the spec's state. A constant shift of the
  // generator z1 keeps the chained form (z1 never multiplies an input), so z1
  // is measured from its value there; any other coordinate must vanish there.
  exmap origin = sys.parameter_values();
  for (const auto& x : sys.state) origin[x] = 0;
  for (size_t i = 0; i < cf.coordinates.size(); ++i) {
    f.z.emplace_back(cf.state_names[i]);
    ex value = cf.coordinates[i];
    ex at0 = evalf(value.subs(origin));
    const bool finite = is_a<numeric>(at0) && ex_to<numeric>(at0).is_real();
    if (i == 0 && finite && !at0.is_zero()) {
      exmap zero;
      for (const auto& x : sys.state) zero[x] = 0;
      const ex shift = value.subs(zero);
      value = value - shift;  // exact, parameters kept symbolic
      f.origin_note = fmt::format("z1 is measured from its value {} at the origin of the state", to_spec_string(shift));
    } else if (i > 0 && finite && !at0.is_zero()) {
      f.origin_note = fmt::format("the chained origin is not the origin of the state ({} = {:.6g} there): the law "
                                  "stabilizes the point where all chained coordinates vanish",
                                  cf.state_names[i], ex_to<numeric>(at0).to_double());
    }
    f.definitions.push_back({f.z.back(), value, "chained coordinate"});
  }
  f.v = cf.v;
  f.v_of_u = cf.inputs;
  f.u_of_v = cf.inverse_inputs;
  f.actuated.push_back(0);
  for (const auto& chain : cf.chains) {
    std::vector<int> c;
    for (int i : chain) c.push_back(i - 1);
    f.chains.push_back(c);
    f.actuated.push_back(c.front());
  }
  NHGEN_ASSERT(f.actuated.size() == sys.m(), "chained_coordinates: one head per input");
  // order p and the power form: refused at the target (synthesis/method.cpp)
  if (sys.has_target() && cf.order == 1 && cf.method.find("power") == std::string::npos) recentre_at_target(sys, cf, f);
  return f;
}

// A target x* of a first-order chained form: the chained form is invariant
// under the translations of its nilpotent group, so with z* = Phi(x*) and
// s = z1 - z1*, the coordinates
//   z~1 = s,   z~_{c_l} = z_{c_l} - sum_{j=0..l} z*_{c_(l-j)} s^j / j!
// along each chain c = (c_0 head, c_1, ...) satisfy the same chained form
// (z~_{c_0}' = v_k, z~_{c_l}' = z~_{c_(l-1)} v1: differentiate, the sum loses
// its j = 0 term and shifts by one) and all vanish exactly at x*. The chained
// inputs, and so u(x, v), are unchanged: the law steers z~ to 0, x to x*.
void recentre_at_target(const Spec& sys, const ChainedForm& cf, ChainedCoordinates& f) {
  NHGEN_ASSERT(cf.order == 1, "recentre_at_target: first order only");
  exmap at = sys.parameter_values();
  for (size_t i = 0; i < sys.n(); ++i) at[sys.state[i]] = sys.simulation->target[i];
  std::vector<ex> raw, star;
  for (size_t i = 0; i < cf.coordinates.size(); ++i) {
    raw.push_back(cf.coordinates[i]);
    star.push_back(cf.coordinates[i].subs(at));
  }
  const ex s = raw[0] - star[0];
  f.definitions[0].value = s;
  for (const auto& c : f.chains)
    for (size_t l = 0; l < c.size(); ++l) {
      ex shift = 0;
      for (size_t j = 0; j <= l; ++j) shift += star[c[l - j]] * pow(s, j) / factorial(j);
      f.definitions[c[l]].value = raw[c[l]] - shift;
    }
  double scale = 1;
  for (const ex& e : sys.simulation->target) scale = std::max(scale, std::fabs(ex_to<numeric>(evalf(e)).to_double()));
  for (const ex& e : star) {
    const ex v = evalf(e);
    if (is_a<numeric>(v)) scale = std::max(scale, std::fabs(ex_to<numeric>(v).to_double()));
  }
  f.offset_floor = 4 * DBL_EPSILON * scale;
  f.origin_note = "re-centred at simulation.target: the chained coordinates are the group translation of Phi(x) "
                  "that vanishes at the target (z~ = 0 exactly at x*)";
}

ChainedCoordinates chained_coordinates(const Spec& sys, const ChainedForm& cf, const ControlLaw& law) {
  ChainedCoordinates f = chained_coordinates(sys, cf);
  for (size_t i = 0; i < f.z.size(); ++i) {
    bool found = false;
    for (const auto& d : law.common)
      if (d.symbol.get_name() == f.z[i].get_name()) {
        f.z[i] = d.symbol;
        f.definitions[i].symbol = d.symbol;
        found = true;
      }
    NHGEN_ASSERT(found, "chained_coordinates: the law does not define " + f.z[i].get_name());
  }
  return f;
}

std::vector<ex> ChainedCoordinates::physical_inputs(const std::vector<ex>& v_values) const {
  exmap m;
  for (size_t r = 0; r < v.size(); ++r) m[v[r]] = v_values[r];
  std::vector<ex> u;
  for (const ex& e : u_of_v) u.push_back(e.subs(m));
  return u;
}

std::vector<ex> ChainedCoordinates::canonical_rates(const std::vector<ex>& v_values) const {
  std::vector<ex> rates(z.size());
  for (size_t i = 0; i < n; ++i)
    for (int k = 0; k + 1 < order; ++k) rates[k * n + i] = jet(i, k + 1);
  std::vector<ex> last(n);
  for (size_t r = 0; r < actuated.size(); ++r) last[actuated[r]] = v_values[r];
  for (const auto& chain : chains)
    for (size_t j = 1; j < chain.size(); ++j) last[chain[j]] = jet(chain[j - 1], 0) * v_values[0];
  for (size_t i = 0; i < n; ++i) rates[(order - 1) * n + i] = last[i];
  return rates;
}

std::vector<ex> ChainedCoordinates::homogeneous_terms() const {
  std::vector<ex> terms;
  for (const auto& chain : chains)
    for (size_t i = 0; i < chain.size(); ++i)
      terms.push_back(i == 0 ? abs(jet(chain[i], 0)) : pow(abs(jet(chain[i], 0)), numeric(1, i + 1)));
  return terms;
}

ex ChainedCoordinates::in_state(const ex& e) const {
  exmap m;
  for (const auto& d : definitions) m[d.symbol] = d.value;
  return e.subs(m);
}

}  // namespace nhgen

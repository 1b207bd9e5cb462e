#include "synthesis/chained_frame.h"

#include "spec/spec_error.h"

using namespace GiNaC;

namespace nhgen {

ChainedFrame chained_frame(const System& sys, const ChainedForm& cf) {
  NHGEN_ASSERT(cf.verified, "chained_frame: the chained form is not verified");
  ChainedFrame f;
  f.order = cf.order;
  f.n = cf.coordinates.size() / cf.order;
  for (size_t i = 0; i < cf.coordinates.size(); ++i) {
    f.z.emplace_back(cf.state_names[i]);
    f.definitions.push_back({f.z.back(), cf.coordinates[i], "chained coordinate"});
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
  NHGEN_ASSERT(f.actuated.size() == sys.m(), "chained_frame: one head per input");
  return f;
}

ChainedFrame chained_frame(const System& sys, const ChainedForm& cf, const ControlLaw& law) {
  ChainedFrame f = chained_frame(sys, cf);
  for (size_t i = 0; i < f.z.size(); ++i) {
    bool found = false;
    for (const auto& d : law.common)
      if (d.symbol.get_name() == f.z[i].get_name()) {
        f.z[i] = d.symbol;
        f.definitions[i].symbol = d.symbol;
        found = true;
      }
    NHGEN_ASSERT(found, "chained_frame: the law does not define " + f.z[i].get_name());
  }
  return f;
}

std::vector<ex> ChainedFrame::physical_inputs(const std::vector<ex>& v_values) const {
  exmap m;
  for (size_t r = 0; r < v.size(); ++r) m[v[r]] = v_values[r];
  std::vector<ex> u;
  for (const ex& e : u_of_v) u.push_back(e.subs(m));
  return u;
}

std::vector<ex> ChainedFrame::canonical_rates(const std::vector<ex>& v_values) const {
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

ex ChainedFrame::in_state(const ex& e) const {
  exmap m;
  for (const auto& d : definitions) m[d.symbol] = d.value;
  return e.subs(m);
}

}  // namespace nhgen

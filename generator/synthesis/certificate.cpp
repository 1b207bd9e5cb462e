#include "synthesis/certificate.h"

#include "algebra/structural_order.h"

#include <map>

#include "algebra/nonsmooth.h"

using namespace GiNaC;

namespace nhgen {

namespace {

bool is_nonsmooth(const ex& e) {
  if (!is_a<function>(e)) return false;
  const std::string name = ex_to<function>(e).get_name();
  return name == "sgn" || name == "sat" || name == "abs" || name == "csgn" || name == "max2" || name == "min2";
}

struct Freezer : public map_function {
  StructuralMap<symbol> frozen;
  ex operator()(const ex& e) override {
    if (is_nonsmooth(e)) {
      auto it = frozen.find(e);
      if (it != frozen.end()) return it->second;
      symbol s("nonsmooth" + std::to_string(frozen.size()));
      frozen.emplace(e, s);
      return s;
    }
    return e.map(*this);
  }
};

}  // namespace

ex freeze_nonsmooth(const ex& e) {
  Freezer f;
  return f(e);
}

ZeroTest identically_zero(const ex& e) {
  TrigForm trig;
  ex frozen = freeze_nonsmooth(e);
  trig.declare_angles({frozen});
  return trig.is_zero(trig.canonical(trig.to_sc(frozen)));
}

Certificate lyapunov_certificate(const std::string& name, const ex& V, const std::vector<symbol>& vars,
                                 const std::vector<ex>& rates, const ex& claimed, const std::string& dynamics,
                                 const std::string& scope) {
  Certificate c;
  c.name = name;
  c.V = V;
  ex vdot = 0;
  for (size_t i = 0; i < vars.size(); ++i) vdot += V.diff(vars[i]) * rates[i];
  c.V_dot = vdot;
  c.claimed = claimed;
  c.dynamics = dynamics;
  c.scope = scope;
  ZeroTest z = identically_zero(vdot - claimed);
  c.exact = z.exact;
  c.residual = z.zero ? ex(0) : normal(vdot - claimed);
  c.status = z.zero ? "verified" : "residual";
  return c;
}

}  // namespace nhgen

#include "algebra/nonsmooth.h"

#include <algorithm>

using namespace GiNaC;

namespace nhgen {

double sgn_value(double x) { return x > 0 ? 1.0 : (x < 0 ? -1.0 : 0.0); }
double sat_value(double x) { return std::clamp(x, -1.0, 1.0); }

namespace {

bool real_numeric(const ex& x) { return is_a<numeric>(x) && ex_to<numeric>(x).is_real(); }

ex sgn_eval(const ex& x) {
  if (real_numeric(x)) return numeric(ex_to<numeric>(x).csgn());
  return sgn(x).hold();
}
ex sgn_evalf(const ex& x) { return sgn_eval(x.evalf()); }
ex sgn_deriv(const ex&, unsigned) { return 0; }  // almost everywhere

ex sat_eval(const ex& x) {
  if (real_numeric(x)) {
    const numeric& v = ex_to<numeric>(x);
    if (v > 1) return 1;
    if (v < -1) return -1;
    return v;
  }
  return sat(x).hold();
}
ex sat_evalf(const ex& x) { return sat_eval(x.evalf()); }

ex max2_eval(const ex& a, const ex& b) {
  if (real_numeric(a) && real_numeric(b)) return ex_to<numeric>(a) >= ex_to<numeric>(b) ? a : b;
  return max2(a, b).hold();
}
ex max2_evalf(const ex& a, const ex& b) { return max2_eval(a.evalf(), b.evalf()); }
ex min2_eval(const ex& a, const ex& b) {
  if (real_numeric(a) && real_numeric(b)) return ex_to<numeric>(a) <= ex_to<numeric>(b) ? a : b;
  return min2(a, b).hold();
}
ex min2_evalf(const ex& a, const ex& b) { return min2_eval(a.evalf(), b.evalf()); }

}  // namespace

REGISTER_FUNCTION(sgn, eval_func(sgn_eval).evalf_func(sgn_evalf).derivative_func(sgn_deriv))
REGISTER_FUNCTION(sat, eval_func(sat_eval).evalf_func(sat_evalf))
REGISTER_FUNCTION(max2, eval_func(max2_eval).evalf_func(max2_evalf))
REGISTER_FUNCTION(min2, eval_func(min2_eval).evalf_func(min2_evalf))

}  // namespace nhgen

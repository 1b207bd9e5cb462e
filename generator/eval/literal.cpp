#include "eval/literal.h"

namespace nhgen {
using namespace GiNaC;

namespace {
bool exact_in_double(const numeric& n) { return abs(n) < numeric(2).power(53); }
bool dyadic(const numeric& v) {
  const numeric q = v.denom();
  return numeric(2).power(q.int_length() - 1).is_equal(q);
}
}  // namespace

bool is_small_fraction(const numeric& v) {
  const numeric a = abs(v);
  return a.is_rational() && !a.is_integer() && !dyadic(a) && exact_in_double(a.numer()) && exact_in_double(a.denom());
}

double literal_double(const numeric& v) {
  if (!is_small_fraction(v)) return v.to_double();
  const double q = v.denom().to_double(), p = abs(v.numer()).to_double();
  return v.is_negative() ? -(p / q) : p / q;
}

}  // namespace nhgen

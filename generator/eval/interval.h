// Interval arithmetic over GiNaC expressions, and a branch-and-bound search that
// decides whether a continuous function has a zero in a box.
//
// Every operation rounds outward (one ulp), so an interval that excludes 0 is a
// proof that the function has no zero on that box. Infinite bounds are allowed
// (unbounded states); x^2 over (-inf, inf) is [0, inf).
#pragma once
#include <ginac/ginac.h>

#include <string>
#include <vector>

namespace nhgen {

struct Interval1 {
  double lo, hi;
  bool contains_zero() const { return lo <= 0 && hi >= 0; }
};

// The functions' bounds, rounded outward (operations.h's table names them).
Interval1 interval_sin(Interval1 a);
Interval1 interval_cos(Interval1 a);
Interval1 interval_tan(Interval1 a);
Interval1 interval_exp(Interval1 a);
Interval1 interval_atan(Interval1 a);
Interval1 interval_sinh(Interval1 a);
Interval1 interval_tanh(Interval1 a);
Interval1 interval_cosh(Interval1 a);
Interval1 interval_abs(Interval1 a);

// Throws std::invalid_argument on a construct it cannot bound.
Interval1 eval_interval(const GiNaC::ex& e, const std::vector<GiNaC::symbol>& vars,
                        const std::vector<Interval1>& box);

enum class ZeroVerdict { kNoZero, kHasZero, kUnknown };

struct ZeroSearch {
  ZeroVerdict verdict = ZeroVerdict::kUnknown;
  std::vector<double> witness;  // a point where the function changes sign / is 0
  int boxes = 0;                // interval evaluations spent
  std::string evidence;         // one line for reports
};

// Whether f (continuous on the box) has a zero in it. Open ends are shrunk by
// 1e-9 of the width (the domain is an open box: zeros on its faces do not count).
ZeroSearch find_zero(const GiNaC::ex& f, const std::vector<GiNaC::symbol>& vars,
                     std::vector<Interval1> box, int budget = 20000, unsigned seed = 1);

}  // namespace nhgen

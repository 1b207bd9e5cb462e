#include "eval/interval.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>
#include <unordered_map>
#include <utility>

#include "algebra/structural_order.h"
#include "eval/compiled_expr.h"
#include "eval/operations.h"

namespace nhgen {
using namespace GiNaC;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

Interval1 widen(double lo, double hi) {
  if (std::isnan(lo) || std::isnan(hi)) return {-kInf, kInf};
  return {std::nextafter(lo, -kInf), std::nextafter(hi, kInf)};
}
Interval1 entire() { return {-kInf, kInf}; }

double mul0(double a, double b) {  // 0 * inf = 0 for interval bounds
  if (a == 0 || b == 0) return 0;
  return a * b;
}

Interval1 imul(Interval1 a, Interval1 b) {
  double p[4] = {mul0(a.lo, b.lo), mul0(a.lo, b.hi), mul0(a.hi, b.lo), mul0(a.hi, b.hi)};
  return widen(*std::min_element(p, p + 4), *std::max_element(p, p + 4));
}

Interval1 iinv(Interval1 a) {
  if (a.contains_zero()) return entire();
  return widen(1 / a.hi, 1 / a.lo);
}

Interval1 ipow(Interval1 a, long k) {
  if (k == 0) return {1, 1};
  if (k < 0) return iinv(ipow(a, -k));
  double l = std::pow(a.lo, static_cast<double>(k)), h = std::pow(a.hi, static_cast<double>(k));
  if (k % 2 == 1) return widen(l, h);
  if (a.contains_zero()) return widen(0, std::max(l, h));
  return widen(std::min(l, h), std::max(l, h));
}

// sin over [lo, hi]: endpoints plus any interior extremum.
Interval1 isin(Interval1 a) {
  if (!std::isfinite(a.lo) || !std::isfinite(a.hi) || a.hi - a.lo >= 2 * M_PI) return {-1, 1};
  double l = std::sin(a.lo), h = std::sin(a.hi);
  double lo = std::min(l, h), hi = std::max(l, h);
  // maxima at pi/2 + 2k pi, minima at -pi/2 + 2k pi
  double kmax = std::ceil((a.lo - M_PI / 2) / (2 * M_PI));
  if (M_PI / 2 + 2 * M_PI * kmax <= a.hi) hi = 1;
  double kmin = std::ceil((a.lo + M_PI / 2) / (2 * M_PI));
  if (-M_PI / 2 + 2 * M_PI * kmin <= a.hi) lo = -1;
  Interval1 r = widen(lo, hi);
  return {std::max(r.lo, -1.0), std::min(r.hi, 1.0)};
}

// cos over [lo, hi] the same way, from cos at the endpoints (not sin(x + pi/2):
// rounding x + pi/2 moves cos near its zeros by up to an ulp of pi, far more
// than the one-ulp widening of a value near 0; tests/numeric_test.cpp).
Interval1 icos(Interval1 a) {
  if (!std::isfinite(a.lo) || !std::isfinite(a.hi) || a.hi - a.lo >= 2 * M_PI) return {-1, 1};
  double l = std::cos(a.lo), h = std::cos(a.hi);
  double lo = std::min(l, h), hi = std::max(l, h);
  // maxima at 2k pi, minima at pi + 2k pi
  double kmax = std::ceil(a.lo / (2 * M_PI));
  if (2 * M_PI * kmax <= a.hi) hi = 1;
  double kmin = std::ceil((a.lo - M_PI) / (2 * M_PI));
  if (M_PI + 2 * M_PI * kmin <= a.hi) lo = -1;
  Interval1 r = widen(lo, hi);
  return {std::max(r.lo, -1.0), std::min(r.hi, 1.0)};
}

Interval1 monotone(Interval1 a, double (*f)(double)) { return widen(f(a.lo), f(a.hi)); }

// Sums' and products' operands in the order of their canonical keys (the same
// rounding in every run), sorted once per search.
struct OperandCache {
  CanonicalKeys keys;
  std::unordered_map<ex, exvector, std::hash<ex>, ex_is_equal> sorted;
};

const exvector& ordered_operands(const ex& e, OperandCache& cache) {
  auto it = cache.sorted.find(e);
  if (it == cache.sorted.end()) it = cache.sorted.emplace(e, cache.keys.sorted_operands(e)).first;
  return it->second;
}

Interval1 eval(const ex& e, const std::vector<symbol>& vars, const std::vector<Interval1>& box, OperandCache& cache) {
  if (is_a<numeric>(e)) {
    double v = ex_to<numeric>(e).to_double();
    return widen(v, v);
  }
  if (is_a<constant>(e)) {
    double v = ex_to<numeric>(evalf(e)).to_double();
    return widen(v, v);
  }
  if (is_a<symbol>(e)) {
    for (size_t i = 0; i < vars.size(); ++i)
      if (vars[i] == e) return box[i];
    throw std::invalid_argument("interval: free symbol");
  }
  if (is_a<add>(e)) {
    Interval1 r{0, 0};
    for (const ex& op : ordered_operands(e, cache)) {
      Interval1 t = eval(op, vars, box, cache);
      r = widen(r.lo + t.lo, r.hi + t.hi);
    }
    return r;
  }
  if (is_a<mul>(e)) {
    Interval1 r{1, 1};
    for (const ex& op : ordered_operands(e, cache)) r = imul(r, eval(op, vars, box, cache));
    return r;
  }
  if (is_a<power>(e)) {
    Interval1 b = eval(e.op(0), vars, box, cache);
    const ex& x = e.op(1);
    if (is_a<numeric>(x) && ex_to<numeric>(x).is_integer()) return ipow(b, ex_to<numeric>(x).to_long());
    if (x.is_equal(numeric(1, 2))) {
      if (b.hi < 0) throw std::invalid_argument("interval: sqrt of a negative interval");
      return widen(std::sqrt(std::max(b.lo, 0.0)), std::sqrt(b.hi));
    }
    throw std::invalid_argument("interval: non-integer power");
  }
  if (is_a<function>(e)) {
    const Operation* op = function_operation(ex_to<function>(e));
    if (!op || !op->interval || op->arity != 1)
      throw std::invalid_argument("interval: unsupported function " + ex_to<function>(e).get_name());
    return op->interval(eval(e.op(0), vars, box, cache));
  }
  throw std::invalid_argument("interval: unsupported expression");
}

}  // namespace

Interval1 interval_sin(Interval1 a) { return isin(a); }
Interval1 interval_cos(Interval1 a) { return icos(a); }
Interval1 interval_tan(Interval1 a) {
  if (!std::isfinite(a.lo) || !std::isfinite(a.hi)) return entire();
  double k = std::ceil((a.lo - M_PI / 2) / M_PI);
  if (M_PI / 2 + M_PI * k <= a.hi) return entire();
  return monotone(a, [](double v) { return std::tan(v); });
}
Interval1 interval_exp(Interval1 a) { return monotone(a, [](double v) { return std::exp(v); }); }
Interval1 interval_atan(Interval1 a) { return monotone(a, [](double v) { return std::atan(v); }); }
Interval1 interval_sinh(Interval1 a) { return monotone(a, [](double v) { return std::sinh(v); }); }
Interval1 interval_tanh(Interval1 a) { return monotone(a, [](double v) { return std::tanh(v); }); }
Interval1 interval_abs(Interval1 a) {
  if (a.contains_zero()) return widen(0, std::max(-a.lo, a.hi));
  return widen(std::min(std::fabs(a.lo), std::fabs(a.hi)), std::max(std::fabs(a.lo), std::fabs(a.hi)));
}
Interval1 interval_cosh(Interval1 a) {
  double h = std::max(std::cosh(a.lo), std::cosh(a.hi));
  return widen(a.contains_zero() ? 1 : std::min(std::cosh(a.lo), std::cosh(a.hi)), h);
}

Interval1 eval_interval(const ex& e, const std::vector<symbol>& vars, const std::vector<Interval1>& box) {
  OperandCache cache;
  return eval(e, vars, box, cache);
}

namespace {

// The zero search's state: the compiled factor, the last positive and negative
// points seen, and the answer once a point settles it.
class ZeroFinder {
 public:
  ZeroFinder(const ex& f, const std::vector<symbol>& vars, ZeroSearch& out) : fn_({f}, vars), out_(out) {}

  // True when p settles the search: the factor vanishes there, or p completes
  // a sign change, which bisection then narrows to a witness.
  bool settles(const std::vector<double>& p) {
    const double v = value(p);
    if (std::isnan(v)) return false;
    if (v == 0) {
      out_.verdict = ZeroVerdict::kHasZero;
      out_.witness = p;
      out_.evidence = "the factor vanishes at a sample point in the domain";
      return true;
    }
    (v > 0 ? pos_ : neg_) = p;
    if (pos_.empty() || neg_.empty()) return false;
    bisect();
    return true;
  }

 private:
  double value(const std::vector<double>& p) {
    double v;
    fn_.eval(p.data(), &v);
    return v;
  }

  // sign change between a positive and a negative point: bisect the segment
  void bisect() {
    std::vector<double> a = pos_, b = neg_, m(a.size());
    for (int it = 0; it < 200; ++it) {
      for (size_t i = 0; i < a.size(); ++i) m[i] = 0.5 * (a[i] + b[i]);
      const double v = value(m);
      if (std::isnan(v) || v == 0) break;
      (v > 0 ? a : b) = m;
    }
    out_.verdict = ZeroVerdict::kHasZero;
    out_.witness = m;
    out_.evidence = "the factor changes sign in the domain (witness found by bisection)";
  }

  CompiledExprs fn_;
  ZeroSearch& out_;
  std::vector<double> pos_, neg_;
};

// Cheap random sampling (unbounded states are sampled in [-10, 10], or 20 wide
// beside a finite end); true when a sample settles the search.
bool sample_for_zero(ZeroFinder& finder, const std::vector<Interval1>& box, unsigned seed) {
  std::mt19937 rng(seed);
  std::vector<double> p(box.size());
  for (int s = 0; s < 2000; ++s) {
    for (size_t i = 0; i < box.size(); ++i) {
      double lo = std::isfinite(box[i].lo) ? box[i].lo : -10, hi = std::isfinite(box[i].hi) ? box[i].hi : 10;
      if (!std::isfinite(box[i].lo) && std::isfinite(box[i].hi)) lo = box[i].hi - 20;
      if (std::isfinite(box[i].lo) && !std::isfinite(box[i].hi)) hi = box[i].lo + 20;
      p[i] = std::uniform_real_distribution<double>(lo, hi)(rng);
    }
    if (finder.settles(p)) return true;
  }
  return false;
}

// The widest dimension of b (an infinite one counts as widest) and its width.
std::pair<size_t, double> widest_dimension(const std::vector<Interval1>& b) {
  size_t split = 0;
  double widest = -1;
  for (size_t i = 0; i < b.size(); ++i) {
    double w = b[i].hi - b[i].lo;
    if (!std::isfinite(w)) w = std::numeric_limits<double>::max();
    if (w > widest) {
      widest = w;
      split = i;
    }
  }
  return {split, widest};
}

// Where to cut an interval: its midpoint, or a finite point of a half-line.
double split_point(const Interval1& iv) {
  if (!std::isfinite(iv.lo) && !std::isfinite(iv.hi)) return 0;
  if (!std::isfinite(iv.hi)) return iv.lo + std::max(1.0, 2 * std::fabs(iv.lo));
  if (!std::isfinite(iv.lo)) return iv.hi - std::max(1.0, 2 * std::fabs(iv.hi));
  return 0.5 * (iv.lo + iv.hi);
}

// A finite point of box b, at the cut `mid` in dimension `split`.
std::vector<double> box_point(const std::vector<Interval1>& b, size_t split, double mid) {
  std::vector<double> c(b.size());
  for (size_t i = 0; i < b.size(); ++i)
    c[i] = i == split ? mid
                      : (std::isfinite(b[i].lo) && std::isfinite(b[i].hi) ? 0.5 * (b[i].lo + b[i].hi)
                                                                             : (std::isfinite(b[i].lo) ? b[i].lo + 1 : (std::isfinite(b[i].hi) ? b[i].hi - 1 : 0)));
  return c;
}

}  // namespace

ZeroSearch find_zero(const ex& f, const std::vector<symbol>& vars, std::vector<Interval1> box, int budget,
                     unsigned seed) {
  ZeroSearch out;
  for (auto& iv : box) {
    double w = iv.hi - iv.lo;
    if (std::isfinite(w)) {
      iv.lo += 1e-9 * w;
      iv.hi -= 1e-9 * w;
    }
  }
  ZeroFinder finder(f, vars, out);
  if (sample_for_zero(finder, box, seed)) return out;
  // branch and bound: prove there is no zero, box by box
  std::vector<std::vector<Interval1>> stack{box};
  OperandCache cache;
  bool touching = false;  // a box too small to split still reaches 0
  while (!stack.empty()) {
    if (out.boxes >= budget) {
      out.verdict = ZeroVerdict::kUnknown;
      out.evidence = fmt::format("undecided after {} interval boxes and 2000 samples (no sign change seen)", out.boxes);
      return out;
    }
    std::vector<Interval1> b = stack.back();
    stack.pop_back();
    ++out.boxes;
    Interval1 r;
    try {
      r = eval(f, vars, b, cache);
    } catch (const std::invalid_argument& e) {
      out.verdict = ZeroVerdict::kUnknown;
      out.evidence = std::string("interval arithmetic cannot bound the factor: ") + e.what();
      return out;
    }
    if (!r.contains_zero()) continue;
    const auto [split, widest] = widest_dimension(b);
    const double mid = split_point(b[split]);
    if (finder.settles(box_point(b, split, mid))) return out;
    if (widest < 1e-12) {
      touching = true;
      continue;
    }
    std::vector<Interval1> left = b, right = b;
    left[split].hi = mid;
    right[split].lo = mid;
    stack.push_back(left);
    stack.push_back(right);
  }
  if (touching) {
    out.verdict = ZeroVerdict::kUnknown;
    out.evidence = "the factor reaches 0 to within interval precision but no sign change was found";
    return out;
  }
  out.verdict = ZeroVerdict::kNoZero;
  out.evidence = fmt::format("no zero in the domain: interval arithmetic excludes 0 on {} boxes covering it", out.boxes);
  return out;
}

}  // namespace nhgen

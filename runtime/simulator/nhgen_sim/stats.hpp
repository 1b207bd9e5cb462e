// nhgen simulator: the statistics a sweep reports (Wilson interval, mergeable statistics).
// SPDX-License-Identifier: MIT
// Copyright (c) 2026 the nhgen authors. MIT licence: free to use, copy, modify and
// distribute, provided this notice is kept; no warranty. Full text: runtime/LICENSE.
#pragma once
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "nhgen_sim/exact_sum.hpp"
#include "nhgen_sim/quantile_sketch.hpp"

namespace nhgen {

struct ProportionInterval {
  double lo = 0, hi = 1;
};

/// z of the two-sided 95% normal quantile, Phi^-1(0.975).
inline constexpr double z95 = 1.959963984540054;

/// Wilson score interval for a binomial proportion with s successes in n trials:
///   p = s / n,  centre = (p + z^2 / 2n) / (1 + z^2 / n),
///   half  = z / (1 + z^2 / n) * sqrt(p (1 - p) / n + z^2 / 4n^2).
/// Why Wilson and not p +- z sqrt(p(1-p)/n): it stays inside [0, 1] and does not
/// collapse to a zero-width interval at s = 0 or s = n (the usual case for a good
/// controller). n = 0 gives [0, 1].
inline ProportionInterval wilson_interval(long long s, long long n, double z = z95) {
  if (n <= 0) return {0.0, 1.0};
  const double nn = static_cast<double>(n), p = static_cast<double>(s) / nn, z2 = z * z;
  const double denom = 1 + z2 / nn;
  const double centre = (p + z2 / (2 * nn)) / denom;
  const double half = z / denom * std::sqrt(p * (1 - p) / nn + z2 / (4 * nn * nn));
  // at s = 0 and s = n the bounds are exactly 0 and 1 (rounding would miss by an ulp)
  return {s <= 0 ? 0.0 : std::max(0.0, centre - half), s >= n ? 1.0 : std::min(1.0, centre + half)};
}

/// Statistics of a sample (all NaN when it is empty). min, max, count and
/// mean are exact (the mean is the exactly rounded sum over the count); the
/// median and p95 are the values of rank floor(q (count - 1)), within
/// QuantileSketch::relative_accuracy (0.1 %): the lower middle value for an
/// even count.
struct Stat {
  long long count = 0;
  double min = std::numeric_limits<double>::quiet_NaN();
  double median = std::numeric_limits<double>::quiet_NaN();
  double mean = std::numeric_limits<double>::quiet_NaN();
  double p95 = std::numeric_limits<double>::quiet_NaN();
  double max = std::numeric_limits<double>::quiet_NaN();
};

/// A Stat built from values as they come, in memory independent of their
/// number, mergeable with another in any grouping to the same bits.
class StatAccumulator {
 public:
  void add(double x) {
    ++count_;
    min_ = std::fmin(min_, x);
    max_ = std::fmax(max_, x);
    sum_.add(x);
    sketch_.add(x);
  }
  void merge(const StatAccumulator& o) {
    count_ += o.count_;
    min_ = std::fmin(min_, o.min_);
    max_ = std::fmax(max_, o.max_);
    sum_.merge(o.sum_);
    sketch_.merge(o.sketch_);
  }
  Stat result() const {
    Stat s;
    s.count = count_;
    if (count_ == 0) return s;
    s.min = min_;
    s.max = max_;
    s.mean = sum_.value() / static_cast<double>(count_);
    // the sketch's value clamped to what was seen: exact for a single value
    auto q = [&](double p) { return std::fmin(max_, std::fmax(min_, sketch_.quantile(p))); };
    s.median = q(0.5);
    s.p95 = q(0.95);
    return s;
  }

  // for sending to another process (nhgen_sim/wire.hpp)
  long long count() const noexcept { return count_; }
  double min() const noexcept { return min_; }
  double max() const noexcept { return max_; }
  const ExactSum& sum() const noexcept { return sum_; }
  const QuantileSketch& sketch() const noexcept { return sketch_; }
  static StatAccumulator from_parts(long long count, double min, double max, const ExactSum& sum,
                                    const QuantileSketch& sketch) {
    StatAccumulator a;
    a.count_ = count;
    a.min_ = min;
    a.max_ = max;
    a.sum_ = sum;
    a.sketch_ = sketch;
    return a;
  }

 private:
  long long count_ = 0;
  double min_ = std::numeric_limits<double>::infinity(), max_ = -std::numeric_limits<double>::infinity();
  ExactSum sum_;
  QuantileSketch sketch_;
};

/// The statistics of a whole sample at once.
inline Stat describe(const std::vector<double>& v) {
  StatAccumulator a;
  for (double x : v) a.add(x);
  return a.result();
}

}  // namespace nhgen

// nhgen simulator: the statistics a sweep reports (Wilson interval, order statistics).
// SPDX-License-Identifier: MIT
// Copyright (c) 2026 the nhgen authors. MIT licence: free to use, copy, modify and
// distribute, provided this notice is kept; no warranty. Full text: runtime/LICENSE.
#pragma once
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace nhgen {

struct Interval {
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
inline Interval wilson_interval(long long s, long long n, double z = z95) {
  if (n <= 0) return {0.0, 1.0};
  const double nn = static_cast<double>(n), p = static_cast<double>(s) / nn, z2 = z * z;
  const double denom = 1 + z2 / nn;
  const double centre = (p + z2 / (2 * nn)) / denom;
  const double half = z / denom * std::sqrt(p * (1 - p) / nn + z2 / (4 * nn * nn));
  // at s = 0 and s = n the bounds are exactly 0 and 1 (rounding would miss by an ulp)
  return {s <= 0 ? 0.0 : std::max(0.0, centre - half), s >= n ? 1.0 : std::min(1.0, centre + half)};
}

/// Order statistics of a sample (all NaN when it is empty).
struct Stat {
  long long count = 0;
  double min = std::numeric_limits<double>::quiet_NaN();
  double median = std::numeric_limits<double>::quiet_NaN();
  double mean = std::numeric_limits<double>::quiet_NaN();
  double max = std::numeric_limits<double>::quiet_NaN();
};

/// The median of an even count is the mean of the two middle values.
inline Stat describe(std::vector<double> v) {
  Stat s;
  s.count = static_cast<long long>(v.size());
  if (v.empty()) return s;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  s.min = v.front();
  s.max = v.back();
  s.median = n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
  double sum = 0;
  for (double x : v) sum += x;  // sorted ascending: a little kinder to rounding
  s.mean = sum / static_cast<double>(n);
  return s;
}

}  // namespace nhgen

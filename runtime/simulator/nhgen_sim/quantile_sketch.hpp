// nhgen simulator: a mergeable quantile sketch with a relative-error guarantee.
// SPDX-License-Identifier: MIT
// Copyright (c) 2026 the nhgen authors. MIT licence: free to use, copy, modify and
// distribute, provided this notice is kept; no warranty. Full text: runtime/LICENSE.
#pragma once
#include <cmath>
#include <cstdint>
#include <limits>
#include <map>

namespace nhgen {

/// DDSketch (Masson, Rim, Lee, "DDSketch: a fast and fully-mergeable quantile
/// sketch with relative-error guarantees", VLDB 2019): |x| falls in bucket
/// i = ceil(log_gamma |x|), gamma = (1 + a) / (1 - a), and is represented by
/// 2 gamma^i / (gamma + 1), within a relative error a of every value in the bucket.
/// The buckets are integer counts, so adding in any order and merging in any
/// grouping give the same sketch: a sweep's quantiles do not depend on its
/// layout over threads and ranks, and no rank keeps its samples. Memory grows
/// with log(max/min) / a, not with the count. Non-finite values are not added.
class QuantileSketch {
 public:
  static constexpr double relative_accuracy = 1e-3;

  void add(double x) {
    if (!std::isfinite(x)) return;
    ++count_;
    if (std::fabs(x) < min_magnitude) {
      ++zeros_;
      return;
    }
    ++(x > 0 ? positive_ : negative_)[bucket(std::fabs(x))];
  }
  void merge(const QuantileSketch& o) {
    count_ += o.count_;
    zeros_ += o.zeros_;
    for (const auto& [k, c] : o.positive_) positive_[k] += c;
    for (const auto& [k, c] : o.negative_) negative_[k] += c;
  }
  long long count() const noexcept { return count_; }

  /// The value of rank floor(q (count - 1)) in ascending order (q in [0, 1]),
  /// within relative_accuracy; NaN when empty.
  double quantile(double q) const {
    if (count_ == 0) return std::numeric_limits<double>::quiet_NaN();
    const long long rank = static_cast<long long>(std::floor(q * static_cast<double>(count_ - 1)));
    long long seen = 0;
    for (auto it = negative_.rbegin(); it != negative_.rend(); ++it)  // most negative first
      if ((seen += it->second) > rank) return -value(it->first);
    if ((seen += zeros_) > rank) return 0.0;
    for (const auto& [k, c] : positive_)
      if ((seen += c) > rank) return value(k);
    return value(positive_.rbegin()->first);  // not reached
  }

  /// The buckets, for sending to another process.
  const std::map<int, long long>& positive() const noexcept { return positive_; }
  const std::map<int, long long>& negative() const noexcept { return negative_; }
  long long zeros() const noexcept { return zeros_; }
  void add_bucket(bool positive, int key, long long count) {
    (positive ? positive_ : negative_)[key] += count;
    count_ += count;
  }
  void add_zeros(long long count) {
    zeros_ += count;
    count_ += count;
  }

 private:
  static constexpr double min_magnitude = 1e-300;  // smaller magnitudes count as 0
  long long count_ = 0, zeros_ = 0;
  std::map<int, long long> positive_, negative_;

  static double gamma() noexcept { return (1 + relative_accuracy) / (1 - relative_accuracy); }
  static int bucket(double m) noexcept { return static_cast<int>(std::ceil(std::log(m) / std::log(gamma()))); }
  static double value(int k) noexcept { return 2 * std::pow(gamma(), k) / (gamma() + 1); }
};

}  // namespace nhgen

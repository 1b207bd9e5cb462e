// nhgen simulator: an exact sum of doubles, the same whatever order they come in.
// SPDX-License-Identifier: MIT
// Copyright (c) 2026 the nhgen authors. MIT licence: free to use, copy, modify and
// distribute, provided this notice is kept; no warranty. Full text: runtime/LICENSE.
#pragma once
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>

namespace nhgen {

/// The exact sum of finite doubles as a fixed-point integer wide enough for all
/// of them (a superaccumulator: bit 0 is 2^-1074, the smallest subnormal), so
/// that adding in any order and merging partial sums in any grouping give the
/// same bits. Why: a sweep's mean must not depend on how its samples were split
/// over threads and ranks, and floating-point addition is not associative.
/// value() rounds the exact sum to nearest once. Non-finite terms are counted
/// apart and make value() NaN or +-inf as IEEE addition would.
class ExactSum {
 public:
  static constexpr int limb_bits = 32;
  static constexpr int limbs = 2100 / limb_bits + 3;  // 2^-1074 .. 2^1024 and carry room

  void add(double x) noexcept {
    if (!std::isfinite(x)) {
      if (std::isnan(x)) ++nan_;
      else if (x > 0) ++pos_inf_;
      else ++neg_inf_;
      return;
    }
    if (x == 0) return;
    int e = 0;
    const double f = std::frexp(std::fabs(x), &e);                 // |x| = f 2^e, f in [0.5, 1)
    const auto m = static_cast<std::int64_t>(std::ldexp(f, 53));    // exact: 53 bits
    int p = e - 53 + 1074;                                         // |x| = m 2^(p - 1074)
    std::int64_t mm = m;
    if (p < 0) {  // subnormal: the low bits of m are zero
      mm >>= -p;
      p = 0;
    }
    const int k = p / limb_bits, s = p % limb_bits;
    // m 2^s over three limbs: m's two 32-bit digits, each shifted by s < 32, fit 64 bits
    const auto um = static_cast<std::uint64_t>(mm);
    const std::uint64_t t0 = (um & 0xFFFFFFFFu) << s, t1 = (um >> 32) << s;
    const std::int64_t sign = x < 0 ? -1 : 1;
    limb_[k] += sign * static_cast<std::int64_t>(t0 & 0xFFFFFFFFu);
    limb_[k + 1] += sign * static_cast<std::int64_t>((t0 >> 32) + (t1 & 0xFFFFFFFFu));
    limb_[k + 2] += sign * static_cast<std::int64_t>(t1 >> 32);
    if (++pending_ >= (1 << 30)) normalize();  // each limb stays far from int64 overflow
  }

  void merge(const ExactSum& o) noexcept {
    ExactSum b = o;
    b.normalize();
    normalize();
    for (int i = 0; i < limbs; ++i) limb_[i] += b.limb_[i];
    nan_ += o.nan_;
    pos_inf_ += o.pos_inf_;
    neg_inf_ += o.neg_inf_;
    normalize();
  }

  /// The exact sum rounded to the nearest double (ties to even).
  double value() const noexcept {
    if (nan_ || (pos_inf_ && neg_inf_)) return std::numeric_limits<double>::quiet_NaN();
    if (pos_inf_) return std::numeric_limits<double>::infinity();
    if (neg_inf_) return -std::numeric_limits<double>::infinity();
    ExactSum c = *this;
    c.normalize();
    // after normalize() limbs 0..limbs-2 are digits in [0, 2^32) and the top limb carries the sign
    bool negative = c.limb_[limbs - 1] < 0;
    if (negative) c.negate();
    int top = limbs - 1;
    while (top >= 0 && c.limb_[top] == 0) --top;
    if (top < 0) return 0.0;
    // the top 64 bits, with every lower bit folded into the last one (sticky):
    // 64 > 53 + 2 bits, enough for a correctly rounded conversion of the whole
    const std::uint64_t a = static_cast<std::uint64_t>(c.limb_[top]);
    if (a >> limb_bits) return negative ? -HUGE_VAL : HUGE_VAL;  // the top limb's carries: far past DBL_MAX
    const std::uint64_t b = top >= 1 ? static_cast<std::uint64_t>(c.limb_[top - 1]) : 0;
    const std::uint64_t d = top >= 2 ? static_cast<std::uint64_t>(c.limb_[top - 2]) : 0;
    int sh = 0;  // leading zeros of a as a 32-bit digit
    while (!((a << sh) & 0x80000000u)) ++sh;
    std::uint64_t w = (a << (32 + sh)) | (b << sh) | (sh ? d >> (32 - sh) : 0);
    bool sticky = sh < 32 && (d & ((std::uint64_t{1} << (32 - sh)) - 1)) != 0;
    for (int i = top - 3; i >= 0; --i) sticky = sticky || c.limb_[i] != 0;
    if (sticky) w |= 1;
    const double r = std::ldexp(static_cast<double>(w), (top - 2) * limb_bits + 32 - sh - 1074);
    return negative ? -r : r;
  }

  /// The state, for sending to another process: limbs, then the three non-finite counts.
  static constexpr int words = limbs + 3;
  void save(std::int64_t* w) const noexcept {
    ExactSum c = *this;
    c.normalize();
    for (int i = 0; i < limbs; ++i) w[i] = c.limb_[i];
    w[limbs] = nan_;
    w[limbs + 1] = pos_inf_;
    w[limbs + 2] = neg_inf_;
  }
  static ExactSum load(const std::int64_t* w) noexcept {
    ExactSum s;
    for (int i = 0; i < limbs; ++i) s.limb_[i] = w[i];
    s.nan_ = w[limbs];
    s.pos_inf_ = w[limbs + 1];
    s.neg_inf_ = w[limbs + 2];
    return s;
  }

 private:
  std::array<std::int64_t, limbs> limb_{};
  std::int64_t nan_ = 0, pos_inf_ = 0, neg_inf_ = 0;
  long pending_ = 0;

  // carries up, so that every limb but the top one is in [0, 2^32)
  void normalize() noexcept {
    for (int i = 0; i + 1 < limbs; ++i) {
      const std::int64_t carry = limb_[i] >> limb_bits;  // arithmetic shift: floor division
      limb_[i] -= carry * (std::int64_t{1} << limb_bits);
      limb_[i + 1] += carry;
    }
    pending_ = 0;
  }
  void negate() noexcept {
    for (auto& l : limb_) l = -l;
    normalize();
  }
};

}  // namespace nhgen

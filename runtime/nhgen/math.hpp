// nhgen runtime: the scalar functions generated expressions call.
// SPDX-License-Identifier: MIT
// Copyright (c) 2026 the nhgen authors. MIT licence: free to use, copy, modify and
// distribute, provided this notice is kept; no warranty. Full text: runtime/LICENSE.
#pragma once
#include <cmath>
#include <limits>

namespace nhgen {

/// sgn(x) = -1, 0, +1 for x < 0, x = 0, x > 0 (sgn(0) = 0, as in the thesis'
/// sliding-mode laws; sgn(NaN) = 0 so a NaN is caught by the state checks, not here).
inline constexpr double sgn(double x) noexcept { return x > 0 ? 1.0 : (x < 0 ? -1.0 : 0.0); }

/// sat(x) = x clamped to [-1, 1] (the boundary-layer replacement of sgn: sat(s / phi)).
/// NaN passes through unchanged so it stays visible.
inline constexpr double sat(double x) noexcept { return x > 1 ? 1.0 : (x < -1 ? -1.0 : x); }

/// max2 / min2: two-argument max and min with NaN propagation from either side
/// (std::max would silently drop a NaN in one argument position).
inline constexpr double max2(double a, double b) noexcept {
  return (a != a || b != b) ? a + b : (a > b ? a : b);
}
inline constexpr double min2(double a, double b) noexcept {
  return (a != a || b != b) ? a + b : (a < b ? a : b);
}

/// std::fmin(m, |x|) for an m that is not NaN (a NaN x leaves m), inline:
/// GCC calls libm's fmin for std::fmin on x86-64. The singular margins.
inline double min_abs(double m, double x) noexcept {
  const double a = std::fabs(x);
  return a < m ? a : m;
}

/// x^(1/3) as std::pow(x, 1.0 / 3) defines it (NaN for x < 0, +0 at -0, +inf
/// at -inf), by
/// std::cbrt: faster, and within 2 ulp of the cube root, where pow is off by
/// up to |ln x| 2^-54 relative because 1/3 is not a double (pow(1e-300, 1.0 / 3)
/// by about 60 ulp). Emitted for every power whose exponent has denominator 3.
inline double cube_root(double x) noexcept {
  if (x > 0) return std::cbrt(x);
  if (x == 0) return 0.0;
  return x == -std::numeric_limits<double>::infinity() ? std::numeric_limits<double>::infinity()
                                                        : std::numeric_limits<double>::quiet_NaN();
}

}  // namespace nhgen

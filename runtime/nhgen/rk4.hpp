// nhgen runtime: fixed-step classical Runge-Kutta (RK4) with the input held.
// SPDX-License-Identifier: MIT
// Copyright (c) 2026 the nhgen authors. MIT licence: free to use, copy, modify and
// distribute, provided this notice is kept; no warranty. Full text: runtime/LICENSE.
#pragma once
#include <array>
#include <cstddef>

#include "nhgen/config.hpp"

namespace nhgen {

/// One classical RK4 step of x' = f(t, x, u) of size h, u held constant over
/// [t, t+h) (zero-order hold, as Simulink's ode4 does between controller samples).
///
/// Butcher tableau:
///      0  |
///     1/2 | 1/2
///     1/2 |  0   1/2
///      1  |  0    0    1
///     ----+---------------------
///         | 1/6  1/3  1/3  1/6
///
///   k1 = f(t, x),  k2 = f(t + h/2, x + h/2 k1),  k3 = f(t + h/2, x + h/2 k2),
///   k4 = f(t + h, x + h k3),   x+ = x + h/6 (k1 + 2 k2 + 2 k3 + k4).
/// Global error O(h^4) on a smooth right-hand side: halving h divides it by ~16.
///
/// Plant is anything with `static void rhs(double t, const double* x, const double* u, double* dx)`.
/// Everything lives on the stack (fixed N), so the step allocates nothing.
template <class Plant, std::size_t N, std::size_t M>
inline void rk4_step(double t, double h, std::array<double, N>& x, const std::array<double, M>& u) noexcept {
  std::array<double, N> k1, k2, k3, k4, xs;
  const double h2 = 0.5 * h;
  Plant::rhs(t, x.data(), u.data(), k1.data());
  NHGEN_UNROLL for (std::size_t i = 0; i < N; ++i) xs[i] = x[i] + h2 * k1[i];
  Plant::rhs(t + h2, xs.data(), u.data(), k2.data());
  NHGEN_UNROLL for (std::size_t i = 0; i < N; ++i) xs[i] = x[i] + h2 * k2[i];
  Plant::rhs(t + h2, xs.data(), u.data(), k3.data());
  NHGEN_UNROLL for (std::size_t i = 0; i < N; ++i) xs[i] = x[i] + h * k3[i];
  Plant::rhs(t + h, xs.data(), u.data(), k4.data());
  const double h6 = h / 6.0;
  NHGEN_UNROLL for (std::size_t i = 0; i < N; ++i) x[i] += h6 * (k1[i] + 2.0 * (k2[i] + k3[i]) + k4[i]);
}

/// The plant integrator over one controller period with RK4: `substeps` equal
/// RK4 steps across [t, t+dt] (1 = one step per period, the ode4 default).
/// Same interface as AdaptiveIntegrator, so simulate() is written once for both.
template <class Plant, std::size_t N, std::size_t M>
class Rk4Integrator {
 public:
  explicit Rk4Integrator(int substeps = 1) noexcept : substeps_(substeps < 1 ? 1 : substeps) {}

  /// Advances x from t to t + dt with u held. Never fails (returns true); a
  /// non-finite result is left in x for the caller's state check to report.
  bool advance(double t, double dt, std::array<double, N>& x, const std::array<double, M>& u) noexcept {
    steps_ += substeps_;
    if (substeps_ == 1) {
      rk4_step<Plant>(t, dt, x, u);
      return true;
    }
    const double h = dt / substeps_;
    for (int s = 0; s < substeps_; ++s) rk4_step<Plant>(t + s * h, h, x, u);
    return true;
  }

  long long accepted_steps() const noexcept { return steps_; }
  long long rejected_steps() const noexcept { return 0; }

 private:
  int substeps_;
  long long steps_ = 0;
};

}  // namespace nhgen

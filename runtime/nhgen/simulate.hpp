// nhgen runtime: the closed-loop simulation of one generated model.
// SPDX-License-Identifier: MIT
// Copyright (c) 2026 the nhgen authors. MIT licence: free to use, copy, modify and
// distribute, provided this notice is kept; no warranty. Full text: runtime/LICENSE.
#pragma once
#include <stdexcept>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <optional>

// Standard library only: the adaptive integrator (Boost.Odeint) is
// nhgen_odeint/adaptive.hpp, included by a generated main.cpp only when it is
// built with it (without -DNHGEN_NO_ODEINT).
#include "nhgen/config.hpp"
#include "nhgen/dense_solve.hpp"
#include "nhgen/logger.hpp"
#include "nhgen/model.hpp"
#include "nhgen/options.hpp"
#include "nhgen/result.hpp"
#include "nhgen/rk4.hpp"

namespace nhgen {

/// Number of controller periods: N = round(t_final / dt).
template <class Model>
long long period_count(const SimOptions& opt = {}) {
  using M = typename Model::meta;
  const double tf = opt.t_final ? *opt.t_final : M::t_final;
  return std::llround(tf / M::dt);
}

/// x_d(t) = Phi^-1(z_d(t)) of a tracked reference R (chained, coordinates,
/// jacobian): Newton from the x_d given (the previous sample's), at most 30
/// steps, until the step is below 1e-15 (relative). False when it did not
/// converge to a finite x_d (the reference left the chart). No heap.
template <class R, std::size_t N>
inline bool reference_state(double t, std::array<double, N>& xd) noexcept {
  std::array<double, N> zd, z, r;
  std::array<double, N * N> J;
  R::chained(t, zd.data());
  for (int it = 0; it < 30; ++it) {
    R::coordinates(xd.data(), z.data());
    R::jacobian(xd.data(), J.data());
    for (std::size_t i = 0; i < N; ++i) r[i] = z[i] - zd[i];
    solve_dense<static_cast<int>(N)>(J.data(), r.data());
    double step = 0;
    for (std::size_t i = 0; i < N; ++i) {
      xd[i] -= r[i];
      step = std::max(step, std::abs(r[i]) / (1 + std::abs(xd[i])));
    }
    if (step <= 1e-15) return true;
    if (!(step == step)) return false;  // NaN: a singular Jacobian
  }
  double z_err = 0;  // 30 steps without the last one below 1e-15: accept a tiny residual only
  R::coordinates(xd.data(), z.data());
  for (std::size_t i = 0; i < N; ++i) z_err = std::max(z_err, std::abs(z[i] - zd[i]) / (1 + std::abs(zd[i])));
  return z_err < 1e-9;
}

namespace detail {

template <std::size_t N>
inline bool all_finite(const std::array<double, N>& v) noexcept {
  bool ok = true;
  NHGEN_UNROLL for (std::size_t i = 0; i < N; ++i) ok &= std::isfinite(v[i]);  // no early exit: vectorises
  return ok;
}

/// |x - target|^2, the target from the model's meta (the origin unless the spec names one, or the meta has none).
template <class M, std::size_t N>
inline double distance2(const std::array<double, N>& x) noexcept {
  double s = 0;
  NHGEN_UNROLL for (std::size_t i = 0; i < N; ++i) {
    const double d = x[i] - target_of<M>(i);
    s += d * d;
  }
  return s;
}

/// The actuator: u clamped to [input_lo, input_hi] in place when the model has
/// limits. Returns 0 when every input was inside, 1 when one was at a bound
/// (within 1e-9 relative), 2 when the law asked for more than a bound.
template <class M, std::size_t N>
inline int saturate(std::array<double, N>& u) noexcept {
  if constexpr (has_input_limits<M>::value) {
    int at = 0;
    for (std::size_t i = 0; i < N; ++i) {
      const double lo = M::input_lo[i], hi = M::input_hi[i];
      const double tol_lo = 1e-9 * std::abs(lo), tol_hi = 1e-9 * std::abs(hi);
      if (u[i] > hi + tol_hi || u[i] < lo - tol_lo) at = 2;
      else if (at == 0 && (u[i] >= hi - tol_hi || u[i] <= lo + tol_lo)) at = 1;
      u[i] = std::min(hi, std::max(lo, u[i]));
    }
    return at;
  } else {
    (void)u;
    return 0;
  }
}

/// The loop, written once for any integrator with
/// `bool advance(t, dt, x, u)`, `accepted_steps()`, `rejected_steps()`.
///
/// Per sample k = 0..N (t_k = k dt, computed, not accumulated):
///   1. check x_k: finite (else abort), in the domain (else abort), distance to
///      the singular set (first approach is an event; dt counted while near);
///      |x_k| against the success radius (for the settling time);
///   2. k = N: done. Otherwise u_k = controller.step(t_k, x_k), checked finite,
///      then saturated at the model's input limits (the plant gets what the actuator gives);
///   3. metrics of u_k, log row, integrate x over [t_k, t_k+1] with u_k held.
/// A controller with singular_margin() is stepped before 1's margin is read
/// from it (the same x_k; a step changes only the controller).
/// No heap, no virtual call (unless a logger is given), no std::function.
template <class Model, class Integ>
RunResult run_loop(const typename model_traits<Model>::state& x0, const SimOptions& opt, Logger* log,
                   Integ& integ) {
  using T = model_traits<Model>;
  using M = typename T::meta;
  using P = typename T::plant;
  constexpr std::size_t nu = T::nu;
  const double dt = M::dt;
  const long long N = period_count<Model>(opt);
  const double r2 = M::success_radius * M::success_radius;
  const double thr = M::singular_threshold;
  const long long stride = opt.log_stride < 1 ? 1 : opt.log_stride;

  RunResult res;
  res.initial_condition.assign(x0.begin(), x0.end());
  typename T::state x = x0;
  typename T::input u{}, u_prev{};
  typename T::chained z{};
  typename T::controller ctl;
  ctl.reset(0.0, x.data());

  auto event = [&](EventKind kind, double t) {
    res.events.push_back(Event{t, kind, std::vector<double>(x.begin(), x.end())});
    if (aborts(kind)) res.abort_reason = kind;
  };
  auto log_row = [&](double t) {
    if constexpr (T::nz > 0) Model::transform::to_chained(x.data(), z.data());
    log->row(t, x.data(), z.data(), u.data(), ctl.monitors(), ctl.mode());
  };

  // a tracking law's reference x_d(t_k), solved at every sample; every norm is then |x - x_d(t)|
  constexpr bool tracking = has_reference<Model>::value;
  bool reference_ok = true;
  typename T::state xd{};
  if constexpr (tracking) {
    xd = Model::reference::initial;
    reference_ok = nhgen::reference_state<typename Model::reference>(0.0, xd);
  }
  auto dist2 = [&]() {
    if constexpr (tracking) {
      double s = 0;
      for (std::size_t i = 0; i < T::nx; ++i) s += (x[i] - xd[i]) * (x[i] - xd[i]);
      return s;
    } else {
      return distance2<M>(x);
    }
  };
  double sum_e2 = 0, max_since_outside = 0;  // the largest e_k after the last one outside the radius
  long long samples = 0;

  double sum_u2 = 0, max_abs = 0, tv = 0;
  long long near_count = 0;  // samples near the singular set (times dt at the end: no drift)
  long long limit_count = 0, clipped_count = 0;  // periods at an input bound, and beyond it
  double min_margin = std::numeric_limits<double>::infinity();
  bool was_near = false;
  long long last_outside = -1;  // last k with |x_k| > r
  long long k = 0;
  double t = 0;
  for (;; ++k) {
    t = static_cast<double>(k) * dt;
    if (!all_finite(x)) {
      event(EventKind::nonfinite_state, t);
      break;
    }
    if (!P::in_domain(x.data())) {
      event(EventKind::left_domain, t);
      break;
    }
    if (!reference_ok) {
      event(EventKind::reference_lost, t);
      break;
    }
    // A controller that computes the margin with its step (sharing the law's
    // trigonometry) steps first; the last sample k = N has no step.
    constexpr bool shared_margin = has_controller_margin<typename T::controller>::value;
    const bool step_first = shared_margin && k < N;
    if (step_first) ctl.step(t, x.data(), u.data());
    double margin;
    if constexpr (shared_margin)
      margin = step_first ? ctl.singular_margin() : P::singular_margin(x.data());
    else
      margin = P::singular_margin(x.data());
    min_margin = std::min(min_margin, margin);
    const bool near = margin < thr;
    if (near && !was_near) {
      event(EventKind::near_singular, t);
      was_near = true;
    }
    const double d2 = dist2();
    if (d2 > r2) last_outside = k;
    if constexpr (tracking) {
      sum_e2 += d2;
      ++samples;
      max_since_outside = d2 > r2 ? 0.0 : std::max(max_since_outside, std::sqrt(d2));
    }
    if (k == N) break;
    if (near) ++near_count;

    if (!step_first) ctl.step(t, x.data(), u.data());
    if (!all_finite(u)) {
      event(EventKind::nonfinite_input, t);
      break;
    }
    const int at_limit = saturate<M>(u);
    if (at_limit > 0) ++limit_count;
    if (at_limit > 1) ++clipped_count;
    double u2 = 0, du = 0, umax = 0;
    NHGEN_UNROLL for (std::size_t i = 0; i < nu; ++i) {
      u2 += u[i] * u[i];
      du += std::abs(u[i] - u_prev[i]);
      umax = std::max(umax, std::abs(u[i]));
    }
    sum_u2 += u2;
    max_abs = std::max(max_abs, umax);
    if (k > 0) tv += du;  // no jump counted into the first input
    u_prev = u;
    if (log && k % stride == 0) log_row(t);

    if constexpr (tracking)
      reference_ok = nhgen::reference_state<typename Model::reference>(static_cast<double>(k + 1) * dt, xd);
    if (!integ.advance(t, dt, x, u)) {
      ++k;  // x is somewhere inside the period; report it at its end
      t = static_cast<double>(k) * dt;
      event(EventKind::integrator_failure, t);
      break;
    }
  }
  if (log) log_row(t);

  res.t_end = t;
  res.steps = std::min(k, N);
  res.integrator_steps = integ.accepted_steps();
  res.rejected_steps = integ.rejected_steps();
  res.final_state.assign(x.begin(), x.end());
  res.final_norm = std::sqrt(dist2());
  if constexpr (tracking) {
    TrackingResult tr;
    tr.rms = samples > 0 ? std::sqrt(sum_e2 / static_cast<double>(samples)) : 0.0;
    tr.max_after_transient = max_since_outside;
    tr.final_reference.assign(xd.begin(), xd.end());
    res.tracking = tr;
  }
  res.control_effort = sum_u2 * dt;  // rectangle rule = exact for the held u
  res.max_abs_input = max_abs;
  res.chattering = tv;
  res.time_near_singular = static_cast<double>(near_count) * dt;
  res.time_at_limit = static_cast<double>(limit_count) * dt;
  res.time_clipped = static_cast<double>(clipped_count) * dt;
  res.min_singular_margin = min_margin;
  res.final_mode = ctl.mode();
  res.converged = !res.abort_reason && res.final_norm <= M::success_radius;
  if (res.converged) res.settling_time = static_cast<double>(last_outside + 1) * dt;
  if (res.tracking) res.tracking->transient_time = res.settling_time;
  return res;
}

}  // namespace detail

/// Simulates Model's closed loop from x0 over [0, t_final] with a given
/// integrator (anything with advance/accepted_steps/rejected_steps, see
/// detail::run_loop). Logging is off unless `log` is given.
template <class Model, class Integ>
RunResult simulate_with(const typename model_traits<Model>::state& x0, const SimOptions& opt, Logger* log,
                        Integ& integ) {
  return detail::run_loop<Model>(x0, opt, log, integ);
}

/// Simulates Model's closed loop from x0 over [0, t_final] with RK4
/// (opt.rk4_substeps steps per period; see detail::run_loop for the order of
/// checks). Logging is off unless `log` is given. opt.integrator must be rk4:
/// the adaptive integrator is nhgen::simulate_adaptive (nhgen_odeint/adaptive.hpp).
template <class Model>
RunResult simulate(const typename model_traits<Model>::state& x0, const SimOptions& opt = {},
                   Logger* log = nullptr) {
  using T = model_traits<Model>;
  if (opt.integrator != Integrator::rk4)
    throw std::invalid_argument("nhgen::simulate integrates with RK4 only: the adaptive integrator is "
                                "nhgen::simulate_adaptive (nhgen_odeint/adaptive.hpp)");
  Rk4Integrator<typename T::plant, T::nx, T::nu> integ(opt.rk4_substeps);
  return detail::run_loop<Model>(x0, opt, log, integ);
}

}  // namespace nhgen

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
#include <utility>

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
#include "nhgen/run_metrics.hpp"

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

/// What ends the run before a step, in this order: a non-finite state, one
/// outside the domain, a tracked reference that left the chart.
template <class P, std::size_t N>
inline std::optional<EventKind> stop_before_step(const std::array<double, N>& x, bool reference_ok) noexcept {
  if (!all_finite(x)) return EventKind::nonfinite_state;
  if (!P::in_domain(x.data())) return EventKind::left_domain;
  if (!reference_ok) return EventKind::reference_lost;
  return std::nullopt;
}

/// The margin a controller computed with its last step (asked only of one that has it).
template <class C>
inline double controller_margin(const C& ctl) noexcept {
  if constexpr (has_controller_margin<C>::value) {
    return ctl.singular_margin();
  } else {
    (void)ctl;
    return std::numeric_limits<double>::quiet_NaN();
  }
}

/// What the run's norms measure from: the model's target, or a tracking law's
/// reference x_d(t_k), solved at every sample (ok is false once it is lost).
template <class Model>
struct LoopReference {
  using T = model_traits<Model>;
  static constexpr bool tracking = has_reference<Model>::value;
  typename T::state xd{};
  bool ok = true;

  LoopReference() noexcept {
    if constexpr (tracking) {
      xd = Model::reference::initial;
      ok = nhgen::reference_state<typename Model::reference>(0.0, xd);
    }
  }
  /// x_d at the next sample t (from the last one).
  void advance(double t) noexcept {
    if constexpr (tracking) ok = nhgen::reference_state<typename Model::reference>(t, xd);
    else (void)t;
  }
  /// |x - x_d(t_k)|^2, or |x - target|^2.
  double dist2(const typename T::state& x) const noexcept {
    if constexpr (tracking) {
      double s = 0;
      for (std::size_t i = 0; i < T::nx; ++i) s += (x[i] - xd[i]) * (x[i] - xd[i]);
      return s;
    } else {
      return distance2<typename T::meta>(x);
    }
  }
};

/// One closed-loop run between its integrations: the state, the controller,
/// the checks and the running sums of the loop below, so that the scalar loop
/// and the lane loop (simulate_lanes.hpp, W runs side by side, their plants
/// integrated together) run the same code per run.
///
/// Per sample k = 0..N (t_k = k dt, computed, not accumulated), before_integration(k):
///   1. check x_k: finite (else abort), in the domain (else abort), distance to
///      the singular set (first approach is an event; dt counted while near);
///      |x_k| against the success radius (for the settling time);
///   2. k = N: done. Otherwise u_k = controller.step(t_k, x_k), checked finite,
///      then saturated at the model's input limits (the plant gets what the actuator gives);
///   3. metrics of u_k, log row; then the caller integrates x over [t_k, t_k+1] with u_k held.
/// A controller with singular_margin() is stepped before 1's margin is read
/// from it (the same x_k; a step changes only the controller).
/// No heap (but the events), no virtual call (unless a logger is given), no std::function.
template <class Model>
class ClosedLoop {
  using T = model_traits<Model>;
  using M = typename T::meta;
  using P = typename T::plant;

 public:
  typename T::state x;
  typename T::input u{};

  /// plan_at_reset false: the controller's reset leaves its plan to the
  /// caller (has_deferred_plan; simulate_lanes.hpp plans lanes together).
  ClosedLoop(const typename T::state& x0, const SimOptions& opt, Logger* log, bool plan_at_reset = true)
      : x(x0), N_(period_count<Model>(opt)), stride_(opt.log_stride < 1 ? 1 : opt.log_stride), log_(log) {
    res_.initial_condition.assign(x0.begin(), x0.end());
    if constexpr (has_deferred_plan<typename T::controller>::value) ctl_.reset(0.0, x.data(), plan_at_reset);
    else ctl_.reset(0.0, x.data());
    (void)plan_at_reset;
  }

  /// Time of the sample the run is at (of its end, once it has ended).
  double t() const noexcept { return t_; }

  /// The controller, as it is between steps.
  const typename T::controller& controller() const noexcept { return ctl_; }
  typename T::controller& controller() noexcept { return ctl_; }

  /// Sample k's checks, step and metrics: true when x is to be integrated over
  /// [t_k, t_k+1] with u held, false when the run ends at k. pass: the
  /// controller's first pass at (t_k, x_k), computed in lanes
  /// (simulate_lanes.hpp; controller::step_with_pass), or null.
  bool before_integration(long long k, const double* pass = nullptr) {  // not noexcept: an event may allocate
    k_ = k;
    t_ = static_cast<double>(k) * M::dt;
    if (const auto stop = stop_before_step<P>(x, ref_.ok)) {
      event(*stop);
      return false;
    }
    // A controller that computes the margin with its step (sharing the law's
    // trigonometry) steps first; the last sample k = N has no step.
    const bool step_first = has_controller_margin<typename T::controller>::value && k < N_;
    if (step_first) step(pass);
    const double margin = step_first ? controller_margin(ctl_) : P::singular_margin(x.data());
    const bool near = margin < M::singular_threshold;
    if (near && !mt_.was_near) event(EventKind::near_singular);
    mt_.state(margin, near, ref_.dist2(x), M::success_radius * M::success_radius, ref_.tracking, k);
    if (k == N_) return false;
    if (near) ++mt_.near_count;

    if (!step_first) step(pass);
    if (!all_finite(u)) {
      event(EventKind::nonfinite_input);
      return false;
    }
    const int at_limit = saturate<M>(u);  // the plant gets what the actuator gives
    mt_.input(u, u_prev_, at_limit, k);
    u_prev_ = u;
    if (log_ && k % stride_ == 0) log_row();
    ref_.advance(static_cast<double>(k + 1) * M::dt);
    return true;
  }

  /// The integration of period k failed: x is somewhere inside the period; it is reported at its end.
  void integration_failed() {
    ++k_;
    t_ = static_cast<double>(k_) * M::dt;
    event(EventKind::integrator_failure);
  }

  /// The result, once before_integration returned false or the integration failed.
  RunResult finish(long long integrator_steps, long long rejected_steps) {
    if (log_) log_row();
    res_.t_end = t_;
    res_.steps = std::min(k_, N_);
    res_.integrator_steps = integrator_steps;
    res_.rejected_steps = rejected_steps;
    res_.final_state.assign(x.begin(), x.end());
    res_.final_norm = std::sqrt(ref_.dist2(x));
    res_.final_mode = ctl_.mode();
    mt_.finish(res_, M::dt, M::success_radius, ref_.tracking, ref_.xd);
    return std::move(res_);
  }

 private:
  long long N_;
  long long stride_;
  Logger* log_;
  RunResult res_;
  typename T::input u_prev_{};
  typename T::chained z_{};
  typename T::controller ctl_;
  LoopReference<Model> ref_;
  RunMetrics mt_;
  long long k_ = 0;
  double t_ = 0;

  void step(const double* pass) {
    if constexpr (has_step_with_pass<typename T::controller>::value) {
      if (pass) {
        ctl_.step_with_pass(t_, x.data(), u.data(), pass);
        return;
      }
    }
    (void)pass;
    ctl_.step(t_, x.data(), u.data());
  }
  void event(EventKind kind) {
    res_.events.push_back(Event{t_, kind, std::vector<double>(x.begin(), x.end())});
    if (aborts(kind)) res_.abort_reason = kind;
  }
  void log_row() {
    if constexpr (T::nz > 0) Model::transform::to_chained(x.data(), z_.data());
    log_->row(t_, x.data(), z_.data(), u.data(), ctl_.monitors(), ctl_.mode());
  }
};

/// The loop, written once for any integrator with
/// `bool advance(t, dt, x, u)`, `accepted_steps()`, `rejected_steps()`:
/// ClosedLoop's samples, the plant integrated between them.
template <class Model, class Integ>
RunResult run_loop(const typename model_traits<Model>::state& x0, const SimOptions& opt, Logger* log,
                   Integ& integ) {
  ClosedLoop<Model> run(x0, opt, log);
  for (long long k = 0;; ++k) {
    if (!run.before_integration(k)) break;
    if (!integ.advance(run.t(), model_traits<Model>::meta::dt, run.x, run.u)) {
      run.integration_failed();
      break;
    }
  }
  return run.finish(integ.accepted_steps(), integ.rejected_steps());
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

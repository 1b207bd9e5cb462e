// nhgen runtime: adaptive Dormand-Prince 5(4) over each controller period (Boost.Odeint).
// The one runtime header outside nhgen/ (it needs Boost): a generated main.cpp
// includes it unless built with -DNHGEN_NO_ODEINT.
// SPDX-License-Identifier: MIT
// Copyright (c) 2026 the nhgen authors. MIT licence: free to use, copy, modify and
// distribute, provided this notice is kept; no warranty. Full text: runtime/LICENSE.
#pragma once
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>

#include <boost/numeric/odeint/stepper/controlled_runge_kutta.hpp>
#include <boost/numeric/odeint/stepper/runge_kutta_dopri5.hpp>

#include "nhgen/model.hpp"
#include "nhgen/options.hpp"
#include "nhgen/simulate.hpp"

namespace nhgen {


/// Integrates x' = f(t, x, u) with u held over one controller period [t, t+dt]
/// by the embedded Dormand-Prince 5(4) pair (runge_kutta_dopri5, FSAL), step size
/// controlled by Odeint's standard error checker:
///   err = max_i |x_err_i| / (abs_tol + rel_tol (|x_i| + h |x'_i|)),
/// a step is accepted when err <= 1. Odeint's default step adjuster then grows h
/// by 0.9 err^(-1/5) (only when err < 0.5, at most x5) or, on rejection, shrinks it
/// by max(0.9 err^(-1/3), 0.2) (orders 5 and 4 of the pair).
///
/// Why per period and not one long integrate_adaptive: u jumps at each sample,
/// so the right-hand side is only piecewise smooth; every period starts with a
/// fresh derivative evaluation under the new u (the FSAL derivative of the last
/// step belongs to the old u) and the last step is clipped to land on t+dt exactly.
/// The step size that worked is carried to the next period.
///
/// State type std::array<double, N>: Odeint's array algebra needs no resizing,
/// so nothing is allocated while integrating.
template <class Plant, std::size_t N, std::size_t M>
class AdaptiveIntegrator {
 public:
  using state_type = std::array<double, N>;

  explicit AdaptiveIntegrator(const AdaptiveOptions& opt = {})
      : opt_(opt),
        stepper_(checker_type(opt.abs_tol, opt.rel_tol, 1.0, 1.0)),
        h_(opt.initial_step > 0 ? opt.initial_step : 0.0) {}

  /// Advances x from t0 to t0 + dt with u held. Returns false when the step
  /// size collapses or max_steps_per_period tries are spent (x is then left
  /// where it got to). A non-finite state is returned as is (true) so the
  /// caller's state check reports it as such.
  bool advance(double t0, double dt, state_type& x, const std::array<double, M>& u) {
    const held_system sys{u.data()};
    const double t1 = t0 + dt;
    if (!(h_ > 0)) h_ = dt / 10;
    state_type dxdt;
    sys(x, dxdt, t0);
    double t = t0;
    for (long tries = 0;; ++tries) {
      const double rem = t1 - t;
      if (rem <= 1e-12 * dt) return true;  // landed (up to rounding of t)
      if (tries >= opt_.max_steps_per_period) return false;
      const bool last = h_ >= rem;
      double h = last ? rem : h_;
      double tt = t;
      if (stepper_.try_step(sys, x, dxdt, tt, h) == boost::numeric::odeint::success) {
        ++accepted_;
        t = last ? t1 : tt;
        // a clipped last step says little about the natural step: keep the larger
        h_ = last ? std::max(h_, h) : h;
        for (std::size_t i = 0; i < N; ++i)
          if (!std::isfinite(x[i])) return true;
      } else {
        ++rejected_;
        h_ = h;
      }
      if (!(h_ > 1e-15 * dt) || !std::isfinite(h_)) return false;
    }
  }

  long long accepted_steps() const noexcept { return accepted_; }
  long long rejected_steps() const noexcept { return rejected_; }

 private:
  // The plant with u bound, as the Odeint "system" (x, dxdt, t); a plain struct,
  // so the call inlines (no std::function).
  struct held_system {
    const double* u;
    void operator()(const state_type& x, state_type& dxdt, double t) const {
      Plant::rhs(t, x.data(), u, dxdt.data());
    }
  };
  using error_stepper = boost::numeric::odeint::runge_kutta_dopri5<state_type>;
  using checker_type = boost::numeric::odeint::default_error_checker<
      double, typename error_stepper::algebra_type, typename error_stepper::operations_type>;
  using controlled_type = boost::numeric::odeint::controlled_runge_kutta<error_stepper, checker_type>;

  AdaptiveOptions opt_;
  controlled_type stepper_;
  double h_;
  long long accepted_ = 0, rejected_ = 0;
};

/// Simulates Model's closed loop from x0 with the adaptive integrator
/// (opt.adaptive's tolerances; opt.integrator is not read).
template <class Model>
RunResult simulate_adaptive(const typename model_traits<Model>::state& x0, const SimOptions& opt = {},
                            Logger* log = nullptr) {
  using T = model_traits<Model>;
  AdaptiveIntegrator<typename T::plant, T::nx, T::nu> integ(opt.adaptive);
  return detail::run_loop<Model>(x0, opt, log, integ);
}

/// simulate_adaptive from nx values: the `adaptive` entry of a CompiledModel (nhgen/simulator.hpp).
template <class Model>
RunResult simulate_adaptive_from(const double* x0, const SimOptions& opt, Logger* log) {
  typename model_traits<Model>::state x;
  for (std::size_t i = 0; i < x.size(); ++i) x[i] = x0[i];
  return simulate_adaptive<Model>(x, opt, log);
}

}  // namespace nhgen

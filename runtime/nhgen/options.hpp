// nhgen runtime: how a simulation is run (integrator, tolerances, logging).
// SPDX-License-Identifier: MIT
// Copyright (c) 2026 the nhgen authors. MIT licence: free to use, copy, modify and
// distribute, provided this notice is kept; no warranty. Full text: runtime/LICENSE.
#pragma once
#include <optional>
#include <string_view>

namespace nhgen {

enum class Integrator { rk4, adaptive };

inline const char* to_string(Integrator i) noexcept { return i == Integrator::rk4 ? "rk4" : "adaptive"; }

inline std::optional<Integrator> parse_integrator(std::string_view s) noexcept {
  if (s == "rk4") return Integrator::rk4;
  if (s == "adaptive") return Integrator::adaptive;
  return std::nullopt;
}

struct AdaptiveOptions {
  double abs_tol = 1e-10;   // per-component error bound: abs_tol + rel_tol (|x| + h |x'|)
  double rel_tol = 1e-10;
  double initial_step = 0;  // first trial step; 0: dt / 10
  long max_steps_per_period = 100000;  // accepted + rejected tries before giving up
};

struct SimOptions {
  Integrator integrator = Integrator::rk4;
  int rk4_substeps = 1;          // RK4 steps per controller period (1: ode4 at the controller rate)
  AdaptiveOptions adaptive;      // tolerances of the Dormand-Prince integrator
  int log_stride = 1;            // log every k-th period (the final sample is always logged)
  std::optional<double> t_final; // override of meta::t_final (dt is always the controller's)
};

}  // namespace nhgen

// nhgen runtime: what a closed-loop run measures along the way, and the RunResult it makes of it.
// SPDX-License-Identifier: MIT
// Copyright (c) 2026 the nhgen authors. MIT licence: free to use, copy, modify and
// distribute, provided this notice is kept; no warranty. Full text: runtime/LICENSE.
#pragma once
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>

#include "nhgen/result.hpp"

namespace nhgen {
namespace detail {

/// The run's running sums, shared by the generated loop (simulate.hpp) and
/// nhgen's in-process one, so that both measure alike. No heap.
struct RunMetrics {
  double sum_e2 = 0, max_since_outside = 0;  // tracking: squared errors; the largest e_k after the last one outside
  long long samples = 0;
  double sum_u2 = 0, max_abs = 0, tv = 0;
  long long near_count = 0;                      // samples near the singular set (times dt at the end: no drift)
  long long limit_count = 0, clipped_count = 0;  // periods at an input bound, and beyond it
  double min_margin = std::numeric_limits<double>::infinity();
  bool was_near = false;
  long long last_outside = -1;  // last k with |x_k| > r

  /// Sample k before its step: the singular margin, and d2 = |x_k - target|^2
  /// (or |x_k - x_d(t_k)|^2 when tracking) against r2.
  void state(double margin, bool near, double d2, double r2, bool tracking, long long k) noexcept {
    min_margin = std::min(min_margin, margin);
    was_near = was_near || near;
    if (d2 > r2) last_outside = k;
    if (tracking) {
      sum_e2 += d2;
      ++samples;
      max_since_outside = d2 > r2 ? 0.0 : std::max(max_since_outside, std::sqrt(d2));
    }
  }

  /// The input of period k after the actuator (at_limit: saturate's 0, 1, 2):
  /// effort, peak, total variation and time at a limit.
  template <class V>
  void input(const V& u, const V& u_prev, int at_limit, long long k) noexcept {
    if (at_limit > 0) ++limit_count;
    if (at_limit > 1) ++clipped_count;
    double u2 = 0, du = 0, umax = 0;
    for (std::size_t i = 0; i < u.size(); ++i) {
      u2 += u[i] * u[i];
      du += std::abs(u[i] - u_prev[i]);
      umax = std::max(umax, std::abs(u[i]));
    }
    sum_u2 += u2;
    max_abs = std::max(max_abs, umax);
    if (k > 0) tv += du;  // no jump counted into the first input
  }

  /// The metrics of `res`, whose abort reason and final norm are set; xd is the
  /// final reference of a tracking run.
  template <class V>
  void finish(RunResult& res, double dt, double success_radius, bool tracking, const V& xd) const {
    if (tracking) {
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
    res.converged = !res.abort_reason && res.final_norm <= success_radius;
    if (res.converged) res.settling_time = static_cast<double>(last_outside + 1) * dt;
    if (res.tracking) res.tracking->transient_time = res.settling_time;
  }
};

}  // namespace detail
}  // namespace nhgen

// nhgen runtime: what one closed-loop run reports (events and metrics).
// SPDX-License-Identifier: MIT
// Copyright (c) 2026 the nhgen authors. MIT licence: free to use, copy, modify and
// distribute, provided this notice is kept; no warranty. Full text: runtime/LICENSE.
#pragma once
#include <optional>
#include <string>
#include <vector>

namespace nhgen {

/// What can happen during a run. All but near_singular abort it.
enum class EventKind {
  nonfinite_state,     // a state component is NaN or +-inf (checked at every sample t_k)
  left_domain,         // plant::in_domain(x) is false: x left the spec's open domain box
  near_singular,       // plant::singular_margin(x) < meta::singular_threshold (first time only)
  nonfinite_input,     // the controller returned a NaN or +-inf input
  integrator_failure,  // the adaptive integrator could not finish a period
  reference_lost,      // a tracking law's x_d(t) = Phi^-1(z_d(t)) has no solution (Newton failed: off the chart)
};

inline const char* to_string(EventKind k) noexcept {
  switch (k) {
    case EventKind::nonfinite_state: return "nonfinite_state";
    case EventKind::left_domain: return "left_domain";
    case EventKind::near_singular: return "near_singular";
    case EventKind::nonfinite_input: return "nonfinite_input";
    case EventKind::integrator_failure: return "integrator_failure";
    case EventKind::reference_lost: return "reference_lost";
  }
  return "unknown";
}

inline bool aborts(EventKind k) noexcept { return k != EventKind::near_singular; }

struct Event {
  double t = 0;               // the sample time t_k at which it was seen
  EventKind kind = EventKind::nonfinite_state;
  std::vector<double> state;  // the plant state at t (as it was: may hold NaN)
};

/// A tracking run's error e(t) = |x(t) - x_d(t)| on the sample grid.
struct TrackingResult {
  double rms = 0;                      // sqrt(mean of e_k^2 over every sample)
  double max_after_transient = 0;      // max e_k from the transient's end on (<= success radius when converged)
  std::optional<double> transient_time;  // as settling_time, for e: set when the error ends inside the radius
  std::vector<double> final_reference;   // x_d(t_end)
};

/// Metrics of one run, on the controller's sample grid t_k = k dt, k = 0..N,
/// N = round(t_final / dt); u_k is held over [t_k, t_k+1).
struct RunResult {
  std::vector<double> initial_condition;
  /// No abort and |x(t_N)| <= success_radius; then settling_time is set.
  bool converged = false;
  /// Set when the run stopped early (nonfinite_state, left_domain, nonfinite_input,
  /// integrator_failure, reference_lost); the matching event is the last one in `events`.
  std::optional<EventKind> abort_reason;
  double t_end = 0;                    // time of the last sample checked (t_final unless aborted)
  long long steps = 0;                 // controller periods integrated (N unless aborted)
  long long integrator_steps = 0;      // accepted plant-integration steps
  long long rejected_steps = 0;        // rejected trial steps (adaptive only)
  std::vector<double> final_state;     // x at t_end
  double final_norm = 0;               // Euclidean norm |x(t_end)|
  /// sup{t_k : |x_k| > r} + dt, i.e. the first sample time from which every
  /// later sample is inside the ball of radius r (0 if all are). Empty when
  /// the run did not converge (|x(t_N)| > r, or aborted).
  std::optional<double> settling_time;
  double control_effort = 0;           // sum_k |u_k|^2 dt  (exact integral of the held u)
  double max_abs_input = 0;            // max_k max_i |u_k,i|
  double chattering = 0;               // total variation sum_k |u_k+1 - u_k|_1
  double time_near_singular = 0;       // sum of dt over samples with margin < threshold
  /// With input limits (meta::input_lo/hi): periods in which some input was at
  /// its bound (commanded there or beyond), and in which the law commanded beyond
  /// it, so that the plant saturated what the law asked for; times dt.
  double time_at_limit = 0;
  double time_clipped = 0;
  double min_singular_margin = 0;      // min_k singular_margin(x_k) (+inf: no singular set)
  int final_mode = 0;                  // controller mode after the last step
  std::vector<Event> events;           // in time order
  /// Set for a tracking law (Model::reference): then final_norm, settling_time and
  /// converged measure |x - x_d(t)|, the error to the reference at the same time.
  std::optional<TrackingResult> tracking;

  /// Why a run is not a success: "" when converged, else the abort kind's name
  /// or "not_settled" (finished, but |x(t_final)| > success_radius).
  std::string failure_reason() const {
    if (converged) return "";
    if (abort_reason) return to_string(*abort_reason);
    return "not_settled";
  }
};

}  // namespace nhgen

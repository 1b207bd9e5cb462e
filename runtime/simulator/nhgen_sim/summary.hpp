// nhgen simulator: summary.json (runs) and sweep.json (Monte Carlo) documents.
// SPDX-License-Identifier: MIT
// Copyright (c) 2026 the nhgen authors. MIT licence: free to use, copy, modify and
// distribute, provided this notice is kept; no warranty. Full text: runtime/LICENSE.
#pragma once
#include <string>
#include <vector>

#include "nhgen_sim/json.hpp"
#include "nhgen/options.hpp"
#include "nhgen/result.hpp"
#include "nhgen/simulator.hpp"
#include "nhgen_sim/stats.hpp"
#include "nhgen_sim/sweep.hpp"

namespace nhgen {

/// The header fields both documents start with.
struct SummaryInfo {
  std::string system, method, integrator;
  double dt = 0, t_final = 0, success_radius = 0, singular_threshold = 0;
  long long log_stride = 1;  // summary.json: the CSVs keep one period in log_stride
  std::vector<double> target;  // every norm and the success test are distances to it
  std::vector<double> input_lo, input_hi;  // the actuators' ranges; empty: no limits
  std::vector<std::string> state_names, input_names, mode_names;
};

inline SummaryInfo summary_info(const ModelInfo& m, const SimOptions& opt) {
  SummaryInfo s;
  s.system = m.system;
  s.method = m.method;
  s.integrator = to_string(opt.integrator);
  s.dt = m.dt;
  s.t_final = opt.t_final ? *opt.t_final : m.t_final;
  s.success_radius = m.success_radius;
  s.singular_threshold = m.singular_threshold;
  s.target = m.target;
  s.input_lo = m.input_lo;
  s.input_hi = m.input_hi;
  s.log_stride = opt.log_stride < 1 ? 1 : opt.log_stride;
  s.state_names = m.state_names;
  s.input_names = m.input_names;
  s.mode_names = m.mode_names;
  return s;
}

namespace detail {

inline void write_info(JsonWriter& w, const SummaryInfo& s) {
  w.key("system").value(s.system);
  w.key("method").value(s.method);
  w.key("integrator").value(s.integrator);
  w.key("dt").value(s.dt);
  w.key("t_final").value(s.t_final);
  w.key("success_radius").value(s.success_radius);
  w.key("singular_threshold").value(s.singular_threshold);
  w.key("target").numbers(s.target);
  if (!s.input_lo.empty()) {  // null: that side of the input is free
    w.key("input_limits").begin_object();
    w.key("lo").numbers(s.input_lo);
    w.key("hi").numbers(s.input_hi);
    w.end_object();
  }
  w.key("state_names").strings(s.state_names);
  w.key("input_names").strings(s.input_names);
  w.key("mode_names").strings(s.mode_names);
}

inline void write_stat(JsonWriter& w, const char* key, const Stat& s) {
  w.key(key).begin_object();
  w.key("count").value(s.count);
  w.key("min").value(s.min);
  w.key("median").value(s.median);
  w.key("mean").value(s.mean);
  w.key("p95").value(s.p95);
  w.key("max").value(s.max);
  w.end_object();
}

}  // namespace detail

/// One run as a JSON object (the elements of summary.json's "runs").
inline void write_run(JsonWriter& w, const RunResult& r) {
  w.begin_object();
  w.key("initial_condition").numbers(r.initial_condition);
  w.key("converged").value(r.converged);
  if (r.converged) w.key("reason").null(); else w.key("reason").value(r.failure_reason());
  w.key("t_end").value(r.t_end);
  w.key("steps").value(r.steps);
  w.key("final_state").numbers(r.final_state);
  w.key("final_norm").value(r.final_norm);
  w.key("settling_time").value(r.settling_time);
  w.key("control_effort").value(r.control_effort);
  w.key("max_abs_input").value(r.max_abs_input);
  w.key("chattering").value(r.chattering);
  w.key("time_near_singular").value(r.time_near_singular);
  w.key("time_at_limit").value(r.time_at_limit);
  w.key("time_clipped").value(r.time_clipped);
  w.key("min_singular_margin").value(r.min_singular_margin);  // null when +inf (no singular set)
  w.key("final_mode").value(r.final_mode);
  if (r.tracking) {  // the error |x - x_d(t)| to the tracked reference
    w.key("tracking").begin_object();
    w.key("rms").value(r.tracking->rms);
    w.key("max_after_transient").value(r.tracking->max_after_transient);
    w.key("transient_time").value(r.tracking->transient_time);
    w.key("final_reference").numbers(r.tracking->final_reference);
    w.end_object();
  }
  w.key("events").begin_array();
  for (const Event& e : r.events) {
    w.begin_object();
    w.key("t").value(e.t);
    w.key("kind").value(to_string(e.kind));
    w.key("state").numbers(e.state);
    w.end_object();
  }
  w.end_array();
  w.end_object();
}

/// summary.json: the header fields and every run.
inline std::string run_summary_json(const SummaryInfo& info, const std::vector<RunResult>& runs) {
  JsonWriter w;
  w.begin_object();
  detail::write_info(w, info);
  w.key("log_stride").value(info.log_stride);
  w.key("runs").begin_array();
  for (const RunResult& r : runs) write_run(w, r);
  w.end_array();
  w.end_object();
  return w.str();
}

/// sweep.json: the header fields, counts, the Wilson interval, statistics and
/// the listed failures. Nothing machine-dependent (threads, wall time), so the
/// file is identical for any thread count.
inline std::string sweep_summary_json(const SummaryInfo& info, const SweepResult& s) {
  JsonWriter w;
  w.begin_object();
  detail::write_info(w, info);
  w.key("samples").value(s.samples);
  w.key("seed").value(static_cast<unsigned long long>(s.seed));
  w.key("box").begin_object();
  w.key("lo").numbers(s.box_lo);
  w.key("hi").numbers(s.box_hi);
  w.end_object();
  w.key("draws").begin_array();
  for (const SweepDraw& d : s.draws) {
    w.begin_object();
    w.key("name").value(d.name);
    w.key("distribution").value(d.kind == SweepDraw::normal ? "normal" : "uniform");
    w.key(d.kind == SweepDraw::normal ? "mean" : "lo").value(d.a);
    w.key(d.kind == SweepDraw::normal ? "sd" : "hi").value(d.b);
    w.end_object();
  }
  w.end_array();
  w.key("successes").value(s.successes);
  w.key("success_rate").value(s.success_rate);
  w.key("ci95").begin_array(true).value(s.ci95.lo).value(s.ci95.hi).end_array();
  w.key("outcomes").begin_object();
  w.key("converged").value(s.outcomes.converged);
  w.key("not_settled").value(s.outcomes.not_settled);
  w.key("nonfinite_state").value(s.outcomes.nonfinite_state);
  w.key("left_domain").value(s.outcomes.left_domain);
  w.key("nonfinite_input").value(s.outcomes.nonfinite_input);
  w.key("integrator_failure").value(s.outcomes.integrator_failure);
  w.key("reference_lost").value(s.outcomes.reference_lost);
  w.end_object();
  detail::write_stat(w, "settling_time", s.settling_time);
  detail::write_stat(w, "control_effort", s.control_effort);
  detail::write_stat(w, "max_abs_input", s.max_abs_input);
  detail::write_stat(w, "chattering", s.chattering);
  detail::write_stat(w, "final_norm", s.final_norm);
  detail::write_stat(w, "time_near_singular", s.time_near_singular);
  w.key("runs_near_singular").value(s.runs_near_singular);
  w.key("steps_total").value(s.steps_total);
  w.key("failures_total").value(s.failures_total);
  w.key("failures").begin_array();
  for (const SweepFailure& f : s.failures) {
    w.begin_object();
    w.key("index").value(f.index);
    w.key("initial_condition").numbers(f.initial_condition);
    if (!f.draws.empty()) w.key("draws").numbers(f.draws);
    w.key("final_norm").value(f.final_norm);
    w.key("t_end").value(f.t_end);
    w.key("reason").value(f.reason);
    w.end_object();
  }
  w.end_array();
  w.end_object();
  return w.str();
}

}  // namespace nhgen

// nhgen simulator: Monte Carlo sweep of initial conditions over a box.
// SPDX-License-Identifier: MIT
// Copyright (c) 2026 the nhgen authors. MIT licence: free to use, copy, modify and
// distribute, provided this notice is kept; no warranty. Full text: runtime/LICENSE.
#pragma once
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "nhgen/options.hpp"
#include "nhgen/result.hpp"
#include "nhgen/simulator.hpp"
#include "nhgen_sim/stats.hpp"

namespace nhgen {

/// SplitMix64 finaliser (Steele, Lea, Flood 2014): a bijective 64-bit mix.
inline constexpr std::uint64_t mix64(std::uint64_t z) noexcept {
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

/// Sample i's initial condition, a function of (seed, i) alone, so a sweep gives
/// the same samples in any order and on any number of threads:
///   s = seed XOR mix64(i);  for j = 0..n-1:  s += 0x9E3779B97F4A7C15,
///   r_j = mix64(s) (SplitMix64),  u_j = (r_j >> 11) 2^-53 in [0, 1),
///   x_j = lo_j + (hi_j - lo_j) u_j.
inline void sample_box(std::uint64_t seed, std::uint64_t i, const double* lo, const double* hi, double* x,
                       std::size_t n) noexcept {
  std::uint64_t s = seed ^ mix64(i);
  for (std::size_t j = 0; j < n; ++j) {
    s += 0x9E3779B97F4A7C15ULL;
    const double u = static_cast<double>(mix64(s) >> 11) * 0x1.0p-53;
    x[j] = lo[j] + (hi[j] - lo[j]) * u;
  }
}

struct SweepOptions {
  long long samples = 1000;
  std::uint64_t seed = 1;
  int threads = 0;              // 0: std::thread::hardware_concurrency()
  SimOptions sim;               // logging is never used in a sweep
  bool progress = true;         // a bar on stderr, only when stderr is a terminal
  std::size_t max_failures = 100;  // failures listed (the lowest indices); all are counted
};

/// One failed sample of a sweep (its initial condition is re-derived from (seed, index)).
struct SweepFailure {
  long long index = 0;
  std::vector<double> initial_condition;
  double final_norm = 0;
  double t_end = 0;
  std::string reason;  // RunResult::failure_reason()
};

/// How the samples of a sweep ended, by RunResult::failure_reason().
// One sample's outcome, as sweep_samples.csv lists it (its initial condition is
// sample_box(seed, index)).
struct SweepSample {
  double final_norm, settling, effort, max_abs, chattering, near_time, t_end;
  long long steps;
  int reason;  // -1 converged, -2 not settled, else an EventKind
};

/// "converged", "not_settled" or the EventKind that ended the run.
inline const char* outcome_name(int reason) noexcept {
  if (reason == -1) return "converged";
  if (reason == -2) return "not_settled";
  return to_string(static_cast<EventKind>(reason));
}

struct OutcomeCounts {
  long long converged = 0, not_settled = 0, nonfinite_state = 0, left_domain = 0, nonfinite_input = 0,
            integrator_failure = 0, reference_lost = 0;
};

/// A Monte Carlo sweep: counts and statistics, no per-run details. Everything
/// but wall_seconds and threads is a function of (model, options, box, seed,
/// samples) alone, whatever the thread count.
struct SweepResult {
  long long samples = 0;
  std::uint64_t seed = 0;
  std::vector<double> box_lo, box_hi;
  long long successes = 0;       // converged runs
  double success_rate = 0;       // successes / samples
  Interval ci95;                 // Wilson score interval of the success rate
  OutcomeCounts outcomes;
  long long failures_total = 0;
  std::vector<SweepFailure> failures;  // the lowest-index failures, at most SweepOptions::max_failures
  Stat settling_time;            // over converged runs
  Stat control_effort;           // over converged runs
  Stat max_abs_input;            // over converged runs
  Stat chattering;               // over converged runs
  Stat final_norm;               // over runs that were not aborted
  Stat time_near_singular;       // over all runs
  long long runs_near_singular = 0;
  long long steps_total = 0;     // controller periods, all runs
  std::vector<SweepSample> per_sample;  // by sample index (sweep_samples.csv)
  double wall_seconds = 0;       // not deterministic: not written to sweep.json
  int threads = 0;               // likewise
};

/// Runs `samples` closed loops from initial conditions drawn uniformly from the
/// box [lo, hi] (sample_box), on `threads` std::threads taking indices from an
/// atomic counter; each result lands in its index' slot, so the outcome does not
/// depend on scheduling. Throws std::invalid_argument when the box has the wrong
/// size (or the integrator asked for is not compiled in). runtime/simulator/src/sweep.cpp.
SweepResult sweep(const CompiledModel& model, const std::vector<double>& lo, const std::vector<double>& hi,
                  const SweepOptions& opt);

}  // namespace nhgen

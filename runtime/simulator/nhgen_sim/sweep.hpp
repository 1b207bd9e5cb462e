// nhgen simulator: Monte Carlo sweep over a box of initial conditions and parameter draws.
// SPDX-License-Identifier: MIT
// Copyright (c) 2026 the nhgen authors. MIT licence: free to use, copy, modify and
// distribute, provided this notice is kept; no warranty. Full text: runtime/LICENSE.
#pragma once
#include <algorithm>
#include <cmath>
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
/// the same samples in any order and on any number of threads and ranks:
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

/// A quantity a sweep draws per sample besides the initial condition: a plant
/// parameter's true value (the controller keeps the nominal one) or the
/// amplitude the spec's perturbations are scaled by.
struct SweepDraw {
  enum Kind { uniform, normal };
  std::string name;
  Kind kind = uniform;
  double a = 0, b = 0;  // uniform: [a, b); normal: mean a, standard deviation b
};

/// What a sweep's samples are drawn from: the box of initial conditions and the draws.
struct SweepSpace {
  std::vector<double> lo, hi;
  std::vector<SweepDraw> draws;
};

/// Sample i's initial condition (sample_box) and draws, from (seed, i) alone:
/// the draws continue sample_box's stream after its n values, a uniform taking
/// one value of it and a normal two (Box-Muller: u1 in (0, 1], u2 in [0, 1),
/// a + b sqrt(-2 ln u1) cos(2 pi u2)).
inline void sample_point(std::uint64_t seed, std::uint64_t i, const SweepSpace& sp, double* x, double* draws) noexcept {
  const std::size_t n = sp.lo.size();
  sample_box(seed, i, sp.lo.data(), sp.hi.data(), x, n);
  std::uint64_t s = (seed ^ mix64(i)) + n * 0x9E3779B97F4A7C15ULL;
  auto next = [&]() {
    s += 0x9E3779B97F4A7C15ULL;
    return mix64(s) >> 11;
  };
  for (std::size_t k = 0; k < sp.draws.size(); ++k) {
    const SweepDraw& d = sp.draws[k];
    if (d.kind == SweepDraw::uniform) {
      draws[k] = d.a + (d.b - d.a) * (static_cast<double>(next()) * 0x1.0p-53);
    } else {
      const double u1 = static_cast<double>(next() + 1) * 0x1.0p-53;
      const double u2 = static_cast<double>(next()) * 0x1.0p-53;
      draws[k] = d.a + d.b * std::sqrt(-2 * std::log(u1)) * std::cos(6.283185307179586 * u2);
    }
  }
}

/// Samples per chunk, the unit of work, of streaming and of resuming: a
/// function of the sample count alone, so a sweep resumed on another layout
/// finds the same chunks. Chunk k is the indices [k C, min(n, (k + 1) C)).
/// C is a multiple of 8, the widest SIMD lane count, so that a chunk is whole
/// batches of lanes (simulate_lanes.hpp), and at most 256, with at least 4096
/// chunks where the samples allow, for the threads and ranks to share.
inline long long sweep_chunk_size(long long samples) noexcept {
  return 8 * std::max(1LL, std::min(32LL, samples / (8 * 4096)));
}

class ChunkDealer;

struct SweepOptions {
  long long samples = 1000;
  std::uint64_t seed = 1;
  int threads = 0;              // 0: std::thread::hardware_concurrency()
  std::string lanes = "auto";   // RK4 samples side by side in the model's SIMD lanes: "auto" (its widest
                                // kernel), a kernel's name ("avx512", "avx2"), or "off"
  SimOptions sim;               // logging is never used in a sweep
  bool progress = true;         // a bar on stderr, only when stderr is a terminal
  std::size_t max_failures = 100;  // failures listed (the lowest indices); all are counted
  int rank = 0, ranks = 1;      // without a dealer, this process runs the chunks k with k mod ranks == rank
  ChunkDealer* dealer = nullptr;  // with one, the ranks take chunks as they go (an MPI job)
  /// Sets this thread's plant to a sample's draws (SimConfig::set_draws); null when there are none.
  void (*set_draws)(const double* values) = nullptr;
};

/// One failed sample of a sweep (its initial condition and draws are re-derived from (seed, index)).
struct SweepFailure {
  long long index = 0;
  std::vector<double> initial_condition, draws;
  double final_norm = 0;
  double t_end = 0;
  std::string reason;  // RunResult::failure_reason()
};

// One sample's outcome, as sweep_samples.csv lists it (its initial condition is
// sample_point(seed, index)).
struct SweepSample {
  double final_norm = 0, settling = -1, effort = 0, max_abs = 0, chattering = 0, near_time = 0, t_end = 0;
  long long steps = 0;
  int reason = -2;  // -1 converged, -2 not settled, else an EventKind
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

/// Everything sweep.json says, accumulated sample by sample in memory that does
/// not grow with the sample count, and mergeable: tallies of disjoint sample
/// sets merged in any grouping equal the tally of their union, to the bit
/// (integer counts, exact sums, a bucket sketch, the lowest-index failures).
/// So threads, ranks and a resumed sweep's finished part merge without
/// gathering samples, and the result does not depend on the layout.
struct SweepTally {
  struct Failure {
    long long index;
    double final_norm, t_end;
    int reason;
  };
  long long samples = 0;
  OutcomeCounts outcomes;
  long long failures_total = 0, runs_near_singular = 0, steps_total = 0;
  StatAccumulator settling_time, control_effort, max_abs_input, chattering, final_norm, time_near_singular;
  std::vector<Failure> failures;  // ascending index, at most max_failures
  std::size_t max_failures = 100;

  void add(long long index, const SweepSample& o);
  void merge(const SweepTally& o);
};

/// A Monte Carlo sweep: counts and statistics, no per-run details. Everything
/// but wall_seconds, threads and ranks is a function of (model, options, space,
/// seed, samples) alone, whatever the layout.
struct SweepResult {
  long long samples = 0;
  std::uint64_t seed = 0;
  std::vector<double> box_lo, box_hi;
  std::vector<SweepDraw> draws;
  long long successes = 0;       // converged runs
  double success_rate = 0;       // successes / samples
  ProportionInterval ci95;                 // Wilson score interval of the success rate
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
  double wall_seconds = 0;       // not deterministic: not in sweep.json
  int threads = 0;               // likewise
  LaneKernel lanes;              // the lanes the samples ran in (width 0: one at a time); likewise
};

/// Receives each finished chunk's samples (a SweepJournal streams them to disk).
class SweepSink {
 public:
  virtual ~SweepSink() = default;
  /// Whether chunk k was finished by an earlier, interrupted run (it is skipped).
  virtual bool finished(long long chunk) const = 0;
  /// Chunk k's samples, indices first_index.. in order; called from any worker thread.
  virtual void write(long long chunk, long long first_index, const std::vector<SweepSample>& samples) = 0;
};

/// Hands out the positions 0, 1, ... of the chunks still to run (the same list
/// on every rank) to the ranks of an MPI job as they ask, so that a rank whose
/// chunks happen to run long is not the one every other rank waits for.
/// ProcessGroup::chunk_dealer makes one (src/process_group_mpi.cpp).
class ChunkDealer {
 public:
  virtual ~ChunkDealer() = default;
  /// The next position for one of this rank's worker threads, or -1 when every
  /// chunk has been dealt; thread-safe, may wait for pump().
  virtual long long next() = 0;
  /// Called by the rank's main thread, again and again, while the workers run
  /// and after they are done: serves and refills (MPI is called from there only).
  /// False once this rank has nothing more to do for the others.
  virtual bool pump() = 0;
  /// This rank's workers are done (or failed): what they did not take is not needed.
  virtual void workers_done() = 0;
};

/// The threads to run `jobs` independent jobs on: `asked` (0: one per hardware
/// thread), at least 1 and at most one per job.
int worker_count(int asked, std::size_t jobs);

/// Runs the chunks that `sink` has not finished: closed loops from
/// sample_point(seed, i), on `threads` std::threads; returns their tally.
/// Without a dealer, this rank's chunks are k with k mod ranks == rank
/// (SweepOptions::rank, ranks), its threads taking them from an atomic counter;
/// with one, every rank's threads take chunks from it. Throws
/// std::invalid_argument when the box has the wrong size (or the integrator
/// asked for is not compiled in). runtime/simulator/src/sweep.cpp.
SweepTally run_sweep_chunks(const CompiledModel& model, const SweepSpace& space, const SweepOptions& opt,
                            SweepSink* sink, int* threads_used = nullptr);

/// The lanes run_sweep_chunks runs the samples in: the model's kernel opt.lanes
/// names ("auto": the widest), when the integrator is RK4 and the kernel takes
/// the space's draws; else none (width 0).
LaneKernel sweep_lanes(const CompiledModel& model, const SweepSpace& space, const SweepOptions& opt);

/// The result a whole sweep's tally describes.
SweepResult sweep_result(const SweepTally& t, const SweepSpace& space, const SweepOptions& opt);

/// The whole sweep in this process, nothing streamed: run_sweep_chunks over every chunk, then sweep_result.
SweepResult sweep(const CompiledModel& model, const std::vector<double>& lo, const std::vector<double>& hi,
                  const SweepOptions& opt);

}  // namespace nhgen

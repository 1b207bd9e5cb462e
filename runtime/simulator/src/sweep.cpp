// nhgen simulator: the Monte Carlo sweep (nhgen_sim/sweep.hpp).
// SPDX-License-Identifier: MIT
// Copyright (c) 2026 the nhgen authors. MIT licence: free to use, copy, modify and
// distribute, provided this notice is kept; no warranty. Full text: runtime/LICENSE.
#include "nhgen_sim/sweep.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <exception>
#include <mutex>
#include <stdexcept>
#include <thread>
#include <vector>

#include "nhgen_sim/platform.hpp"

namespace nhgen {

namespace {

inline void print_progress(long long done, long long total, double seconds) {
  constexpr int width = 30;
  const double f = total > 0 ? static_cast<double>(done) / static_cast<double>(total) : 1.0;
  const int filled = static_cast<int>(f * width);
  char bar[width + 1];
  for (int i = 0; i < width; ++i) bar[i] = i < filled ? '#' : '.';
  bar[width] = 0;
  std::fprintf(stderr, "\r[%s] %5.1f%%  %lld/%lld  %.1f s", bar, 100 * f, done, total, seconds);
  std::fflush(stderr);
}

SweepSample sample_of(const RunResult& r) {
  SweepSample o;
  o.final_norm = r.final_norm;
  o.settling = r.settling_time ? *r.settling_time : -1;
  o.effort = r.control_effort;
  o.max_abs = r.max_abs_input;
  o.chattering = r.chattering;
  o.near_time = r.time_near_singular;
  o.t_end = r.t_end;
  o.steps = r.steps;
  o.reason = r.converged ? -1 : (r.abort_reason ? static_cast<int>(*r.abort_reason) : -2);
  return o;
}

void add_counts(OutcomeCounts& a, const OutcomeCounts& b) {
  a.converged += b.converged;
  a.not_settled += b.not_settled;
  a.nonfinite_state += b.nonfinite_state;
  a.left_domain += b.left_domain;
  a.nonfinite_input += b.nonfinite_input;
  a.integrator_failure += b.integrator_failure;
  a.reference_lost += b.reference_lost;
}

}  // namespace

void SweepTally::add(long long index, const SweepSample& o) {
  ++samples;
  steps_total += o.steps;
  time_near_singular.add(o.near_time);
  if (o.near_time > 0) ++runs_near_singular;
  if (o.reason == -1) {
    ++outcomes.converged;
    settling_time.add(o.settling);
    control_effort.add(o.effort);
    max_abs_input.add(o.max_abs);
    chattering.add(o.chattering);
  } else {
    switch (o.reason) {
      case -2: ++outcomes.not_settled; break;
      case static_cast<int>(EventKind::nonfinite_state): ++outcomes.nonfinite_state; break;
      case static_cast<int>(EventKind::left_domain): ++outcomes.left_domain; break;
      case static_cast<int>(EventKind::nonfinite_input): ++outcomes.nonfinite_input; break;
      case static_cast<int>(EventKind::reference_lost): ++outcomes.reference_lost; break;
      default: ++outcomes.integrator_failure; break;
    }
    ++failures_total;
    // keep the lowest max_failures indices, in order
    if (failures.size() < max_failures || (!failures.empty() && index < failures.back().index)) {
      const Failure f{index, o.final_norm, o.t_end, o.reason};
      failures.insert(std::upper_bound(failures.begin(), failures.end(), f,
                                       [](const Failure& a, const Failure& b) { return a.index < b.index; }),
                      f);
      if (failures.size() > max_failures) failures.pop_back();
    }
  }
  if (o.reason == -1 || o.reason == -2) final_norm.add(o.final_norm);
}

void SweepTally::merge(const SweepTally& o) {
  samples += o.samples;
  add_counts(outcomes, o.outcomes);
  failures_total += o.failures_total;
  runs_near_singular += o.runs_near_singular;
  steps_total += o.steps_total;
  settling_time.merge(o.settling_time);
  control_effort.merge(o.control_effort);
  max_abs_input.merge(o.max_abs_input);
  chattering.merge(o.chattering);
  final_norm.merge(o.final_norm);
  time_near_singular.merge(o.time_near_singular);
  std::vector<Failure> all;
  std::merge(failures.begin(), failures.end(), o.failures.begin(), o.failures.end(), std::back_inserter(all),
             [](const Failure& a, const Failure& b) { return a.index < b.index; });
  if (all.size() > max_failures) all.resize(max_failures);
  failures = std::move(all);
}

namespace {

// The chunks a rank runs: with a dealer every rank's list is the same (every
// unfinished chunk) and the dealer hands out its positions; without, this
// rank's share of the unfinished ones.
struct ChunkList {
  std::vector<long long> chunks;
  long long samples = 0;
};

ChunkList chunks_to_run(long long n, long long chunk, int ranks, int rank, bool dealt, SweepSink* sink) {
  ChunkList list;
  const long long chunks = (n + chunk - 1) / chunk;
  for (long long k = dealt ? 0 : rank; k < chunks; k += dealt ? 1 : ranks)
    if (!sink || !sink->finished(k)) {
      list.chunks.push_back(k);
      list.samples += std::min(n, (k + 1) * chunk) - k * chunk;
    }
  return list;
}

// The main thread while the workers run: it serves the dealer (the only thread
// that talks to the other ranks) and draws the bar, at most ~10 times a
// second: it must not cost the workers anything.
void serve_while_running(ChunkDealer* dealer, bool bar, const std::atomic<int>& running,
                         const std::atomic<long long>& done, long long todo_samples,
                         std::chrono::steady_clock::time_point t0) {
  using Clock = std::chrono::steady_clock;
  if (!dealer && !bar) return;
  auto last = Clock::now() - std::chrono::seconds(1);
  while (running.load() > 0) {
    if (dealer) dealer->pump();
    if (bar && Clock::now() - last > std::chrono::milliseconds(100)) {
      print_progress(done.load(std::memory_order_relaxed), todo_samples,
                     std::chrono::duration<double>(Clock::now() - t0).count());
      last = Clock::now();
    }
    std::this_thread::sleep_for(dealer ? std::chrono::milliseconds(1) : std::chrono::milliseconds(20));
  }
  if (bar) {
    print_progress(done.load(), todo_samples, std::chrono::duration<double>(Clock::now() - t0).count());
    std::fputc('\n', stderr);
  }
}

// The workers' tallies as one (failures in sample order, at most max_failures).
SweepTally merged(const std::vector<SweepTally>& tallies, std::size_t max_failures) {
  SweepTally all;
  all.max_failures = max_failures;
  for (const auto& t : tallies) all.merge(t);
  return all;
}

}  // namespace

int worker_count(int asked, std::size_t jobs) {
  const int threads = asked > 0 ? asked : static_cast<int>(std::thread::hardware_concurrency());
  return static_cast<int>(std::max<long long>(1, std::min<long long>(std::max(threads, 1), static_cast<long long>(jobs))));
}

LaneKernel sweep_lanes(const CompiledModel& model, const SweepSpace& space, const SweepOptions& opt) {
  if (opt.lanes == "off" || opt.sim.integrator != Integrator::rk4) return {};
  for (const LaneKernel& k : model.lanes)
    if ((opt.lanes == "auto" || opt.lanes == k.name) && k.run && k.width > 1 &&
        static_cast<std::size_t>(k.ndraws) == space.draws.size())
      return k;
  return {};
}

SweepTally run_sweep_chunks(const CompiledModel& model, const SweepSpace& space, const SweepOptions& opt,
                            SweepSink* sink, int* threads_used) {
  using Clock = std::chrono::steady_clock;
  const std::size_t nx = model.info.nx;
  if (space.lo.size() != nx || space.hi.size() != nx)
    throw std::invalid_argument("sweep box has " + std::to_string(space.lo.size()) + "/" +
                                std::to_string(space.hi.size()) + " bounds, the model has " +
                                std::to_string(nx) + " states");
  if (!space.draws.empty() && !opt.set_draws)
    throw std::invalid_argument("the sweep draws " + std::to_string(space.draws.size()) +
                                " values but the model cannot take them");
  const long long n = std::max(0LL, opt.samples);
  const long long chunk = sweep_chunk_size(n);
  const int ranks = std::max(1, opt.ranks), rank = std::clamp(opt.rank, 0, ranks - 1);
  ChunkDealer* const dealer = opt.dealer;
  const ChunkList list = chunks_to_run(n, chunk, ranks, rank, dealer != nullptr, sink);
  const std::vector<long long>& todo = list.chunks;
  const long long todo_samples = list.samples;
  const int threads = worker_count(opt.threads, todo.size());
  if (threads_used) *threads_used = threads;

  std::vector<SweepTally> tallies(static_cast<std::size_t>(threads));
  for (auto& t : tallies) t.max_failures = opt.max_failures;
  std::atomic<std::size_t> next{0};
  std::atomic<long long> done{0};
  std::atomic<int> running{threads};
  std::exception_ptr error;
  std::mutex error_mutex;
  std::atomic<bool> failed{false};
  SimOptions sim = opt.sim;
  // the next chunk for a worker, or -1
  auto take = [&]() -> long long {
    if (failed.load(std::memory_order_relaxed)) return -1;
    if (dealer) {
      const long long pos = dealer->next();
      return pos < 0 ? -1 : todo[static_cast<std::size_t>(pos)];
    }
    const std::size_t t = next.fetch_add(1);
    return t < todo.size() ? todo[t] : -1;
  };

  const LaneKernel lanes = sweep_lanes(model, space, opt);
  const long long width = std::max(1, lanes.width);  // samples per call
  auto worker = [&](SweepTally& tally) {
    try {
      const std::size_t nd = space.draws.size(), w = static_cast<std::size_t>(width);
      std::vector<double> x0(nx * w), draws(std::max<std::size_t>(nd * w, 1));
      std::vector<RunResult> results(w);
      std::vector<SweepSample> samples;
      for (long long k; (k = take()) >= 0;) {
        const long long begin = k * chunk, end = std::min(n, begin + chunk);
        samples.clear();
        for (long long i = begin; i < end; i += width) {
          const int count = static_cast<int>(std::min(width, end - i));
          for (int l = 0; l < count; ++l)
            sample_point(opt.seed, static_cast<std::uint64_t>(i + l), space, &x0[static_cast<std::size_t>(l) * nx],
                         &draws[static_cast<std::size_t>(l) * nd]);
          if (lanes.run) {
            lanes.run(x0.data(), draws.data(), count, sim, results.data());
          } else {
            if (opt.set_draws) opt.set_draws(draws.data());  // this thread's plant
            results[0] = model.simulate(x0.data(), sim);
          }
          for (int l = 0; l < count; ++l) {
            samples.push_back(sample_of(results[static_cast<std::size_t>(l)]));
            tally.add(i + l, samples.back());
          }
        }
        if (sink) sink->write(k, begin, samples);
        done.fetch_add(end - begin, std::memory_order_relaxed);
      }
    } catch (...) {
      std::lock_guard<std::mutex> lock(error_mutex);
      if (!error) error = std::current_exception();
      failed.store(true);
    }
    running.fetch_sub(1);
  };

  const auto t0 = Clock::now();
  std::vector<std::thread> pool;
  pool.reserve(static_cast<std::size_t>(threads));
  for (int w = 0; w < threads; ++w) pool.emplace_back(worker, std::ref(tallies[static_cast<std::size_t>(w)]));
  // (no bar across ranks: under mpirun no rank's stderr is a terminal)
  serve_while_running(dealer, opt.progress && !dealer && stderr_is_terminal(), running, done, todo_samples, t0);
  for (auto& th : pool) th.join();
  if (dealer) {  // this rank is done; rank 0 serves the others until they are too
    dealer->workers_done();
    while (dealer->pump()) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  if (error) std::rethrow_exception(error);
  return merged(tallies, opt.max_failures);
}

SweepResult sweep_result(const SweepTally& t, const SweepSpace& space, const SweepOptions& opt) {
  SweepResult res;
  res.samples = t.samples;
  res.seed = opt.seed;
  res.box_lo = space.lo;
  res.box_hi = space.hi;
  res.draws = space.draws;
  res.outcomes = t.outcomes;
  res.successes = t.outcomes.converged;
  res.success_rate = t.samples > 0 ? static_cast<double>(res.successes) / static_cast<double>(t.samples) : 0.0;
  res.ci95 = wilson_interval(res.successes, t.samples);
  res.failures_total = t.failures_total;
  res.runs_near_singular = t.runs_near_singular;
  res.steps_total = t.steps_total;
  res.settling_time = t.settling_time.result();
  res.control_effort = t.control_effort.result();
  res.max_abs_input = t.max_abs_input.result();
  res.chattering = t.chattering.result();
  res.final_norm = t.final_norm.result();
  res.time_near_singular = t.time_near_singular.result();
  for (const auto& f : t.failures) {
    SweepFailure o;
    o.index = f.index;
    o.initial_condition.resize(space.lo.size());
    o.draws.resize(space.draws.size());
    sample_point(opt.seed, static_cast<std::uint64_t>(f.index), space, o.initial_condition.data(), o.draws.data());
    o.final_norm = f.final_norm;
    o.t_end = f.t_end;
    o.reason = outcome_name(f.reason);
    res.failures.push_back(std::move(o));
  }
  return res;
}

SweepResult sweep(const CompiledModel& model, const std::vector<double>& lo, const std::vector<double>& hi,
                  const SweepOptions& opt) {
  using Clock = std::chrono::steady_clock;
  const auto t0 = Clock::now();
  SweepSpace space{lo, hi, {}};
  int threads = 0;
  const SweepTally t = run_sweep_chunks(model, space, opt, nullptr, &threads);
  SweepResult r = sweep_result(t, space, opt);
  r.threads = threads;
  r.lanes = sweep_lanes(model, space, opt);
  r.wall_seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  return r;
}

}  // namespace nhgen

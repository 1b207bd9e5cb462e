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

}  // namespace

SweepResult sweep(const CompiledModel& model, const std::vector<double>& lo, const std::vector<double>& hi,
                  const SweepOptions& opt) {
  using Clock = std::chrono::steady_clock;
  const std::size_t nx = model.info.nx;
  if (lo.size() != nx || hi.size() != nx)
    throw std::invalid_argument("sweep box has " + std::to_string(lo.size()) + "/" +
                                std::to_string(hi.size()) + " bounds, the model has " +
                                std::to_string(nx) + " states");
  const long long n = std::max(0LL, opt.samples);
  int threads = opt.threads > 0 ? opt.threads : static_cast<int>(std::thread::hardware_concurrency());
  threads = static_cast<int>(std::max(1LL, std::min<long long>(threads < 1 ? 1 : threads, n)));

  std::vector<SweepSample> out(static_cast<std::size_t>(n));
  std::atomic<long long> next{0}, done{0};
  std::exception_ptr error;
  std::mutex error_mutex;
  std::atomic<bool> failed{false};
  const long long chunk = std::max(1LL, std::min(64LL, n / (64LL * threads)));
  SimOptions sim = opt.sim;

  auto worker = [&]() {
    try {
      std::vector<double> x0(nx);
      for (;;) {
        const long long begin = next.fetch_add(chunk);
        if (begin >= n) return;
        const long long end = std::min(n, begin + chunk);
        for (long long i = begin; i < end; ++i) {
          sample_box(opt.seed, static_cast<std::uint64_t>(i), lo.data(), hi.data(), x0.data(), nx);
          const RunResult r = model.simulate(x0.data(), sim);
          SweepSample& o = out[static_cast<std::size_t>(i)];
          o.final_norm = r.final_norm;
          o.settling = r.settling_time ? *r.settling_time : -1;
          o.effort = r.control_effort;
          o.max_abs = r.max_abs_input;
          o.chattering = r.chattering;
          o.near_time = r.time_near_singular;
          o.t_end = r.t_end;
          o.steps = r.steps;
          o.reason = r.converged ? -1 : (r.abort_reason ? static_cast<int>(*r.abort_reason) : -2);
        }
        done.fetch_add(end - begin, std::memory_order_relaxed);
      }
    } catch (...) {
      std::lock_guard<std::mutex> lock(error_mutex);
      if (!error) error = std::current_exception();
      failed.store(true);
      next.store(n);  // stop the others
    }
  };

  const auto t0 = Clock::now();
  std::vector<std::thread> pool;
  pool.reserve(static_cast<std::size_t>(threads));
  for (int w = 0; w < threads; ++w) pool.emplace_back(worker);
  if (opt.progress && stderr_is_terminal()) {
    // at most ~10 updates a second: the bar must not cost the workers anything
    while (done.load(std::memory_order_relaxed) < n && !failed.load()) {
      print_progress(done.load(std::memory_order_relaxed), n,
                             std::chrono::duration<double>(Clock::now() - t0).count());
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
    print_progress(done.load(), n, std::chrono::duration<double>(Clock::now() - t0).count());
    std::fputc('\n', stderr);
  }
  for (auto& th : pool) th.join();
  if (error) std::rethrow_exception(error);

  SweepResult res;
  res.samples = n;
  res.seed = opt.seed;
  res.box_lo = lo;
  res.box_hi = hi;
  res.threads = threads;
  res.wall_seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  std::vector<double> settle, effort, max_abs, tv, fnorm, near;
  for (long long i = 0; i < n; ++i) {
    const SweepSample& o = out[static_cast<std::size_t>(i)];
    res.steps_total += o.steps;
    near.push_back(o.near_time);
    if (o.near_time > 0) ++res.runs_near_singular;
    if (o.reason == -1) {
      ++res.outcomes.converged;
      settle.push_back(o.settling);
      effort.push_back(o.effort);
      max_abs.push_back(o.max_abs);
      tv.push_back(o.chattering);
    } else {
      switch (o.reason) {
        case -2: ++res.outcomes.not_settled; break;
        case static_cast<int>(EventKind::nonfinite_state): ++res.outcomes.nonfinite_state; break;
        case static_cast<int>(EventKind::left_domain): ++res.outcomes.left_domain; break;
        case static_cast<int>(EventKind::nonfinite_input): ++res.outcomes.nonfinite_input; break;
        case static_cast<int>(EventKind::reference_lost): ++res.outcomes.reference_lost; break;
        default: ++res.outcomes.integrator_failure; break;
      }
      ++res.failures_total;
      if (res.failures.size() < opt.max_failures) {
        SweepFailure f;
        f.index = i;
        f.initial_condition.resize(nx);
        sample_box(opt.seed, static_cast<std::uint64_t>(i), lo.data(), hi.data(), f.initial_condition.data(), nx);
        f.final_norm = o.final_norm;
        f.t_end = o.t_end;
        f.reason = outcome_name(o.reason);
        res.failures.push_back(std::move(f));
      }
    }
    if (o.reason == -1 || o.reason == -2) fnorm.push_back(o.final_norm);
  }
  res.successes = res.outcomes.converged;
  res.success_rate = n > 0 ? static_cast<double>(res.successes) / static_cast<double>(n) : 0.0;
  res.ci95 = wilson_interval(res.successes, n);
  res.settling_time = describe(std::move(settle));
  res.control_effort = describe(std::move(effort));
  res.max_abs_input = describe(std::move(max_abs));
  res.chattering = describe(std::move(tv));
  res.final_norm = describe(std::move(fnorm));
  res.time_near_singular = describe(std::move(near));
  res.per_sample = std::move(out);
  return res;
}

}  // namespace nhgen

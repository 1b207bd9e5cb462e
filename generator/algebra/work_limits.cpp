#include "algebra/work_limits.h"

#include <fmt/format.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <mutex>
#include <thread>
#include <vector>

namespace nhgen {
using namespace GiNaC;
using Clock = std::chrono::steady_clock;

namespace {

struct State {
  std::mutex mu;
  WorkLimits limits;
  Clock::time_point start = Clock::now();
  std::vector<std::string> steps;  // innermost last
  bool watchdog_started = false;
};

State& state() {
  static State* s = new State;  // never destroyed: the watchdog may read it at exit
  return *s;
}

std::string current_step_locked(const State& s) {
  if (s.steps.empty()) return "symbolic work";
  std::string r;
  for (const auto& w : s.steps) r += (r.empty() ? "" : ": ") + w;
  return r;
}

std::string time_message(const State& s) {
  return fmt::format("nhgen: error: work limit: {} ran past the time limit of {} s (raise it with --time-limit)",
                     current_step_locked(s), s.limits.seconds);
}

// The backstop for a single GiNaC call that does not return: grace past the
// deadline, then the same message and exit status as check_deadline().
void watchdog() {
  for (;;) {
    double budget;
    Clock::time_point start;
    {
      State& s = state();
      std::lock_guard<std::mutex> lock(s.mu);
      budget = s.limits.seconds;
      start = s.start;
    }
    if (budget > 0) {
      auto hard = start + std::chrono::duration<double>(budget * 1.1 + 5);
      if (Clock::now() >= hard) {
        std::string msg;
        {
          State& s = state();
          std::lock_guard<std::mutex> lock(s.mu);
          msg = time_message(s) + "\n";
        }
        ssize_t ignored = ::write(2, msg.data(), msg.size());
        (void)ignored;
        ::_exit(kExitWorkLimit);
      }
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
  }
}

}  // namespace

void set_work_limits(const WorkLimits& limits) {
  State& s = state();
  std::lock_guard<std::mutex> lock(s.mu);
  s.limits = limits;
  s.start = Clock::now();
  if (!s.watchdog_started && limits.seconds > 0) {
    s.watchdog_started = true;
    std::thread(watchdog).detach();
  }
}

const WorkLimits& work_limits() { return state().limits; }

void end_symbolic_work() {
  State& s = state();
  std::lock_guard<std::mutex> lock(s.mu);
  s.limits.seconds = 0;
}

WorkStep::WorkStep(std::string what) {
  State& s = state();
  std::lock_guard<std::mutex> lock(s.mu);
  s.steps.push_back(std::move(what));
}

WorkStep::~WorkStep() {
  State& s = state();
  std::lock_guard<std::mutex> lock(s.mu);
  if (!s.steps.empty()) s.steps.pop_back();
}

void check_deadline() {
  State& s = state();
  std::lock_guard<std::mutex> lock(s.mu);
  if (s.limits.seconds <= 0) return;
  double elapsed = std::chrono::duration<double>(Clock::now() - s.start).count();
  if (elapsed > s.limits.seconds) {
    std::string msg = time_message(s).substr(std::string("nhgen: error: ").size());
    s.limits.seconds = 0;  // reported here: the watchdog must not report it again while the stack unwinds
    throw WorkLimitError(msg);
  }
}

size_t expression_nodes(const ex& e, size_t cap) {
  // iterative: an expression may be deeper than the stack allows
  size_t count = 0;
  std::vector<ex> todo{e};
  while (!todo.empty()) {
    ex x = todo.back();
    todo.pop_back();
    if (++count > cap) return cap + 1;
    for (size_t i = 0; i < x.nops(); ++i) todo.push_back(x.op(i));
  }
  return count;
}

void check_work(const ex& e) {
  check_deadline();
  size_t cap;
  {
    State& s = state();
    std::lock_guard<std::mutex> lock(s.mu);
    cap = s.limits.max_nodes;
  }
  if (cap == 0) return;
  if (expression_nodes(e, cap) > cap) {
    State& s = state();
    std::lock_guard<std::mutex> lock(s.mu);
    throw WorkLimitError(fmt::format(
        "work limit: {} built an expression of more than {} nodes (raise it with --max-nodes)",
        current_step_locked(s), cap));
  }
}

}  // namespace nhgen

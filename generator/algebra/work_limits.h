// Bounded symbolic work. Exact algebra on a user's system can grow without
// bound (nested functions, huge powers, deep brackets); nhgen never hangs on
// it silently. Every expensive step names itself with a WorkStep; growth is
// checked with check_work() between GiNaC operations, and a watchdog ends the
// process with the same message if a single GiNaC call outlives the deadline.
//
// A limit reached is neither a spec error nor a bug: exit status 4, one line
// naming the step, what was reached and the option that raises the limit.
#pragma once
#include <ginac/ginac.h>

#include <cstddef>
#include <stdexcept>
#include <string>

namespace nhgen {

struct WorkLimits {
  double seconds = 120;          // wall-clock budget of the symbolic work of one command (0: none)
  size_t max_nodes = 2000000;    // largest expression tree (nodes) any step may build
};

class WorkLimitError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

constexpr int kExitWorkLimit = 4;

// Process-wide: set once by the command line; starts the clock and the watchdog.
void set_work_limits(const WorkLimits& limits);
const WorkLimits& work_limits();
// The symbolic work is over (its result is being printed, or an error is):
// the watchdog stands down, so that slow destructors or output never trip it.
void end_symbolic_work();

// Names the step in progress for messages ("bracket [g1,[g1,g2]]"); nests.
class WorkStep {
 public:
  explicit WorkStep(std::string what);
  ~WorkStep();
  WorkStep(const WorkStep&) = delete;
  WorkStep& operator=(const WorkStep&) = delete;
};

// Throws WorkLimitError when the deadline has passed or e exceeds max_nodes.
void check_work(const GiNaC::ex& e);
void check_deadline();

// Number of nodes of e's tree, counted up to `cap` (returns cap + 1 past it).
size_t expression_nodes(const GiNaC::ex& e, size_t cap);

}  // namespace nhgen

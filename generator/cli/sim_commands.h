// nhgen generate / run / sweep: emit a system's code, compile it (cached by
// content hash), and run the standalone simulator it builds. The compiler and
// the simulator run as children (build/child_process.h): interrupts reach them.
// Each command's output folder appears complete or not at all (written into a
// temporary sibling and swapped into place); docs/simulation.md.
#pragma once
#include <stdexcept>
#include <string>

namespace nhgen {

struct SimCommand {
  std::string spec, out, method;
  long samples = 0;     // sweep: 0 = the spec's
  int threads = 0;      // sweep: 0 = all cores
  long long seed = -1;  // sweep: -1 = the spec's
  int ranks = 0;        // sweep: > 0 runs the simulator on that many MPI ranks (mpirun -n)
  bool resume = false;  // sweep: go on from the journal an interrupted sweep left beside DIR
  std::string integrator = "rk4";
  std::string runtime_dir;  // generate: as written into CMakeLists.txt (empty: relative path to runtime/)
  bool quiet = false;   // no compiler/progress chatter on stderr
  bool no_compile = false;  // run: the in-process simulator (sim/interpreted_run.h), no C++ compiler
  bool python = false;  // generate: also the pybind11 module python.cpp
};

// The generated simulator refused the command (exit status 2) and said why on
// stderr: nhgen exits 2 too, adding nothing (a resumed sweep that is another sweep's).
struct SimulatorRefused : std::runtime_error {
  using std::runtime_error::runtime_error;
};

int generate_command(const SimCommand& c);
int run_command(const SimCommand& c);
int sweep_command(const SimCommand& c);

}  // namespace nhgen

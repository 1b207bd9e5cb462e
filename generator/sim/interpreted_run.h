// `nhgen run --no-compile`: a quick look without a C++ compiler. The spec's
// closed loop runs in this process, its expressions evaluated by CompiledLaw,
// with the generated simulator's semantics (the run loop of
// runtime/nhgen/simulate.hpp: checks, events, metrics, logging), and the
// simulator application (runtime/simulator) writes the same files as the
// compiled `sim run` (summary.json, run_<k>.csv). Slower per step than
// generated code, and RK4 only.
#pragma once
#include <string>
#include <vector>

#include "spec/spec.h"
#include "synthesis/control_law.h"
#include "transform/chained_form.h"

namespace nhgen {

// Runs `sim run` with the arguments after the command (e.g. {"--out", DIR,
// "--log-stride", "10"}) on the in-process model; returns its exit status
// (runtime/simulator: 0 done, 1 an output could not be written, 2 bad arguments,
// 3 internal error).
// Not reentrant: one interpreted run at a time in a process.
int run_interpreted(const Spec& sys, const ChainedForm* chained, const ControlLaw& law,
                    const std::vector<std::string>& sim_run_args);

}  // namespace nhgen

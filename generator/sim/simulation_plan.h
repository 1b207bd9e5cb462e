// How big one simulation is, decided before anything is emitted or compiled
// (docs/simulation.md): a spec whose t_final / step passes kMaxStepsPerRun is
// refused (exit 2, at simulation.t_final); the CSV of a run keeps one step in
// k so that it has at most kMaxCsvRows rows (summary.json says k as log_stride).
#pragma once
#include "spec/spec.h"

namespace nhgen {

constexpr double kMaxStepsPerRun = 1e8;
constexpr long long kMaxCsvRows = 100000;

// Throws SpecError past kMaxStepsPerRun; returns the CSV log stride.
long long plan_simulation(const Spec& sys);

// A sweep samples simulation.sweep.box: throws SpecError (at the simulation
// block, or the spec's first line) when the spec has none.
void check_sweep_box(const Spec& sys);

}  // namespace nhgen

#include "sim/simulation_plan.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace nhgen {
namespace {

// t_final's location; the spec's first line when it has no simulation block.
SourceLocation t_final_location(const SimulationSpec& sim, const std::string& file) {
  return sim.t_final_where.line > 0 ? sim.t_final_where : SourceLocation{file, 1, 1};
}

}  // namespace

long long plan_simulation(const Spec& sys) {
  const SimulationSpec sim = sys.simulation ? *sys.simulation : SimulationSpec{};
  const double periods = sim.t_final / sim.step;
  if (!(periods <= kMaxStepsPerRun))
    throw SpecError(t_final_location(sim, sys.source_file), "simulation.t_final",
                    fmt::format("t_final / step = {:g} / {:g} = {:.3g} integration steps per run, more than the "
                                "limit of {:.0e} (docs/simulation.md): shorten t_final or lengthen simulation.step",
                                sim.t_final, sim.step, periods, kMaxStepsPerRun));
  const long long n = std::max(1LL, std::llround(periods));
  // rows: every stride-th of the n periods, and the final sample
  return std::max(1LL, (n + kMaxCsvRows - 2) / (kMaxCsvRows - 1));
}

void check_sweep_box(const Spec& sys) {
  const auto& sim = sys.simulation;
  if (!sim || !sim->sweep || sim->sweep->box.empty())
    throw SpecError(sim ? sim->where : SourceLocation{sys.source_file, 1, 1}, "simulation.sweep.box",
                    "a sweep needs simulation.sweep.box (the ranges of the initial conditions to sample)");
}

}  // namespace nhgen

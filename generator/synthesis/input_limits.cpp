#include "synthesis/input_limits.h"

#include <fmt/format.h>

#include <cmath>
#include <limits>

#include "algebra/nonsmooth.h"

using namespace GiNaC;

namespace nhgen {

namespace {

// max(a_0, a_1, ...) as nested max2 (the law's nonsmooth vocabulary).
ex max_of(const std::vector<ex>& v) {
  ex m = v.front();
  for (size_t i = 1; i < v.size(); ++i) m = max2(m, v[i]);
  return m;
}

}  // namespace

double symmetric_input_bound(const Spec& sys) {
  double b = std::numeric_limits<double>::infinity();
  for (const auto& l : sys.limits)
    if (l) b = std::min(b, std::min(-l->lo, l->hi));
  return b;
}

ControlLaw time_scaled(const Spec& sys, ControlLaw law) {
  const symbol tau("tau"), lambda("lambda_u");
  const exmap clock{{law.time, tau}};
  auto on_clock = [&clock](ex& e) { e = e.subs(clock); };

  for (auto& d : law.common) on_clock(d.value);
  for (auto& [name, e] : law.monitors) on_clock(e);
  for (Mode& md : law.modes) {
    for (auto& d : md.definitions) on_clock(d.value);
    for (auto& e : md.inputs) on_clock(e);
    for (auto& e : md.internal_rates) on_clock(e);
    for (auto& e : md.chained_inputs) on_clock(e);
    for (auto& e : md.nominal_chained_inputs) on_clock(e);
    for (Transition& tr : md.transitions) {
      on_clock(tr.guard);
      for (auto& [i, e] : tr.latches) on_clock(e);
      for (LatchSolve& s : tr.solves) {
        for (auto& e : s.matrix) on_clock(e);
        for (auto& e : s.rhs) on_clock(e);
      }
    }
    // lambda from this mode's inputs: u_i / hi_i > 1 above the range, u_i / lo_i > 1 below it
    std::vector<ex> ratios{1};
    for (size_t j = 0; j < sys.limits.size() && j < md.inputs.size(); ++j)
      if (sys.limits[j] && !md.inputs[j].is_zero()) {
        ratios.push_back(md.inputs[j] / numeric(sys.limits[j]->hi));
        ratios.push_back(md.inputs[j] / numeric(sys.limits[j]->lo));
      }
    const ex scale = ratios.size() == 1 ? ex(1) : 1 / max_of(ratios);
    md.definitions.push_back({lambda, scale, "input scaling to the limits, in (0, 1]"});
    for (auto& e : md.inputs) e = e * lambda;
    for (auto& e : md.internal_rates) e = e * lambda;
    for (auto& e : md.chained_inputs) e = e * lambda;
    md.internal_rates.push_back(lambda);  // the clock
  }
  // reset happens at t0 = tau(t0): initial values keep t
  law.internal.push_back({tau, law.time, "the law's clock: dtau/dt = lambda (t when no input is at a limit)"});
  law.monitors.push_back({"tau", tau});

  std::string ranges;
  for (size_t j = 0; j < sys.limits.size(); ++j)
    if (sys.limits[j])
      ranges += fmt::format("{}{} in [{:g}, {:g}]", ranges.empty() ? "" : ", ", sys.input_names[j], sys.limits[j]->lo,
                            sys.limits[j]->hi);
  law.notes.push_back(fmt::format(
      "inputs time-scaled to the limits ({}): u = lambda u_nom, lambda = 1 / max(1, u_i/hi_i, u_i/lo_i) in (0, 1] "
      "(beyond-chained note 6.1). The path is the one without limits, run more slowly: the law's clock tau "
      "(dtau/dt = lambda) replaces t in its guards, latches and time-varying terms, and every certificate's V' is "
      "multiplied by lambda > 0 (its sign, and so the claim, is kept; the decay rate in t is not)",
      ranges));
  if (!sys.perturbations.empty())
    law.notes.push_back("time scaling is exact for the nominal driftless model only: a perturbation acts in t, not in "
                        "tau, so it weighs more where lambda < 1");
  return law;
}

}  // namespace nhgen

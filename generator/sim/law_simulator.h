// A reference closed-loop simulation of a ControlLaw on the real plant,
// evaluated from the expressions (no generated code): RK4 with the input held
// over each step, the law's hybrid semantics exactly as in control_law.h.
// Used by the tests and as the independent check of the emitted simulator.
#pragma once
#include <string>
#include <vector>

#include "spec/spec.h"
#include "synthesis/control_law.h"
#include "transform/chained_form.h"

namespace nhgen {

struct LawSimOptions {
  double dt = 1e-3;
  double t_final = 20;
  bool perturbed = true;   // apply the spec's perturbations
  int log_every = 0;       // keep every k-th sample in the trajectory (0: none)
};

struct LawSimResult {
  bool finite = true;              // no NaN/inf anywhere
  double t_end = 0;                // where it stopped (t_final unless not finite)
  std::vector<double> final_state;
  double final_norm = 0;             // |x - target| (target: simulation.target, else the origin; tracking: x_d(t_end))
  double max_abs_input = 0;
  double control_effort = 0;       // integral of |u|^2 dt
  double chattering = 0;           // total variation of u, sum of |u_k+1 - u_k|_1
  double time_at_limit = 0;        // dt times the periods with an input at its spec limit (or beyond)
  double time_clipped = 0;         // ... with the law asking beyond a limit (the actuator saturated)
  std::vector<double> norm_history;  // |x - target| (tracking: |x - x_d(t)|) at every step (index k: t = k dt)
  std::vector<double> final_reference;  // a tracking law's x_d(t_end)
  bool reference_lost = false;          // Phi(x_d) = z_d(t) had no solution Newton found (the run stopped)
  std::vector<std::string> modes_visited;
  std::vector<double> final_monitors;
  std::vector<std::vector<double>> trajectory;  // sampled states (log_every)
  // sup{t : |x(t)| > r} (0 if always inside); negative when |x(t_end)| > r.
  double settling_time(double r, double dt) const;
};

LawSimResult simulate_law(const Spec& sys, const ChainedForm* chained, const ControlLaw& law,
                          const std::vector<double>& x0, const LawSimOptions& options);

}  // namespace nhgen

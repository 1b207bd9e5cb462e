#include "sim/law_simulator.h"

#include <algorithm>
#include <cmath>

#include "sim/compiled_law.h"
#include "sim/rk4_step.h"

using namespace GiNaC;

namespace nhgen {

double LawSimResult::settling_time(double r, double dt) const {
  if (norm_history.empty() || norm_history.back() > r) return -1;
  for (size_t k = norm_history.size(); k-- > 0;)
    if (norm_history[k] > r) return (k + 1) * dt;
  return 0;
}

LawSimResult simulate_law(const Spec& sys, const ChainedForm* chained, const ControlLaw& law,
                          const std::vector<double>& x0, const LawSimOptions& opt) {
  CompiledLaw cl(sys, chained, law, opt.dt, opt.perturbed);
  const size_t n = cl.n(), m = cl.m();
  LawSimResult res;
  cl.reset(0.0, x0.data());
  std::vector<double> x(x0), u(m), u_prev(m, 0.0);
  Rk4Scratch scratch(n);
  const auto plant = [&](double tt, const double* at, double* dx) { cl.rhs(tt, at, u.data(), dx); };
  const long steps = std::lround(opt.t_final / opt.dt);
  auto finite = [](const std::vector<double>& v) {
    return std::all_of(v.begin(), v.end(), [](double a) { return std::isfinite(a); });
  };
  // norms are distances to the target, or for a tracking law to the reference
  // x_d(t) = Phi^-1(z_d(t)), solved by Newton at every sample from the previous one
  std::vector<double> target = cl.reference_initial();
  bool reference_ok = !cl.has_reference() || cl.reference_state(0.0, target);
  auto norm = [&target](const std::vector<double>& v) {
    double s = 0;
    for (size_t i = 0; i < v.size(); ++i) s += (v[i] - target[i]) * (v[i] - target[i]);
    return std::sqrt(s);
  };
  res.norm_history.reserve(steps + 1);
  res.norm_history.push_back(norm(x));
  for (long k = 0; k < steps; ++k) {
    const double t = k * opt.dt;
    cl.step(t, x.data(), u.data());
    if (!finite(u) || !finite(x)) {
      res.finite = false;
      res.t_end = t;
      break;
    }
    // the actuator saturates at the spec's limits (as runtime/nhgen/simulate.hpp's saturate)
    const int at_limit = cl.saturate(u.data());
    if (at_limit > 0) res.time_at_limit += opt.dt;
    if (at_limit > 1) res.time_clipped += opt.dt;
    double un = 0, tv = 0;
    for (size_t j = 0; j < m; ++j) {
      un += u[j] * u[j];
      res.max_abs_input = std::max(res.max_abs_input, std::fabs(u[j]));
      if (k > 0) tv += std::fabs(u[j] - u_prev[j]);
    }
    res.control_effort += un * opt.dt;
    res.chattering += tv;
    u_prev = u;
    rk4_step(plant, t, opt.dt, x, scratch);  // u held over the step, rounded as the generated simulator
    if (cl.has_reference() && reference_ok) reference_ok = cl.reference_state(t + opt.dt, target);
    if (!reference_ok) {  // as the runtime's reference_lost: the run stops
      res.reference_lost = true;
      res.t_end = t + opt.dt;
      break;
    }
    res.norm_history.push_back(norm(x));
    if (opt.log_every > 0 && k % opt.log_every == 0) res.trajectory.push_back(x);
    res.t_end = t + opt.dt;
    res.final_monitors.assign(cl.monitors(), cl.monitors() + cl.nmon());
  }
  for (int mi : cl.modes_visited()) res.modes_visited.push_back(law.modes[mi].name);
  if (!finite(x)) res.finite = false;
  res.final_state = x;
  res.final_norm = norm(x);
  if (cl.has_reference()) res.final_reference = target;
  return res;
}

}  // namespace nhgen

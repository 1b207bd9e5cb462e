#include "sim/interpreted_run.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>

#include "algebra/internal_error.h"
#include "nhgen/run_metrics.hpp"
#include "nhgen/simulator.hpp"
#include "sim/compiled_law.h"
#include "sim/rk4_step.h"

namespace nhgen {

namespace {

// What the SimulateFn reads: the application calls a plain function pointer.
struct Interpreted {
  CompiledLaw* law = nullptr;
  const ModelInfo* info = nullptr;
};
Interpreted g_model;

bool all_finite(const std::vector<double>& v) {
  return std::all_of(v.begin(), v.end(), [](double a) { return std::isfinite(a); });
}

// What ends the run before a step, in the order the generated loop checks it.
std::optional<EventKind> stop_before_step(const CompiledLaw& cl, const std::vector<double>& x, bool reference_ok) {
  if (!all_finite(x)) return EventKind::nonfinite_state;
  if (!cl.in_domain(x.data())) return EventKind::left_domain;
  if (!reference_ok) return EventKind::reference_lost;
  return std::nullopt;
}

// The run loop of runtime/nhgen/simulate.hpp (detail::run_loop), step for step,
// on run-time sizes: the same order of checks, events, metrics and logging.
RunResult interpreted_loop(const double* x0, const SimOptions& opt, Logger* log) {
  if (opt.integrator != Integrator::rk4)
    throw std::invalid_argument("nhgen run --no-compile integrates with RK4 only");
  CompiledLaw& cl = *g_model.law;
  const ModelInfo& info = *g_model.info;
  const size_t n = cl.n(), m = cl.m();
  const double dt = info.dt;
  const long long N = std::llround((opt.t_final ? *opt.t_final : info.t_final) / dt);
  const double r2 = info.success_radius * info.success_radius;
  const long long stride = opt.log_stride < 1 ? 1 : opt.log_stride;
  const int substeps = opt.rk4_substeps < 1 ? 1 : opt.rk4_substeps;

  RunResult res;
  res.initial_condition.assign(x0, x0 + n);
  std::vector<double> x(x0, x0 + n), u(m, 0.0), u_prev(m, 0.0), z(cl.nz() + 1, 0.0);
  Rk4Scratch scratch(n);
  const auto plant = [&](double tt, const double* at, double* dx) { cl.rhs(tt, at, u.data(), dx); };
  cl.reset(0.0, x.data());

  auto event = [&](EventKind kind, double t) {
    res.events.push_back(Event{t, kind, x});
    if (aborts(kind)) res.abort_reason = kind;
  };
  auto log_row = [&](double t) {
    cl.to_chained(x.data(), z.data());
    log->row(t, x.data(), z.data(), u.data(), cl.monitors(), cl.mode());
  };
  const bool tracking = cl.has_reference();
  bool reference_ok = true;
  std::vector<double> xd = cl.reference_initial();  // the target, or x_d(t) of a tracking law
  if (tracking) reference_ok = cl.reference_state(0.0, xd);
  auto dist2 = [&]() {
    double s = 0;
    for (size_t i = 0; i < n; ++i) s += (x[i] - xd[i]) * (x[i] - xd[i]);
    return s;
  };
  detail::RunMetrics mt;
  long long k = 0;
  double t = 0;
  for (;; ++k) {
    t = static_cast<double>(k) * dt;
    if (const auto stop = stop_before_step(cl, x, reference_ok)) {
      event(*stop, t);
      break;
    }
    // as the generated loop: a controller that computes the margin with its
    // step steps first; the last sample k = N has no step
    const bool step_first = cl.has_controller_margin() && k < N;
    if (step_first) cl.step(t, x.data(), u.data());
    const double margin = step_first ? cl.controller_margin() : cl.singular_margin(x.data());
    const bool near = margin < info.singular_threshold;
    if (near && !mt.was_near) event(EventKind::near_singular, t);
    mt.state(margin, near, dist2(), r2, tracking, k);
    if (k == N) break;
    if (near) ++mt.near_count;

    if (!step_first) cl.step(t, x.data(), u.data());
    if (!all_finite(u)) {
      event(EventKind::nonfinite_input, t);
      break;
    }
    const int at_limit = cl.saturate(u.data());  // the plant gets what the actuator gives
    mt.input(u, u_prev, at_limit, k);
    u_prev = u;
    if (log && k % stride == 0) log_row(t);

    if (tracking) reference_ok = cl.reference_state(static_cast<double>(k + 1) * dt, xd);
    const double h = dt / substeps;
    for (int s = 0; s < substeps; ++s) rk4_step(plant, substeps == 1 ? t : t + s * h, substeps == 1 ? dt : h, x, scratch);
  }
  if (log) log_row(t);

  res.t_end = t;
  res.steps = std::min(k, N);
  res.integrator_steps = res.steps * substeps;
  res.rejected_steps = 0;
  res.final_state = x;
  res.final_norm = std::sqrt(dist2());
  res.final_mode = cl.mode();
  mt.finish(res, dt, info.success_radius, tracking, xd);
  return res;
}

ModelInfo model_info(const Spec& sys, const ChainedForm* cf, const ControlLaw& law) {
  const SimulationSpec sim = sys.simulation ? *sys.simulation : SimulationSpec{};
  ModelInfo info;
  info.system = sys.name;
  info.method = law.method;
  info.nx = sys.n();
  info.nu = sys.m();
  info.nz = cf ? cf->coordinates.size() : 0;
  info.nmon = law.monitors.size();
  info.nmodes = law.modes.size();
  info.dt = sim.step;
  info.t_final = sim.t_final;
  info.success_radius = sim.success_radius;
  info.singular_threshold = sim.singular_threshold;
  info.target = sys.target();
  if (sys.has_limits())
    for (const auto& l : sys.limits) {
      info.input_lo.push_back(l ? l->lo : -std::numeric_limits<double>::infinity());
      info.input_hi.push_back(l ? l->hi : std::numeric_limits<double>::infinity());
    }
  info.state_names = sys.state_names;
  info.input_names = sys.input_names;
  if (cf) info.chained_names = cf->state_names;
  for (const auto& [name, e] : law.monitors) info.monitor_names.push_back(name);
  for (const auto& md : law.modes) info.mode_names.push_back(md.name);
  return info;
}

}  // namespace

int run_interpreted(const Spec& sys, const ChainedForm* chained, const ControlLaw& law,
                    const std::vector<std::string>& sim_run_args) {
  NHGEN_ASSERT(!g_model.law, "run_interpreted: one interpreted run at a time");
  const SimulationSpec sim = sys.simulation ? *sys.simulation : SimulationSpec{};
  CompiledLaw cl(sys, chained, law, sim.step);
  const ModelInfo info = model_info(sys, chained, law);
  CompiledModel model;
  model.info = info;
  model.rk4 = &interpreted_loop;
  model.reentrant = false;  // one CompiledLaw and its scratch, g_model
  SimConfig cfg;
  for (const auto& ic : sim.initial_conditions) {
    std::vector<double> x0;
    for (const auto& e : ic) x0.push_back(GiNaC::ex_to<GiNaC::numeric>(GiNaC::evalf(e)).to_double());
    cfg.initial_conditions.push_back(x0);
  }
  std::vector<std::string> words = {"sim", "run"};
  words.insert(words.end(), sim_run_args.begin(), sim_run_args.end());
  std::vector<char*> argv;
  for (auto& w : words) argv.push_back(w.data());
  argv.push_back(nullptr);
  g_model = {&cl, &info};
  int status = 0;
  try {
    status = sim_main(static_cast<int>(words.size()), argv.data(), model, cfg);
  } catch (...) {
    g_model = {};
    throw;
  }
  g_model = {};
  return status;
}

}  // namespace nhgen

#include "sim/law_simulator.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <memory>

#include "eval/compiled_expr.h"
#include "nhgen/ls_steering.hpp"
#include "transform/plant_model.h"
#include "spec/spec_error.h"

using namespace GiNaC;

namespace nhgen {

namespace {

struct CompiledTransition {
  int target;
  std::unique_ptr<CompiledExprs> guard;    // one output
  std::vector<int> latch_index;
  std::unique_ptr<CompiledExprs> values;   // latches, then each solve's matrix and rhs
  std::vector<const LatchSolve*> solves;
};

struct CompiledMode {
  std::unique_ptr<CompiledExprs> outputs;  // inputs, internal rates, monitors
  std::vector<CompiledTransition> transitions;
};

// The run-time planner of a steering law, its fields evaluated from the
// expressions (the generated controller evaluates them from emitted code).
class SteeringController {
 public:
  using Planner = LsSteering<16, 4, 64, 1024, 4096>;
  SteeringController(const System& sys, const SteeringPlanner& p, double dt) : sys_(sys), plan_(p) {
    const exmap params = sys.parameter_values();
    const size_t n = sys.n(), s = p.fields.size();
    std::vector<ex> B, G;
    for (size_t i = 0; i < n; ++i)
      for (size_t j = 0; j < s; ++j) B.push_back(p.fields[j][i].subs(params));
    for (size_t i = 0; i < n; ++i)
      for (size_t j = 0; j < sys.m(); ++j) G.push_back(p.fields[j][i].subs(params));
    std::vector<symbol> vars(sys.state.begin(), sys.state.end());
    fields_ = std::make_unique<CompiledExprs>(B, vars);
    inputs_ = std::make_unique<CompiledExprs>(G, vars);
    for (const auto& node : p.hall) nodes_.push_back(HallNode{node.left, node.right, node.generator});
    Planner::Config c;
    c.n = static_cast<int>(n);
    c.m = static_cast<int>(sys.m());
    c.r = p.step;
    c.s = static_cast<int>(s);
    c.hall = nodes_.data();
    c.dt = dt;
    c.max_input = p.max_input;
    c.max_amplitude = p.max_amplitude;
    c.plan_steps = p.plan_steps;
    c.predict_substeps = p.predict_substeps;
    c.max_halvings = p.max_halvings;
    c.corrections = p.corrections;
    planner_ = std::make_unique<Planner>();
    NHGEN_ASSERT(planner_->configure(c), "simulate_law: the steering plan exceeds the reference planner's capacity");
    for (const auto& name : sys.state_names) {
      auto it = sys.domain.find(name);
      lo_.push_back(it == sys.domain.end() ? -INFINITY : it->second.lo_value);
      hi_.push_back(it == sys.domain.end() ? INFINITY : it->second.hi_value);
    }
  }
  // u (m values) then the monitors lambda, predicted distance, plan status
  void step(const double* x, double* out) {
    auto fields = [this](const double* at, double* B) { fields_->eval(at, B); };
    auto inputs = [this](const double* at, double* G) { inputs_->eval(at, G); };
    auto in_domain = [this](const double* at) {
      for (size_t i = 0; i < lo_.size(); ++i)
        if (!(at[i] > lo_[i] && at[i] < hi_[i])) return false;
      return true;
    };
    planner_->step(x, plan_.goal.data(), out, fields, inputs, in_domain);
    const size_t m = sys_.m();
    out[m] = planner_->lambda();
    out[m + 1] = planner_->predicted_distance();
    out[m + 2] = planner_->status();
  }

 private:
  const System& sys_;
  const SteeringPlanner& plan_;
  std::unique_ptr<CompiledExprs> fields_, inputs_;
  std::vector<HallNode> nodes_;
  std::unique_ptr<Planner> planner_;
  std::vector<double> lo_, hi_;
};

}  // namespace

double LawSimResult::settling_time(double r, double dt) const {
  if (norm_history.empty() || norm_history.back() > r) return -1;
  for (size_t k = norm_history.size(); k-- > 0;)
    if (norm_history[k] > r) return (k + 1) * dt;
  return 0;
}

LawSimResult simulate_law(const System& sys, const ChainedForm* chained, const ControlLaw& law,
                          const std::vector<double>& x0, const LawSimOptions& opt) {
  const size_t n = sys.n(), m = sys.m(), ni = law.internal.size(), nl = law.latched.size();
  const size_t nmon = law.monitors.size();
  exmap params = sys.parameter_values();
  // controller variables: x, t, internal, latched
  std::vector<symbol> vars(sys.state.begin(), sys.state.end());
  vars.push_back(law.time);
  for (const auto& v : law.internal) vars.push_back(v.symbol);
  for (const auto& v : law.latched) vars.push_back(v.symbol);
  DefinitionSubstitution common(params);
  common.define(law.common);

  std::vector<CompiledMode> modes(law.modes.size());
  std::unique_ptr<SteeringController> steer;
  if (law.steering) steer = std::make_unique<SteeringController>(sys, *law.steering, opt.dt);
  for (size_t mi = 0; mi < law.modes.size() && !steer; ++mi) {
    const Mode& md = law.modes[mi];
    DefinitionSubstitution f = common;
    f.define(md.definitions);
    std::vector<ex> outs;
    for (const ex& e : md.inputs) outs.push_back(f(e));
    for (const ex& e : md.internal_rates) outs.push_back(f(e));
    for (const auto& [name, e] : law.monitors) outs.push_back(f(e));
    modes[mi].outputs = std::make_unique<CompiledExprs>(outs, vars);
    for (const auto& tr : md.transitions) {
      CompiledTransition ct;
      ct.target = law.mode_index(tr.target);
      NHGEN_ASSERT(ct.target >= 0, "simulate_law: unknown mode " + tr.target);
      ct.guard = std::make_unique<CompiledExprs>(std::vector<ex>{f(tr.guard)}, vars);
      std::vector<ex> vals;
      for (const auto& [idx, e] : tr.latches) {
        ct.latch_index.push_back(idx);
        vals.push_back(f(e));
      }
      for (const auto& s : tr.solves) {
        for (const ex& e : s.matrix) vals.push_back(f(e));
        for (const ex& e : s.rhs) vals.push_back(f(e));
        ct.solves.push_back(&s);
      }
      ct.values = std::make_unique<CompiledExprs>(vals, vars);
      modes[mi].transitions.push_back(std::move(ct));
    }
  }
  std::vector<ex> init;
  for (const auto& v : law.internal) init.push_back(common(v.initial));
  for (const auto& v : law.latched) init.push_back(common(v.initial));
  CompiledExprs initial(init, vars);

  PlantModel pm = plant_model(sys, chained);
  std::vector<symbol> pvars(sys.state.begin(), sys.state.end());
  for (const auto& u : sys.inputs) pvars.push_back(u);
  pvars.push_back(sys.time);
  std::vector<ex> rhs;
  for (const ex& e : opt.perturbed ? pm.rhs : pm.nominal_rhs) rhs.push_back(e.subs(params));
  CompiledExprs plant(rhs, pvars);

  LawSimResult res;
  std::vector<double> cv(vars.size(), 0.0);  // x, t, internal, latched
  std::copy(x0.begin(), x0.end(), cv.begin());
  cv[n] = 0;
  {
    std::vector<double> iv(ni + nl);
    initial.eval(cv.data(), iv.data());
    std::copy(iv.begin(), iv.end(), cv.begin() + n + 1);
  }
  int mode = law.mode_index(law.initial_mode);
  NHGEN_ASSERT(mode >= 0, "simulate_law: unknown initial mode");
  res.modes_visited.push_back(law.modes[mode].name);
  std::vector<double> x(x0), out(m + ni + nmon), u(m), u_prev(m, 0.0), pin(n + m + 1), k1(n), k2(n), k3(n), k4(n), xt(n);
  const long steps = std::lround(opt.t_final / opt.dt);
  auto finite = [](const std::vector<double>& v) {
    return std::all_of(v.begin(), v.end(), [](double a) { return std::isfinite(a); });
  };
  auto f = [&](double t, const std::vector<double>& xs, std::vector<double>& dx) {
    std::copy(xs.begin(), xs.end(), pin.begin());
    std::copy(u.begin(), u.end(), pin.begin() + n);
    pin[n + m] = t;
    plant.eval(pin.data(), dx.data());
  };
  // norms are distances to the target, or for a tracking law to the reference
  // x_d(t) = Phi^-1(z_d(t)), solved by Newton at every sample from the previous one
  std::vector<double> target = sys.target();
  std::unique_ptr<CompiledExprs> ref_z, ref_phi, ref_jac;
  if (law.reference) {
    std::vector<ex> jac;
    for (const ex& p : law.reference->coordinates)
      for (const auto& xs : sys.state) jac.push_back(p.diff(xs));
    std::vector<symbol> xv(sys.state.begin(), sys.state.end());
    ref_z = std::make_unique<CompiledExprs>(law.reference->chained, std::vector<symbol>{sys.time});
    ref_phi = std::make_unique<CompiledExprs>(law.reference->coordinates, xv);
    ref_jac = std::make_unique<CompiledExprs>(jac, xv);
    target = law.reference->initial_state;
  }
  // Newton's buffers, allocated once per run
  std::vector<double> ref_zd(n), ref_zk(n), ref_J(n * n);
  Eigen::MatrixXd ref_M(n, n);
  Eigen::VectorXd ref_r(n), ref_dx(n);
  Eigen::PartialPivLU<Eigen::MatrixXd> ref_lu(static_cast<Eigen::Index>(n));
  auto reference_state = [&](double t) -> bool {  // target <- x_d(t), Newton from its value; false: lost
    ref_z->eval(&t, ref_zd.data());
    for (int it = 0; it < 30; ++it) {
      ref_phi->eval(target.data(), ref_zk.data());
      ref_jac->eval(target.data(), ref_J.data());
      for (size_t i = 0; i < n; ++i) {
        ref_r(i) = ref_zk[i] - ref_zd[i];
        for (size_t j = 0; j < n; ++j) ref_M(i, j) = ref_J[i * n + j];
      }
      ref_lu.compute(ref_M);
      ref_dx = ref_lu.solve(ref_r);
      double step = 0;
      for (size_t i = 0; i < n; ++i) {
        target[i] -= ref_dx(i);
        step = std::max(step, std::fabs(ref_dx(i)) / (1 + std::fabs(target[i])));
      }
      if (step <= 1e-15) return true;
      if (!std::isfinite(step)) return false;
    }
    ref_phi->eval(target.data(), ref_zk.data());
    double z_err = 0;
    for (size_t i = 0; i < n; ++i) z_err = std::max(z_err, std::fabs(ref_zk[i] - ref_zd[i]) / (1 + std::fabs(ref_zd[i])));
    return z_err < 1e-9;
  };
  bool reference_ok = !law.reference || reference_state(0.0);
  auto norm = [&target](const std::vector<double>& v) {
    double s = 0;
    for (size_t i = 0; i < v.size(); ++i) s += (v[i] - target[i]) * (v[i] - target[i]);
    return std::sqrt(s);
  };
  res.norm_history.reserve(steps + 1);
  res.norm_history.push_back(norm(x));
  for (long k = 0; k < steps; ++k) {
    const double t = k * opt.dt;
    std::copy(x.begin(), x.end(), cv.begin());
    cv[n] = t;
    for (int hop = 0; hop < law.max_transitions_per_step && !steer; ++hop) {
      bool fired = false;
      for (auto& tr : modes[mode].transitions) {
        double g;
        tr.guard->eval(cv.data(), &g);
        if (!(g >= 0)) continue;
        std::vector<double> vals(tr.values->outputs());
        tr.values->eval(cv.data(), vals.data());
        for (size_t i = 0; i < tr.latch_index.size(); ++i) cv[n + 1 + ni + tr.latch_index[i]] = vals[i];
        size_t at = tr.latch_index.size();
        for (const LatchSolve* s : tr.solves) {
          const int kdim = static_cast<int>(s->rhs.size());
          Eigen::MatrixXd M(kdim, kdim);
          Eigen::VectorXd b(kdim);
          for (int r = 0; r < kdim; ++r)
            for (int c = 0; c < kdim; ++c) M(r, c) = vals[at++];
          for (int r = 0; r < kdim; ++r) b(r) = vals[at++];
          Eigen::VectorXd sol = M.partialPivLu().solve(b);
          for (int r = 0; r < kdim; ++r) cv[n + 1 + ni + s->targets[r]] = sol(r);
        }
        mode = tr.target;
        if (res.modes_visited.back() != law.modes[mode].name) res.modes_visited.push_back(law.modes[mode].name);
        fired = true;
        break;
      }
      if (!fired) break;
    }
    if (steer) {
      NHGEN_ASSERT(ni == 0 && nmon == 3, "simulate_law: a steering law has no internal states and three monitors");
      steer->step(x.data(), out.data());
    } else {
      modes[mode].outputs->eval(cv.data(), out.data());
    }
    std::copy(out.begin(), out.begin() + m, u.begin());
    if (!finite(u) || !finite(x)) {
      res.finite = false;
      res.t_end = t;
      break;
    }
    // the actuator saturates at the spec's limits (as runtime/nhgen/simulate.hpp's saturate)
    int at_limit = 0;
    for (size_t j = 0; j < sys.limits.size(); ++j) {
      if (!sys.limits[j]) continue;
      const double lo = sys.limits[j]->lo, hi = sys.limits[j]->hi;
      if (u[j] > hi + 1e-9 * std::fabs(hi) || u[j] < lo - 1e-9 * std::fabs(lo)) at_limit = 2;
      else if (at_limit == 0 && (u[j] >= hi - 1e-9 * std::fabs(hi) || u[j] <= lo + 1e-9 * std::fabs(lo))) at_limit = 1;
      u[j] = std::min(hi, std::max(lo, u[j]));
    }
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
    for (size_t i = 0; i < ni; ++i) cv[n + 1 + i] += opt.dt * out[m + i];
    // classical RK4 with u held over the step
    f(t, x, k1);
    for (size_t i = 0; i < n; ++i) xt[i] = x[i] + 0.5 * opt.dt * k1[i];
    f(t + 0.5 * opt.dt, xt, k2);
    for (size_t i = 0; i < n; ++i) xt[i] = x[i] + 0.5 * opt.dt * k2[i];
    f(t + 0.5 * opt.dt, xt, k3);
    for (size_t i = 0; i < n; ++i) xt[i] = x[i] + opt.dt * k3[i];
    f(t + opt.dt, xt, k4);
    for (size_t i = 0; i < n; ++i) x[i] += opt.dt / 6.0 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
    if (law.reference && reference_ok) reference_ok = reference_state(t + opt.dt);
    if (!reference_ok) {  // as the runtime's reference_lost: the run stops
      res.reference_lost = true;
      res.t_end = t + opt.dt;
      break;
    }
    res.norm_history.push_back(norm(x));
    if (opt.log_every > 0 && k % opt.log_every == 0) res.trajectory.push_back(x);
    res.t_end = t + opt.dt;
    res.final_monitors.assign(out.begin() + m + ni, out.end());
  }
  if (!finite(x)) res.finite = false;
  res.final_state = x;
  res.final_norm = norm(x);
  if (law.reference) res.final_reference = target;
  return res;
}

}  // namespace nhgen

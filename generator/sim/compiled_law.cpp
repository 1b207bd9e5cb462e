#include "sim/compiled_law.h"

#include <algorithm>
#include <cmath>

#include "algebra/internal_error.h"
#include "eval/compiled_expr.h"
#include "nhgen/dense_solve.hpp"
#include "nhgen/ls_steering.hpp"
#include "sim/rk4_step.h"
#include "synthesis/mode_pass.h"
#include "transform/plant_model.h"

using namespace GiNaC;

namespace nhgen {

namespace {

struct CompiledTransition {
  int target;
  std::vector<int> latch_index;
  // latches, then each solve's matrix and rhs, over the variables and the
  // common definitions' values from the mode's pass (the emitted latch_<k> reads defs_)
  std::unique_ptr<CompiledExprs> values;
  std::vector<const LatchSolve*> solves;
  bool planned = false;                    // then the law's LatchPlan chooses (after the latches)
};

// One candidate of a LatchPlan: latched[index[i]] = values(i).
struct CompiledCandidate {
  std::vector<int> index;
  std::unique_ptr<CompiledExprs> values;
};

// A mode's one pass, lowered as the emitter lowers the generated controller's
// mode_<k> (emit/units.cpp, mode_data): the same outputs from the same
// definitions, so that both compute every value with the same operations in the
// same order and round alike. Its outputs: the common definitions, the guards,
// the inputs, the internal rates, the monitors, the singular factors.
struct CompiledMode {
  std::unique_ptr<CompiledExprs> pass;
  size_t nguards = 0;
  std::vector<CompiledTransition> transitions;
};

// The run-time planner of a steering law, its fields evaluated from the
// expressions (the generated controller evaluates them from emitted code).
class SteeringController {
 public:
  using Planner = LsSteering<16, 4, 64, 1024, 4096>;
  // lo, hi: the open domain box (the planner keeps its predictions inside)
  SteeringController(const Spec& sys, const SteeringPlanner& p, double dt, const std::vector<double>& lo,
                     const std::vector<double>& hi)
      : sys_(sys), plan_(p), lo_(lo), hi_(hi) {
    const exmap params = sys.parameter_values();
    const size_t n = sys.n(), s = p.fields.size();
    std::vector<ex> B, G;
    for (size_t i = 0; i < n; ++i)
      for (size_t j = 0; j < s; ++j) B.push_back(p.fields[j][i]);
    for (size_t i = 0; i < n; ++i)
      for (size_t j = 0; j < sys.m(); ++j) G.push_back(p.fields[j][i]);
    std::vector<symbol> vars(sys.state.begin(), sys.state.end());
    fields_ = std::make_unique<CompiledExprs>(B, vars, params);
    inputs_ = std::make_unique<CompiledExprs>(G, vars, params);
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
    NHGEN_ASSERT(planner_->configure(c), "CompiledLaw: the steering plan exceeds the reference planner's capacity");
  }
  void reset() { planner_->reset(); }
  // u (m values) then the monitors lambda, predicted distance, plan status
  void step(const double* x, double* out) {
    auto fields = [this](const double* at, double* B) { fields_->eval_as_emitted(at, B); };
    auto inputs = [this](const double* at, double* G) { inputs_->eval_as_emitted(at, G); };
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
  const Spec& sys_;
  const SteeringPlanner& plan_;
  std::unique_ptr<CompiledExprs> fields_, inputs_;
  std::vector<HallNode> nodes_;
  std::unique_ptr<Planner> planner_;
  const std::vector<double>& lo_;
  const std::vector<double>& hi_;
};

std::vector<symbol> states_of(const Spec& sys) { return std::vector<symbol>(sys.state.begin(), sys.state.end()); }

}  // namespace

struct CompiledLaw::Impl {
  const Spec& sys;
  const ControlLaw& law;
  double dt;
  size_t ni, nl;
  std::vector<CompiledMode> modes;
  std::vector<double> lo, hi;              // the open domain box (before steer, which reads it)
  std::unique_ptr<SteeringController> steer;
  std::unique_ptr<CompiledExprs> initial;  // internal, then latched values at reset
  std::unique_ptr<CompiledExprs> plant;    // x, u, t -> x'
  std::unique_ptr<CompiledExprs> nominal;  // x, u, t -> x' without perturbations (a LatchPlan's model)
  std::vector<CompiledCandidate> candidates;
  double singular_threshold = 0;
  bool predicting = false, replanned = false;  // inside a LatchPlan's prediction; a planned switch seen there
  std::unique_ptr<CompiledExprs> margin;   // x -> the singular factors
  std::unique_ptr<CompiledExprs> chained;  // x -> z
  std::unique_ptr<CompiledExprs> ref_z, ref_phi, ref_jac;
  std::vector<double> cv;                  // the controller's variables: x, t, internal, latched, then defs
  std::vector<double> out;                 // a mode's pass (a steering law: inputs, monitors)
  bool pass_has_margin = false;            // each mode's pass computes the singular factors
  double pass_margin = INFINITY;           // min |singular factor| of the last mode pass
  mutable std::vector<double> pin, factors;
  // Newton's buffers for the tracked reference, allocated once
  mutable std::vector<double> ref_zd, ref_zk, ref_J;
  mutable std::vector<double> ref_r;  // the Newton residual, then its step (runtime/nhgen/dense_solve.hpp)

  // Mode md's pass and its transitions' latches, lowered as the emitter writes
  // mode_<k> and latch_<j> (emit/units.cpp: mode_data, transition_data).
  void compile_mode(const Mode& md, CompiledMode& cm, const std::vector<symbol>& vars,
                    const std::vector<symbol>& latch_vars, const ChainedForm* cf, const exmap& params) {
    const ModePass pass = mode_pass(law, md, cf);
    cm.pass = std::make_unique<CompiledExprs>(pass.outputs, vars, params, pass.definitions);
    cm.nguards = pass.nguards;
    for (const auto& tr : md.transitions) {
      CompiledTransition ct;
      ct.target = law.mode_index(tr.target);
      NHGEN_ASSERT(ct.target >= 0, "CompiledLaw: unknown mode " + tr.target);
      for (const auto& [idx, e] : tr.latches) ct.latch_index.push_back(idx);
      for (const auto& sv : tr.solves) ct.solves.push_back(&sv);
      // the common definitions are read from the pass (latch_vars)
      ct.values = std::make_unique<CompiledExprs>(latch_values(md, tr), latch_vars, params);
      ct.planned = tr.planned && law.plan.has_value();
      cm.transitions.push_back(std::move(ct));
    }
  }

  Impl(const Spec& s, const ChainedForm* cf, const ControlLaw& l, double step, bool perturbed)
      : sys(s), law(l), dt(step), ni(l.internal.size()), nl(l.latched.size()) {
    const size_t n = sys.n(), m = sys.m();
    const exmap params = sys.parameter_values();
    std::vector<symbol> vars = states_of(sys);
    vars.push_back(law.time);
    for (const auto& v : law.internal) vars.push_back(v.symbol);
    for (const auto& v : law.latched) vars.push_back(v.symbol);
    DefinitionSubstitution common;  // the parameters stay symbols, read as constants (eval/compiled_expr.h)
    common.define(law.common);
    for (const auto& name : sys.state_names) {
      auto it = sys.domain.find(name);
      lo.push_back(it == sys.domain.end() ? -INFINITY : it->second.lo_value);
      hi.push_back(it == sys.domain.end() ? INFINITY : it->second.hi_value);
    }
    if (law.steering) steer = std::make_unique<SteeringController>(sys, *law.steering, dt, lo, hi);
    std::vector<symbol> latch_vars = vars;  // a latch also reads the common definitions (defs_)
    for (const Definition& d : law.common) latch_vars.push_back(d.symbol);
    size_t widest = 0;
    modes.resize(law.modes.size());
    for (size_t mi = 0; mi < law.modes.size() && !steer; ++mi) {
      compile_mode(law.modes[mi], modes[mi], vars, latch_vars, cf, params);
      widest = std::max(widest, modes[mi].pass->outputs());
    }
    // as the emitted reset: with a LatchPlan, the candidates' values are the plan's (0 before it)
    std::vector<ex> init;
    for (const auto& v : law.internal) init.push_back(common(v.initial));
    std::vector<bool> planned(law.latched.size(), false);
    if (law.plan)
      for (const auto& [idx, e] : law.plan->candidates.front().latches) planned[static_cast<size_t>(idx)] = true;
    for (size_t i = 0; i < law.latched.size(); ++i) init.push_back(planned[i] ? ex(0) : common(law.latched[i].initial));
    initial = std::make_unique<CompiledExprs>(init, vars, params);

    PlantModel pm = plant_model(sys, cf);
    std::vector<symbol> pvars = states_of(sys);
    for (const auto& u : sys.inputs) pvars.push_back(u);
    pvars.push_back(sys.time);
    std::vector<ex> rhs;
    for (const ex& e : perturbed ? pm.rhs : pm.nominal_rhs) rhs.push_back(e);
    plant = std::make_unique<CompiledExprs>(rhs, pvars, params);
    if (law.plan) {
      std::vector<ex> nrhs;
      for (const ex& e : pm.nominal_rhs) nrhs.push_back(e);
      nominal = std::make_unique<CompiledExprs>(nrhs, pvars, params);
      for (const auto& cand : law.plan->candidates) {
        CompiledCandidate cc;
        std::vector<ex> vals;
        for (const auto& [idx, e] : cand.latches) {
          cc.index.push_back(idx);
          vals.push_back(common(e));
        }
        cc.values = std::make_unique<CompiledExprs>(vals, vars, params);
        candidates.push_back(std::move(cc));
      }
      singular_threshold = sys.simulation ? sys.simulation->singular_threshold : SimulationSpec{}.singular_threshold;
    }

    std::vector<ex> fs, zs;
    if (cf) {
      for (const auto& f : cf->singular) fs.push_back(f.readable);
      for (const ex& z : cf->coordinates) zs.push_back(z);
    }
    margin = std::make_unique<CompiledExprs>(fs, states_of(sys), params);
    chained = std::make_unique<CompiledExprs>(zs, states_of(sys), params);
    if (law.reference) {
      std::vector<ex> jac;
      for (const ex& p : law.reference->coordinates)
        for (const auto& xs : sys.state) jac.push_back(p.diff(xs));
      ref_z = std::make_unique<CompiledExprs>(law.reference->chained, std::vector<symbol>{sys.time}, params);
      ref_phi = std::make_unique<CompiledExprs>(law.reference->coordinates, states_of(sys), params);
      ref_jac = std::make_unique<CompiledExprs>(jac, states_of(sys), params);
    }
    pass_has_margin = !steer && cf && !cf->singular.empty();
    cv.assign(latch_vars.size(), 0.0);
    out.assign(std::max(widest, m + ni + law.monitors.size()), 0.0);
    pin.assign(n + m + 1, 0.0);
    factors.assign(fs.size(), 0.0);
    ref_zd.assign(n, 0.0);
    ref_zk.assign(n, 0.0);
    ref_J.assign(n * n, 0.0);
    ref_r.assign(n, 0.0);
  }
};

CompiledLaw::CompiledLaw(const Spec& sys, const ChainedForm* chained, const ControlLaw& law, double dt,
                         bool perturbed)
    : impl_(std::make_unique<Impl>(sys, chained, law, dt, perturbed)),
      n_(sys.n()),
      m_(sys.m()),
      nz_(chained ? chained->coordinates.size() : 0),
      nmon_(law.monitors.size()),
      monitors_(law.monitors.size(), 0.0) {
  NHGEN_ASSERT(!law.steering || (impl_->ni == 0 && nmon_ == 3),
               "CompiledLaw: a steering law has no internal states and three monitors");
}

CompiledLaw::~CompiledLaw() = default;

void CompiledLaw::reset(double t0, const double* x0) {
  Impl& s = *impl_;
  std::fill(s.cv.begin(), s.cv.end(), 0.0);
  s.pass_margin = INFINITY;
  std::copy(x0, x0 + n_, s.cv.begin());
  s.cv[n_] = t0;
  std::vector<double> iv(s.ni + s.nl);
  s.initial->eval_as_emitted(s.cv.data(), iv.data());
  std::copy(iv.begin(), iv.end(), s.cv.begin() + static_cast<long>(n_) + 1);
  if (s.steer) s.steer->reset();
  mode_ = s.law.mode_index(s.law.initial_mode);
  NHGEN_ASSERT(mode_ >= 0, "CompiledLaw: unknown initial mode");
  visited_.assign(1, mode_);
  std::fill(monitors_.begin(), monitors_.end(), 0.0);
  if (s.law.plan) plan(t0, x0, s.cv, mode_);
}

void CompiledLaw::set_candidate(size_t q, const std::vector<double>& before) {
  Impl& s = *impl_;
  const CompiledCandidate& cand = s.candidates[q];
  std::vector<double> vals(cand.index.size());
  cand.values->eval_as_emitted(before.data(), vals.data());
  for (size_t i = 0; i < vals.size(); ++i) s.cv[n_ + 1 + s.ni + static_cast<size_t>(cand.index[i])] = vals[i];
}

// As the generated controller's plan(): each candidate predicted from x in mode
// `target`, the first that lasts the horizon kept, else the one that lasted longest.
void CompiledLaw::plan(double t, const double* x, const std::vector<double>& before, int target) {
  Impl& s = *impl_;
  if (s.predicting) {  // a planned switch inside a prediction: the spec's pre-phase, and the prediction ends
    set_candidate(0, before);
    s.replanned = true;
    return;
  }
  const std::vector<double> cv = s.cv, before_copy = before, monitors = monitors_;
  const std::vector<int> visited = visited_;
  double best_lasted = -1;
  std::vector<double> chosen;
  for (size_t q = 0; q < s.candidates.size(); ++q) {
    s.cv = cv;
    set_candidate(q, before_copy);
    const std::vector<double> start = s.cv;
    mode_ = target;
    const double lasted = predict(t, x);
    if (lasted > best_lasted) {
      best_lasted = lasted;
      chosen = start;
    }
    if (lasted >= s.law.plan->horizon) break;
  }
  s.cv = chosen;
  mode_ = target;
  visited_ = visited;
  monitors_ = monitors;
}

// How long the nominal closed loop from x stays finite, in the domain and at
// singular margin >= the threshold (the horizon: all of it; a prediction that
// settles or re-plans has lasted).
double CompiledLaw::predict(double t, const double* x0) {
  Impl& s = *impl_;
  const double horizon = s.law.plan->horizon;
  const int settled = s.law.mode_index(s.law.plan->settled_mode);
  const long long steps = std::llround(horizon / s.dt);
  const size_t n = n_, m = m_;
  std::vector<double> x(x0, x0 + n), u(m), pin(n + m + 1);
  Rk4Scratch scratch(n);
  auto f = [&](double tt, const double* at, double* dx) {
    std::copy(at, at + n, pin.begin());
    std::copy(u.begin(), u.end(), pin.begin() + static_cast<long>(n));
    pin[n + m] = tt;
    s.nominal->eval_as_emitted(pin.data(), dx);
  };
  s.predicting = true;
  s.replanned = false;
  double lasted = horizon;
  for (long long k = 0;; ++k) {
    const double tk = t + static_cast<double>(k) * s.dt;
    const bool finite = std::all_of(x.begin(), x.end(), [](double v) { return std::isfinite(v); });
    if (!finite || !in_domain(x.data()) || singular_margin(x.data()) < s.singular_threshold) {
      lasted = static_cast<double>(k) * s.dt;
      break;
    }
    if (k == steps) break;
    step(tk, x.data(), u.data());
    if (s.replanned || mode_ == settled) break;
    saturate(u.data());
    rk4_step(f, tk, s.dt, x, scratch);
  }
  s.predicting = false;
  s.replanned = false;
  return lasted;
}

void CompiledLaw::step(double t, const double* x, double* u) {
  Impl& s = *impl_;
  const size_t n = n_, m = m_, latched_at = n + 1 + s.ni, nd = s.law.common.size(), defs_at = latched_at + s.nl;
  std::copy(x, x + n, s.cv.begin());
  s.cv[n] = t;
  if (s.steer) {
    s.steer->step(x, s.out.data());
    std::copy(s.out.begin(), s.out.begin() + static_cast<long>(m), u);
    std::copy(s.out.begin() + static_cast<long>(m), s.out.begin() + static_cast<long>(m + nmon_), monitors_.begin());
    return;
  }
  // as the generated controller's step: each pass evaluates the current mode;
  // a guard that fires latches and switches, and the new mode is evaluated again
  for (int hop = 0;; ++hop) {
    s.modes[mode_].pass->eval_as_emitted(s.cv.data(), s.out.data());
    std::copy(s.out.begin(), s.out.begin() + static_cast<long>(nd), s.cv.begin() + static_cast<long>(defs_at));
    if (hop == s.law.max_transitions_per_step || !switch_mode(t, x)) break;
  }
  const CompiledMode& md = s.modes[mode_];
  const size_t at = nd + md.nguards;
  std::copy(s.out.begin() + static_cast<long>(at), s.out.begin() + static_cast<long>(at + m), u);
  for (size_t i = 0; i < s.ni; ++i) s.cv[n + 1 + i] += s.dt * s.out[at + m + i];
  const size_t mon_at = at + m + s.ni;
  std::copy(s.out.begin() + static_cast<long>(mon_at), s.out.begin() + static_cast<long>(mon_at + nmon_),
            monitors_.begin());
  s.pass_margin = INFINITY;
  for (size_t k = mon_at + nmon_; k < md.pass->outputs(); ++k) s.pass_margin = std::fmin(s.pass_margin, std::fabs(s.out[k]));
}

// The first transition of the current mode whose guard (in the pass just
// evaluated) is >= 0: its latches (and solves, and the plan's choice), then the
// switch. False when none fires.
bool CompiledLaw::switch_mode(double t, const double* x) {
  Impl& s = *impl_;
  const size_t latched_at = n_ + 1 + s.ni, nd = s.law.common.size();
  const CompiledMode& md = s.modes[mode_];
  for (size_t k = 0; k < md.transitions.size(); ++k) {
    if (!(s.out[nd + k] >= 0)) continue;
    const CompiledTransition& tr = md.transitions[k];
    std::vector<double> vals(tr.values->outputs());
    tr.values->eval_as_emitted(s.cv.data(), vals.data());
    const std::vector<double> before = tr.planned ? s.cv : std::vector<double>{};
    for (size_t i = 0; i < tr.latch_index.size(); ++i) s.cv[latched_at + tr.latch_index[i]] = vals[i];
    size_t at = tr.latch_index.size();
    for (const LatchSolve* ls : tr.solves) {  // M row-major, then b; solved as the emitted latch solves
      const size_t k = ls->rhs.size();
      double* M = vals.data() + at;
      double* b = M + k * k;
      solve_dense(static_cast<int>(k), M, b);
      for (size_t r = 0; r < k; ++r) s.cv[latched_at + static_cast<size_t>(ls->targets[r])] = b[r];
      at += k * k + k;
    }
    if (tr.planned) plan(t, x, before, tr.target);
    mode_ = tr.target;
    if (visited_.back() != mode_) visited_.push_back(mode_);
    return true;
  }
  return false;
}

double CompiledLaw::controller_margin() const { return impl_->pass_margin; }

bool CompiledLaw::has_controller_margin() const { return impl_->pass_has_margin; }

int CompiledLaw::saturate(double* u) const {
  int at = 0;
  const auto& limits = impl_->sys.limits;
  for (size_t j = 0; j < limits.size() && j < m_; ++j) {
    if (!limits[j]) continue;
    const double lo = limits[j]->lo, hi = limits[j]->hi;
    const double tol_lo = 1e-9 * std::fabs(lo), tol_hi = 1e-9 * std::fabs(hi);
    if (u[j] > hi + tol_hi || u[j] < lo - tol_lo) at = 2;
    else if (at == 0 && (u[j] >= hi - tol_hi || u[j] <= lo + tol_lo)) at = 1;
    u[j] = std::min(hi, std::max(lo, u[j]));
  }
  return at;
}

void CompiledLaw::rhs(double t, const double* x, const double* u, double* dx) const {
  Impl& s = *impl_;
  std::copy(x, x + n_, s.pin.begin());
  std::copy(u, u + m_, s.pin.begin() + static_cast<long>(n_));
  s.pin[n_ + m_] = t;
  s.plant->eval_as_emitted(s.pin.data(), dx);
}

bool CompiledLaw::in_domain(const double* x) const {
  for (size_t i = 0; i < n_; ++i)
    if (!(x[i] > impl_->lo[i] && x[i] < impl_->hi[i])) return false;
  return true;
}

double CompiledLaw::singular_margin(const double* x) const {
  Impl& s = *impl_;
  s.margin->eval_as_emitted(x, s.factors.data());
  double m = INFINITY;
  for (double f : s.factors) m = std::fmin(m, std::fabs(f));
  return m;
}

void CompiledLaw::to_chained(const double* x, double* z) const { impl_->chained->eval_as_emitted(x, z); }

bool CompiledLaw::has_reference() const { return impl_->law.reference.has_value(); }

std::vector<double> CompiledLaw::reference_initial() const {
  return has_reference() ? impl_->law.reference->initial_state : impl_->sys.target();
}

// As runtime/nhgen/simulate.hpp's reference_state: at most 30 Newton steps, done
// below 1e-15 (relative), lost on a NaN step, else a tiny residual accepted.
bool CompiledLaw::reference_state(double t, std::vector<double>& xd) const {
  const Impl& s = *impl_;
  const size_t n = n_;
  s.ref_z->eval_as_emitted(&t, s.ref_zd.data());
  for (int it = 0; it < 30; ++it) {
    s.ref_phi->eval_as_emitted(xd.data(), s.ref_zk.data());
    s.ref_jac->eval_as_emitted(xd.data(), s.ref_J.data());
    for (size_t i = 0; i < n; ++i) s.ref_r[i] = s.ref_zk[i] - s.ref_zd[i];
    solve_dense(static_cast<int>(n), s.ref_J.data(), s.ref_r.data());  // J is row-major, as the runtime's
    double step = 0;
    for (size_t i = 0; i < n; ++i) {
      const double d = s.ref_r[i];
      xd[i] -= d;
      step = std::max(step, std::fabs(d) / (1 + std::fabs(xd[i])));
    }
    if (step <= 1e-15) return true;
    if (!(step == step)) return false;  // NaN: a singular Jacobian
  }
  s.ref_phi->eval_as_emitted(xd.data(), s.ref_zk.data());
  double z_err = 0;
  for (size_t i = 0; i < n; ++i)
    z_err = std::max(z_err, std::fabs(s.ref_zk[i] - s.ref_zd[i]) / (1 + std::fabs(s.ref_zd[i])));
  return z_err < 1e-9;
}

}  // namespace nhgen

// A spec's closed loop compiled for evaluation in this process (eval/compiled_expr.h):
// the controller with the hybrid semantics of synthesis/control_law.h, the real
// plant, its domain and singular set, the chained coordinates and a tracking
// law's reference. What the generated code computes, from the expressions; the
// reference simulator (law_simulator.h) and `nhgen run --no-compile`
// (interpreted_run.h) are loops around it.
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "spec/spec.h"
#include "synthesis/control_law.h"
#include "transform/chained_form.h"

namespace nhgen {

class CompiledLaw {
 public:
  // perturbed: the plant with the spec's perturbations (else the nominal model).
  // The law, system and chained form must outlive this object.
  CompiledLaw(const Spec& sys, const ChainedForm* chained, const ControlLaw& law, double dt, bool perturbed = true);
  ~CompiledLaw();
  CompiledLaw(const CompiledLaw&) = delete;
  CompiledLaw& operator=(const CompiledLaw&) = delete;

  size_t n() const { return n_; }
  size_t m() const { return m_; }
  size_t nz() const { return nz_; }
  size_t nmon() const { return nmon_; }

  // The controller: reset at the first measurement, then one step per period
  // (transitions, at most law.max_transitions_per_step, then the outputs; the
  // internal states advance by one Euler step of their rates).
  void reset(double t0, const double* x0);
  void step(double t, const double* x, double* u);
  int mode() const { return mode_; }
  const double* monitors() const { return monitors_.data(); }
  // every mode entered since reset, in order, without repeats in a row
  const std::vector<int>& modes_visited() const { return visited_; }

  // The actuator: u clamped to the spec's limits; 0 inside, 1 at a bound, 2 beyond one.
  int saturate(double* u) const;

  // The plant and where x is.
  void rhs(double t, const double* x, const double* u, double* dx) const;
  bool in_domain(const double* x) const;
  double singular_margin(const double* x) const;  // +inf without a singular set
  // The singular margin of the x of the last step, computed in the mode's pass
  // as the generated controller's singular_margin() (+inf before the first
  // step, without a chained form, and for a steering law).
  double controller_margin() const;
  bool has_controller_margin() const;  // the law's pass computes the singular factors
  void to_chained(const double* x, double* z) const;

  // A tracking law's reference: xd <- x_d(t) by Newton from its value (false: lost).
  bool has_reference() const;
  std::vector<double> reference_initial() const;
  bool reference_state(double t, std::vector<double>& xd) const;

 private:
  // A LatchPlan's choice (synthesis/control_law.h) and its predictions.
  void plan(double t, const double* x, const std::vector<double>& before, int target);
  double predict(double t, const double* x0);
  void set_candidate(size_t q, const std::vector<double>& before);
  bool switch_mode(double t, const double* x);
  struct Impl;
  std::unique_ptr<Impl> impl_;
  size_t n_ = 0, m_ = 0, nz_ = 0, nmon_ = 0;
  int mode_ = 0;
  std::vector<double> monitors_;
  std::vector<int> visited_;
};

}  // namespace nhgen

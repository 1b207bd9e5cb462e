// Lie derivative, Lie bracket and ad^k over sc-form vector fields.
#pragma once
#include <ginac/ginac.h>

#include <unordered_map>
#include <vector>

#include "algebra/trig_form.h"
#include "algebra/vector_field.h"

namespace nhgen {

// Differential calculus on the state space of one system, in sc form.
// Gradients of components are cached: a Hall basis differentiates each
// bracket once, however many brackets it enters.
class FieldCalculus {
 public:
  FieldCalculus(TrigForm& trig, std::vector<GiNaC::symbol> state);

  TrigForm& trig() { return trig_; }
  const std::vector<GiNaC::symbol>& state() const { return state_; }

  // Original expressions -> canonical sc form.
  VectorField to_sc(const VectorField& f);
  // L_f h = dh/dx . f
  GiNaC::ex lie_derivative(const GiNaC::ex& h, const VectorField& f);
  // The same sum, not simplified: for zero tests (TrigForm::is_zero decides it
  // exactly without normal()) and for values at points.
  GiNaC::ex lie_derivative_unsimplified(const GiNaC::ex& h, const VectorField& f);
  /// [f, g] = Dg f - Df g  (the sign convention of the thesis, Appendix A)
  VectorField bracket(const VectorField& f, const VectorField& g);
  // ad_f^k g = [f, [f, ... [f, g]]]
  VectorField ad(const VectorField& f, const VectorField& g, int k);
  bool is_zero(const VectorField& f) const;
  // dh/dx, once per h (the Lie derivatives and the Jacobian of the chained
  // coordinates share them)
  const std::vector<GiNaC::ex>& gradient(const GiNaC::ex& h);

 private:
  TrigForm& trig_;
  std::vector<GiNaC::symbol> state_;
  std::unordered_map<GiNaC::ex, std::vector<GiNaC::ex>, std::hash<GiNaC::ex>, GiNaC::ex_is_equal> gradients_;
};

}  // namespace nhgen

// The Spec: what a spec says, as GiNaC symbols and expressions.
// Every later stage reads this value and nothing of the YAML.
#pragma once
#include <ginac/ginac.h>

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "algebra/vector_field.h"
#include "spec/spec_error.h"

namespace nhgen {

struct Parameter {
  std::string name;
  GiNaC::symbol symbol;
  GiNaC::ex value;  // exact (decimals read as rationals)
};

struct Interval {
  GiNaC::ex lo, hi;  // exact constants
  double lo_value = 0, hi_value = 0;
};

// A Pfaffian constraint sum_j A_j(q) q_dot_j = 0.
struct PfaffianConstraint {
  std::string text;
  GiNaC::ex expr;                   // as written, in q and q_dot
  std::vector<GiNaC::ex> covector;  // A_j(q)
  SourceLocation where;
};

struct ChainedFormSpec {
  std::optional<GiNaC::ex> generator;      // h1
  std::vector<GiNaC::ex> chains;           // last coordinate of each chain
  std::vector<GiNaC::ex> coordinates;      // or every coordinate explicitly
  std::string target = "chained";          // chained | power
  SourceLocation where;
};

struct Perturbation {
  std::string input;                  // v<k> or u<k>
  std::optional<GiNaC::ex> expr;      // additive, known to the simulation only
  std::optional<double> bound;
  std::optional<GiNaC::ex> regressor; // perturbation = regressor * theta
  std::optional<double> theta;
  SourceLocation where;
};

struct ControllerSpec {
  std::string method;                 // empty: the default for the system
  std::string robust = "none";        // none | ism
  bool robust_given = false;          // false: ism by default when the spec has perturbations
  std::string switching = "sign";     // sign | saturation | super-twisting
  double switching_eps = 0.05;
  std::map<std::string, double> gains;
  std::vector<double> poles;
  SourceLocation where, method_where, poles_where;
  std::map<std::string, SourceLocation> gain_where;
};

// A quantity a sweep draws per sample: a parameter's true value in the plant
// (the controller keeps the nominal one) or the perturbations' amplitude.
struct SweepDrawSpec {
  std::string name;     // a parameter's, or "perturbation_scale"
  bool normal = false;  // uniform on [a, b), or normal with mean a and standard deviation b
  double a = 0, b = 0;
  bool scale = false;   // the perturbations' amplitude, not a parameter
};

struct SweepSpec {
  int samples = 1000;
  unsigned seed = 1;
  std::map<std::string, std::pair<double, double>> box;  // by state name
  std::vector<SweepDrawSpec> parameters;                  // in the spec's order
  std::optional<SweepDrawSpec> perturbation_scale;        // scales every perturbation term
  // every draw, parameters first: the order of sweep_samples.csv's columns and of plant::set_draws
  std::vector<SweepDrawSpec> draws() const {
    std::vector<SweepDrawSpec> d = parameters;
    if (perturbation_scale) d.push_back(*perturbation_scale);
    return d;
  }
  bool draws_parameter(const std::string& name) const {
    for (const auto& p : parameters)
      if (p.name == name) return true;
    return false;
  }
};

struct SimulationSpec {
  double t_final = 20;
  double step = 1e-3;
  std::vector<std::vector<GiNaC::ex>> initial_conditions;  // full state each
  double success_radius = 1e-2;
  std::vector<GiNaC::ex> target;  // full state the laws steer to; empty: the origin
  std::optional<SweepSpec> sweep;
  SourceLocation where, t_final_where, step_where, target_where;  // the simulation block and its keys
  // not a key: a state is "near the singular set" when its margin is below this
  double singular_threshold = 1e-3;
};

// limits.<input>: [lo, hi], lo < 0 < hi: the actuator's range (a real actuator saturates there).
struct InputLimit {
  double lo = 0, hi = 0;
  SourceLocation where;
};

// reference.outputs.<state>: the flat outputs of a chained-form system (its
// generator and chain-end states) as expressions in t, to be tracked.
// Or reference.waypoints.<state>: values of the flat outputs at the knots (the
// generator's values strictly monotone), joined by Hermite polynomials in the
// generator, which moves at reference.speed.
struct ReferenceSpec {
  std::vector<std::pair<int, GiNaC::ex>> outputs;  // state index, expression in t and parameters
  std::vector<std::pair<int, std::vector<double>>> waypoints;  // state index, its values at the knots
  double speed = 1;                                 // |d/dt| of the generator along waypoints
  std::map<int, SourceLocation> where;              // each output's expression or list
  SourceLocation block;                             // the reference key
};

// report: how the HTML report draws the system: `plane: [x, y]` or `[x, y,
// heading]` (state names: the path in the plane), `units: {<state, input or
// t>: "m"}` (axis labels).
struct ReportSpec {
  std::vector<int> plane;                    // 2 or 3 state indices; empty: the default rule
  std::map<std::string, std::string> units;  // by state, input name or "t"
};

struct Spec {
  std::string name, title, source_file;
  int order = 1;
  std::vector<std::string> config_names;  // q (order p) or the state (order 1)
  std::vector<std::string> state_names;   // full state: q, q_dot, ..., q_d(p-1)
  std::vector<GiNaC::symbol> state;
  std::vector<std::string> input_names;
  std::vector<GiNaC::symbol> inputs;
  std::vector<Parameter> parameters;
  GiNaC::symbol time{"t"};

  // x' = drift + sum_i input_fields[i] * u_i on the full state.
  VectorField drift;
  std::vector<VectorField> input_fields;
  bool has_drift() const;

  std::map<std::string, Interval> domain;   // open box, by state name
  std::vector<PfaffianConstraint> constraints;
  bool from_constraints = false;            // fields derived from `constraints`
  std::vector<GiNaC::symbol> velocities;    // q_dot symbols used by constraints

  std::optional<ChainedFormSpec> chained_form;
  std::vector<Perturbation> perturbations;
  std::optional<ControllerSpec> controller;
  std::optional<SimulationSpec> simulation;
  std::optional<ReferenceSpec> reference;        // a trajectory to track instead of a point to reach
  std::vector<std::optional<InputLimit>> limits;  // by input index; empty: no input is bounded
  SourceLocation limits_where;
  std::optional<ReportSpec> report;

  size_t n() const { return state.size(); }
  size_t m() const { return inputs.size(); }
  int state_index(const std::string& name) const;  // -1 if none
  GiNaC::exmap parameter_values() const;
  // simulation.target as numbers: the state the laws steer to (the origin when none is given)
  std::vector<double> target() const;
  bool has_target() const { return simulation && !simulation->target.empty(); }
  bool has_limits() const { return !limits.empty(); }
};

}  // namespace nhgen

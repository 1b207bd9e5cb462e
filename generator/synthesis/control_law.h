// The ControlLaw: what a synthesis method returns, as plain expressions.
//
// A law is a small hybrid system evaluated by a digital controller at the
// simulation step dt (the input is held over each step, as on hardware):
//   1. if a transition of the current mode has guard >= 0, its latches are
//      evaluated (with the values before the switch) and the mode changes;
//      repeated up to `max_transitions_per_step` times;
//   2. the common definitions, then the mode's definitions, are evaluated in
//      order (each may use the state, t, parameters, internal states, latched
//      values and earlier definitions);
//   3. the mode's `inputs` are the physical inputs u held over [t, t + dt);
//   4. internal states advance by one explicit Euler step with the mode's
//      `internal_rates` (evaluated at the step's start, with the value the law
//      applied: an ISM integral integrates the nominal input that was held).
// reset(t0, x0) sets internal states and latched values from their `initial`
// expressions (in the state symbols and t) and enters `initial_mode`.
#pragma once
#include <ginac/ginac.h>

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "algebra/vector_field.h"

namespace nhgen {

struct Definition {
  GiNaC::symbol symbol;
  GiNaC::ex value;
  std::string meaning;  // one line, for the report ("chained coordinate", "sliding variable")
};

// A value of the controller: continuous (integrated) or latched (set at reset
// and at mode switches).
struct LawVariable {
  GiNaC::symbol symbol;
  GiNaC::ex initial;  // in the state symbols, t and parameters
  std::string meaning;
};

// A small dense linear solve evaluated when a transition fires:
// targets = matrix^-1 * rhs (row-major matrix, size k x k). Used by laws that
// re-plan (PUOL).
struct LatchSolve {
  std::vector<GiNaC::ex> matrix;
  std::vector<GiNaC::ex> rhs;
  std::vector<int> targets;  // indices into ControlLaw::latched
};

struct Transition {
  std::string target;   // mode name
  GiNaC::ex guard;      // fires when guard >= 0
  std::string why;      // "|z1| >= c", for the report
  std::vector<std::pair<int, GiNaC::ex>> latches;  // latched[index] = value at the switch
  std::vector<LatchSolve> solves;  // like the latches, from the values before the switch
  bool planned = false;  // the law's LatchPlan chooses what is latched (after `latches`)
};

struct Mode {
  std::string name;
  std::string description;
  std::vector<Definition> definitions;
  std::vector<GiNaC::ex> inputs;          // physical inputs, one per system input
  std::vector<GiNaC::ex> internal_rates;  // one per internal state
  // The chained inputs v the mode applies (laws designed in chained
  // coordinates; empty otherwise), and, once the ISM wrapper has added its
  // term, the nominal ones it was built on.
  std::vector<GiNaC::ex> chained_inputs;
  std::vector<GiNaC::ex> nominal_chained_inputs;
  std::vector<Transition> transitions;
};

// Definitions substituted in order, so that an expression is in the law's
// variables only (how the reference simulator and the emitter read a law).
class DefinitionSubstitution {
 public:
  explicit DefinitionSubstitution(GiNaC::exmap base = {}) : map_(std::move(base)) {}
  void define(const std::vector<Definition>& defs) {
    for (const auto& d : defs) map_[d.symbol] = d.value.subs(map_);
  }
  GiNaC::ex operator()(const GiNaC::ex& e) const { return e.subs(map_); }

 private:
  GiNaC::exmap map_;
};

inline Mode make_mode(std::string name, std::string description, std::vector<Definition> definitions = {}) {
  Mode m;
  m.name = std::move(name);
  m.description = std::move(description);
  m.definitions = std::move(definitions);
  return m;
}

// A Lyapunov claim and its symbolic check.
struct Certificate {
  std::string name;            // what the function is about
  GiNaC::ex V, V_dot;          // V and V' computed along the stated dynamics
  GiNaC::ex claimed;           // the form the method claims for V'
  GiNaC::ex residual;          // V_dot - claimed after simplification
  std::string status;          // "verified" | "residual" | "not-claimed"
  bool exact = true;           // zero test exact (false: decided by sampling)
  std::string dynamics;        // along which dynamics V' was computed
  std::string scope;           // what it covers and what it does not
  std::vector<std::string> checks;  // further checks made (Hurwitz, P > 0, ...)
};

struct Gain {
  std::string name;
  double value = 0;
  std::string meaning;
  bool from_spec = false;  // false: the documented default
};

// A law computed at run time by an algorithm rather than by expressions:
// repeated Lafferriere-Sussmann steering (synthesis/ls_steering.h), executed by
// runtime/nhgen/ls_steering.hpp in the generated controller and in the
// reference simulator alike. What is symbolic is the P. Hall fields it plans with.
struct SteeringPlanner {
  struct Node {
    int left = -1, right = -1, generator = -1;  // as runtime/nhgen/ls_steering.hpp's HallNode
    std::string name;                          // "[g1,[g1,g2]]"
  };
  int step = 0;                      // bracket length r of the plans
  std::vector<Node> hall;            // every P. Hall element up to length r, generators first
  std::vector<VectorField> fields;   // B_j(x) in the state and parameter symbols; zero where it vanishes
  std::vector<double> goal;          // the state the plans steer to
  double max_input = 0;              // |u_i| while a segment runs (its duration is |a| / max_input)
  double max_amplitude = 0;          // largest |a| of a segment (the flow time of one field)
  int plan_steps = 0;                // RK4 steps of the extended plan's Chen series
  int predict_substeps = 0;          // RK4 steps per segment of the model check
  int max_halvings = 0;              // damping lambda >= 2^-max_halvings
  int corrections = 0;               // re-aims of a plan at the model's miss
  int max_segments = 0;              // the longest plan the realization can produce
  int tensor_dim = 0;                // sum_{k <= r} m^k
};

// A supervisor that chooses by prediction (the sigma-process' pre-phase). At
// reset and at every transition marked `planned`, the candidates' latched
// values are tried in order: from x, with the candidate's values and the
// transition's target mode, the controller predicts its own closed loop on the
// nominal model (a copy of itself on the spec's dynamics without perturbations,
// nominal parameters, inputs clamped to the limits, RK4 at the controller step)
// for `horizon` seconds, and keeps the first candidate whose prediction stays
// finite, inside the domain and at singular margin >= the simulation's
// threshold until it ends: at the horizon, on entering `settled_mode`, or at a
// planned transition (the next plan's business). When none does, the
// candidate whose prediction stayed in the chart longest. The generated
// controller and the reference simulator run the same procedure.
struct LatchPlan {
  struct Candidate {
    std::string name;                                // "spec gains", "forward", ...
    std::vector<std::pair<int, GiNaC::ex>> latches;  // latched[index] = value, in x, t and the law's variables
  };
  std::vector<Candidate> candidates;  // tried in this order; every one sets the same indices
  double horizon = 0;
  std::string settled_mode;           // a prediction that enters it has succeeded
};

// A trajectory the law tracks. The reference state is x_d(t) = Phi^-1(z_d(t)):
// the simulators solve Phi(x_d) = z_d(t) by Newton at every sample (from the
// previous x_d, first from initial_state), and every norm they report is
// |x - x_d(t)|.
struct LawReference {
  std::vector<GiNaC::ex> chained;      // z_d(t), the reference chained state
  std::vector<GiNaC::ex> coordinates;  // the law's z = Phi(x) (parameters substituted)
  std::vector<GiNaC::ex> feedforward;  // u_d(t, x): the physical inputs of the reference's chained inputs
  std::vector<double> initial_state;   // x_d(0) = Phi^-1(z_d(0)), by Newton at synthesis
  double min_generator_speed = 0;      // min |v1d| over the sampled [0, t_final]
};

struct ControlLaw {
  std::string method;       // registry name
  std::string title;
  bool thesis_reproduction = false;  // a faithful reproduction of the thesis, not a stabilizer
  std::string claim;        // what the method claims for the real plant, in one line
  int order = 1;

  std::vector<GiNaC::symbol> state;   // the plant's state symbols (Spec::state)
  GiNaC::symbol time;
  std::vector<Definition> common;     // evaluated first in every mode (z = Phi(x), ...)
  std::vector<LawVariable> internal;  // integrated controller states
  std::vector<LawVariable> latched;   // values set at reset and at switches
  std::vector<Mode> modes;
  std::string initial_mode;
  int max_transitions_per_step = 4;

  // Signals worth logging (sliding variables, estimates, sigma coordinates).
  std::vector<std::pair<std::string, GiNaC::ex>> monitors;
  std::vector<Gain> gains;
  std::vector<Certificate> certificates;
  std::vector<std::string> notes;     // honest remarks: readings of the thesis, limits

  // Set for a run-time planner: then `modes` holds one mode without inputs
  // (for the report) and the inputs come from the planner.
  std::optional<SteeringPlanner> steering;
  // Set for a supervisor that chooses its latched values by prediction.
  std::optional<LatchPlan> plan;
  // Set for a tracking law: the reference it follows.
  std::optional<LawReference> reference;

  const Mode& mode(const std::string& name) const;
  int mode_index(const std::string& name) const;  // -1 if none
};

}  // namespace nhgen

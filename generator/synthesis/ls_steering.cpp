#include "synthesis/ls_steering.h"

#include "synthesis/input_limits.h"

#include <fmt/format.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <map>

#include "algebra/expr_printer.h"
#include "algebra/hall_basis.h"
#include "algebra/internal_error.h"
#include "synthesis/gains.h"
#include "synthesis/input_limits.h"

using namespace GiNaC;

namespace nhgen {

namespace {

// Capacities of the reference simulator's planner (sim/law_simulator.cpp);
// the generated controller is sized exactly.
constexpr int kMaxStep = 6, kMaxStates = 16, kMaxInputs = 4, kMaxHall = 64, kMaxTensor = 1024, kMaxSegments = 4096;

struct HallFields {
  int step = 0;  // bracket length r; 0: none found
  std::vector<SteeringPlanner::Node> nodes;
  std::vector<VectorField> fields;
};

// [f, g] = Dg f - Df g on expressions (the LARC's convention), for the Hall
// elements the LARC did not need to compute.
VectorField plain_bracket(const std::vector<symbol>& state, const VectorField& f, const VectorField& g) {
  VectorField out(state.size(), ex(0));
  for (size_t i = 0; i < state.size(); ++i)
    for (size_t j = 0; j < state.size(); ++j) out[i] += g[i].diff(state[j]) * f[j] - f[i].diff(state[j]) * g[j];
  for (auto& e : out) e = e.expand();
  return out;
}

// Every Hall element up to length r with its field: the LARC's computed
// brackets by name, zero for the ones it proved vanishing, and the rest
// (a level the LARC stopped inside once the rank was full) computed here.
bool hall_fields(const SynthesisInput& in, int r, HallFields& out) {
  std::map<std::string, const VectorField*> known;
  // the inputs' fields as the spec gives them (the model the plans are checked on)
  const std::vector<std::string> input_names = generator_names(in.sys);
  for (size_t i = 0; i < in.sys.input_fields.size() && i < input_names.size(); ++i)
    known[input_names[i]] = &in.sys.input_fields[i];
  for (const auto& b : in.larc.brackets) known[b.name] = &b.readable;
  HallBasis hall(input_names);
  for (int d = 2; d <= r; ++d) hall.add_level(d);
  const VectorField zero(in.sys.n(), ex(0));
  for (size_t j = 0; j < hall.size(); ++j) {
    const HallElement& h = hall[j];
    SteeringPlanner::Node node;
    node.left = h.left;
    node.right = h.right;
    node.generator = h.generator;
    node.name = h.name;
    auto it = known.find(h.name);
    if (it != known.end()) {
      out.fields.push_back(*it->second);
    } else if (std::find(in.larc.vanishing.begin(), in.larc.vanishing.end(), h.name) != in.larc.vanishing.end()) {
      out.fields.push_back(zero);
    } else if (h.generator < 0) {
      out.fields.push_back(plain_bracket(in.sys.state, out.fields[h.left], out.fields[h.right]));
    } else {
      return false;
    }
    out.nodes.push_back(node);
  }
  out.step = r;
  return true;
}

// Numerical rank of the fields at a point (SVD, relative threshold).
size_t rank_at(const Spec& sys, const std::vector<VectorField>& fields, const std::vector<double>& at) {
  exmap point = sys.parameter_values();
  for (size_t i = 0; i < sys.n(); ++i) point[sys.state[i]] = at[i];
  Eigen::MatrixXd B(sys.n(), fields.size());
  for (size_t j = 0; j < fields.size(); ++j)
    for (size_t i = 0; i < sys.n(); ++i) {
      ex v = evalf(fields[j][i].subs(point));
      if (!is_a<numeric>(v) || !ex_to<numeric>(v).is_real()) return 0;
      B(i, j) = ex_to<numeric>(v).to_double();
    }
  if (!B.allFinite()) return 0;
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(B);
  const auto& s = svd.singularValues();
  size_t rank = 0;
  for (int k = 0; k < s.size(); ++k) rank += s(k) > 1e-9 * std::max(1.0, s(0));
  return rank;
}

bool goal_in_domain(const Spec& sys, const std::vector<double>& goal) {
  for (size_t i = 0; i < sys.n(); ++i) {
    auto it = sys.domain.find(sys.state_names[i]);
    if (it != sys.domain.end() && !(goal[i] > it->second.lo_value && goal[i] < it->second.hi_value)) return false;
  }
  return true;
}

// sum_{k <= r} m^k, and the segments of the longest realization:
// N(generator) = 1, N([a, b]) = 2 (N(a) + N(b)), every element of length >= 2
// once plus one segment per input.
void sizes(const HallFields& h, size_t m, int r, int& tensor_dim, int& max_segments) {
  tensor_dim = 0;
  long p = 1;
  for (int k = 0; k <= r; ++k, p *= static_cast<long>(m)) tensor_dim += static_cast<int>(p);
  std::vector<long> count(h.nodes.size(), 1);
  long total = static_cast<long>(m);
  for (size_t j = 0; j < h.nodes.size(); ++j)
    if (h.nodes[j].generator < 0) {
      count[j] = 2 * (count[h.nodes[j].left] + count[h.nodes[j].right]);
      total += count[j];
    }
  max_segments = static_cast<int>(std::min<long>(total, 1L << 30));
}

// The plans' Hall fields: the bracket length r is at least the LARC's generic
// depth and gives full rank at the goal (step 0 with `why` when no length up
// to kMaxStep does).
HallFields steering_fields(const SynthesisInput& in, const std::vector<double>& goal, std::string& why) {
  const LarcReport& L = in.larc;
  int r = std::max(L.depth, 1);
  if (r > kMaxStep) {
    why = fmt::format("needs brackets of length {} (plans are built up to length {}: their segments grow as 4^r)", r,
                      kMaxStep);
    return {};
  }
  // past what the LARC computed, at most two more levels
  const int bound = std::min(std::max(L.depth_reached, r) + 2, kMaxStep);
  for (; r <= bound; ++r) {
    HallFields h;
    if (!hall_fields(in, r, h)) break;
    if (rank_at(in.sys, h.fields, goal) == in.sys.n()) return h;
  }
  why = fmt::format("the brackets up to length {} do not have rank {} at the goal", bound, in.sys.n());
  return {};
}

}  // namespace

Applicability ls_steering_applies(const SynthesisInput& in) {
  const Spec& sys = in.sys;
  if (sys.order != 1) return {false, "first-order systems only (the plan moves along the input fields)"};
  if (sys.has_drift()) return {false, "driftless systems only (the plan composes flows of the input fields)"};
  if (in.larc.verdict != Verdict::kHolds)
    return {false, fmt::format("needs a proved LARC (the verdict is {})", verdict_name(in.larc.verdict))};
  const std::vector<double> goal = sys.target();
  if (!goal_in_domain(sys, goal))
    return {false, sys.has_target() ? "the target is outside the spec's domain" : "the goal (the origin) is outside the spec's domain"};
  std::string why;
  const HallFields h = steering_fields(in, goal, why);
  if (h.step == 0) return {false, why};
  const int r = h.step;
  int dim = 0, segs = 0;
  sizes(h, sys.m(), r, dim, segs);
  if (static_cast<int>(sys.n()) > kMaxStates || static_cast<int>(sys.m()) > kMaxInputs ||
      static_cast<int>(h.nodes.size()) > kMaxHall || dim > kMaxTensor || segs > kMaxSegments)
    return {false, fmt::format("plans of bracket length {} on {} inputs are too large ({} Hall elements, {} segments)", r,
                               sys.m(), h.nodes.size(), segs)};
  return {true, fmt::format("driftless, LARC proved; plans along the Hall fields up to length {}", r)};
}

ControlLaw ls_steering(const SynthesisInput& in) {
  const Spec& sys = in.sys;
  GainReader g(in.controller);
  // under limits a segment's |u_i| fits every input's range in both directions
  const double bound = symmetric_input_bound(sys);
  const double u_max = g.positive("max_input", std::min(10.0, bound),
                                  "|u_i| while a segment runs: a segment of flow time a lasts |a| / max_input");
  if (u_max > bound * (1 + 1e-12))
    g.reject("max_input", fmt::format("{:g} exceeds what the spec's limits allow every input in both directions "
                                      "({:g})", u_max, bound));
  const double a_max = g.positive("max_amplitude", 0.8, "largest flow time |a| of one segment (how far one field is followed)");
  const double halvings = g.positive("max_halvings", 10, "the damping lambda goes down to 2^-max_halvings");
  const double plan_steps = g.positive("plan_steps", 100, "RK4 steps of the extended plan's Chen series");
  const double substeps = g.positive("predict_substeps", 8, "RK4 steps per segment when a plan is checked on the model");
  const double corrections =
      g.get("corrections", 4, "re-aims of each plan at what the model says it misses (0: plain LS plans)");
  g.reject_unknown("ls-steering");
  for (const auto& [name, v] : {std::pair<const char*, double>{"max_halvings", halvings}, {"plan_steps", plan_steps},
                                {"predict_substeps", substeps}, {"corrections", corrections}})
    if (v != std::floor(v) || v < 0 || v > 10000) g.reject(name, "must be a whole number from 0 to 10000");

  SteeringPlanner p;
  p.goal = sys.target();
  std::string why;
  HallFields h = steering_fields(in, p.goal, why);
  NHGEN_ASSERT(h.step > 0, "ls-steering: synthesized where it does not apply: " + why);
  p.step = h.step;
  p.hall = h.nodes;
  p.fields = h.fields;
  p.max_input = u_max;
  p.max_amplitude = a_max;
  p.plan_steps = static_cast<int>(plan_steps);
  p.predict_substeps = static_cast<int>(substeps);
  p.max_halvings = static_cast<int>(halvings);
  p.corrections = static_cast<int>(corrections);
  sizes(h, sys.m(), p.step, p.tensor_dim, p.max_segments);

  ControlLaw law;
  law.method = "ls-steering";
  law.title = "repeated Lafferriere-Sussmann steering (plans along the P. Hall fields, re-planned every cycle)";
  law.claim = fmt::format("exact one-cycle steering for systems nilpotent of step {}, locally superlinear otherwise "
                          "(Lafferriere-Sussmann 1991); measured, not proved, away from the goal",
                          p.step);
  law.state = sys.state;
  law.time = sys.time;
  law.gains = g.used();
  Mode steer = make_mode("steer", fmt::format("run the planned segments; re-plan from the measured state when they end "
                                              "(bracket length {}, {} Hall fields)",
                                              p.step, p.hall.size()));
  law.modes = {steer};
  law.initial_mode = "steer";
  Certificate c;
  c.name = "none claimed (sampled steering)";
  c.status = "not-claimed";
  c.scope = "no Lyapunov function: each cycle's plan is checked on the model (it must stay in the domain and end "
            "closer to the goal), and the next cycle re-plans from the measured state; a cycle whose plan fails "
            "holds the inputs at zero and tries again";
  law.certificates.push_back(c);
  law.notes.push_back(fmt::format("|u_i| = {:g} while a segment runs, |a| <= {:g} per segment; plans damped down to "
                                  "lambda = 2^-{}, each plan re-aimed up to {} times at the model's miss; {} Hall fields, at most {} "
                                  "segments per plan",
                                  u_max, a_max, p.max_halvings, p.corrections, p.hall.size(), p.max_segments));
  for (const auto& f : in.larc.singular)
    if (f.kind == SingularFactor::Kind::kZero && f.in_domain != false && f.resolved_depth > p.step)
      law.notes.push_back(fmt::format("where {} = 0 the fields up to length {} lose rank (full rank there needs length "
                                      "{}): a plan whose line crosses it fails, and the controller holds still",
                                      to_spec_string(f.readable), p.step, f.resolved_depth));
  if (!sys.perturbations.empty())
    law.notes.push_back("the plans use the nominal model; a perturbation makes each cycle miss by its effect and the "
                        "next cycle re-plans (convergence becomes linear, not superlinear)");
  // the planner's own values (the reference simulator and the generated
  // controller read them from it); the expressions are never evaluated
  law.monitors = {{"lambda", ex(0)}, {"predicted_distance", ex(0)}, {"plan_status", ex(0)}};
  law.steering = std::move(p);
  return law;
}

}  // namespace nhgen

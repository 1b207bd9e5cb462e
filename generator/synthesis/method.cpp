#include "synthesis/method.h"

#include <fmt/format.h>

#include <cmath>

#include "algebra/expr_printer.h"

#include "synthesis/chained_tracking.h"
#include "synthesis/input_limits.h"
#include "synthesis/ism.h"
#include "synthesis/ls_steering.h"
#include "synthesis/mccloskey_murray.h"
#include "synthesis/puol.h"
#include "synthesis/sigma_process.h"
#include "synthesis/surface_vessel.h"
#include "synthesis/thesis_chain.h"
#include "synthesis/thesis_extended.h"

using namespace GiNaC;

namespace nhgen {

const std::vector<MethodEntry>& methods() {
  static const std::vector<MethodEntry> all = {
      {"sigma-process", "Astolfi's sigma-process with supervisor (first order, any number of chains)", false,
       sigma_process_applies, sigma_process, /*targets=*/true, LimitDesign::time_scaling},
      {"sigma-process-p", "order-p sigma-process with Hermite pre-phase (p = 2, 3; n = 3)", false,
       sigma_process_order_p_applies, sigma_process_order_p},
      {"puol", "periodically updated open loop: sinusoidal steering re-planned every period (first order)", false,
       puol_applies, puol, /*targets=*/true, LimitDesign::time_scaling},
      {"ls-steering",
       "repeated Lafferriere-Sussmann steering along the P. Hall fields (any driftless system with a proved LARC)",
       false, ls_steering_applies, ls_steering, /*targets=*/true, LimitDesign::planner},
      {"surface-vessel",
       "sigma-process stabilizer of the underactuated surface vessel (3.18): chained form with an integrator",
       false, surface_vessel_applies, surface_vessel},
      {"mccloskey-murray", "M'Closkey-Murray homogeneous time-varying feedback (three-state chains)", false,
       mccloskey_murray_applies, mccloskey_murray, /*targets=*/true, LimitDesign::time_scaling},
      {"chained-tracking",
       "tracking of the flat outputs (reference.outputs) in chained form: feed-forward and error backstepping",
       false, chained_tracking_applies, chained_tracking, false, LimitDesign::none, /*tracking=*/true},
      {"thesis-extended", "the thesis' Method-1: AISMC on the Lie-bracket extended system (reproduction)", true,
       thesis_extended_applies, thesis_extended},
      {"thesis-chain", "the thesis' Method-2: AISMC on a chain of integrators (reproduction)", true,
       thesis_chain_applies, thesis_chain},
  };
  return all;
}

const char* to_string(LimitDesign d) {
  switch (d) {
    case LimitDesign::time_scaling: return "time-scaled";
    case LimitDesign::planner: return "planned";
    case LimitDesign::none: break;
  }
  return "saturates only";
}

const MethodEntry* find_method(const std::string& name) {
  for (const auto& m : methods())
    if (m.name == name) return &m;
  return nullptr;
}

// The measured comparison (docs/synthesis.md): the sigma-process converges
// from every tested initial condition of the first-order examples; the
// order-p sigma-process is the only working method for p >= 2; without a
// chained form, repeated LS steering needs only the proved LARC; the surface
// vessel has its own chained structure with an integrator.
std::string target_off_chart(const SynthesisInput& in);

std::string default_method(const SynthesisInput& in) {
  if (in.sys.reference) return chained_tracking_applies(in).applies ? "chained-tracking" : "";
  // with a target, a chained-form law only where the target is in its chart
  const bool chart = !in.sys.has_target() || !in.chained || target_off_chart(in).empty();
  for (const char* name : {"sigma-process", "sigma-process-p", "puol", "ls-steering", "surface-vessel"}) {
    const MethodEntry* m = find_method(name);
    const bool needs_chart = m->name != "ls-steering";
    if ((m->targets || !in.sys.has_target()) && (chart || !needs_chart) && m->applies(in).applies) return name;
  }
  return "";
}

// "" when the target is inside the chart of the chained form, else which factor vanishes there.
std::string target_off_chart(const SynthesisInput& in) {
  exmap at = in.sys.parameter_values();
  for (size_t i = 0; i < in.sys.n(); ++i) at[in.sys.state[i]] = in.sys.simulation->target[i];
  for (const auto& f : in.chained->singular) {
    const ex v = evalf(f.readable.subs(at));
    if (is_a<numeric>(v) && std::fabs(ex_to<numeric>(v).to_double()) < 1e-12)
      return fmt::format("{} = 0 there: {}", to_spec_string(f.readable),
                         f.kind == SingularFactor::Kind::kZero ? "the input map is singular"
                                                               : "a pole of the transformation");
  }
  return "";
}

namespace {
// Errors point at controller.method, else at the controller, else at the
// spec's first line (a method named on the command line, or none).
SourceLocation where(const SynthesisInput& in) {
  if (!in.controller.method_where.file.empty()) return in.controller.method_where;
  if (!in.controller.where.file.empty()) return in.controller.where;
  return {in.sys.source_file, 1, 1};
}
}  // namespace

// A chained-form law re-centred at the target (synthesis/chained_coordinates.h)
// needs the chart there: no factor of the singular set may vanish at it.
void check_target_in_chart(const SynthesisInput& in) {
  if (in.chained->method.find("power") != std::string::npos)
    throw SpecError(in.sys.simulation->target_where, "simulation.target",
                    "targets re-centre the chained form; the power form (chained_form.target: power) is not re-centred");
  const std::string why = target_off_chart(in);
  if (!why.empty())
    throw SpecError(in.sys.simulation->target_where, "simulation.target",
                    "the target lies on the chained form's singular set (" + why +
                        "); the chained coordinates do not exist at it (ls-steering needs no chart)");
}

// The spec's input limits: the method's own design, or a plain statement that
// the plant will saturate. The ISM term is not combined with either: its
// equivalent-control argument needs the unbounded input.
ControlLaw within_limits(const SynthesisInput& in, const MethodEntry& m, ControlLaw law) {
  if (in.controller.robust == "ism" && in.controller.robust_given && !m.thesis)
    throw SpecError(in.controller.where.file.empty() ? where(in) : in.controller.where, "controller.robust",
                    "robust: ism is not combined with limits (its sliding term needs inputs beyond any bound to "
                    "reject a disturbance); say robust: none");
  if (in.controller.robust == "ism" && !m.thesis)
    law.notes.push_back("no ISM wrapper (the default for perturbed specs): the spec bounds the inputs");
  switch (m.limits) {
    case LimitDesign::time_scaling: return time_scaled(in.sys, std::move(law));
    case LimitDesign::planner:  // the planner read the bound (its max_input)
      law.notes.push_back(fmt::format("within the limits: every segment runs one input at |u_i| = {:g}, inside every "
                                      "input's range in both directions; the plans are the same, slower",
                                      law.steering ? law.steering->max_input : 0.0));
      return law;
    case LimitDesign::none: break;
  }
  law.notes.push_back(fmt::format("{} is not designed for input limits: the plant saturates each input at its "
                                  "limit, which changes the law's direction of motion; convergence under the "
                                  "limits is not claimed (time_clipped in summary.json says how long the law asked "
                                  "for more)",
                                  m.name));
  return law;
}

ControlLaw synthesize(const SynthesisInput& in, const std::string& requested) {
  std::string name = requested.empty() ? in.controller.method : requested;
  if (name.empty()) name = default_method(in);
  if (name.empty() && in.sys.reference)
    throw SpecError(in.sys.reference->block, "reference",
                    "no method that tracks a reference applies here: chained-tracking: " +
                        chained_tracking_applies(in).reason);
  if (name.empty() && in.sys.has_target()) {
    std::string why;
    for (const auto& m : methods())
      if (m.targets) why += fmt::format("; {}: {}", m.name, m.applies(in).reason);
    throw SpecError(in.sys.simulation->target_where, "simulation.target",
                    "no method that steers to a target applies here" + why);
  }
  if (name.empty()) {
    std::string why, thesis;
    for (const auto& m : methods()) {
      if (!m.thesis) why += fmt::format("; {}: {}", m.name, m.applies(in).reason);
      else if (m.applies(in).applies) thesis += (thesis.empty() ? "" : " or ") + m.name;
    }
    throw SpecError(where(in), "controller.method",
                    "no stabilizing method applies to this system" + why +
                        (thesis.empty() ? std::string() : " (name " + thesis + " explicitly to reproduce the thesis)"));
  }
  const MethodEntry* m = find_method(name);
  if (!m) {
    std::string known;
    for (const auto& e : methods()) known += (known.empty() ? "" : ", ") + e.name;
    throw SpecError(where(in), "controller.method",
                    fmt::format("'{}' is not a method (known: {})", name, known));
  }
  Applicability a = m->applies(in);
  if (!a.applies)
    throw SpecError(where(in), "controller.method",
                    fmt::format("method '{}' does not apply: {}", name, a.reason));
  if (in.sys.reference && !m->tracking)
    throw SpecError(in.sys.reference->block, "reference",
                    fmt::format("method '{}' does not track a reference (chained-tracking does)", name));
  if (in.sys.has_target() && !m->targets) {
    std::string can;
    for (const auto& e : methods())
      if (e.targets && e.applies(in).applies) can += (can.empty() ? "" : ", ") + e.name;
    throw SpecError(in.sys.simulation->target_where, "simulation.target",
                    fmt::format("method '{}' steers to the origin only ({}); {}", name,
                                m->thesis ? "a reproduction of the thesis" : "its design is not re-centred",
                                can.empty() ? "no method that steers to a target applies here"
                                            : "these steer to a target: " + can));
  }
  if (in.sys.has_target() && in.chained && m->name != "ls-steering") check_target_in_chart(in);
  ControlLaw law = m->synthesize(in);
  if (in.sys.has_limits()) return within_limits(in, *m, std::move(law));
  if (in.controller.robust == "ism" && law.steering) {
    if (in.controller.robust_given)
      throw SpecError(in.controller.where.file.empty() ? where(in) : in.controller.where, "controller.robust",
                      "robust: ism needs a law in chained coordinates; " + name +
                          " re-plans from the measured state instead (say robust: none)");
    law.notes.push_back("no ISM wrapper (the default for perturbed specs): this law re-plans from the measured state");
    return law;
  }
  if (in.controller.robust == "ism" && !m->thesis) law = with_ism(in, std::move(law));
  return law;
}

}  // namespace nhgen

#include "synthesis/mccloskey_murray.h"

#include <fmt/format.h>

#include "synthesis/certificate.h"
#include "synthesis/chained_coordinates.h"
#include "synthesis/gains.h"
#include "algebra/nonsmooth.h"

using namespace GiNaC;

namespace nhgen {

Applicability mccloskey_murray_applies(const SynthesisInput& in) {
  if (!in.chained) return {false, "needs a chained form (the spec has no chained_form)"};
  if (in.chained->order != 1) return {false, "first-order chained forms only"};
  if (in.chained->coordinates.size() != 3 || in.chained->chains.size() != 1)
    return {false, fmt::format("three-state single chains only (n = {}); no verified formula for n > 3",
                               in.chained->coordinates.size())};
  return {true, "three-state chained form"};
}

ControlLaw mccloskey_murray(const SynthesisInput& in) {
  const Spec& sys = in.sys;
  ChainedCoordinates f = chained_coordinates(sys, *in.chained);
  GainReader g(in.controller);
  const double k = g.positive("k", 1.0, "linear part -k x1, -k x2");
  const double kz = g.get("k_z", 2.0, "time-varying gain on x3 (rate grows with it)");
  if (kz == 0) g.reject("k_z", "must be nonzero (k_z = 0 leaves x3 uncontrolled)");
  const double omega = g.positive("omega", 1.0, "excitation frequency (rad/s)");
  g.reject_unknown("mccloskey-murray");
  const ex x1 = f.jet(0, 0), x2 = f.jet(f.chains[0][0], 0), x3 = f.jet(f.chains[0][1], 0);
  const symbol& t = sys.time;
  // rho = (x1^4 + x2^4 + x3^2)^(1/4), homogeneous of degree 1 for weights (1, 1, 2);
  // floored so that u = 0 (not 0/0) at the origin
  symbol rho("rho");
  ex rho_value = max2(pow(pow(x1, 4) + pow(x2, 4) + pow(x3, 2), numeric(1, 4)), 1e-100);  // rho^3 stays a normal double
  std::vector<ex> v = {-k * x1 + kz * x3 * cos(omega * t) / rho, -k * x2 + kz * x3 * x3 * sin(omega * t) / pow(rho, 3)};

  ControlLaw law;
  law.method = "mccloskey-murray";
  law.title = "M'Closkey-Murray homogeneous time-varying feedback (n = 3)";
  law.claim = "rho-exponential stability (M'Closkey & Murray 1997); continuous, slow, smallest effort";
  law.state = sys.state;
  law.time = t;
  law.common = f.definitions;
  if (!f.origin_note.empty()) law.notes.push_back(f.origin_note);
  law.common.push_back({rho, rho_value, "homogeneous norm (x1^4 + x2^4 + x3^2)^(1/4)"});
  law.gains = g.used();
  Mode m = make_mode("time-varying", "u1 = -k x1 + k_z x3 cos(wt)/rho, u2 = -k x2 + k_z x3^2 sin(wt)/rho^3");
  m.chained_inputs = v;
  m.inputs = f.physical_inputs(v);
  law.modes = {m};
  law.initial_mode = m.name;
  law.monitors = {{"rho", rho}};
  // No symbolic Lyapunov function: the claim rests on homogeneity and averaging.
  // What is checked symbolically: the closed loop is homogeneous of degree 0
  // for the dilation (1, 1, 2), the property the stability proof uses.
  Certificate c;
  c.name = "none claimed (homogeneity checked instead)";
  c.status = "not-claimed";
  symbol lam("lambda");
  exmap dil = {{f.z[0], lam * f.z[0]}, {f.z[f.chains[0][0]], lam * f.z[f.chains[0][0]]},
               {f.z[f.chains[0][1]], lam * lam * f.z[f.chains[0][1]]}};
  // rho(dilated) = lambda rho for lambda > 0
  std::vector<ex> vr = {-k * x1 + kz * x3 * cos(omega * t) / rho, -k * x2 + kz * x3 * x3 * sin(omega * t) / pow(rho, 3)};
  bool homogeneous = true;
  for (const ex& e : vr) homogeneous = homogeneous && identically_zero(e.subs(dil).subs(rho == lam * rho) - lam * e).zero;
  c.checks.push_back(fmt::format("u(Delta_lambda x, t) = lambda u(x, t) for the dilation (1, 1, 2): {}",
                                 homogeneous ? "yes (symbolic)" : "NO"));
  c.scope = "rho-exponential stability is the paper's averaging result [lit], with the '+' sign for x3' = x2 u1 "
            "validated in simulation (the other sign diverges); no Lyapunov function is checked here";
  law.certificates.push_back(c);
  return law;
}

}  // namespace nhgen

#include "synthesis/puol.h"

#include <fmt/format.h>

#include <cmath>

#include "synthesis/chained_coordinates.h"
#include "synthesis/gains.h"
#include "algebra/nonsmooth.h"

using namespace GiNaC;

namespace nhgen {

Applicability puol_applies(const SynthesisInput& in) {
  if (!in.chained) return {false, "needs a chained form (the spec has no chained_form)"};
  if (in.chained->order != 1)
    return {false, "first-order chained forms only (for p >= 2 the plan is ill-conditioned in the note's tests)"};
  return {true, "first-order chained form"};
}

namespace {

// int_0^1 (1 - s)^e (1 - cos 2 pi s)^f cos(2 pi m s) ds by composite
// Gauss-Legendre (16 panels x 8 nodes): exact to rounding for these smooth,
// low-frequency integrands.
double plan_integral(int e, int f, int m) {
  static const double x8[] = {-0.9602898564975363, -0.7966664774136267, -0.5255324099163290, -0.1834346424956498,
                              0.1834346424956498,  0.5255324099163290,  0.7966664774136267,  0.9602898564975363};
  static const double w8[] = {0.1012285362903763, 0.2223810344533745, 0.3137066458778873, 0.3626837833783620,
                              0.3626837833783620, 0.3137066458778873, 0.2223810344533745, 0.1012285362903763};
  const int panels = 16;
  double sum = 0;
  for (int pnl = 0; pnl < panels; ++pnl) {
    const double a = double(pnl) / panels, h = 1.0 / panels;
    for (int i = 0; i < 8; ++i) {
      const double s = a + h * (x8[i] + 1) / 2;
      sum += h / 2 * w8[i] * std::pow(1 - s, e) * std::pow(1 - std::cos(2 * M_PI * s), f) * std::cos(2 * M_PI * m * s);
    }
  }
  return sum;
}

double factorial(int i) { return i <= 1 ? 1.0 : i * factorial(i - 1); }

double binom(int n, int k) { return factorial(n) / (factorial(k) * factorial(n - k)); }

// The plan matrix for the input the controller really applies: u1 and the heads
// held over each of the K = T/dt steps (zero-order hold). The chain is
// xbar' = u1 N xbar + e1 u2 with N nilpotent, so every step's transition is a
// polynomial in N and they all commute: column l of M is
//   sum_k cos_l(k) exp((U_K - U_(k+1)) N) G_k e1,   G_k = sum_b u1_k^b dt^(b+1)/(b+1)! N^b,
// with u1_k = alpha/T + beta s_k (alpha = -x1, beta = a rho, s_k = w sin(w k dt)).
// Entry (i, l) is a polynomial in (alpha, beta) of degree i; coef[i][l][p] is
// the coefficient of alpha^p beta^(i-p), summed here once at synthesis time.
std::vector<std::vector<std::vector<double>>> zoh_plan_coefficients(size_t L, double T, double dt) {
  const long K = std::lround(T / dt);
  const double w = 2 * M_PI / T;
  std::vector<double> sk(K), Bk(K, 0.0);
  for (long k = 0; k < K; ++k) sk[k] = w * std::sin(w * k * dt);
  for (long k = K - 2; k >= 0; --k) Bk[k] = Bk[k + 1] + dt * sk[k + 1];  // dt * sum_{j > k} s_j
  std::vector<std::vector<std::vector<double>>> coef(L, std::vector<std::vector<double>>(L));
  for (size_t i = 0; i < L; ++i)
    for (size_t l = 0; l < L; ++l) coef[i][l].assign(i + 1, 0.0);
  for (long k = 0; k < K; ++k) {
    const double Ak = double(K - k - 1) * dt / T;  // alpha part of U_K - U_(k+1)
    for (size_t l = 0; l < L; ++l) {
      const double c = std::cos(double(l) * w * k * dt);
      for (size_t i = 0; i < L; ++i)
        for (size_t b = 0; b <= i; ++b) {
          const size_t a = i - b;
          const double g = std::pow(dt, double(b + 1)) / factorial(int(b + 1)) / factorial(int(a));
          for (size_t p1 = 0; p1 <= a; ++p1)
            for (size_t p2 = 0; p2 <= b; ++p2)
              coef[i][l][p1 + p2] += c * g * binom(int(a), int(p1)) * std::pow(Ak, double(p1)) *
                                     std::pow(Bk[k], double(a - p1)) * binom(int(b), int(p2)) *
                                     std::pow(1 / T, double(p2)) * std::pow(sk[k], double(b - p2));
        }
    }
  }
  return coef;
}

// Chain j's plan at the switch: M(alpha, beta) c = -exp(U(T) N) xbar for the
// latched coefficients c (W(s) = alpha (1 - s) + beta (1 - cos 2 pi s)); M
// from the held-input sums (zoh) or the continuous-time integrals.
LatchSolve chain_plan(const ChainedCoordinates& f, size_t j, const ex& alpha, const ex& beta, bool zoh, double T,
                      double dt, const std::vector<int>& targets) {
  const auto& chain = f.chains[j];
  const size_t L = chain.size();
  const ex z1 = f.jet(0, 0);
  LatchSolve ls;
  const auto coef = zoh ? zoh_plan_coefficients(L, T, dt) : std::vector<std::vector<std::vector<double>>>{};
  for (size_t i = 0; i < L; ++i) {
    for (size_t m = 0; m < L; ++m) {
      ex Mim = 0;
      if (zoh) {
        for (size_t q = 0; q <= i; ++q) Mim += coef[i][m][q] * pow(alpha, q) * pow(-beta, i - q);
        ls.matrix.push_back(Mim);
        continue;
      }
      for (size_t e = 0; e <= i; ++e)
        Mim += binomial(numeric(i), numeric(e)) * pow(alpha, e) * pow(beta, i - e) *
               plan_integral(static_cast<int>(e), static_cast<int>(i - e), static_cast<int>(m));
      ls.matrix.push_back(T / factorial(static_cast<int>(i)) * Mim);
    }
    // free response: exp(U(T) N) xbar, U(T) = -z1
    ex free = 0;
    for (size_t l = 0; l <= i; ++l) free += pow(-z1, i - l) / factorial(static_cast<int>(i - l)) * f.jet(chain[l], 0);
    ls.rhs.push_back(-free);
  }
  ls.targets = targets;
  return ls;
}

}  // namespace

ControlLaw puol(const SynthesisInput& in) {
  const Spec& sys = in.sys;
  ChainedCoordinates f = chained_coordinates(sys, *in.chained);
  GainReader g(in.controller);
  const double T = g.positive("T", 2.0, "re-planning period (s)");
  const double a = g.positive("a", 1.0, "excitation: amplitude of the u1 oscillation per unit of the homogeneous norm");
  const bool zoh = g.get("zoh", 1.0, "1: plan for the held input the controller applies (deadbeat on the chained "
                                     "form); 0: plan in continuous time (O(dt) residual per period)") != 0;
  const double dt = sys.simulation ? sys.simulation->step : SimulationSpec{}.step;
  if (zoh && std::fabs(T / dt - std::round(T / dt)) > 1e-9 * (T / dt))
    g.reject("T", fmt::format("must be a whole number of controller steps (dt = {:g}) for the hold-exact plan", dt));
  g.reject_unknown("puol");
  const symbol& t = sys.time;
  const ex z1 = f.jet(0, 0);
  ex rho = abs(z1);
  for (const ex& term : f.homogeneous_terms()) rho += term;

  ControlLaw law;
  law.method = "puol";
  law.title = "periodically updated open loop (sinusoidal steering re-planned every period)";
  law.claim = "deadbeat for the nominal chained model (x(t_k+1) = 0 up to the hold discretization), rho-exponential";
  law.state = sys.state;
  law.time = t;
  law.common = f.definitions;
  if (!f.origin_note.empty()) law.notes.push_back(f.origin_note);
  law.gains = g.used();
  symbol tk("tk"), x1k("x1k"), rhok("rhok");
  law.latched = {{tk, t - T, "start of the current period"},
                 {x1k, z1, "z1 at the start of the period"},
                 {rhok, rho, "homogeneous norm at the start of the period"}};
  std::vector<std::vector<int>> coeff_index(f.chains.size());
  for (size_t j = 0; j < f.chains.size(); ++j)
    for (size_t l = 0; l < f.chains[j].size(); ++l) {
      coeff_index[j].push_back(static_cast<int>(law.latched.size()));
      law.latched.push_back({symbol(fmt::format("c{}_{}", j + 1, l)), 0, fmt::format("chain {} coefficient {}", j + 1, l)});
    }
  const ex tau = t - tk;
  const ex w = 2 * Pi / T;
  std::vector<ex> v(sys.m());
  v[0] = -x1k / T + a * rhok * w * sin(w * tau);
  for (size_t j = 0; j < f.chains.size(); ++j) {
    ex uj = 0;
    for (size_t l = 0; l < f.chains[j].size(); ++l) uj += law.latched[coeff_index[j][l]].symbol * cos(double(l) * w * tau);
    v[j + 1] = uj;
  }
  // the plan, from the state at the switch: W(s) = alpha (1 - s) + beta (1 - cos 2 pi s)
  const ex alpha = -z1, beta = -a * max2(rho, 1e-12);
  Transition replan{"plan", t - tk - T * (1 - 1e-9), "a period is over: measure and re-plan", {}, {}};
  replan.latches = {{0, t}, {1, z1}, {2, rho}};
  for (size_t j = 0; j < f.chains.size(); ++j)
    replan.solves.push_back(chain_plan(f, j, alpha, beta, zoh, T, dt, coeff_index[j]));
  Mode plan = make_mode("plan", "follow the planned manoeuvre; re-plan at every period");
  plan.chained_inputs = v;
  plan.inputs = f.physical_inputs(v);
  plan.transitions.push_back(replan);
  law.modes = {plan};
  law.initial_mode = "plan";
  law.monitors = {{"rho", rho}};
  Certificate c;
  c.name = "none claimed (deadbeat plan)";
  c.status = "not-claimed";
  c.scope = zoh ? "the plan reaches the origin of the nominal chained model in one period under the controller's "
                  "zero-order hold (planned for the held input); on a plant whose input map B(x) varies, the held "
                  "physical input leaves a small residual that the next plan removes; no Lyapunov function"
                : "the plan reaches the origin of the nominal chained model in one period when applied in continuous "
                  "time; under the zero-order hold of the controller a residual of order dt remains per period and is "
                  "removed by re-planning; no Lyapunov function";
  law.certificates.push_back(c);
  law.notes.push_back(zoh ? fmt::format("period T = {} s ({} steps of the held input), excitation a = {}; the plan is "
                                        "exact for the held input",
                                        T, std::lround(T / dt), a)
                          : fmt::format("period T = {} s, excitation a = {}; the plan uses the continuous-time model "
                                        "(the held input leaves an O(dt) residual each period)",
                                        T, a));
  return law;
}

}  // namespace nhgen

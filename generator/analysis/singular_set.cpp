#include "analysis/singular_set.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include "algebra/expr_printer.h"
#include "algebra/readable.h"
#include "algebra/trig_factor.h"
#include "eval/interval.h"

namespace nhgen {
using namespace GiNaC;

namespace {

void add_factor(const ex& base, int mult, SingularFactor::Kind kind, const TrigForm& trig,
                std::vector<SingularFactor>& out) {
  {
    // drop the integer content and a leading minus: the zero set is the same
    ex b = expand(base);
    numeric content = b.integer_content();
    if (!content.is_zero()) b = expand(b / content);
    if (to_spec_string(readable_factor(b, trig)).rfind("-", 0) == 0) b = expand(-b);
    bool dup = false;
    for (const auto& existing : out)
      dup = dup || (existing.kind == kind && (normal(existing.sc - b).is_zero() || normal(existing.sc + b).is_zero()));
    if (dup) return;
    SingularFactor s;
    s.sc = b;
    s.readable = readable_factor(b, trig);
    s.kind = kind;
    s.multiplicity = mult;
    out.push_back(s);
  }
}

void collect_factors(const ex& poly, SingularFactor::Kind kind, const TrigForm& trig,
                     std::vector<SingularFactor>& out) {
  if (is_a<numeric>(poly)) return;
  TrigFactorization fz = factor_sc(poly, trig);
  for (const auto& [base, mult] : fz.factors)
    if (!is_a<numeric>(base)) add_factor(base, mult, kind, trig, out);
}

}  // namespace

std::vector<SingularFactor> singular_factors(const FactoredDeterminant& det, const TrigForm& trig) {
  std::vector<SingularFactor> out;
  for (const auto& [g, k] : det.factors)
    if (!is_a<numeric>(g)) add_factor(g, k > 0 ? k : -k, k > 0 ? SingularFactor::Kind::kZero : SingularFactor::Kind::kPole, trig, out);
  return out;
}

void add_poles(const ex& sc_rational, const TrigForm& trig, std::vector<SingularFactor>& into) {
  ex nd = trig.canonical(sc_rational).numer_denom();
  collect_factors(nd.op(1), SingularFactor::Kind::kPole, trig, into);
}

std::vector<std::pair<double, double>> domain_box(const Spec& sys) {
  constexpr double inf = std::numeric_limits<double>::infinity();
  std::vector<std::pair<double, double>> box(sys.n(), {-inf, inf});
  for (size_t i = 0; i < sys.n(); ++i) {
    auto it = sys.domain.find(sys.state_names[i]);
    if (it != sys.domain.end()) box[i] = {it->second.lo_value, it->second.hi_value};
  }
  return box;
}

// The factor over the domain box: only the states it depends on, with bounds.
static ZeroSearch search_zero(const SingularFactor& f, const Spec& sys, unsigned seed, int budget,
                       std::vector<size_t>* used) {
  // the readable form (cos(a - b) rather than its expansion) gives tight intervals
  ex g = f.readable.subs(sys.parameter_values());
  std::vector<symbol> vars;
  std::vector<Interval1> box;
  auto dbox = domain_box(sys);
  for (size_t i = 0; i < sys.n(); ++i)
    if (g.has(sys.state[i])) {
      vars.push_back(sys.state[i]);
      box.push_back({dbox[i].first, dbox[i].second});
      used->push_back(i);
    }
  return find_zero(g, vars, box, budget, seed);
}

void classify_in_domain(SingularFactor& f, const Spec& sys, const TrigForm& trig) {
  std::vector<size_t> used;
  ZeroSearch z = search_zero(f, sys, static_cast<unsigned>(derive_seed(trig.seed(), SeedStream::kClassifyZero)), 20000, &used);
  f.domain_evidence = z.evidence;
  if (z.verdict == ZeroVerdict::kNoZero) f.in_domain = false;
  if (z.verdict == ZeroVerdict::kHasZero) {
    f.in_domain = true;
    f.witness = point_on_zero_set(f, sys, 1, 0).value_or(std::vector<double>{});
  }
}

std::optional<std::vector<double>> point_on_zero_set(const SingularFactor& f, const Spec& sys, unsigned seed,
                                                     uint64_t fill_seed) {
  std::vector<size_t> used;
  // search k of the LARC seed (algebra/seeds.h); fill_seed 0 (no seed given): k itself
  const unsigned search = fill_seed == 0 ? seed : static_cast<unsigned>(derive_seed(fill_seed, seed));
  ZeroSearch z = search_zero(f, sys, search, 2000, &used);
  if (z.verdict != ZeroVerdict::kHasZero || z.witness.empty()) return std::nullopt;
  // the other states: random in the box ([-2, 2] where unbounded), or its centre
  auto dbox = domain_box(sys);
  std::mt19937_64 rng(fill_seed + seed);
  std::vector<double> x(sys.n());
  for (size_t i = 0; i < sys.n(); ++i) {
    double lo = std::isfinite(dbox[i].first) ? dbox[i].first : -2, hi = std::isfinite(dbox[i].second) ? dbox[i].second : 2;
    x[i] = fill_seed == 0 ? 0.5 * (lo + hi) : std::uniform_real_distribution<double>(lo, hi)(rng);
  }
  for (size_t k = 0; k < used.size(); ++k) x[used[k]] = z.witness[k];
  return x;
}

std::vector<exmap> solve_factor(const ex& sc_factor, const Spec& sys, const TrigForm& trig) {
  ex F = expand(sc_factor);
  // a state entering polynomially with degree one: x = -B/A
  for (const symbol& x : sys.state) {
    if (!F.has(x) || !F.is_polynomial(x) || F.degree(x) != 1) continue;
    bool in_trig = false;
    for (const auto& a : trig.angles())
      if (a.arg.has(x) && (F.has(a.S) || F.has(a.C))) in_trig = true;
    if (in_trig) continue;
    ex A = F.coeff(x, 1), B = F.coeff(x, 0);
    if (A.has(x) || normal(A).is_zero()) continue;
    return {exmap{{x, normal(-B / A)}}};
  }
  // a single sine or cosine (times a constant), possibly shifted by +-1
  for (const auto& a : trig.angles()) {
    if (!a.linear_base) continue;
    bool is_state = true;  // a linear form in the states alone
    for (const_preorder_iterator it = a.arg.preorder_begin(); it != a.arg.preorder_end(); ++it)
      if (is_a<symbol>(*it)) is_state = is_state && std::find(sys.state.begin(), sys.state.end(), *it) != sys.state.end();
    if (!is_state) continue;
    // fixing sin/cos of this angle alone is consistent only if every other
    // angle that shares one of its variables is an independent linear form in
    // the states too (then the angles are coordinates: any values are taken by
    // some real state). The caller checks the rest (no such state occurs
    // outside trigonometric functions).
    bool shared = false;
    for (const auto& b : trig.angles())
      if (!b.arg.is_equal(a.arg))
        for (const_preorder_iterator it = a.arg.preorder_begin(); it != a.arg.preorder_end(); ++it)
          if (is_a<symbol>(*it) && b.arg.has(*it)) {
            bool b_states = b.linear_base;
            for (const_preorder_iterator jt = b.arg.preorder_begin(); jt != b.arg.preorder_end(); ++jt)
              if (is_a<symbol>(*jt))
                b_states = b_states && std::find(sys.state.begin(), sys.state.end(), *jt) != sys.state.end();
            if (!b_states) shared = true;
          }
    if (shared) continue;
    for (int which = 0; which < 2; ++which) {
      const symbol& v = which == 0 ? a.C : a.S;
      const symbol& w = which == 0 ? a.S : a.C;
      if (!F.is_polynomial(v) || F.degree(v) != 1) continue;
      ex A = F.coeff(v, 1), B = F.coeff(v, 0);
      if (!is_a<numeric>(A) || !is_a<numeric>(B)) continue;
      numeric value = -ex_to<numeric>(B) / ex_to<numeric>(A);
      if (value.is_zero()) return {exmap{{v, 0}, {w, 1}}, exmap{{v, 0}, {w, -1}}};
      if (value.is_equal(1) || value.is_equal(-1)) return {exmap{{v, value}, {w, 0}}};
    }
  }
  return {};
}

}  // namespace nhgen

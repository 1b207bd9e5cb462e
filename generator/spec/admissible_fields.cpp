#include "spec/admissible_fields.h"

#include <fmt/format.h>

#include "algebra/expr_printer.h"
#include "algebra/trig_factor.h"
#include "algebra/trig_form.h"

namespace nhgen {
using namespace GiNaC;

namespace {

// v scaled to polynomial components without common factors: denominators
// cleared, the gcd divided out, then the factors only the circle relation
// reveals (sin(theta) times every component), found by factoring one component
// and divided out exactly.
void simplest_multiple(std::vector<ex>& v, const TrigForm& trig) {
  const size_t n = v.size();
  ex l = 1;
  for (const ex& c : v) l = lcm(l, c.denom());
  ex g = 0;
  for (ex& c : v) {
    c = normal(c * l);
    g = g.is_zero() ? c : gcd(g, c);
  }
  for (ex& c : v) c = expand(normal(c / g));
  // common factors that only the circle relation reveals (sin(theta) times
  // every component): found by factoring one component, divided out exactly
  size_t first = 0;
  while (first < n && v[first].is_zero()) ++first;
  if (first < n) {
    TrigFactorization fz = factor_sc(v[first], trig);
    for (const auto& [fac, mult] : fz.factors)
      for (int r = 0; r < mult; ++r) {
        std::vector<ex> q(n);
        bool all = !is_a<numeric>(fac);
        for (size_t i = 0; i < n && all; ++i) {
          if (v[i].is_zero()) continue;
          std::optional<ex> d = divide_sc(v[i], fac, trig);
          all = d.has_value();
          if (all) q[i] = *d;
        }
        if (!all) break;
        for (size_t i = 0; i < n; ++i) v[i] = v[i].is_zero() ? ex(0) : q[i];
      }
  }
}

}  // namespace

Spec with_admissible_fields(const Spec& in, std::uint64_t seed) {
  Spec sys = in;
  const size_t n = sys.n(), k = sys.constraints.size();
  TrigForm trig(seed);
  std::vector<std::vector<ex>> R(k, std::vector<ex>(n));
  for (size_t r = 0; r < k; ++r)
    for (size_t j = 0; j < n; ++j) R[r][j] = trig.canonical(trig.to_sc(sys.constraints[r].covector[j]));
  // Gauss-Jordan over the rational functions, simplest pivots first
  std::vector<int> pivot_of_row;
  std::vector<bool> is_pivot(n, false);
  std::vector<size_t> rows;
  for (size_t r = 0; r < k; ++r) {
    int best = -1;
    size_t best_size = 0;
    for (size_t j = 0; j < n; ++j) {
      if (is_pivot[j] || R[r][j].is_zero()) continue;
      size_t size = is_a<numeric>(R[r][j]) ? 0 : to_spec_string(R[r][j]).size();
      if (best < 0 || size < best_size) {
        best = static_cast<int>(j);
        best_size = size;
      }
    }
    if (best < 0) continue;  // dependent constraint
    ex p = R[r][best];
    for (size_t j = 0; j < n; ++j) R[r][j] = trig.canonical(R[r][j] / p);
    for (size_t o = 0; o < k; ++o) {
      if (o == r || R[o][best].is_zero()) continue;
      ex factor = R[o][best];
      for (size_t j = 0; j < n; ++j) R[o][j] = trig.canonical(R[o][j] - factor * R[r][j]);
    }
    is_pivot[best] = true;
    pivot_of_row.push_back(best);
    rows.push_back(r);
  }
  sys.input_fields.clear();
  sys.inputs.clear();
  sys.input_names.clear();
  for (size_t f = 0; f < n; ++f) {
    if (is_pivot[f]) continue;
    std::vector<ex> v(n, 0);
    v[f] = 1;
    for (size_t i = 0; i < rows.size(); ++i) v[pivot_of_row[i]] = trig.canonical(-R[rows[i]][f]);
    simplest_multiple(v, trig);
    VectorField field;
    for (const ex& c : v) field.push_back(trig.from_sc(trig.canonical(c)));
    // sign: the first nonzero component reads without a leading minus
    for (const ex& c : field) {
      if (c.is_zero()) continue;
      if (to_spec_string(c).rfind("-", 0) == 0)
        for (ex& d : field) d = -d;
      break;
    }
    sys.input_fields.push_back(field);
    std::string name = fmt::format("u{}", sys.input_fields.size());
    sys.input_names.push_back(name);
    sys.inputs.push_back(symbol(name));
  }
  sys.drift.assign(n, 0);
  return sys;
}

}  // namespace nhgen

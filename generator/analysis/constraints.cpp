#include "analysis/constraints.h"

#include <fmt/format.h>

#include "algebra/exact_rank.h"
#include "algebra/expr_printer.h"
#include "algebra/lie.h"
#include "algebra/readable.h"
#include "algebra/trig_factor.h"
#include "algebra/trig_form.h"

namespace nhgen {
using namespace GiNaC;

System with_admissible_fields(const System& in, std::uint64_t seed) {
  System sys = in;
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
    // clear denominators and common factors: polynomial fields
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

ConstraintReport check_constraints(const System& sys, std::uint64_t seed) {
  ConstraintReport rep;
  const size_t n = sys.n();
  TrigForm trig(seed);
  FieldCalculus calc(trig, sys.state);
  for (const auto& c : sys.constraints) {
    ConstraintCheck chk;
    chk.text = c.text;
    chk.expr = c.expr;
    std::vector<ex> w;
    for (const ex& a : c.covector) w.push_back(trig.canonical(trig.to_sc(a)));
    auto d = [&](size_t i, size_t j) { return trig.diff(w[i], sys.state[j]); };
    chk.exact = true;
    for (size_t i = 0; i < n && chk.exact; ++i)
      for (size_t j = i + 1; j < n && chk.exact; ++j)
        chk.exact = trig.is_zero(d(i, j) - d(j, i)).zero;
    chk.integrable = true;
    for (size_t i = 0; i < n && chk.integrable; ++i)
      for (size_t j = i + 1; j < n && chk.integrable; ++j)
        for (size_t k = j + 1; k < n && chk.integrable; ++k) {
          ex term = w[i] * (d(k, j) - d(j, k)) + w[j] * (d(i, k) - d(k, i)) + w[k] * (d(j, i) - d(i, j));
          if (!trig.is_zero(term).zero) {
            chk.integrable = false;
            chk.witness = fmt::format("(w ^ dw)[{},{},{}] = {}", sys.state_names[i], sys.state_names[j],
                                      sys.state_names[k], to_spec_string(readable(trig.canonical(term), trig)));
          }
        }
    rep.each.push_back(chk);
  }
  // the set: involutive iff brackets of admissible fields stay in their span
  std::vector<VectorField> fields;
  for (const auto& g : sys.input_fields) fields.push_back(calc.to_sc(g));
  rep.admissible_dimension = fields.size();
  std::vector<VectorField> all = fields;
  for (size_t i = 0; i < fields.size(); ++i)
    for (size_t j = i + 1; j < fields.size(); ++j) all.push_back(calc.bracket(fields[i], fields[j]));
  std::vector<ex> comps;
  for (const auto& f : all) comps.insert(comps.end(), f.begin(), f.end());
  PointSampler sampler(trig, sys.state, sys.parameter_values(), 7);
  size_t best = 0;
  bool overflowed = false;
  for (int p = 0; p < 3; ++p) {
    SamplePoint pt = sampler.draw(comps);
    std::vector<NumericColumn> cols;
    // a pole or an overflow at a random point is not the generic rank: skip it
    try {
      for (const auto& f : all) cols.push_back(evaluate_field(f, pt));
    } catch (const std::domain_error&) {
      continue;
    } catch (const EvaluationOverflow&) {
      overflowed = true;
      continue;
    }
    best = std::max(best, rank_of(cols, n));
  }
  // rank above the fields' count proves non-integrable; anything less needs every point
  if (best <= fields.size() && overflowed)
    throw EvaluationOverflow("constraints: the fields' values at the sample points leave the 40-digit floating-point "
                             "range, so whether the constraints are integrable cannot be decided");
  rep.distribution_rank = best;
  rep.set_integrable = best == fields.size();
  return rep;
}

}  // namespace nhgen

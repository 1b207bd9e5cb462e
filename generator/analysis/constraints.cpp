#include "analysis/constraints.h"

#include <fmt/format.h>

#include "algebra/exact_rank.h"
#include "algebra/expr_printer.h"
#include "algebra/lie.h"
#include "algebra/seeds.h"
#include "algebra/readable.h"
#include "algebra/trig_factor.h"
#include "algebra/trig_form.h"

namespace nhgen {
using namespace GiNaC;

ConstraintReport check_constraints(const Spec& sys, std::uint64_t seed) {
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
  PointSampler sampler(trig, sys.state, sys.parameter_values(), derive_seed(seed, SeedStream::kConstraintRank));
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

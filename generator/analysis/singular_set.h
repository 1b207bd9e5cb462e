// Singular sets: where a basis of fields loses rank, or where the fields are
// undefined; which of those points lie in the domain; how to solve a factor.
#pragma once
#include <ginac/ginac.h>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "algebra/determinant.h"
#include "algebra/trig_form.h"
#include "spec/spec.h"

namespace nhgen {

struct SingularFactor {
  enum class Kind { kZero, kPole };
  GiNaC::ex sc;        // the factor, sc form (a polynomial)
  GiNaC::ex readable;  // the factor in trigonometric form, for people
  Kind kind = Kind::kZero;
  int multiplicity = 1;
  std::optional<bool> in_domain;  // empty: undecided
  std::string domain_evidence;
  std::vector<double> witness;  // a point on the factor's zero set in the domain
  // resolution (zero factors only)
  bool resolved = false;
  std::vector<std::string> restored_by;
  std::string how;  // "symbolic" | "sampled"
  std::string detail;
  int resolved_depth = 0;  // depth of the deepest bracket the restored rank needs
  int depth_reached = 0;   // deepest level evaluated on the factor
  // a proof that the rank stays below n on the factor: every field is tangent
  // to its zero set (L_g h = 0 where h = 0), so no motion leaves it
  bool invariant = false;
  std::string proof;
};

// The factors of a factored determinant: positive multiplicity -> zero (the
// basis loses rank), negative -> pole; numeric content and duplicates dropped.
std::vector<SingularFactor> singular_factors(const FactoredDeterminant& det, const TrigForm& trig);
// Appends the pole factors of `sc_rational` not yet in `into`.
void add_poles(const GiNaC::ex& sc_rational, const TrigForm& trig, std::vector<SingularFactor>& into);

// Decides whether the factor vanishes in the declared domain (open box; states
// without bounds are unbounded; parameters take their values).
void classify_in_domain(SingularFactor& f, const Spec& sys, const TrigForm& trig);

// A point of the domain on the factor's zero set (a sign-change witness for the
// states it depends on; the others random from `fill_seed`, or the box centre
// when fill_seed is 0), or nothing when none is found.
std::optional<std::vector<double>> point_on_zero_set(const SingularFactor& f, const Spec& sys, unsigned seed,
                                                     uint64_t fill_seed);

// Exact solutions of factor = 0 for one variable: each branch maps a state or an
// angle symbol to its value (possibly in terms of other states). Empty when the
// factor cannot be solved that way.
std::vector<GiNaC::exmap> solve_factor(const GiNaC::ex& sc_factor, const Spec& sys, const TrigForm& trig);

// The domain box as intervals over the full state (infinite where unbounded).
std::vector<std::pair<double, double>> domain_box(const Spec& sys);

}  // namespace nhgen

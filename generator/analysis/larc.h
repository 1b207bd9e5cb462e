// The Lie algebra rank condition (controllability of driftless systems) and,
// with drift, the accessibility rank condition: f joins the generators.
#pragma once
#include <ginac/ginac.h>

#include <cstdint>
#include <string>
#include <vector>

#include "algebra/lie.h"
#include "algebra/trig_form.h"
#include "analysis/singular_set.h"
#include "spec/system.h"

namespace nhgen {

struct LarcOptions {
  int max_depth = 0;       // 0: n (at least 2, at most 12)
  int samples = 1000;      // domain samples for the numerical backing
  uint64_t seed = 1;       // every random choice derives from it
  int rank_points = 3;     // exact points for the generic rank
};

struct NamedField {
  std::string name;
  std::string left, right;  // children of a bracket [left, right]; empty for generators
  int depth = 1;
  VectorField sc;        // exact sc form
  VectorField readable;  // display form
};

struct NumericBacking {
  uint64_t seed = 0;
  int count = 0;
  double min_singular_value = 0;
  int rank_deficient = 0;
  int undefined = 0;                              // samples where a field is not finite
  std::vector<std::pair<double, double>> box;     // sampled box (by state)
};

struct LarcReport {
  size_t n = 0;
  bool with_drift = false;
  bool holds = false;
  size_t generic_rank = 0;
  int depth = 0;                         // smallest depth reaching the generic rank
  int max_depth = 0;                     // how deep the search was allowed to go
  std::vector<NamedField> generators;    // f (with drift), g1..gm
  std::vector<NamedField> brackets;      // nonzero Hall elements computed, in order
  std::vector<std::string> vanishing;    // Hall elements that are identically zero
  std::vector<std::pair<int, size_t>> rank_by_depth;
  std::vector<std::string> basis;        // n names (or generic_rank names)
  GiNaC::ex determinant_sc;              // det of the basis, sc form (when rank n)
  GiNaC::ex determinant;                 // display form
  bool has_determinant = false;
  std::vector<SingularFactor> singular;  // zeros and poles
  bool rank_exact = true;                // all rank points evaluated exactly over Q
  int rank_points = 0;
  uint64_t seed = 0;
  NumericBacking samples;
  std::vector<std::string> notes;
};

LarcReport check_larc(const System& sys, const LarcOptions& options);

// Input-field names as reported: "f" for the drift, then g1..gm.
std::vector<std::string> generator_names(const System& sys);

}  // namespace nhgen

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
#include "spec/spec.h"

namespace nhgen {

struct LarcOptions {
  int max_depth = 0;       // 0: n (at least 2, at most 12); given: also the deepening bound
  int samples = 1000;      // domain samples for the numerical backing
  uint64_t seed = 1;       // every random choice derives from it
  int rank_points = 3;     // exact points for the generic rank
  // Where the rank is not full within max_depth (generically, on a singular
  // factor, at an equilibrium), the depth is raised up to depth_bound before
  // the answer is "undecided up to depth D". 0: max_depth when max_depth was
  // given, else max(max_depth, min(n + 4, 12)).
  int depth_bound = 0;
  // Soft budgets of that deepening: Hall elements computed in all, and seconds
  // spent deepening; past either, the deepening stops with "undecided".
  size_t max_brackets = 1500;
  double deepen_seconds = 60;
};

// holds: a proof of full rank everywhere in the domain (generically on each
// singular factor, exactly at each named equilibrium); fails: a proof that the
// rank is below n somewhere in the domain; undecided: neither within the bound.
enum class Verdict { kHolds, kFails, kUndecided };
const char* verdict_name(Verdict v);  // "holds" | "fails" | "undecided"

// The rank at one named point (an equilibrium), brackets evaluated exactly there.
struct PointCheck {
  std::string label;                // "the origin", "the rest point of initial condition 1"
  std::vector<GiNaC::ex> point;     // full state
  size_t rank = 0;
  int depth = 0;                    // the depth of the deepest bracket needed for `rank`
  int depth_reached = 0;            // deepest level evaluated there
  std::vector<std::string> basis;   // independent fields at the point (greedy, in Hall order)
  std::vector<std::pair<int, size_t>> rank_by_depth;  // rank of every bracket up to each depth there
  bool exact = true;                // evaluated over Q (else 40-digit floats)
  bool full() const { return rank > 0 && rank == point.size(); }
  std::string stopped;              // why the deepening stopped short (budget), if it did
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
  Verdict verdict = Verdict::kUndecided;
  bool holds = false;                    // verdict == kHolds
  std::string reason;                    // the proof of kFails, or why kUndecided
  size_t generic_rank = 0;
  int depth = 0;                         // smallest depth reaching the generic rank
  int max_depth = 0;                     // how deep the generic search was allowed to go
  int depth_bound = 0;                   // how deep the deepening was allowed to go
  int depth_reached = 0;                 // the deepest Hall level computed
  bool generic_closed = false;           // generic rank < n proved by a closed distribution
  std::string stopped;                   // the budget that stopped a deepening, if any
  std::vector<NamedField> generators;    // f (with drift), g1..gm
  std::vector<NamedField> brackets;      // nonzero Hall elements computed, in order
  std::vector<std::string> vanishing;    // Hall elements that are identically zero
  std::vector<std::pair<int, size_t>> rank_by_depth;
  std::vector<std::string> basis;        // n names (or generic_rank names)
  GiNaC::ex determinant_sc;              // det of the basis, sc form (when rank n)
  GiNaC::ex determinant;                 // display form
  bool has_determinant = false;
  std::vector<SingularFactor> singular;  // zeros and poles
  std::vector<PointCheck> equilibria;    // with drift: named rest points in the domain
  bool rank_exact = true;                // all rank points evaluated exactly over Q
  int overflowed_evaluations = 0;        // field values past the floating-point range (no evidence)
  int rank_points = 0;
  uint64_t seed = 0;
  NumericBacking samples;
  std::vector<std::string> notes;
};

LarcReport check_larc(const Spec& sys, const LarcOptions& options);

// Input-field names as reported: "f" for the drift, then g1..gm.
std::vector<std::string> generator_names(const Spec& sys);

}  // namespace nhgen

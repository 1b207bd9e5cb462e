// The thesis' Method-1 (Lie-bracket extended system, sections 4.2.5, 5.3.3.1,
// 6.1.4), reproduced faithfully; see docs/thesis-methods.md.
#pragma once
#include <ginac/ginac.h>

#include <string>
#include <vector>

#include "analysis/singular_set.h"
#include "synthesis/method.h"

namespace nhgen {

Applicability thesis_extended_applies(const SynthesisInput& in);
ControlLaw thesis_extended(const SynthesisInput& in);

// A choice of the extended system's matrix G = [g1..gm, brackets]: first
// order in the spec's state, order p in the chained coordinates (jets 0).
struct ExtendedMatrix {
  std::vector<std::string> names;        // its columns
  std::vector<VectorField> columns;      // readable, in the design coordinates
  GiNaC::ex det;                         // det G, factored (readable)
  std::vector<SingularFactor> zeros;     // zero factors of det G not excluded from the domain
};

// [0]: the G the law uses (first order: the analysis' basis; order p: the
// chained fields and ad_g1^k of the heads). First order also lists, for every
// bracket the analysis found restoring the rank on a zero of det G, that G
// with the bracket swapped in (the hopping robot's: the thesis' own choice).
std::vector<ExtendedMatrix> extended_matrices(const SynthesisInput& in);

}  // namespace nhgen

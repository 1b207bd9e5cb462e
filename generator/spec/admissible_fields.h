// A first-order system given by Pfaffian constraints A(q) q' = 0 becomes a
// driftless system: its admissible fields span the null space of A(q).
#pragma once
#include <cstdint>

#include "algebra/seeds.h"
#include "spec/spec.h"

namespace nhgen {

// A basis of the null space of A(q) (A g = 0) by Gauss-Jordan over the
// rational functions, cleared of denominators and common factors. Sets
// input_fields and names the inputs u1..u_{n-k}. The loader applies it to every
// spec with `constraints`, so later stages see fields and inputs as for
// `dynamics`.
// The loader uses the default seed (the zero tests of the elimination draw
// their points from it, algebra/seeds.h).
Spec with_admissible_fields(const Spec& sys, std::uint64_t seed = kDefaultSeed);

}  // namespace nhgen

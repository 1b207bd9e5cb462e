// A vector field on the state: one expression per state component.
#pragma once
#include <ginac/ginac.h>

#include <vector>

namespace nhgen {

using VectorField = std::vector<GiNaC::ex>;

}  // namespace nhgen

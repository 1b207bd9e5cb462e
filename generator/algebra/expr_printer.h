// Prints expressions in the spec's own syntax (sin, cos, tan, sec, ^, pi and
// the declared names) so that every printed expression can be read back.
#pragma once
#include <ginac/ginac.h>

#include <string>

namespace nhgen {

// sin(a)/cos(a) is written tan(a) and 1/cos(a) sec(a); terms are sorted so that
// the same expression always prints the same way.
std::string to_spec_string(const GiNaC::ex& e);

}  // namespace nhgen

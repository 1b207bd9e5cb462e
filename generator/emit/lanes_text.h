// Straight-line code on SIMD lanes: an emit_body text (emit/cpp_printer.h)
// rewritten for nhgen::lanes::Lanes<W> (runtime/nhgen/lanes.hpp), for the
// plant, the law's passes and the nominal model of a sweep's lanes.
#pragma once
#include <string>

namespace nhgen {

// The body with its locals of type V and its std:: and nhgen:: calls those of
// nhgen::lanes, which has every function cpp_printer.h prints. Only the
// printer's own calls have these prefixes: no identifier of emitted code can
// (spec_identifier, generated_identifier). A sin and a cos of the same operand
// become one nhgen::lanes::sincos at the first of the two, read through
// sc_<operand> (no identifier of emitted code has that shape): the vector
// libm computes both for little more than one.
std::string on_lanes(std::string body);

}  // namespace nhgen

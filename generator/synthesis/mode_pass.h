// What one evaluation of a law's mode computes, as one list: the generated
// controller's mode_<k> (emit/units.cpp) and the in-process loop
// (sim/compiled_law.cpp) lower the same list, so that both compute every value
// with the same operations and round alike.
#pragma once
#include <ginac/ginac.h>

#include <cstddef>
#include <vector>

#include "eval/straightline.h"
#include "synthesis/control_law.h"
#include "transform/chained_form.h"

namespace nhgen {

// The outputs, in this order: the common definitions' values, the guards, the
// inputs, the internal rates, the monitors, the singular factors; the
// definitions (the common ones, then the mode's) as named values.
struct ModePass {
  std::vector<NamedValue> definitions;
  std::vector<GiNaC::ex> outputs;
  std::size_t ncommon = 0, nguards = 0, ninputs = 0, nrates = 0, nmonitors = 0, nfactors = 0;
};
// cf: the transformation, whose singular factors (readable) the pass evaluates
// for the controller's own singular margin; null without a chained form.
ModePass mode_pass(const ControlLaw& law, const Mode& md, const ChainedForm* cf);

// A transition's latch values: the latches, then each solve's matrix
// (row-major) and right-hand side; the mode's definitions substituted, the
// common ones left as symbols (read from the pass).
std::vector<GiNaC::ex> latch_values(const Mode& md, const Transition& tr);

}  // namespace nhgen

#include "synthesis/control_law.h"

#include "spec/spec_error.h"

namespace nhgen {

int ControlLaw::mode_index(const std::string& name) const {
  for (size_t i = 0; i < modes.size(); ++i)
    if (modes[i].name == name) return static_cast<int>(i);
  return -1;
}

const Mode& ControlLaw::mode(const std::string& name) const {
  int i = mode_index(name);
  NHGEN_ASSERT(i >= 0, "ControlLaw: no mode " + name);
  return modes[i];
}

}  // namespace nhgen

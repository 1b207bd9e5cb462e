// Reading method gains from the spec with documented defaults, recording
// every value used (and whether the spec gave it) in the law.
#pragma once
#include <set>
#include <string>
#include <vector>

#include "spec/system.h"
#include "synthesis/control_law.h"

namespace nhgen {

// Gains read by the ISM wrapper (not by the nominal method).
bool is_ism_gain(const std::string& name);

class GainReader {
 public:
  explicit GainReader(const ControllerSpec& spec) : spec_(spec) {}
  // The spec's value of `name`, else `fallback`; recorded either way.
  double get(const std::string& name, double fallback, const std::string& meaning);
  const std::vector<Gain>& used() const { return used_; }
  // Throws SpecError for a spec gain the method never asked for.
  void reject_unknown(const std::string& method) const;

 private:
  const ControllerSpec& spec_;
  std::vector<Gain> used_;
  std::set<std::string> asked_;
};

}  // namespace nhgen

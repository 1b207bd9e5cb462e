// Reading method gains from the spec with documented defaults, recording
// every value used (and whether the spec gave it) in the law.
#pragma once
#include <set>
#include <string>
#include <vector>

#include "spec/spec.h"
#include "synthesis/control_law.h"

namespace nhgen {

// Gains read by the ISM wrapper (not by the nominal method).
bool is_ism_gain(const std::string& name);

class GainReader {
 public:
  explicit GainReader(const ControllerSpec& spec) : spec_(spec) {}
  // The spec's value of `name`, else `fallback`; recorded either way.
  double get(const std::string& name, double fallback, const std::string& meaning);
  // The same, for a gain that must be > 0 (else a SpecError at the gain).
  double positive(const std::string& name, double fallback, const std::string& meaning);
  // Throws SpecError at `name` with `why` (a gain whose value the method cannot use).
  [[noreturn]] void reject(const std::string& name, const std::string& why) const;
  // Throws SpecError for a spec gain of the ISM wrapper that this wrapper
  // configuration does not use (e.g. k1 without super-twisting).
  void reject_unused_ism(const std::string& configuration) const;
  const std::vector<Gain>& used() const { return used_; }
  // Throws SpecError for a spec gain the method never asked for.
  void reject_unknown(const std::string& method) const;

 private:
  const ControllerSpec& spec_;
  std::vector<Gain> used_;
  std::set<std::string> asked_;
};

}  // namespace nhgen

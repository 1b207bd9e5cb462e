#include "synthesis/gains.h"

#include <fmt/format.h>

namespace nhgen {

bool is_ism_gain(const std::string& name) {
  for (const char* g : {"eta_margin", "eta_min", "L", "k1", "k2", "Kp", "gamma_theta", "theta_max", "adaptive_eta",
                        "gamma_eta"})
    if (name == g) return true;
  return false;
}

double GainReader::get(const std::string& name, double fallback, const std::string& meaning) {
  asked_.insert(name);
  auto it = spec_.gains.find(name);
  Gain g{name, it == spec_.gains.end() ? fallback : it->second, meaning, it != spec_.gains.end()};
  for (auto& u : used_)
    if (u.name == name) return u.value;
  used_.push_back(g);
  return g.value;
}

double GainReader::positive(const std::string& name, double fallback, const std::string& meaning) {
  const double v = get(name, fallback, meaning);
  if (!(v > 0)) reject(name, fmt::format("must be > 0, got {:g}", v));
  return v;
}

void GainReader::reject(const std::string& name, const std::string& why) const {
  throw SpecError(spec_.gain_where.count(name) ? spec_.gain_where.at(name) : spec_.where, "controller.gains." + name,
                  why);
}

void GainReader::reject_unused_ism(const std::string& configuration) const {
  for (const auto& [name, value] : spec_.gains) {
    (void)value;
    if (is_ism_gain(name) && !asked_.count(name))
      reject(name, fmt::format("not used by the ISM wrapper with {}", configuration));
  }
}

void GainReader::reject_unknown(const std::string& method) const {
  for (const auto& [name, value] : spec_.gains) {
    (void)value;
    if (asked_.count(name)) continue;
    if (spec_.robust == "ism" && is_ism_gain(name)) continue;  // read by the ISM wrapper
    std::string known;
    for (const auto& a : asked_) known += (known.empty() ? "" : ", ") + a;
    throw SpecError(spec_.gain_where.count(name) ? spec_.gain_where.at(name) : spec_.where, "controller.gains." + name,
                    fmt::format("method '{}' has no gain '{}' (its gains: {})", method, name,
                                known.empty() ? "none" : known));
  }
}

}  // namespace nhgen

#include "report/combined_summary.h"

namespace nhgen {

using nlohmann::json;

json combined_summary(const std::string& system, const std::vector<std::pair<std::string, json>>& per_method,
                      const std::vector<std::pair<std::string, std::string>>& refused) {
  json top = {{"system", system}, {"method", "all"}};
  json runs = json::array(), ms = json::array(), skipped = json::array();
  for (const auto& [folder, s] : per_method) {
    if (!top.contains("state_names"))
      for (const char* k : {"integrator", "dt", "t_final", "success_radius", "target", "state_names", "input_names"})
        if (s.contains(k)) top[k] = s[k];
    ms.push_back(folder);
    const json rs = s.value("runs", json::array());
    for (size_t k = 0; k < rs.size(); ++k) {
      json r = rs[k];
      r["method"] = folder;
      r["folder"] = folder;
      r["initial_condition_index"] = k;
      runs.push_back(r);
    }
  }
  for (const auto& [m, why] : refused) skipped.push_back({{"method", m}, {"reason", why}});
  top["methods"] = ms;
  top["not_run"] = skipped;
  top["runs"] = runs;
  return top;
}

}  // namespace nhgen

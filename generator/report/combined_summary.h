// `run --method all`: one DIR/summary.json over every method's own, each run
// carrying its method and folder, and the methods that applied but refused.
#pragma once
#include <nlohmann/json.hpp>

#include <string>
#include <utility>
#include <vector>

namespace nhgen {

// per_method: (folder, that method's summary.json), in the order run; the
// shared keys (integrator, dt, t_final, success_radius, target, state and
// input names) are taken from the first.
nlohmann::json combined_summary(const std::string& system,
                                const std::vector<std::pair<std::string, nlohmann::json>>& per_method,
                                const std::vector<std::pair<std::string, std::string>>& refused);

}  // namespace nhgen

// The objectives a scenario can name: one line each.

#include "core/error.h"
#include "exploration/objective.h"

namespace sfnn::exploration {
namespace {

template <typename T>
std::unique_ptr<Objective> make(const ObjectiveParams& /*params*/) {
  return std::make_unique<T>();
}

}  // namespace

const std::vector<ObjectiveInfo>& objectives() {
  static const std::vector<ObjectiveInfo> kObjectives = {
      {"tunnel", "g_t, eq. 3-6: large near planes seen edge-on (looking down the tunnel)",
       &make<TunnelObjective>},
      {"manhole", "g_m, eq. 7-12: planes faced at the ideal distance, aimed at a manhole centre",
       [](const ObjectiveParams& p) -> std::unique_ptr<Objective> {
         return std::make_unique<ManholeObjective>(p.manhole);
       }},
      {"tunnel_then_manhole", "g_t until a manhole candidate is seen, then g_m (the paper's cases)",
       [](const ObjectiveParams& p) -> std::unique_ptr<Objective> {
         return std::make_unique<TunnelThenManholeObjective>(p);
       }},
      {"weighted", "weighted sum of named objectives",
       [](const ObjectiveParams& p) -> std::unique_ptr<Objective> {
         return std::make_unique<WeightedObjective>(p);
       }},
  };
  return kObjectives;
}

std::vector<std::string> objective_names() {
  std::vector<std::string> names;
  for (const ObjectiveInfo& info : objectives()) names.emplace_back(info.name);
  return names;
}

std::unique_ptr<Objective> make_objective(const std::string& name, const ObjectiveParams& params) {
  std::string known;
  for (const ObjectiveInfo& info : objectives()) {
    if (name == info.name) return info.make(params);
    known += (known.empty() ? "" : ", ") + std::string(info.name);
  }
  throw UsageError("unknown objective '" + name + "' (known: " + known + ")");
}

}  // namespace sfnn::exploration

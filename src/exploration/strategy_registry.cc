#include <algorithm>
#include <numeric>

#include "core/error.h"
#include "exploration/strategy.h"

namespace sfnn::exploration {

#define STRATEGY(name, summary) std::unique_ptr<Strategy> make_##name(const ExplorationParams&);
#include "exploration/strategies.def"
#undef STRATEGY

const std::vector<StrategyInfo>& strategies() {
  static const std::vector<StrategyInfo> kStrategies = {
#define STRATEGY(name, summary) {#name, summary, &make_##name},
#include "exploration/strategies.def"
#undef STRATEGY
  };
  return kStrategies;
}

std::vector<std::string> strategy_names() {
  std::vector<std::string> names;
  for (const StrategyInfo& info : strategies()) names.emplace_back(info.name);
  return names;
}

std::unique_ptr<Strategy> make_strategy(const std::string& name, const ExplorationParams& params) {
  std::string known;
  for (const StrategyInfo& info : strategies()) {
    if (name == info.name) return info.make(params);
    known += (known.empty() ? "" : ", ") + std::string(info.name);
  }
  throw UsageError("unknown strategy '" + name + "' (known: " + known + ")");
}

std::optional<Decision> best_reachable(Step& step, const std::vector<int>& indices,
                                       const std::function<double(int)>& score, double floor) {
  std::vector<std::pair<double, int>> ranked;
  for (const int i : step.safe(indices)) {
    const double s = score(i);
    if (s > floor) ranked.emplace_back(s, i);
  }
  std::stable_sort(ranked.begin(), ranked.end(),
                   [](const auto& a, const auto& b) { return a.first > b.first; });
  for (const auto& [s, i] : ranked) {
    if (step.motion_safe(i)) return Decision{i, s, -1};
  }
  return std::nullopt;
}

}  // namespace sfnn::exploration

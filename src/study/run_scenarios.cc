#include "study/run_scenarios.h"

namespace sfnn::experiment {

RunScenarios::RunScenarios(const RunConfig& config) : maps_(run_maps(config)) {
  for (std::size_t m = 0; m < maps_.size(); ++m) {
    const LoadedScenario* like = nullptr;
    for (std::size_t earlier = 0; earlier < m; ++earlier) {
      if (maps_[earlier].scenario.scene_file == maps_[m].scenario.scene_file) {
        like = base_[earlier].get();
      }
    }
    base_.push_back(std::make_unique<LoadedScenario>(like ? load_like(maps_[m].scenario, *like)
                                                          : load_all(maps_[m].scenario)));
  }
  for (std::size_t m = 0; m < maps_.size(); ++m) {
    for (std::size_t v = 0; v < config.variants.size(); ++v) {
      const Variant& variant = config.variants[v];
      if (!variant.runs_on(maps_[m].label)) continue;
      if (variant.overrides.empty()) {
        arms_[{m, v}] = base_[m].get();
        continue;
      }
      owned_.push_back(std::make_unique<LoadedScenario>(
          load_like(variant_scenario(*maps_[m].entry, variant), *base_[m])));
      arms_[{m, v}] = owned_.back().get();
    }
  }
}

const LoadedScenario* RunScenarios::arm(std::size_t m, std::size_t v) const {
  const auto it = arms_.find({m, v});
  return it == arms_.end() ? nullptr : it->second;
}

}  // namespace sfnn::experiment

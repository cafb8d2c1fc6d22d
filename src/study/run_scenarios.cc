#include "study/run_scenarios.h"

namespace sfnn::experiment {

RunScenarios::RunScenarios(const RunConfig& config) : maps_(run_maps(config)) {
  for (std::size_t m = 0; m < maps_.size(); ++m) {
    base_.emplace_back();
    for (int scene = 0; scene < maps_[m].scenes; ++scene) {
      const Scenario scenario = scene_scenario(maps_[m].scenario, *maps_[m].entry, scene);
      const LoadedScenario* like = nullptr;
      for (std::size_t earlier = 0; earlier < m; ++earlier) {
        for (const auto& loaded : base_[earlier]) {
          if (loaded->scenario.scene_file == scenario.scene_file) like = loaded.get();
        }
      }
      base_[m].push_back(
          std::make_unique<LoadedScenario>(like ? load_like(scenario, *like) : load_all(scenario)));
    }
  }
  for (std::size_t m = 0; m < maps_.size(); ++m) {
    for (std::size_t v = 0; v < config.variants.size(); ++v) {
      const Variant& variant = config.variants[v];
      if (!variant.runs_on(maps_[m].label)) continue;
      for (int scene = 0; scene < maps_[m].scenes; ++scene) {
        const LoadedScenario& base = *base_[m][static_cast<std::size_t>(scene)];
        if (variant.overrides.empty()) {
          arms_[{m, scene, v}] = &base;
          continue;
        }
        owned_.push_back(std::make_unique<LoadedScenario>(load_like(
            scene_scenario(variant_scenario(*maps_[m].entry, variant), *maps_[m].entry, scene),
            base)));
        arms_[{m, scene, v}] = owned_.back().get();
      }
    }
  }
}

const LoadedScenario& RunScenarios::base(std::size_t m, int scene) const {
  return *base_[m].at(static_cast<std::size_t>(scene));
}

const LoadedScenario* RunScenarios::arm(std::size_t m, int scene, std::size_t v) const {
  const auto it = arms_.find({m, scene, v});
  return it == arms_.end() ? nullptr : it->second;
}

}  // namespace sfnn::experiment

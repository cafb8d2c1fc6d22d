#pragma once

// The scenarios a run needs, loaded once: each scene of each map (maps of one scene share it),
// and once more per variant that changes a key, on each scene of each map it runs on (an arm).

#include <cstddef>
#include <map>
#include <memory>
#include <tuple>
#include <vector>

#include "simulation/scenario.h"
#include "study/records.h"
#include "study/run_config.h"

namespace sfnn::experiment {

class RunScenarios {
 public:
  explicit RunScenarios(const RunConfig& config);
  std::size_t size() const { return maps_.size(); }
  const RunMap& map(std::size_t m) const { return maps_[m]; }
  // Scene `scene` of map m as the map gives it.
  const LoadedScenario& base(std::size_t m, int scene = 0) const;
  // The scene start `start` of map m is on.
  const LoadedScenario& base_of_start(std::size_t m, int start) const {
    return base(m, maps_[m].scene_of(start));
  }
  // Null when the variant does not run on the map.
  const LoadedScenario* arm(std::size_t m, int scene, std::size_t v) const;
  int starts(std::size_t m) const { return maps_[m].starts; }

 private:
  std::vector<RunMap> maps_;
  std::vector<std::vector<std::unique_ptr<LoadedScenario>>> base_;  // [map][scene]
  std::vector<std::unique_ptr<LoadedScenario>> owned_;
  std::map<std::tuple<std::size_t, int, std::size_t>, const LoadedScenario*> arms_;
};

}  // namespace sfnn::experiment

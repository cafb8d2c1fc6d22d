#pragma once

// The scenarios a run needs, loaded once: each map (maps of one scene share it), and once more
// per variant that changes a key, on each map it runs on (an arm).

#include <cstddef>
#include <map>
#include <memory>
#include <utility>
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
  const LoadedScenario& base(std::size_t m) const { return *base_[m]; }
  // Null when the variant does not run on the map.
  const LoadedScenario* arm(std::size_t m, std::size_t v) const;
  int starts(std::size_t m) const { return maps_[m].starts; }

 private:
  std::vector<RunMap> maps_;
  std::vector<std::unique_ptr<LoadedScenario>> base_;
  std::vector<std::unique_ptr<LoadedScenario>> owned_;
  std::map<std::pair<std::size_t, std::size_t>, const LoadedScenario*> arms_;
};

}  // namespace sfnn::experiment

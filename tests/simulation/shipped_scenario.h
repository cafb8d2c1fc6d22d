#pragma once

// A shipped scenario of configs/scenarios/, loaded with its scene and robot, at another c_max.

#include <string>

#include "simulation/scenario.h"
#include "support/test_support.h"

namespace sfnn::experiment::test_scenarios {

inline LoadedScenario shipped(const std::string& name, int c_max) {
  Scenario s = load_scenario(test::source_path("configs/scenarios/" + name + ".yaml"));
  s.c_max = c_max;
  return load_all(s);
}

}  // namespace sfnn::experiment::test_scenarios

#pragma once

// What the exploration tests build their hand-made worlds from: the climber, a coarse map and
// poses in degrees.

#include <vector>

#include "mapping/occupancy_map.h"
#include "robot/kinematics.h"
#include "robot/robot_model.h"
#include "support/test_support.h"

namespace sfnn::exploration::hand_built {

inline robot::RobotModel climber() {
  return robot::load_robot(sfnn::test::source_path("robots/climber.urdf"));
}

// 0.05 m cells and no margin: the bounds are the grid.
inline mapping::MapParams coarse() {
  mapping::MapParams p;
  p.resolution = 0.05;
  p.margin = 0.0;
  return p;
}

inline robot::JointVector deg(std::vector<double> d) { return robot::q_from_degrees(d); }

}  // namespace sfnn::exploration::hand_built

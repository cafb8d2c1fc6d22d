#pragma once

// Command-line options that place the robot: its URDF and YAML, the base site it is attached to
// and its joint angles. Shared by every command that poses the robot (robot, scan, ...).

#include <CLI/CLI.hpp>
#include <string>

#include "app/options.h"
#include "core/types.h"
#include "robot/robot_model.h"
#include "world/scene.h"

namespace sfnn::app {

struct RobotOptions {
  std::string urdf;
  std::string config;  // robot YAML; "" for the one beside the URDF
  std::string base;    // a base site of the scene; "" for its first
  std::string q_deg;   // "DEG,DEG,..."; "" for the robot's default pose

  // Adds the URDF option under `urdf_names` (CLI11 spelling, e.g. "--urdf,--robot"), and
  // --robot-config, --base and --q.
  // Returns the URDF option.
  CLI::Option* add_to(CLI::App& command, const std::string& urdf_names);

  bool given() const { return !urdf.empty(); }
  // Throws UsageError when --robot-config, --base or --q come without the URDF.
  void require_urdf_for_others(const std::string& urdf_option) const;

  robot::RobotModel load_model() const;
  // The base footpad on the scene's --base site; the world origin without a scene (then --base
  // is a usage error).
  Pose base_pose(const world::Scene* scene) const;
  const world::BaseSite* base_site(const world::Scene* scene) const;
  // --q in radians, checked against the model (count and limits); the default pose without --q.
  robot::JointVector q(const robot::RobotModel& model) const;
};

// Where a camera command's depth camera is: the robot's camera with --robot, else --eye/--target
// or the scene's default view.
struct CameraPlacement {
  Pose X_WC = Pose::Identity();
  std::string robot_name;  // "" when the view is not the robot's
};
// Throws UsageError when --robot comes with --eye/--target, or robot options without --robot.
CameraPlacement place_camera(const ViewOptions& view, const RobotOptions& robot,
                             const world::Scene& scene);

// Parses "DEG,DEG,..." for `model`; throws UsageError naming `option` and, for a limit, the joint.
robot::JointVector parse_q_degrees(const std::string& option, const std::string& text,
                                   const robot::RobotModel& model);

}  // namespace sfnn::app

#include "app/robot_options.h"

#include <cmath>
#include <sstream>

#include "core/error.h"
#include "robot/attachment.h"
#include "robot/kinematics.h"

namespace sfnn::app {

CLI::Option* RobotOptions::add_to(CLI::App& command, const std::string& urdf_names) {
  CLI::Option* option = command.add_option(urdf_names, urdf, "Robot URDF (robots/climber.urdf)");
  command.add_option("--robot-config", config,
                     "Robot YAML: frames, default pose, ellipsoids (default: beside the URDF)");
  command.add_option("--base", base, "Base site of the scene the robot stands on (default: first)");
  command.add_option("--q", q_deg,
                     "Joint angles in degrees, base to hand: DEG,DEG,... (default: the robot's "
                     "default pose)");
  return option;
}

void RobotOptions::require_urdf_for_others(const std::string& urdf_option) const {
  for (const auto& [name, value] :
       {std::pair<const char*, const std::string*>{"--robot-config", &config},
        {"--base", &base},
        {"--q", &q_deg}}) {
    if (!value->empty()) throw UsageError(std::string(name) + " needs " + urdf_option);
  }
}

robot::RobotModel RobotOptions::load_model() const { return robot::load_robot(urdf, config); }

const world::BaseSite* RobotOptions::base_site(const world::Scene* scene) const {
  if (scene == nullptr) {
    if (!base.empty()) throw UsageError("--base needs --scene");
    return nullptr;
  }
  if (!base.empty()) return &scene->base(base);
  if (scene->bases.empty()) {
    throw UsageError("scene '" + scene->name + "' has no base sites to attach the robot to");
  }
  return &scene->bases.front();
}

Pose RobotOptions::base_pose(const world::Scene* scene) const {
  const world::BaseSite* site = base_site(scene);
  return site ? robot::attach_base(*site) : Pose::Identity();
}

robot::JointVector RobotOptions::q(const robot::RobotModel& model) const {
  return q_deg.empty() ? model.default_q() : parse_q_degrees("--q", q_deg, model);
}

robot::JointVector parse_q_degrees(const std::string& option, const std::string& text,
                                   const robot::RobotModel& model) {
  std::vector<double> degrees;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    std::size_t used = 0;
    double value = 0.0;
    try {
      value = std::stod(item, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    while (used < item.size() && item[used] == ' ') ++used;
    if (item.empty() || used != item.size() || !std::isfinite(value)) {
      throw UsageError(option + ": '" + item + "' is not a number of degrees");
    }
    degrees.push_back(value);
  }
  if (!text.empty() && text.back() == ',')
    throw UsageError(option + ": trailing comma in '" + text + "'");
  if (static_cast<int>(degrees.size()) != model.dof()) {
    throw UsageError(option + ": expected " + std::to_string(model.dof()) +
                     " joint angles in degrees (base to hand) for robot '" + model.name() +
                     "', got " + std::to_string(degrees.size()));
  }
  const robot::JointVector q = robot::q_from_degrees(degrees);
  const std::string problem = model.check_q(q);
  if (!problem.empty()) throw UsageError(option + ": " + problem);
  return q;
}

CameraPlacement place_camera(const ViewOptions& view, const RobotOptions& robot,
                             const world::Scene& scene) {
  CameraPlacement placement;
  if (robot.given()) {
    if (!view.eye.empty() || !view.target.empty()) {
      throw UsageError(
          "--robot and --eye/--target exclude each other: the robot's camera gives "
          "the view");
    }
    const robot::RobotModel model = robot.load_model();
    placement.X_WC = robot::camera_pose(model, robot.base_pose(&scene), robot.q(model));
    placement.robot_name = model.name();
  } else {
    robot.require_urdf_for_others("--robot");
    const world::View resolved = view.resolve(scene);
    placement.X_WC = look_at(resolved.eye, resolved.target);
  }
  return placement;
}

}  // namespace sfnn::app

// Fuzz target: the robot loader, a robot YAML and a URDF read together. The input is the YAML,
// a line `#--- urdf ---`, then the URDF (without that line the whole input is the URDF, read
// with the shipped robots/climber.yaml). A robot that loads must keep what RobotModel promises.

#include <cstddef>
#include <cstdint>
#include <string>

#include "core/config.h"
#include "core/log.h"
#include "fuzz/fuzz_support.h"
#include "robot/robot_model.h"

namespace sfnn::fuzz {
namespace {

const char* const kYamlName = "fuzz-robot.yaml";
const char* const kUrdfName = "fuzz-robot.urdf";

void check_model(const robot::RobotModel& model) {
  require(model.dof() > 0 && static_cast<std::size_t>(model.dof()) == model.joints().size(),
          "dof() counts the joints");
  require(model.links().size() == model.joints().size() + 1, "one link more than joints");
  require(model.ellipsoids().size() == model.links().size(), "one ellipsoid per link");
  for (std::size_t i = 0; i < model.ellipsoids().size(); ++i) {
    const auto& e = model.ellipsoids()[i];
    require(e.link == static_cast<int>(i), "ellipsoids()[i] belongs to link i");
    require(e.semi_axes.allFinite() && (e.semi_axes.array() > 0).all(),
            "semi-axes positive and finite");
  }
  require((model.lower_limits().array() <= model.upper_limits().array()).all(),
          "lower limits at most upper limits");
  require(model.check_q(model.default_q()).empty(), "the default pose is within the limits");
  require(model.X_HC().matrix().allFinite(), "the camera frame is finite");
  require(model.link_index(model.frames().hand) == static_cast<int>(model.links().size()) - 1,
          "the hand is the last link");
}

void check_robot(const std::string& input) {
  const Split parts = split_at_marker(input, "#--- urdf ---");
  robot::RobotConfig config;
  std::string urdf;
  if (parts.found) {
    config = robot::read_robot_config(ConfigNode::parse_string(parts.first, kYamlName));
    urdf = parts.second;
  } else {
    static const robot::RobotConfig kShipped =
        robot::load_robot_config(std::string(SFNN_SOURCE_DIR) + "/robots/climber.yaml");
    config = kShipped;
    urdf = parts.first;
  }
  check_model(robot::RobotModel::from_urdf_string(urdf, kUrdfName, config));
}

}  // namespace
}  // namespace sfnn::fuzz

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  // Without a YAML part, a URDF that breaks the shipped YAML's ellipsoids is named by that file.
  return sfnn::fuzz::fuzz_one(
      data, size, sfnn::fuzz::check_robot,
      {sfnn::fuzz::kYamlName, sfnn::fuzz::kUrdfName, "robots/climber.yaml"});
}

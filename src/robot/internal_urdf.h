#pragma once

// Reading a URDF (robot module internal). urdfdom returns nullptr on bad input and only tells
// stderr why, accepts lower > upper and reads a missing limit as 0, so the XML is first checked
// here for what urdfdom would swallow, with messages naming the file, line, joint and link.

#include <map>
#include <string>
#include <vector>

#include "core/types.h"
#include "robot/robot_model.h"

namespace sfnn::robot::internal {

// What a URDF may hold (README "Limits"). A URDF is 5 elements deep (robot, link, collision,
// geometry, box); the climber has 7 joints, links of at most half a metre.
constexpr int kMaxUrdfDepth = 32;
constexpr int kMaxUrdfJoints = 64;
constexpr double kMaxUrdfOffset = 100.0;  // m, a joint origin or collision solid from its parent

struct UrdfJoint {
  enum class Type { kRevolute, kContinuous, kPrismatic, kFixed, kFloating, kPlanar, kUnknown };
  std::string name;
  Type type = Type::kUnknown;
  std::string parent;
  std::string child;
  Pose origin = Pose::Identity();  // child joint frame in the parent link frame
  Vec3 axis = Vec3::UnitX();       // as written (urdfdom's default is x)
  double lower = 0.0;
  double upper = 0.0;
  int line = 0;  // of the <joint> element
};

struct UrdfLink {
  std::string name;
  std::vector<CollisionSolid> collision;
  bool has_mesh_collision = false;  // a <mesh> collision, which the model cannot use
  int line = 0;
};

// The robot as written in the URDF: every link and joint, checked to form one tree.
struct UrdfRobot {
  std::string source;
  std::string name;
  std::string root;  // the only link without a parent joint
  std::map<std::string, UrdfLink> links;
  std::map<std::string, UrdfJoint> joints;
  std::map<std::string, std::string> parent_joint;  // link -> joint that has it as child

  // "<source>:<line>: " for a joint or link, "<source>: " when the line is unknown.
  std::string where_joint(const std::string& name) const;
  std::string where_link(const std::string& name) const;
};

const char* to_string(UrdfJoint::Type type);

// Throws DataError naming `source` (and the line, joint or link) for malformed XML, a revolute
// joint without full limits, a link or joint defined twice, a joint naming an undefined link, a
// link with two parents, or links that do not form one tree; and for whatever else urdfdom
// refuses, with urdfdom's own reason.
UrdfRobot parse_urdf(const std::string& xml, const std::string& source);

}  // namespace sfnn::robot::internal

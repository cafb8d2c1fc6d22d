#pragma once

// The climbing robot as the simulator knows it: an immutable model of the kinematic chain from the
// base footpad to the hand footpad (read from a URDF with urdfdom), the camera frames in the hand
// (the paper's fTc), joint limits, collision solids and the bounding ellipsoids of eq. 13 (read
// from the robot YAML). Kinematics are free functions on it (robot/kinematics.h).

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/config.h"
#include "core/types.h"

namespace sfnn::robot {

// Joint angles in radians, one per joint of the chain, from the base to the hand.
using JointVector = Eigen::VectorXd;

enum class Camera { kDepth, kRgb };

// One solid of a link's collision geometry.
struct CollisionSolid {
  enum class Kind { kBox, kCylinder, kSphere };
  Kind kind = Kind::kBox;
  Pose X_LS = Pose::Identity();  // the solid in its link frame; a cylinder's axis is its z
  Vec3 size =
      Vec3::Zero();  // box: full extents; cylinder: (radius, radius, length); sphere: (r, r, r)

  // Points of the solid whose convex hull is the solid (a cylinder's rims as `segments`-gons,
  // a sphere as 6 poles and `segments` points on each of 3 great circles), in the link frame.
  std::vector<Vec3> hull_points(int segments = 64) const;
};

struct Link {
  std::string name;
  std::vector<CollisionSolid> collision;
};

// A revolute joint of the chain: child link frame = parent link frame * X_PJ * rotation(axis, q).
struct Joint {
  std::string name;
  Pose X_PJ = Pose::Identity();  // joint frame in the parent link frame at q = 0 (URDF <origin>)
  Vec3 axis = Vec3::UnitZ();     // unit, in the joint frame
  double lower = 0.0;            // rad
  double upper = 0.0;            // rad
};

// A link's bounding ellipsoid (eq. 13): its axes are the link frame's axes.
struct Ellipsoid {
  int link = 0;                   // index into RobotModel::links()
  Vec3 centre = Vec3::Zero();     // in the link frame, m
  Vec3 semi_axes = Vec3::Ones();  // a, b, c along link x, y, z, m
};

// Names of the URDF links the model needs (robot YAML `frames`).
struct FrameNames {
  std::string base = "base_footpad";
  std::string hand = "hand_footpad";
  std::string depth_camera = "depth_camera_optical_frame";
  std::string rgb_camera = "rgb_camera_optical_frame";
};

// What the robot YAML says (robots/climber.yaml documents the format). Nodes are kept so that a
// check against the URDF can name the YAML key it concerns; a config built in code has none.
struct RobotConfig {
  struct EllipsoidEntry {
    std::string link;
    Vec3 centre = Vec3::Zero();
    Vec3 semi_axes = Vec3::Ones();
    std::optional<ConfigNode> node;       // the list element
    std::optional<ConfigNode> link_node;  // its `link` value
  };

  std::string source;  // the YAML file, "" when built in code
  std::string name;
  std::string urdf;  // path of the URDF, resolved against the YAML's folder
  FrameNames frames;
  std::vector<double> default_q;  // rad
  std::vector<EllipsoidEntry> ellipsoids;
  std::optional<ConfigNode> node;  // the `robot` map
  std::optional<ConfigNode> frames_node;
  std::optional<ConfigNode> default_q_node;
  std::optional<ConfigNode> ellipsoids_node;
};

RobotConfig read_robot_config(const ConfigNode& root);
// Throws MissingInputError if the file cannot be read, DataError naming file, line and key.
RobotConfig load_robot_config(const std::string& path);
// The robot YAML that belongs to a URDF: same folder and name, extension .yaml.
std::string default_config_path(const std::string& urdf_path);

// The immutable robot model. Copies share one description.
class RobotModel {
 public:
  // Reads and checks the URDF against `config`. Throws MissingInputError when the file cannot be
  // read, DataError naming the file and the joint or link (or the YAML key) at fault.
  static RobotModel load(const std::string& urdf_path, const RobotConfig& config);
  static RobotModel from_urdf_string(const std::string& urdf_xml, const std::string& source_name,
                                     const RobotConfig& config);

  const std::string& name() const;
  const std::string& source() const;  // the URDF file
  int dof() const;
  // Chain order: joints()[i] moves links()[i + 1]; links()[0] is the base footpad and
  // links().back() the hand footpad.
  const std::vector<Joint>& joints() const;
  const std::vector<Link>& links() const;
  // One per link, ellipsoids()[i].link == i.
  const std::vector<Ellipsoid>& ellipsoids() const;
  // Index into links(), or -1 when `name` is not a link of the chain.
  int link_index(const std::string& name) const;
  const FrameNames& frames() const;
  // The camera frame in the hand link frame (the paper's fTc).
  const Pose& X_HC(Camera camera = Camera::kDepth) const;
  const JointVector& default_q() const;
  JointVector lower_limits() const;
  JointVector upper_limits() const;

  // "" when q has dof() values, each within its joint's limits (widened by `tolerance` rad);
  // otherwise what is wrong, naming the first joint at fault, in degrees.
  std::string check_q(const JointVector& q, double tolerance = 1e-9) const;
  bool within_limits(const JointVector& q, double tolerance = 1e-9) const {
    return check_q(q, tolerance).empty();
  }

  struct Data;

 private:
  explicit RobotModel(std::shared_ptr<const Data> data) : data_(std::move(data)) {}
  std::shared_ptr<const Data> data_;
};

// The URDF at `urdf_path` with the robot YAML at `config_path` ("" for the one beside the URDF).
RobotModel load_robot(const std::string& urdf_path, const std::string& config_path = "");

// The version of urdfdom, as CMake found it, for the provenance of results (run.yaml).
std::string urdfdom_version();

}  // namespace sfnn::robot

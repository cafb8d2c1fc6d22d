#include "robot/robot_model.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <tuple>

#include "core/error.h"
#include "core/files.h"
#include "core/format.h"
#include "robot/internal_urdf.h"

namespace sfnn::robot {

struct RobotModel::Data {
  std::string name;
  std::string source;
  FrameNames frames;
  std::vector<Joint> joints;
  std::vector<Link> links;
  std::vector<Ellipsoid> ellipsoids;
  Pose X_HC_depth = Pose::Identity();
  Pose X_HC_rgb = Pose::Identity();
  JointVector default_q;
};

namespace {

using internal::UrdfJoint;
using internal::UrdfRobot;

std::string format_point(const Vec3& p) {
  // Below 5e-13 m a coordinate is the rounding of the link transforms: written 0.
  const auto coordinate = [](double x) { return format_number(std::abs(x) < 5e-13 ? 0.0 : x); };
  return "(" + coordinate(p.x()) + ", " + coordinate(p.y()) + ", " + coordinate(p.z()) + ")";
}

// " (<yaml>: key 'robot.frames.<key>')", naming where a frame name came from.
std::string named_by(const RobotConfig& config, const std::string& key) {
  if (!config.frames_node) return " (frames." + key + ")";
  return " (" + config.source + ": key '" + config.frames_node->key_path() + "." + key + "')";
}

// Fails at `node` when the config came from a file, else with the config's (or URDF's) name.
[[noreturn]] void fail_at(const std::optional<ConfigNode>& node, const std::string& fallback,
                          const std::string& what) {
  if (node) node->fail(what);
  throw DataError(fallback + ": " + what);
}

// The fixed transform from `ancestor` down to `link` when only fixed joints lie between them;
// otherwise false, with the link it hangs off instead (a chain link, or the root) in `stopped_at`.
bool fixed_to(const UrdfRobot& urdf, const std::string& link, const std::string& ancestor,
              Pose* X_AL, std::string* stopped_at, const std::vector<std::string>& chain_links) {
  Pose X = Pose::Identity();
  std::string current = link;
  while (current != ancestor) {
    for (const std::string& chain_link : chain_links) {
      if (current == chain_link) {
        *stopped_at = current;
        return false;
      }
    }
    const auto parent = urdf.parent_joint.find(current);
    if (parent == urdf.parent_joint.end()) {
      *stopped_at = current;
      return false;
    }
    const UrdfJoint& joint = urdf.joints.at(parent->second);
    if (joint.type != UrdfJoint::Type::kFixed) {
      *stopped_at = joint.parent;
      return false;
    }
    X = joint.origin * X;
    current = joint.parent;
  }
  *X_AL = X;
  return true;
}

// "" when q fits the joints; otherwise what is wrong, in degrees, naming the first joint at fault.
std::string check_joint_vector(const std::vector<Joint>& joints, const std::string& robot_name,
                               const JointVector& q, double tolerance) {
  if (q.size() != static_cast<Eigen::Index>(joints.size())) {
    return "expected " + std::to_string(joints.size()) + " joint angles for robot '" + robot_name +
           "', got " + std::to_string(q.size());
  }
  for (std::size_t i = 0; i < joints.size(); ++i) {
    const Joint& joint = joints[i];
    const double value = q[static_cast<Eigen::Index>(i)];
    if (!std::isfinite(value) || value < joint.lower - tolerance ||
        value > joint.upper + tolerance) {
      return "joint '" + joint.name + "' at " + format_number(rad_to_deg(value)) +
             " deg is outside its limits [" + format_number(rad_to_deg(joint.lower)) + ", " +
             format_number(rad_to_deg(joint.upper)) + "] deg";
    }
  }
  return "";
}

// The joints from the base to the hand, in chain order, after checking that both are links
// and the base is the root.
std::vector<std::string> chain_joint_names(const UrdfRobot& urdf, const RobotConfig& config) {
  const FrameNames& frames = config.frames;
  const std::string& src = urdf.source;
  for (const auto& [role, name] :
       {std::pair<std::string, std::string>{"base", frames.base}, {"hand", frames.hand}}) {
    if (urdf.links.count(name) == 0) {
      throw DataError(src + ": the " + role + " link '" + name + "' is not a link of the URDF" +
                      named_by(config, role));
    }
  }
  if (urdf.root != frames.base) {
    const std::string& joint = urdf.parent_joint.at(frames.base);
    throw DataError(urdf.where_link(frames.base) + "the base link '" + frames.base +
                    "' must be the root of the tree, but joint '" + joint +
                    "' has it as its child (the root is '" + urdf.root + "')");
  }
  if (frames.hand == frames.base) {
    throw DataError(src + ": the hand link '" + frames.hand + "' is the base link" +
                    named_by(config, "hand"));
  }
  std::vector<std::string> chain_joints;  // hand to base, reversed below
  for (std::string link = frames.hand; link != frames.base;) {
    const std::string& joint = urdf.parent_joint.at(link);
    chain_joints.push_back(joint);
    link = urdf.joints.at(joint).parent;
  }
  std::reverse(chain_joints.begin(), chain_joints.end());

  return chain_joints;
}

// The chain's revolute joints into `data`; returns the chain's links, base first.
std::vector<std::string> add_chain_joints(const UrdfRobot& urdf, const FrameNames& frames,
                                          const std::vector<std::string>& chain_joints,
                                          RobotModel::Data* data) {
  std::vector<std::string> chain_links = {frames.base};
  for (const std::string& name : chain_joints) {
    const UrdfJoint& joint = urdf.joints.at(name);
    const std::string where = urdf.where_joint(name);
    if (joint.type == UrdfJoint::Type::kContinuous) {
      throw DataError(where + "joint '" + name +
                      "' is continuous; the chain needs revolute joints with limits");
    }
    if (joint.type != UrdfJoint::Type::kRevolute) {
      throw DataError(where + "joint '" + name + "' on the chain from '" + frames.base + "' to '" +
                      frames.hand + "' is " + internal::to_string(joint.type) +
                      "; the chain must be revolute joints only");
    }
    if (joint.lower > joint.upper) {
      throw DataError(where + "joint '" + name + "': lower limit " + format_number(joint.lower) +
                      " rad is above upper limit " + format_number(joint.upper) + " rad");
    }
    if (joint.lower == joint.upper) {
      throw DataError(where + "joint '" + name + "': lower and upper limits are both " +
                      format_number(joint.lower) + " rad, so it cannot move");
    }
    if (joint.axis.norm() < 1e-9) throw DataError(where + "joint '" + name + "' has a zero axis");
    Joint out;
    out.name = name;
    out.X_PJ = joint.origin;
    out.axis = joint.axis.normalized();
    out.lower = joint.lower;
    out.upper = joint.upper;
    data->joints.push_back(out);
    chain_links.push_back(joint.child);
  }

  return chain_links;
}

void refuse_branches(const UrdfRobot& urdf, const FrameNames& frames,
                     const std::vector<std::string>& chain_joints) {
  // Off the chain only fixed frames (the cameras) may hang.
  for (const auto& [name, joint] : urdf.joints) {
    if (joint.type == UrdfJoint::Type::kFixed) continue;
    if (std::find(chain_joints.begin(), chain_joints.end(), name) != chain_joints.end()) continue;
    throw DataError(urdf.where_joint(name) + "not a chain: joint '" + name + "' (" +
                    internal::to_string(joint.type) + ") branches off link '" + joint.parent +
                    "'; only fixed frames may hang off the chain from '" + frames.base + "' to '" +
                    frames.hand + "'");
  }
}

void add_chain_links(const UrdfRobot& urdf, const std::vector<std::string>& chain_links,
                     RobotModel::Data* data) {
  for (const std::string& name : chain_links) {
    const internal::UrdfLink& link = urdf.links.at(name);
    if (link.has_mesh_collision) {
      throw DataError(urdf.where_link(name) + "link '" + name +
                      "' has <mesh> collision geometry, which the model cannot use (give boxes, "
                      "cylinders or spheres)");
    }
    if (link.collision.empty()) {
      throw DataError(urdf.where_link(name) + "link '" + name +
                      "' has no <collision> geometry that urdfdom could read (every link of the "
                      "chain needs a box, cylinder or sphere, each size a positive number)");
    }
    data->links.push_back(Link{name, link.collision});
  }
}

void add_cameras(const UrdfRobot& urdf, const RobotConfig& config,
                 const std::vector<std::string>& chain_links, RobotModel::Data* data) {
  const FrameNames& frames = config.frames;
  const std::string& src = urdf.source;
  // The cameras, fixed to the hand.
  for (const auto& [label, name, key, X] :
       {std::tuple<std::string, std::string, std::string, Pose*>{
            "depth camera", frames.depth_camera, "depth_camera", &data->X_HC_depth},
        {"RGB camera", frames.rgb_camera, "rgb_camera", &data->X_HC_rgb}}) {
    if (urdf.links.count(name) == 0) {
      throw DataError(src + ": the " + label + " frame '" + name + "' is not a link of the URDF" +
                      named_by(config, key));
    }
    std::vector<std::string> others(chain_links.begin(), chain_links.end() - 1);
    std::string stopped_at;
    if (!fixed_to(urdf, name, frames.hand, X, &stopped_at, others)) {
      throw DataError(urdf.where_link(name) + "the " + label + " frame '" + name +
                      "' must be fixed to the hand link '" + frames.hand +
                      "', but it hangs off link '" + stopped_at + "'");
    }
  }
}

void add_ellipsoids(const UrdfRobot& urdf, const RobotConfig& config,
                    const std::vector<std::string>& chain_links, RobotModel::Data* data) {
  const FrameNames& frames = config.frames;
  const std::string& src = urdf.source;
  // Bounding ellipsoids: exactly one per link of the chain, each around its link's solids.
  const std::string config_name = config.source.empty() ? "robot config" : config.source;
  std::vector<int> entry_of(chain_links.size(), -1);
  for (std::size_t e = 0; e < config.ellipsoids.size(); ++e) {
    const auto& entry = config.ellipsoids[e];
    const auto it = std::find(chain_links.begin(), chain_links.end(), entry.link);
    if (it == chain_links.end()) {
      const std::string what = urdf.links.count(entry.link)
                                   ? "link '" + entry.link + "' is not on the chain from '" +
                                         frames.base + "' to '" + frames.hand + "'"
                                   : "no link '" + entry.link + "' in " + src;
      fail_at(entry.link_node, config_name, what);
    }
    const auto index = static_cast<std::size_t>(it - chain_links.begin());
    if (entry_of[index] >= 0) {
      fail_at(entry.link_node, config_name,
              "link '" + entry.link + "' already has an ellipsoid (ellipsoids[" +
                  std::to_string(entry_of[index]) + "])");
    }
    entry_of[index] = static_cast<int>(e);
  }
  for (std::size_t i = 0; i < chain_links.size(); ++i) {
    if (entry_of[i] < 0) {
      fail_at(config.ellipsoids_node, config_name,
              "no ellipsoid for link '" + chain_links[i] + "'");
    }
    const auto& entry = config.ellipsoids[static_cast<std::size_t>(entry_of[i])];
    Ellipsoid ellipsoid{static_cast<int>(i), entry.centre, entry.semi_axes};
    const Vec3 inverse_axes = ellipsoid.semi_axes.cwiseInverse();
    for (const CollisionSolid& solid : data->links[i].collision) {
      for (const Vec3& p : solid.hull_points()) {
        const double distance = (p - ellipsoid.centre).cwiseProduct(inverse_axes).squaredNorm();
        if (distance > 1.0 + 1e-9) {
          fail_at(entry.node, config_name,
                  "does not enclose the collision geometry of link '" + entry.link +
                      "': its point " + format_point(p) + " has algebraic distance " +
                      format_number(distance));
        }
      }
    }
    data->ellipsoids.push_back(ellipsoid);
  }
}

void set_default_pose(const UrdfRobot& urdf, const RobotConfig& config, RobotModel::Data* data) {
  const std::string& src = urdf.source;
  const std::string config_name = config.source.empty() ? "robot config" : config.source;
  // The default pose.
  const int dof = static_cast<int>(data->joints.size());
  data->default_q = JointVector::Zero(dof);
  if (!config.default_q.empty()) {
    if (static_cast<int>(config.default_q.size()) != dof) {
      fail_at(config.default_q_node, config_name,
              "expected " + std::to_string(dof) + " angles (one per joint of " + src + "), got " +
                  std::to_string(config.default_q.size()));
    }
    for (int i = 0; i < dof; ++i)
      data->default_q[i] = config.default_q[static_cast<std::size_t>(i)];
  }
  const std::string problem = check_joint_vector(data->joints, data->name, data->default_q, 1e-9);
  if (!problem.empty()) fail_at(config.default_q_node, config_name, problem);
}

std::shared_ptr<RobotModel::Data> build_model(const UrdfRobot& urdf, const RobotConfig& config) {
  auto data = std::make_shared<RobotModel::Data>();
  data->name = urdf.name;
  data->source = urdf.source;
  data->frames = config.frames;
  const std::vector<std::string> chain_joints = chain_joint_names(urdf, config);
  const std::vector<std::string> chain_links =
      add_chain_joints(urdf, config.frames, chain_joints, data.get());
  refuse_branches(urdf, config.frames, chain_joints);
  add_chain_links(urdf, chain_links, data.get());
  add_cameras(urdf, config, chain_links, data.get());
  add_ellipsoids(urdf, config, chain_links, data.get());
  set_default_pose(urdf, config, data.get());
  return data;
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// Config

RobotConfig read_robot_config(const ConfigNode& root) {
  const MapReader top(root);
  const ConfigNode robot_node = top.get("robot", "a map");
  top.finish();
  const MapReader map(robot_node);

  RobotConfig config;
  config.source = root.file();
  config.node = robot_node;
  config.urdf = resolve_relative_to(root.file(), map.string("urdf"));

  config.frames_node = map.get("frames", "a map");
  const MapReader frames(*config.frames_node);
  config.frames.base = frames.string("base");
  config.frames.hand = frames.string("hand");
  config.frames.depth_camera = frames.string("depth_camera");
  config.frames.rgb_camera = frames.string("rgb_camera");
  frames.finish();

  config.default_q_node = map.get("default_q_deg", "a list of joint angles in degrees");
  for (double degrees : read_numbers(*config.default_q_node, NumberRule::any("degrees"), 0)) {
    config.default_q.push_back(deg_to_rad(degrees));
  }

  config.ellipsoids_node = map.get("ellipsoids", "a list of {link, centre, semi_axes}");
  for (const ConfigNode& element : config.ellipsoids_node->elements()) {
    const MapReader entry(element);
    RobotConfig::EllipsoidEntry out;
    out.node = element;
    out.link_node = entry.get("link", "a link name");
    out.link = out.link_node->to_string();
    out.centre = entry.vec3("centre", NumberRule::any("metres"));
    out.semi_axes = entry.vec3("semi_axes", NumberRule::positive("metres"));
    entry.finish();
    config.ellipsoids.push_back(out);
  }
  map.finish();
  return config;
}

RobotConfig load_robot_config(const std::string& path) {
  const ConfigNode root = ConfigNode::parse_file(path);
  // {robot: {based_on: FILE, ...}}: FILE's robot with the keys given here in place of its own.
  const MapReader top(root);
  const std::optional<ConfigNode> robot = top.find("robot");
  if (!robot || robot->kind() != ConfigNode::Kind::kMap) return read_robot_config(root);
  const MapReader map(*robot);
  const std::optional<ConfigNode> based_on = map.find("based_on");
  if (!based_on) return read_robot_config(root);
  top.finish();
  std::vector<ConfigOverride> overrides = read_leaf_overrides(*robot);
  overrides.erase(std::remove_if(overrides.begin(), overrides.end(),
                                 [](const ConfigOverride& o) { return o.path == "based_on"; }),
                  overrides.end());
  const ConfigNode base = ConfigNode::parse_file(based_on->to_existing_file("robot config"));
  RobotConfig config = read_robot_config(base.with_overrides(overrides, "robot"));
  config.source = root.file();
  return config;
}

std::string default_config_path(const std::string& urdf_path) {
  return std::filesystem::path(urdf_path).replace_extension(".yaml").string();
}

// ---------------------------------------------------------------------------------------------
// Solids

std::vector<Vec3> CollisionSolid::hull_points(int segments) const {
  std::vector<Vec3> local;
  const double pi = kPi;
  // Polygon vertices pushed out so that the polygon contains its circle.
  const double out = 1.0 / std::cos(pi / segments);
  switch (kind) {
    case Kind::kBox:
      for (int corner = 0; corner < 8; ++corner) {
        local.push_back(0.5 * Vec3((corner & 1) ? size.x() : -size.x(),
                                   (corner & 2) ? size.y() : -size.y(),
                                   (corner & 4) ? size.z() : -size.z()));
      }
      break;
    case Kind::kCylinder:
      for (int i = 0; i < segments; ++i) {
        const double angle = 2.0 * pi * i / segments;
        const double r = size.x() * out;
        for (double z : {-0.5 * size.z(), 0.5 * size.z()}) {
          local.emplace_back(r * std::cos(angle), r * std::sin(angle), z);
        }
      }
      break;
    case Kind::kSphere:
      for (int axis = 0; axis < 3; ++axis) {
        for (int i = 0; i < segments; ++i) {
          const double angle = 2.0 * pi * i / segments;
          Vec3 p = Vec3::Zero();
          p[(axis + 1) % 3] = size.x() * out * std::cos(angle);
          p[(axis + 2) % 3] = size.x() * out * std::sin(angle);
          local.push_back(p);
        }
      }
      break;
  }
  std::vector<Vec3> points;
  points.reserve(local.size());
  for (const Vec3& p : local) points.push_back(X_LS * p);
  return points;
}

// ---------------------------------------------------------------------------------------------
// RobotModel

RobotModel RobotModel::from_urdf_string(const std::string& urdf_xml, const std::string& source_name,
                                        const RobotConfig& config) {
  return RobotModel(build_model(internal::parse_urdf(urdf_xml, source_name), config));
}

RobotModel RobotModel::load(const std::string& urdf_path, const RobotConfig& config) {
  return from_urdf_string(read_text_file(urdf_path, "URDF"), urdf_path, config);
}

const std::string& RobotModel::name() const { return data_->name; }
const std::string& RobotModel::source() const { return data_->source; }
int RobotModel::dof() const { return static_cast<int>(data_->joints.size()); }
const std::vector<Joint>& RobotModel::joints() const { return data_->joints; }
const std::vector<Link>& RobotModel::links() const { return data_->links; }
const std::vector<Ellipsoid>& RobotModel::ellipsoids() const { return data_->ellipsoids; }
const FrameNames& RobotModel::frames() const { return data_->frames; }
const JointVector& RobotModel::default_q() const { return data_->default_q; }

int RobotModel::link_index(const std::string& link_name) const {
  for (std::size_t i = 0; i < data_->links.size(); ++i) {
    if (data_->links[i].name == link_name) return static_cast<int>(i);
  }
  return -1;
}

const Pose& RobotModel::X_HC(Camera camera) const {
  return camera == Camera::kDepth ? data_->X_HC_depth : data_->X_HC_rgb;
}

JointVector RobotModel::lower_limits() const {
  JointVector q(dof());
  for (int i = 0; i < dof(); ++i) q[i] = data_->joints[static_cast<std::size_t>(i)].lower;
  return q;
}

JointVector RobotModel::upper_limits() const {
  JointVector q(dof());
  for (int i = 0; i < dof(); ++i) q[i] = data_->joints[static_cast<std::size_t>(i)].upper;
  return q;
}

std::string RobotModel::check_q(const JointVector& q, double tolerance) const {
  return check_joint_vector(data_->joints, data_->name, q, tolerance);
}

RobotModel load_robot(const std::string& urdf_path, const std::string& config_path) {
  require_readable_file(urdf_path, "URDF");  // before its YAML, so a wrong path names the URDF
  const std::string path = config_path.empty() ? default_config_path(urdf_path) : config_path;
  return RobotModel::load(urdf_path, load_robot_config(path));
}

std::string urdfdom_version() { return SFNN_URDFDOM_VERSION; }

}  // namespace sfnn::robot

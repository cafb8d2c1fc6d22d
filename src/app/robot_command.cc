// sfnn-bench robot: poses the robot (optionally in a scene) and prints, as YAML, every link frame,
// the camera poses and what the robot touches.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <optional>
#include <tuple>

#include "app/commands.h"
#include "app/robot_options.h"
#include "core/log.h"
#include "core/yaml_writer.h"
#include "robot/collision/collision_world.h"
#include "robot/kinematics.h"
#include "world/scene.h"

namespace sfnn::app {
namespace {

// Printed values are rounded to 1e-6 so that 6e-17 prints as 0.
double tidy(double value) {
  const double rounded = std::round(value * 1e6) / 1e6;
  return rounded == 0.0 ? 0.0 : rounded;
}

std::vector<double> tidy(const Vec3& v) { return {tidy(v.x()), tidy(v.y()), tidy(v.z())}; }

// Roll, pitch, yaw in degrees as URDF writes them: R = Rz(yaw) Ry(pitch) Rx(roll).
Vec3 rpy_degrees(const Mat3& R) {
  const double pitch = std::asin(std::clamp(-R(2, 0), -1.0, 1.0));
  double roll = 0.0;
  double yaw = 0.0;
  if (std::abs(R(2, 0)) < 1.0 - 1e-12) {
    roll = std::atan2(R(2, 1), R(2, 2));
    yaw = std::atan2(R(1, 0), R(0, 0));
  } else {
    yaw = std::atan2(-R(0, 1), R(1, 1));  // gimbal lock: put all of the turn in yaw
  }
  return Vec3(rad_to_deg(roll), rad_to_deg(pitch), rad_to_deg(yaw));
}

void write_frame(YamlWriter& out, const Pose& X) {
  out.key("origin").numbers(tidy(Vec3(X.translation())));
  out.key("rpy_deg").numbers(tidy(rpy_degrees(X.linear())));
}

std::string part_name(const world::Scene* scene, const robot::Proximity& p) {
  if (scene == nullptr || p.link_b != robot::Proximity::kScene) return "";
  const world::Part* part = scene->truth.part(p.part);
  return part ? part->name : "";
}

struct RobotArgs {
  std::string scene_file;
  RobotOptions robot;
};

void write_link_frames(YamlWriter& out, const robot::RobotModel& model, const Pose& X_WB,
                       const robot::JointVector& q) {
  out.key("links").comment("X_WL: origin in m, roll-pitch-yaw in deg (URDF: Rz Ry Rx)");
  out.begin_map();
  const std::vector<Pose> X_WL = robot::link_poses(model, X_WB, q);
  for (std::size_t i = 0; i < X_WL.size(); ++i) {
    out.key(model.links()[i].name).begin_map();
    write_frame(out, X_WL[i]);
    out.end_map();
  }
  out.end_map();
}

void write_cameras(YamlWriter& out, const robot::RobotModel& model, const Pose& X_WB,
                   const robot::JointVector& q) {
  out.key("cameras").comment("X_WC (eq. 2): p_c the centre, n_c the viewing direction");
  out.begin_map();
  for (const auto& [label, camera, frame] :
       {std::tuple<const char*, robot::Camera, std::string>{"depth", robot::Camera::kDepth,
                                                            model.frames().depth_camera},
        {"rgb", robot::Camera::kRgb, model.frames().rgb_camera}}) {
    const Pose X_WC = robot::camera_pose(model, X_WB, q, camera);
    const robot::CameraRay ray = robot::camera_ray(X_WC);
    out.key(label).begin_map();
    out.key("frame").value(frame);
    out.key("p_c").numbers(tidy(ray.centre));
    out.key("n_c").numbers(tidy(ray.direction));
    out.key("rpy_deg").numbers(tidy(rpy_degrees(X_WC.linear())));
    std::vector<double> rotation;
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) rotation.push_back(tidy(X_WC.linear()(r, c)));
    }
    out.key("R_WC").numbers(rotation);
    out.end_map();
  }
  out.end_map();
}

void write_collision(YamlWriter& out, const robot::CollisionWorld& collision,
                     const robot::CollisionReport& report, const robot::RobotModel& model,
                     const world::Scene* scene) {
  out.key("collision").begin_map();
  out.key("checked").value(std::string(scene ? "robot against the scene and its own links"
                                             : "robot's own links (no scene)"));
  out.key("range_m").value(collision.options().distance_range);
  if (const robot::Proximity* nearest = report.closest()) {
    out.key("min_distance_m").value(tidy(report.min_distance));
    out.key("nearest").value(robot::describe(*nearest, model, part_name(scene, *nearest)));
  } else {
    out.key("min_distance_m").value(std::string("beyond range"));
  }
  out.key("contacts").begin_list();
  for (const robot::Proximity& contact : report.contacts) {
    out.value(robot::describe(contact, model, part_name(scene, contact)));
  }
  out.end_list();
  out.end_map();
}

void run_robot(const RobotArgs& args) {
  const robot::RobotModel model = args.robot.load_model();
  std::optional<world::Scene> scene;
  if (!args.scene_file.empty()) scene = world::load_scene(args.scene_file);
  const world::Scene* scene_ptr = scene ? &*scene : nullptr;
  const world::BaseSite* site = args.robot.base_site(scene_ptr);
  const Pose X_WB = args.robot.base_pose(scene_ptr);
  const robot::JointVector q = args.robot.q(model);

  YamlWriter out;
  out.begin_map();
  out.key("robot").value(model.name());
  out.key("urdf").value(model.source());
  out.key("config").value(args.robot.config.empty() ? robot::default_config_path(model.source())
                                                    : args.robot.config);
  out.key("scene").value(scene ? scene->name : std::string("none (base at the world origin)"));
  if (site) out.key("base").value(site->name);
  std::vector<double> q_deg;
  for (double degrees : robot::q_to_degrees(q)) q_deg.push_back(tidy(degrees));
  out.key("q_deg").numbers(q_deg);
  write_link_frames(out, model, X_WB, q);
  write_cameras(out, model, X_WB, q);
  robot::CollisionWorld collision = scene ? robot::CollisionWorld(model, scene->mesh, scene->truth)
                                          : robot::CollisionWorld(model);
  const robot::CollisionReport report = collision.check(X_WB, q);
  write_collision(out, collision, report, model, scene_ptr);
  out.end_map();

  std::fputs(out.str().c_str(), stdout);
  if (report.in_contact()) {
    log_warning("robot '" + model.name() + "' is in contact: " +
                robot::describe(report.contacts.front(), model,
                                part_name(scene_ptr, report.contacts.front())) +
                (report.contacts.size() > 1
                     ? " and " + std::to_string(report.contacts.size() - 1) + " more"
                     : std::string()));
  }
}

}  // namespace

void add_robot_command(CLI::App& app) {
  auto args = std::make_shared<RobotArgs>();
  CLI::App* command = app.add_subcommand(
      "robot", "Pose the robot; print its link frames, camera poses and contacts (YAML)");
  args->robot.add_to(*command, "--urdf,--robot")->required();
  command->add_option("--scene", args->scene_file,
                      "Scene YAML the robot stands in (default: none, base at the origin)");
  command->callback([args] { run_robot(*args); });
}

}  // namespace sfnn::app

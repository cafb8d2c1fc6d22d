// `sfnn-bench detect`: one depth image through perception and both detectors, scored against
// the scene's ground truth.

#include <filesystem>
#include <memory>
#include <sstream>

#include "app/commands.h"
#include "app/detect_output.h"
#include "app/options.h"
#include "app/robot_options.h"
#include "core/error.h"
#include "core/files.h"
#include "core/log.h"
#include "core/yaml_writer.h"
#include "perception/perception.h"
#include "robot/kinematics.h"
#include "sensor/ray_caster.h"

namespace sfnn::app {
namespace {

struct DetectArgs {
  std::string scene_file;
  std::string out_dir;
  ViewOptions view;
  RobotOptions robot;  // the robot's depth camera instead of --eye/--target
  SensorOptions sensor;
  PipelineOptions pipeline;
};

std::vector<double> vec(const Vec3& v) { return {v.x(), v.y(), v.z()}; }

// Wall-clock times of the frame's stages, apart from the results so that those are the same
// bytes on every run.
std::string timing_yaml(const perception::PlaneFrame& frame, const detection::FrameDetection& d) {
  YamlWriter out;
  out.comment("Wall-clock milliseconds of this run's stages (they vary from run to run)");
  out.begin_map().key("time_ms").begin_map();
  out.key("cloud").value(frame.times.cloud).key("normals").value(frame.times.normals);
  out.key("planes").value(frame.times.planes).key("area").value(frame.times.area);
  out.key("perception").value(frame.times.total);
  out.key("tunnel").value(d.times.tunnel).key("manhole").value(d.times.manhole);
  out.end_map().end_map();
  return out.str();
}

std::string detection_yaml(const DetectArgs& args, const world::Scene& scene, const Pose& X_WC,
                           const std::string& robot, const std::string& noise,
                           const perception::PlaneFrame& frame, const detection::FrameDetection& d,
                           const FrameScores& s) {
  YamlWriter out;
  out.begin_map().key("detection").begin_map();
  out.key("scene").value(scene.name).key("scene_file").value(args.scene_file);
  if (!robot.empty()) out.key("robot").value(robot).key("q_deg").value(args.robot.q_deg);
  out.key("camera_position").numbers(vec(X_WC.translation()));
  out.key("camera_forward").numbers(vec(X_WC.linear().col(2)));
  out.key("noise").value(noise).key("seed").value(static_cast<std::int64_t>(args.sensor.seed));
  out.key("planes").value(static_cast<std::int64_t>(frame.planes.size()));

  const auto& t = d.tunnel;
  out.key("tunnel").begin_map();
  out.key("found").value(t.found);
  if (t.found) {
    out.key("confidence").value(t.confidence);
    out.key("axis").numbers(vec(t.axis)).key("centre").numbers(vec(t.centre));
    out.key("width_axis").numbers(vec(t.width_axis)).key("height_axis").numbers(vec(t.height_axis));
    out.key("width").value(t.width).key("height").value(t.height);
    out.key("wall_planes").begin_list();
    for (const auto& wall : t.wall_planes) {
      out.numbers(std::vector<double>(wall.begin(), wall.end()));
    }
    out.end_list();
  } else {
    out.key("reason").value(t.reason);
  }
  if (s.has_tunnel) {
    out.key("truth").begin_map();
    out.key("visible").value(s.visibility.tunnel);
    if (t.found) {
      out.key("width_error")
          .value(s.tunnel.width_error)
          .key("height_error")
          .value(s.tunnel.height_error);
      out.key("size_error").value(s.tunnel.size_error);
      out.key("axis_angle_error_deg").value(rad_to_deg(s.tunnel.axis_angle_error));
      out.key("centre_error").value(s.tunnel.centre_error);
      out.key("correct").value(s.tunnel.correct);
    }
    out.end_map();
  }
  out.end_map();

  const auto& m = d.manhole;
  out.key("manhole").begin_map();
  out.key("status").value(detection::to_string(m.status));
  if (m.has_centre()) {
    out.key("plate").value(m.plate);
    out.key("centre").numbers(vec(m.centre)).key("normal").numbers(vec(m.normal));
    out.key("major_axis").numbers(vec(m.major_axis));
    out.key("semi_major").value(m.semi_major).key("semi_minor").value(m.semi_minor);
    out.key("residual").value(m.residual).key("coverage").value(m.coverage);
    out.key("confidence").value(m.confidence).key("edge_points").value(m.edge_points);
    out.key("test").begin_map();
    out.key("size_ok").value(m.size_ok).key("inside_image").value(m.inside_image);
    out.key("residual_ok").value(m.residual_ok);
    out.end_map();
  }
  if (!m.reason.empty()) out.key("reason").value(m.reason);
  if (!scene.truth.manholes.empty()) {
    out.key("truth").begin_map();
    out.key("visible").value(s.visibility.manhole >= 0);
    if (s.manhole_scored) {
      out.key("manhole").value(s.manhole.manhole);
      out.key("size_error").value(s.manhole.size_error);
      out.key("centre_error").value(s.manhole.centre_error);
      out.key("axis_angle_error_deg").value(rad_to_deg(s.manhole.axis_angle_error));
      out.key("normal_angle_error_deg").value(rad_to_deg(s.manhole.normal_angle_error));
      out.key("correct").value(s.manhole.correct);
    }
    out.end_map();
  }
  out.end_map();
  out.end_map().end_map();
  return out.str();
}

void run_detect(const DetectArgs& args) {
  const world::Scene scene = world::load_scene(args.scene_file);
  const CameraPlacement camera = place_camera(args.view, args.robot, scene);
  const Pose& X_WC = camera.X_WC;
  const std::string& robot_name = camera.robot_name;
  const sensor::Intrinsics intrinsics = args.sensor.intrinsics();
  const auto noise = args.sensor.noise_model();
  const perception::PerceptionParams perception_params = args.pipeline.perception();
  const detection::DetectionParams detection_params = args.pipeline.detection();

  const sensor::RayCaster caster(scene.mesh);
  const sensor::Scan scan = args.sensor.expose(caster, scene, intrinsics, X_WC, *noise);

  perception::Perception perception(perception_params, args.sensor.threads);
  const perception::PlaneFrame frame = perception.process(scan.image);
  const detection::FrameDetection found = detection::detect(frame, detection_params);
  const FrameScores scores = score_frame(scan, scene, found);

  ensure_directory(args.out_dir);
  const auto path = [&args](const char* name) {
    return (std::filesystem::path(args.out_dir) / name).string();
  };
  write_text_file(path("planes.csv"), planes_csv(frame));
  write_planes_png(scan.image, frame, found, path("planes.png"));
  write_text_file(path("detection.yaml"), detection_yaml(args, scene, X_WC, robot_name,
                                                         noise->name(), frame, found, scores));
  write_text_file(path("timing.yaml"), timing_yaml(frame, found));

  std::ostringstream line;
  line.precision(3);
  line << scene.name << (robot_name.empty() ? "" : ", camera of robot '" + robot_name + "'") << ": "
       << frame.planes.size() << " planes; tunnel " << (found.tunnel.found ? "found" : "not found");
  if (found.tunnel.found)
    line << " (" << found.tunnel.width << " x " << found.tunnel.height << " m)";
  line << "; manhole " << detection::to_string(found.manhole.status) << "; "
       << frame.times.total + found.times.tunnel + found.times.manhole << " ms -> " << args.out_dir;
  log_info(line.str());
}

}  // namespace

void add_detect_command(CLI::App& app) {
  auto args = std::make_shared<DetectArgs>();
  CLI::App* command =
      app.add_subcommand("detect",
                         "Render one depth image, extract planes, detect tunnel and manhole; write "
                         "planes.csv, planes.png and detection.yaml (with ground-truth scores)");
  command->add_option("--scene", args->scene_file, "Scene YAML (scenes/*.yaml)")->required();
  command->add_option("--out", args->out_dir, "Output folder")->required();
  args->view.add_to(*command);
  args->robot.add_to(*command, "--robot,--urdf");
  args->sensor.add_to(*command);
  args->pipeline.add_to(*command);
  command->callback([args] { run_detect(*args); });
}

}  // namespace sfnn::app

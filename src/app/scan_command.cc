#include <memory>
#include <sstream>

#include "app/commands.h"
#include "app/options.h"
#include "app/robot_options.h"
#include "core/log.h"
#include "core/timer.h"
#include "sensor/ray_caster.h"
#include "simulation/view_files.h"
#include "world/scene.h"

namespace sfnn::app {
namespace {

struct ScanArgs {
  std::string scene_file;
  std::string out_dir;
  ViewOptions view;
  RobotOptions robot;  // the robot's depth camera instead of --eye/--target
  SensorOptions sensor;
};

void run_scan(const ScanArgs& args) {
  const world::Scene scene = world::load_scene(args.scene_file);
  const CameraPlacement camera = place_camera(args.view, args.robot, scene);
  const sensor::Intrinsics intrinsics = args.sensor.intrinsics();
  const auto noise = args.sensor.noise_model();

  const Stopwatch clock;
  const sensor::RayCaster caster(scene.mesh);
  const double build_s = clock.seconds();
  const sensor::Scan scan = args.sensor.expose(caster, scene, intrinsics, camera.X_WC, *noise);
  const double render_s = clock.seconds() - build_s;

  experiment::write_scan_files(
      scan, scene, {args.scene_file, scene.name, noise->name(), args.sensor.seed}, args.out_dir);
  std::ostringstream line;
  line.precision(3);
  const std::string from =
      camera.robot_name.empty() ? "" : ", camera of robot '" + camera.robot_name + "'";
  line << scene.name << from << ": " << scan.image.valid_count() << " of "
       << scan.image.depth.size() << " pixels with depth (" << scene.mesh.triangle_count()
       << " triangles, BVH " << build_s * 1e3 << " ms, render " << render_s * 1e3 << " ms) -> "
       << args.out_dir;
  log_info(line.str());
}

}  // namespace

void add_scan_command(CLI::App& app) {
  auto args = std::make_shared<ScanArgs>();
  CLI::App* command = app.add_subcommand(
      "scan", "Render one depth image of a scene; write depth, labels, cloud and camera");
  command->add_option("--scene", args->scene_file, "Scene YAML (scenes/*.yaml)")->required();
  command->add_option("--out", args->out_dir, "Output folder")->required();
  args->view.add_to(*command);
  args->robot.add_to(*command, "--robot,--urdf");
  args->sensor.add_to(*command);
  command->callback([args] { run_scan(*args); });
}

}  // namespace sfnn::app

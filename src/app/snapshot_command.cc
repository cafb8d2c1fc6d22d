// `sfnn-bench snapshot`: a third-person picture of the robot of a scenario at one pose: the
// scene, the robot, its camera's frustum, what the camera sees by plane, what it detects.

#include <memory>
#include <sstream>

#include "app/commands.h"
#include "app/options.h"
#include "app/robot_options.h"
#include "core/error.h"
#include "core/log.h"
#include "robot/kinematics.h"
#include "simulation/pictures.h"
#include "simulation/scenario.h"
#include "simulation/seeds.h"
#include "simulation/view_pipeline.h"

namespace sfnn::app {
namespace {

struct SnapshotArgs {
  std::string scenario_file;
  std::string q_deg;
  int start = -1;
  std::string out;
  int threads = 0;
};

void run_snapshot(const SnapshotArgs& args) {
  if ((args.start >= 0) == !args.q_deg.empty()) {
    throw UsageError("give one of --start K and --q DEG,...");
  }
  const experiment::LoadedScenario loaded =
      experiment::load_all(experiment::load_scenario(args.scenario_file));
  const robot::JointVector q = args.start >= 0 ? experiment::start_pose(loaded, args.start).q
                                               : parse_q_degrees("--q", args.q_deg, loaded.model);
  const Pose X_WC = robot::camera_pose(loaded.model, loaded.X_WB, q);
  experiment::ViewPipeline pipeline(loaded.scene, loaded.intrinsics, *loaded.scenario.noise,
                                    loaded.perception, loaded.detection, args.threads);
  const experiment::ViewResult& view = pipeline.run(
      X_WC, experiment::stream_seed(loaded.scenario.seed, experiment::Stream::kSensorNoise,
                                    experiment::StreamKey(loaded.scene.name)));
  const auto rgb = experiment::render_trial_snapshot(loaded, pipeline.caster(), q,
                                                     view.measured.image, view.frame, view.found);
  const sensor::Intrinsics k = experiment::snapshot_intrinsics();
  std::ostringstream pose;
  for (const double d : robot::q_to_degrees(q)) pose << (pose.tellp() > 0 ? ", " : "") << d;
  const std::string tunnel = view.found.tunnel.found() ? "found" : "not found";
  render::write_rgb_png(
      rgb, k.width, k.height,
      {loaded.scenario.name + " at q = [" + pose.str() + "] deg",
       "tunnel " + tunnel + ", manhole " + detection::to_string(view.found.manhole.status) + ", " +
           std::to_string(view.frame.planes.size()) + " planes"},
      args.out);
  log_info(loaded.scenario.name + ": snapshot -> " + args.out);
}

}  // namespace

void add_snapshot_command(CLI::App& app) {
  auto args = std::make_shared<SnapshotArgs>();
  CLI::App* command = app.add_subcommand(
      "snapshot", "Render a third-person picture of a scenario's robot at a pose (OSMesa PNG)");
  command->add_option("--scenario", args->scenario_file, "Scenario YAML")->required();
  command->add_option("--q", args->q_deg, "Joint angles in degrees: DEG,DEG,...");
  command->add_option("--start", args->start, "Or the scenario's start pose K")
      ->check(index_validator());
  command->add_option("--out", args->out, "PNG file")->required();
  add_threads_option(*command, args->threads, "Threads for rendering the scan");
  command->callback([args] { run_snapshot(*args); });
}

}  // namespace sfnn::app

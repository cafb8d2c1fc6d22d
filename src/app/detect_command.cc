// `sfnn-bench detect`: one depth image through perception and both detectors, scored against
// the scene's ground truth; or, with --sweep DIR --view K, view K of a detect-sweep replayed.

#include <memory>
#include <sstream>

#include "app/commands.h"
#include "app/options.h"
#include "app/robot_options.h"
#include "core/error.h"
#include "core/log.h"
#include "simulation/view_files.h"
#include "study/view_sweep.h"

namespace sfnn::app {
namespace {

struct DetectArgs {
  std::string scene_file;
  std::string out_dir;
  ViewOptions view;
  RobotOptions robot;  // the robot's depth camera instead of --eye/--target
  SensorOptions sensor;
  PipelineOptions pipeline;
  std::string sweep_dir;  // replay a sweep's view instead
  std::int64_t view_index = -1;
};

// What to render: the scene, the camera pose, the pipeline's files and the noise seed.
struct DetectRequest {
  world::Scene scene;
  Pose X_WC = Pose::Identity();
  experiment::PipelineFiles files;
  std::uint64_t noise_seed = 0;
  experiment::ViewProvenance provenance;
};

DetectRequest from_options(const DetectArgs& args) {
  if (args.scene_file.empty()) throw UsageError("--scene is required (or --sweep DIR --view K)");
  DetectRequest r;
  r.scene = world::load_scene(args.scene_file);
  const CameraPlacement camera = place_camera(args.view, args.robot, r.scene);
  r.X_WC = camera.X_WC;
  r.files = pipeline_files(args.sensor, args.pipeline);
  r.noise_seed = args.sensor.view_noise_seed(r.scene);
  r.provenance.scene_file = args.scene_file;
  r.provenance.robot = camera.robot_name;
  r.provenance.q_deg = args.robot.q_deg;
  r.provenance.seed = args.sensor.seed;
  return r;
}

DetectRequest from_sweep(const DetectArgs& args, const CLI::App& command) {
  for (const char* option :
       {"--scene", "--eye", "--target", "--robot", "--camera", "--noise", "--noise-config",
        "--seed", "--perception-config", "--detection-config"}) {
    if (command.count(option) > 0) {
      throw UsageError(std::string(option) +
                       " cannot go with --sweep: the sweep's sweep.yaml says how view K was made");
    }
  }
  const experiment::SweepSettings settings = experiment::read_sweep_settings(args.sweep_dir);
  if (args.view_index < 0 || args.view_index >= settings.views) {
    throw UsageError("--view " + std::to_string(args.view_index) + ": the sweep in '" +
                     args.sweep_dir + "' has views 0 to " + std::to_string(settings.views - 1));
  }
  DetectRequest r;
  r.scene = world::load_scene(settings.scene_file);
  const world::View view = experiment::sample_view(r.scene, settings, args.view_index);
  r.X_WC = look_at(view.eye, view.target);
  r.files = settings.pipeline;
  r.noise_seed = experiment::view_noise_seed(r.scene, settings, args.view_index);
  r.provenance.scene_file = settings.scene_file;
  r.provenance.seed = settings.seed;
  r.provenance.sweep = args.sweep_dir;
  r.provenance.view = args.view_index;
  return r;
}

void run_detect(const DetectArgs& args, const CLI::App& command) {
  if (args.sweep_dir.empty() != (args.view_index < 0)) {
    throw UsageError("--sweep and --view go together: give both or neither");
  }
  DetectRequest request = args.sweep_dir.empty() ? from_options(args) : from_sweep(args, command);
  const auto noise = request.files.noise_model();
  const auto perception = request.files.perception();
  const auto detection = request.files.detection();
  request.provenance.noise = noise->name();
  experiment::ViewPipeline pipeline(request.scene, request.files.intrinsics(), *noise, perception,
                                    detection, args.sensor.threads);
  const experiment::ViewResult& view = pipeline.run(request.X_WC, request.noise_seed);
  experiment::write_view_report(request.provenance, request.scene, view, args.out_dir);

  const auto& found = view.found;
  std::ostringstream line;
  line.precision(3);
  line << request.scene.name
       << (request.provenance.robot.empty()
               ? ""
               : ", camera of robot '" + request.provenance.robot + "'")
       << ": " << view.frame.planes.size() << " planes; tunnel "
       << (found.tunnel.found() ? "found" : "not found");
  if (found.tunnel.found())
    line << " (" << found.tunnel.width << " x " << found.tunnel.height << " m)";
  line << "; manhole " << detection::to_string(found.manhole.status) << "; "
       << view.frame.times.total + found.times.tunnel + found.times.manhole << " ms -> "
       << args.out_dir;
  log_info(line.str());
}

}  // namespace

void add_detect_command(CLI::App& app) {
  auto args = std::make_shared<DetectArgs>();
  CLI::App* command =
      app.add_subcommand("detect",
                         "Render one depth image, extract planes, detect tunnel and manhole; write "
                         "planes.csv, planes.png and detection.yaml (with ground-truth scores)");
  command->add_option("--scene", args->scene_file, "Scene YAML (scenes/*.yaml)");
  command->add_option("--out", args->out_dir, "Output folder")->required();
  args->view.add_to(*command);
  args->robot.add_to(*command, "--robot,--urdf");
  args->sensor.add_to(*command);
  args->pipeline.add_to(*command);
  command->add_option("--sweep", args->sweep_dir,
                      "Replay a view of the detect-sweep in this folder (with --view)");
  command->add_option("--view", args->view_index, "Index of the sweep's view to replay")
      ->check(index_validator());
  command->callback([args, command] { run_detect(*args, *command); });
}

}  // namespace sfnn::app

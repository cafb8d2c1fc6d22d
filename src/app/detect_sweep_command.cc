// `sfnn-bench detect-sweep`: N random views from inside a scene's tunnel through perception and
// both detectors; precision, recall, error and timing tables against the ground truth.

#include <cstdio>
#include <memory>

#include "app/commands.h"
#include "app/options.h"
#include "core/log.h"
#include "study/statistics.h"
#include "study/view_sweep.h"

namespace sfnn::app {
namespace {

struct SweepArgs {
  experiment::SweepSettings settings;
  std::string out_dir;
  SensorOptions sensor;
  PipelineOptions pipeline;
};

void run_sweep(SweepArgs& args) {
  experiment::SweepSettings& settings = args.settings;
  settings.seed = args.sensor.seed;
  settings.threads = args.sensor.threads;
  settings.pipeline = pipeline_files(args.sensor, args.pipeline);
  const world::Scene scene = world::load_scene(settings.scene_file);
  const experiment::SweepResult result = experiment::run_sweep(scene, settings);
  experiment::write_sweep(settings, result, args.out_dir);

  char line[256];
  for (const auto& [name, tally] :
       {std::pair{"tunnel", result.tunnel}, std::pair{"manhole", result.manhole}}) {
    std::snprintf(line, sizeof line,
                  "%s: %s %zu views, %zu visible, %zu found (%zu true, %zu false): precision %.3f, "
                  "recall %.3f",
                  scene.name.c_str(), name, tally.views, tally.visible, tally.found,
                  tally.true_positives, tally.false_positives, tally.precision(), tally.recall());
    log_info(line);
  }
  std::vector<double> total;
  for (const auto& v : result.views) {
    total.push_back(v.times.total + v.found.times.tunnel + v.found.times.manhole);
  }
  std::snprintf(line, sizeof line, "%s: perception + detection median %.1f ms a frame -> %s",
                scene.name.c_str(), experiment::summarise(total).median, args.out_dir.c_str());
  log_info(line);
}

}  // namespace

void add_detect_sweep_command(CLI::App& app) {
  auto args = std::make_shared<SweepArgs>();
  experiment::SweepSettings& s = args->settings;
  CLI::App* command =
      app.add_subcommand("detect-sweep",
                         "Detect from N random views inside a scene's tunnel; write precision, "
                         "recall, error and timing tables");
  command->add_option("--scene", s.scene_file, "Scene YAML (scenes/*.yaml)")->required();
  command->add_option("--views", s.views, "Number of random views (at most 1,000,000)")
      ->required()
      ->check(whole_number_validator(1, experiment::kMaxSweepViews, "views"));
  command->add_option("--out", args->out_dir, "Output folder")->required();
  command->add_option("--max-yaw-deg", s.max_yaw_deg,
                      "Views turn from up or down the tunnel by at most this much (default 180: "
                      "any direction)");
  command->add_option("--max-pitch-deg", s.max_pitch_deg,
                      "Views pitch up or down by at most this much (default 30)");
  command->add_option(
      "--margin", s.margin,
      "Eyes keep this far from the walls, the ends and manhole plates, m (default 0.2)");
  args->sensor.add_to(*command);
  args->pipeline.add_to(*command);
  command->callback([args] { run_sweep(*args); });
}

}  // namespace sfnn::app

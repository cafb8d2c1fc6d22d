#include "app/options.h"

#include "core/config.h"
#include "core/error.h"
#include "experiment/seeds.h"

namespace sfnn::app {

void ViewOptions::add_to(CLI::App& command) {
  command.add_option("--eye", eye, "Camera position X,Y,Z in metres (world frame)");
  command.add_option("--target", target, "Point X,Y,Z the camera looks at");
}

world::View ViewOptions::resolve(const world::Scene& scene) const {
  if (eye.empty() != target.empty()) {
    throw UsageError("--eye and --target go together: give both or neither");
  }
  world::View view = scene.default_view;
  if (!eye.empty()) {
    view.eye = parse_vec3_argument("--eye", eye);
    view.target = parse_vec3_argument("--target", target);
    if ((view.target - view.eye).norm() < 1e-6) {
      throw UsageError("--target must differ from --eye");
    }
  }
  return view;
}

void SensorOptions::add_to(CLI::App& command) {
  command.add_option("--camera", camera_file,
                     "Camera intrinsics YAML (default: Structure Sensor, 640x480, 58 deg)");
  command.add_option("--noise", noise, "Noise model: " + [] {
    std::string names;
    for (const auto& m : sensor::noise_models()) {
      names += std::string(names.empty() ? "" : ", ") + m.name + " (" + m.summary + ")";
    }
    return names;
  }());
  command.add_option("--noise-config", noise_config, "Noise model YAML with its parameters");
  command.add_option("--seed", seed, "Seed of every random draw");
  command.add_option("--threads", threads, "Threads for rendering (default: all cores)")
      ->check(CLI::NonNegativeNumber);
}

sensor::Intrinsics SensorOptions::intrinsics() const {
  return pipeline_files(*this, {}).intrinsics();
}

std::unique_ptr<sensor::NoiseModel> SensorOptions::noise_model() const {
  return pipeline_files(*this, {}).noise_model();
}

std::uint64_t SensorOptions::view_noise_seed(const world::Scene& scene) const {
  return experiment::stream_seed(seed, experiment::Stream::kSensorNoise,
                                 experiment::StreamKey(scene.name));
}

sensor::Scan SensorOptions::expose(const sensor::RayCaster& caster, const world::Scene& scene,
                                   const sensor::Intrinsics& intrinsics, const Pose& X_WC,
                                   const sensor::NoiseModel& noise) const {
  sensor::Scan scan = caster.render(intrinsics, X_WC, threads);
  noise.apply(scan, view_noise_seed(scene));
  return scan;
}

void PipelineOptions::add_to(CLI::App& command) {
  command.add_option("--perception-config", perception_config,
                     "Perception YAML (default: built in, as configs/perception.yaml)");
  command.add_option("--detection-config", detection_config,
                     "Detection YAML (default: built in, as configs/detection.yaml)");
}

experiment::PipelineFiles pipeline_files(const SensorOptions& sensor,
                                         const PipelineOptions& pipeline) {
  experiment::PipelineFiles files;
  files.camera_file = sensor.camera_file;
  files.noise = sensor.noise;
  files.noise_config = sensor.noise_config;
  files.perception_config = pipeline.perception_config;
  files.detection_config = pipeline.detection_config;
  return files;
}

}  // namespace sfnn::app

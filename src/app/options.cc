#include "app/options.h"

#include <charconv>
#include <limits>
#include <utility>

#include "core/config.h"
#include "core/error.h"
#include "core/threads.h"
#include "simulation/seeds.h"

namespace sfnn::app {

CLI::Validator whole_number_validator(long long lo, long long hi, const std::string& unit) {
  return CLI::Validator(
      [lo, hi, unit](const std::string& text) -> std::string {
        long long value = 0;
        const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
        if (error != std::errc() || end != text.data() + text.size() || value < lo || value > hi) {
          const std::string range =
              hi == std::numeric_limits<int>::max()
                  ? "from " + std::to_string(lo)
                  : "from " + std::to_string(lo) + " to " + std::to_string(hi);
          return "expected a whole number " + std::string(unit.empty() ? "" : "of " + unit + " ") +
                 range + ", got \"" + text + "\"";
        }
        return "";
      },
      "N");
}

CLI::Validator index_validator() {
  return whole_number_validator(0, std::numeric_limits<int>::max(), "").name("INDEX");
}

CLI::Option* add_threads_option(CLI::App& command, int& threads, const std::string& help) {
  return command.add_option("--threads", threads, help)
      ->check(CLI::Validator(
          [](const std::string& text) -> std::string {
            long long value = 0;
            const auto [end, error] =
                std::from_chars(text.data(), text.data() + text.size(), value);
            if (error != std::errc() || end != text.data() + text.size()) {
              return "expected a thread count from 0 (every core) to " +
                     std::to_string(kMaxThreads) + ", got \"" + text + "\"";
            }
            return thread_count_problem(value);
          },
          "0.." + std::to_string(kMaxThreads)));
}

CLI::Option* add_seed_option(CLI::App& command, std::uint64_t& seed, const std::string& help) {
  return command.add_option("--seed", seed, help)
      ->check(CLI::Validator(
          [](const std::string& text) -> std::string {
            std::uint64_t value = 0;
            const auto [end, error] =
                std::from_chars(text.data(), text.data() + text.size(), value);
            if (text.empty() || text[0] == '-' || text[0] == '+' || error != std::errc() ||
                end != text.data() + text.size()) {
              return "expected a seed from 0 to 18446744073709551615, got \"" + text + "\"";
            }
            return "";
          },
          "UINT64"));
}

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
    for (const auto& [option, point] : {std::pair{"--eye", view.eye}, {"--target", view.target}}) {
      if (const std::string problem = scene.reach_problem(point); !problem.empty()) {
        throw UsageError(std::string(option) + ": " + problem);
      }
    }
  }
  return view;
}

void SensorOptions::add_to(CLI::App& command) {
  command.add_option("--camera", camera_file,
                     "Camera intrinsics YAML (default: Structure Sensor, 640x480, 58 deg)");
  command.add_option(
      "--noise", noise, "Noise model: " + [] {
        std::string names;
        for (const auto& m : sensor::noise_models()) {
          names += std::string(names.empty() ? "" : ", ") + m.name + " (" + m.summary + ")";
        }
        return names;
      }());
  CLI::Option* config = command.add_option(
      "--noise-config", noise_config, "Noise model YAML with its parameters (instead of --noise)");
  // Both given: which one is meant is unknown (--noise none was silently overridden before).
  command.get_option("--noise")->excludes(config);
  add_seed_option(command, seed, "Seed of every random draw");
  add_threads_option(command, threads, "Threads for rendering (default: all cores)");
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

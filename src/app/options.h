#pragma once

#include <CLI/CLI.hpp>

#include <cstdint>
#include <optional>
#include <string>

#include "core/types.h"
#include "sensor/camera.h"
#include "sensor/noise.h"
#include "sensor/ray_caster.h"
#include "simulation/pipeline_files.h"
#include "world/scene.h"

namespace sfnn::app {

// An index option (a start pose, a sweep view): a whole number from 0. CLI11's own
// NonNegativeNumber printed the largest double, 309 digits, as the bound.
CLI::Validator index_validator();
// A whole number in [lo, hi]; `unit` names it in the message ("views").
CLI::Validator whole_number_validator(long long lo, long long hi, const std::string& unit);
// `--threads`, checked by core's thread_count_problem (0 = every core).
CLI::Option* add_threads_option(CLI::App& command, int& threads, const std::string& help);
// `--seed`: a decimal integer from 0 to 2^64 - 1, nothing else (no sign, no wrap-around).
CLI::Option* add_seed_option(CLI::App& command, std::uint64_t& seed, const std::string& help);

// Options shared by every command that renders from a camera pose.
struct ViewOptions {
  std::string eye;
  std::string target;

  void add_to(CLI::App& command);
  // The scene's default view with --eye/--target applied; throws UsageError if only one is given.
  world::View resolve(const world::Scene& scene) const;
};

struct SensorOptions {
  std::string camera_file;  // empty: Structure Sensor defaults
  std::string noise = "none";
  std::string noise_config;  // a noise YAML, instead of --noise (not both)
  std::uint64_t seed = 1;
  int threads = 0;

  void add_to(CLI::App& command);
  sensor::Intrinsics intrinsics() const;
  std::unique_ptr<sensor::NoiseModel> noise_model() const;
  // The seed of a single view's noise (`scan`, `detect`): the same for both, so that they see
  // the same image of the same view.
  std::uint64_t view_noise_seed(const world::Scene& scene) const;
  // One exposure from X_WC with `noise` drawn from view_noise_seed.
  sensor::Scan expose(const sensor::RayCaster& caster, const world::Scene& scene,
                      const sensor::Intrinsics& intrinsics, const Pose& X_WC,
                      const sensor::NoiseModel& noise) const;
};

// The perception and detection configs of `detect` and `detect-sweep`: the built-in defaults
// (equal to configs/perception.yaml and configs/detection.yaml) unless a file is given.
struct PipelineOptions {
  std::string perception_config;
  std::string detection_config;

  void add_to(CLI::App& command);
};

// The files the options name, as the experiment module takes them.
experiment::PipelineFiles pipeline_files(const SensorOptions& sensor,
                                         const PipelineOptions& pipeline);

}  // namespace sfnn::app

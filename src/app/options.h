#pragma once

#include <CLI/CLI.hpp>

#include <cstdint>
#include <optional>
#include <string>

#include "core/types.h"
#include "sensor/camera.h"
#include "sensor/noise.h"
#include "sensor/ray_caster.h"
#include "world/scene.h"

namespace sfnn::app {

// Options shared by every command that renders from a camera pose.
struct ViewOptions {
  std::string eye;
  std::string target;

  void add_to(CLI::App& command);
  // The scene's default view with --eye/--target applied; throws UsageError if only one is given.
  world::View resolve(const world::Scene& scene) const;
};

struct SensorOptions {
  std::string camera_file;   // empty: Structure Sensor defaults
  std::string noise = "none";
  std::string noise_config;  // a noise YAML; overrides --noise
  std::uint64_t seed = 1;
  int threads = 0;

  void add_to(CLI::App& command);
  sensor::Intrinsics intrinsics() const;
  std::unique_ptr<sensor::NoiseModel> noise_model() const;
  // One exposure from X_WC with `noise` on the scene's scan stream of --seed: `scan` and
  // `detect` of the same view and seed see the same image.
  sensor::Scan expose(const sensor::RayCaster& caster, const world::Scene& scene,
                      const sensor::Intrinsics& intrinsics, const Pose& X_WC,
                      const sensor::NoiseModel& noise) const;
};

}  // namespace sfnn::app

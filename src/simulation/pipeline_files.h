#pragma once

// The sensor and the robot-side pipeline as a run names them: files, or "" for the built-in
// defaults (the Structure Sensor, configs/perception.yaml, configs/detection.yaml). Recorded with
// a run's results so that any of its views can be rebuilt.

#include <memory>
#include <string>

#include "detection/detection_params.h"
#include "perception/perception_params.h"
#include "sensor/camera.h"
#include "sensor/noise.h"

namespace sfnn::experiment {

struct PipelineFiles {
  std::string camera_file;
  std::string noise = "none";  // a registered noise model, with its defaults
  std::string noise_config;    // a noise YAML (model and parameters); overrides `noise`
  std::string perception_config;
  std::string detection_config;

  sensor::Intrinsics intrinsics() const;
  std::unique_ptr<sensor::NoiseModel> noise_model() const;
  perception::PerceptionParams perception() const;
  detection::DetectionParams detection() const;
};

}  // namespace sfnn::experiment

#include "simulation/pipeline_files.h"

namespace sfnn::experiment {

sensor::Intrinsics PipelineFiles::intrinsics() const {
  return camera_file.empty() ? sensor::Intrinsics::structure_sensor()
                             : sensor::load_intrinsics(camera_file);
}

std::unique_ptr<sensor::NoiseModel> PipelineFiles::noise_model() const {
  return noise_config.empty() ? sensor::make_noise_model(noise)
                              : sensor::load_noise_model(noise_config);
}

perception::PerceptionParams PipelineFiles::perception() const {
  return perception_config.empty() ? perception::PerceptionParams{}
                                   : perception::load_perception_params(perception_config);
}

detection::DetectionParams PipelineFiles::detection() const {
  return detection_config.empty() ? detection::DetectionParams{}
                                  : detection::load_detection_params(detection_config);
}

}  // namespace sfnn::experiment

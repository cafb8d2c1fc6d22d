#pragma once

#include <memory>

#include "perception/perception_params.h"
#include "perception/plane.h"
#include "sensor/scan.h"

namespace sfnn::perception {
struct OrganizedCloud;
}

namespace sfnn::perception {

// The paper's perception step (Section II-A/B): a depth image becomes an organised cloud in the
// camera frame, PCL integral-image normals, planes by region growing, and each plane's area; the
// planes are then moved to the world frame with the image's X_WC. It sees only the DepthImage.
// One object per camera stream: it keeps the PCL estimators and buffers alive across frames.
class Perception {
 public:
  // threads <= 0: OpenMP's default. The result does not depend on it.
  explicit Perception(const PerceptionParams& params = {}, int threads = 0);
  ~Perception();
  Perception(const Perception&) = delete;
  Perception& operator=(const Perception&) = delete;

  // Throws DataError if the depth buffer does not match the intrinsics' size.
  PlaneFrame process(const sensor::DepthImage& image);

  const PerceptionParams& params() const;

 private:
  // The image's organised cloud (its dropouts filled first, when the parameters say so), in a
  // buffer kept across frames.
  const OrganizedCloud& cloud_of(const sensor::DepthImage& image);

  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace sfnn::perception

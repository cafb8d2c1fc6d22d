#pragma once

#include <cmath>
#include <cstdint>
#include <vector>

#include "core/types.h"
#include "sensor/camera.h"

namespace sfnn::sensor {

// A depth in metres as the Structure Sensor's 16-bit image stores it: whole millimetres, 0 where
// there is no return (or it does not fit).
inline std::uint16_t depth_mm(float metres) {
  const double mm = std::round(static_cast<double>(metres) * 1000.0);
  return (mm > 0 && mm <= 65535) ? static_cast<std::uint16_t>(mm) : 0;
}

// What the robot's depth camera delivers, and all that perception may see: depth in metres along
// the optical axis, row-major, 0 where there is no reading.
struct DepthImage {
  Intrinsics intrinsics;
  Pose X_WC = Pose::Identity();  // camera pose when the image was taken
  std::vector<float> depth;

  int width() const { return intrinsics.width; }
  int height() const { return intrinsics.height; }
  float at(int u, int v) const { return depth[static_cast<std::size_t>(v) * width() + u]; }
  std::size_t valid_count() const;
};

// One simulated exposure: the depth image plus the simulator's own ground-truth channels (what
// each pixel hit), which only noise models, rendering and scoring may use.
struct Scan {
  DepthImage image;
  std::vector<std::uint16_t> labels;  // part id hit; 0 where nothing was hit within max_range
  // Cosine of the angle of incidence (between the ray and the surface normal), NaN where nothing
  // was hit within max_range. Kept as a cosine because an acos per pixel costs an eighth of a
  // frame; use incidence_angle() where the angle itself is wanted.
  std::vector<float> incidence_cos;
  std::vector<std::uint8_t> material;  // world::Material of the surface hit

  double incidence_angle(std::size_t pixel) const;  // rad; NaN where nothing was hit
};

}  // namespace sfnn::sensor

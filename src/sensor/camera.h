#pragma once

#include <string>

#include "core/config.h"
#include "core/types.h"

namespace sfnn::sensor {

// Pinhole intrinsics in the ROS CameraInfo convention: pixel (u, v) has its centre at integer
// coordinates, u to the right, v down; the optical frame has z forward, x right, y down.
struct Intrinsics {
  int width = 640;
  int height = 480;
  double fx = 0.0;
  double fy = 0.0;
  double cx = 0.0;
  double cy = 0.0;
  double min_range = 0.4;  // depth (along the optical axis) below which nothing is measured, m
  double max_range = 3.5;  // and above which, m

  // The Structure Sensor: 640 x 480, 58 degrees horizontal field of view, 0.4-3.5 m.
  static Intrinsics structure_sensor();
  // Square pixels and a centred principal point.
  static Intrinsics from_horizontal_fov(int width, int height, double hfov_rad, double min_range,
                                        double max_range);

  // Direction through pixel (u, v) in the camera frame, scaled so that its z is 1: a point at
  // depth d along it is d * ray(u, v).
  Vec3 ray(double u, double v) const { return Vec3((u - cx) / fx, (v - cy) / fy, 1.0); }
  double horizontal_fov() const;
  std::size_t pixel_count() const { return static_cast<std::size_t>(width) * height; }
};

// Reads a `camera:` map. Either `K` (9 numbers, row-major) or `horizontal_fov_deg` gives the
// projection; `width`, `height`, `min_range` and `max_range` are required.
Intrinsics read_intrinsics(const ConfigNode& camera_node);
// Reads a camera file ({camera: ..., optionally X_WC: ...}).
Intrinsics load_intrinsics(const std::string& path);

// camera.yaml: the intrinsics (readable back by load_intrinsics) and the camera pose X_WC.
std::string camera_yaml(const Intrinsics& intrinsics, const Pose& X_WC);

}  // namespace sfnn::sensor

#pragma once

#include <algorithm>
#include <cstdint>
#include <limits>
#include <vector>

#include "core/types.h"
#include "sensor/camera.h"

namespace sfnn::perception {

// Label of a pixel that belongs to no plane.
constexpr std::int32_t kNoPlane = -1;

// Inclusive pixel bounds.
struct PixelBox {
  int u_min = 0;
  int v_min = 0;
  int u_max = -1;
  int v_max = -1;

  // The box of no pixel in a width x height image, ready to grow by add().
  static PixelBox none(int width, int height) { return PixelBox{width, height, -1, -1}; }
  bool empty() const { return u_max < u_min || v_max < v_min; }
  void add(int u, int v) {
    u_min = std::min(u_min, u);
    v_min = std::min(v_min, v);
    u_max = std::max(u_max, u);
    v_max = std::max(v_max, v);
  }
  void add(const PixelBox& other) {
    u_min = std::min(u_min, other.u_min);
    v_min = std::min(v_min, other.v_min);
    u_max = std::max(u_max, other.u_max);
    v_max = std::max(v_max, other.v_max);
  }
};

// One plane extracted from a depth image: the Pi_i = {p_i, n_i} of the paper plus what its
// objectives (eq. 3-12) and the detectors need. Geometry is in the world frame.
struct Plane {
  int id = 0;                   // index in its frame's planes, and the label of its pixels
  Vec3 point = Vec3::Zero();    // centroid of the inliers (lies on the fitted plane)
  Vec3 normal = Vec3::UnitZ();  // unit, pointing to the side of the camera that saw it
  double offset = 0.0;          // the plane is {x : normal . x = offset}
  double area = 0.0;            // m^2, by the configured method
  double area_footprint = std::numeric_limits<double>::quiet_NaN();  // m^2, NaN: not computed
  double area_mesh = std::numeric_limits<double>::quiet_NaN();       // m^2, NaN: not computed
  std::size_t inliers = 0;                                           // pixels
  double rms = 0.0;  // rms point-to-plane distance of the inliers, m
  // Inlier pixels (v * width + u) with a 4-neighbour outside the plane, in raster order, in the
  // image the plane came from.
  std::vector<std::uint32_t> boundary;
  PixelBox box;
  int scan = 0;          // index of the scan it came from (see PlaneSet)
  int observations = 1;  // scans merged into it

  double signed_distance(const Vec3& p) const { return normal.dot(p) - offset; }
};

// The one rule for "two planes are one surface", used by the tunnel detector's walls, the plane
// set's matches across scans and the manhole detector's plate pieces: unit normals within
// max_angle_deg of each other, and the two points' separation along the mean normal within
// max_offset. It is symmetric in a and b. Measuring along the mean normal, not along either
// plane's own, keeps two plates of one wall that are tilted a degree about their own centres,
// metres apart, within a few millimetres of each other, as they are.
bool coplanar(const Vec3& normal_a, const Vec3& point_a, const Vec3& normal_b, const Vec3& point_b,
              double max_angle_deg, double max_offset);
inline bool coplanar(const Plane& a, const Plane& b, double max_angle_deg, double max_offset) {
  return coplanar(a.normal, a.point, b.normal, b.point, max_angle_deg, max_offset);
}

// Wall-clock time of each perception stage for one image, milliseconds.
struct PerceptionTimes {
  double cloud = 0.0;  // dropout filling and back-projection
  double normals = 0.0;
  double planes = 0.0;  // region growing, labels, boxes and boundaries
  double area = 0.0;
  double total = 0.0;
};

// The planes of one depth image and the pixel labels that are their inlier masks.
struct PlaneFrame {
  sensor::Intrinsics intrinsics;
  Pose X_WC = Pose::Identity();
  std::vector<Plane> planes;
  std::vector<std::int32_t> labels;  // per pixel, row-major: a plane id or kNoPlane
  PerceptionTimes times;

  int width() const { return intrinsics.width; }
  int height() const { return intrinsics.height; }
  // 1 where the pixel is an inlier of plane `id`, else 0.
  std::vector<std::uint8_t> mask(int id) const;
  // World point where the ray through pixel (u, v) (sub-pixel allowed) meets plane `plane`;
  // false if the ray is parallel to it or meets it behind the camera.
  bool ray_on_plane(double u, double v, const Plane& plane, Vec3* point_W) const;
  // Pixel (u, v) where world point p_W projects; false if it is behind the camera.
  bool project(const Vec3& p_W, Vec2* pixel) const;
  // The plane's boundary pixels as world points on the fitted plane.
  std::vector<Vec3> boundary_points(const Plane& plane) const;
};

}  // namespace sfnn::perception

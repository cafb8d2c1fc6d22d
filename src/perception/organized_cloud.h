#pragma once

#include <cmath>
#include <string>
#include <vector>

#include "core/types.h"
#include "sensor/scan.h"

namespace sfnn::perception {

// An organised point cloud in the camera's optical frame: one point per pixel, row-major,
// NaN where the depth image has no reading.
struct OrganizedCloud {
  int width = 0;
  int height = 0;
  std::vector<Vec3f> points;

  const Vec3f& at(int u, int v) const { return points[static_cast<std::size_t>(v) * width + u]; }
  static bool is_valid(const Vec3f& p) { return std::isfinite(p.z()); }
};

// Back-projects each pixel: p = depth * K^-1 [u, v, 1].
OrganizedCloud depth_to_cloud(const sensor::DepthImage& image);
// The same into a reused cloud, rows on `threads` threads (<= 0: OpenMP's default), with
// `column_rays` a reused table of each column's ray; the same points for any thread count.
void depth_to_cloud(const sensor::DepthImage& image, int threads, OrganizedCloud* cloud,
                    std::vector<double>* column_rays);

// Writes an organised PCD v0.7 (binary, HEIGHT > 1, NaN for invalid points); throws IoError.
void write_pcd(const OrganizedCloud& cloud, const std::string& path);
// Reads one back (for tests and tools); throws MissingInputError or DataError.
OrganizedCloud read_pcd(const std::string& path);

}  // namespace sfnn::perception

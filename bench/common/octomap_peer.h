#pragma once

// OctoMap as the map's peer: a depth image's points at a ray stride, in the world frame, as
// octomap::OcTree::insertPointCloud takes them. Used by bench/exploration and bench/frame.

#include <octomap/OcTree.h>

#include "sensor/scan.h"

namespace sfnn::bench {

inline octomap::Pointcloud octomap_cloud(const sensor::DepthImage& image, int stride) {
  const auto& k = image.intrinsics;
  octomap::Pointcloud cloud;
  for (int v = 0; v < k.height; v += stride) {
    for (int u = 0; u < k.width; u += stride) {
      const float d = image.at(u, v);
      if (!(d > 0) || d > k.max_range) continue;  // the map's rule: no reading, no evidence
      const Vec3 p = image.X_WC * (k.ray(u, v) * static_cast<double>(d));
      cloud.push_back(static_cast<float>(p.x()), static_cast<float>(p.y()),
                      static_cast<float>(p.z()));
    }
  }
  return cloud;
}

inline octomap::point3d octomap_origin(const sensor::DepthImage& image) {
  const Vec3 eye = image.X_WC.translation();
  return {static_cast<float>(eye.x()), static_cast<float>(eye.y()), static_cast<float>(eye.z())};
}

}  // namespace sfnn::bench

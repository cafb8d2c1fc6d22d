#pragma once

#include <cstdint>
#include <vector>

#include "core/types.h"
#include "perception/organized_cloud.h"
#include "perception/perception_params.h"

namespace sfnn::perception {

// A least-squares plane fitted to a region's points, camera frame.
struct RegionFit {
  Vec3 normal = Vec3::UnitZ();  // unit, towards the camera (normal . centroid < 0)
  double offset = 0.0;          // {x : normal . x = offset}
  Vec3 centroid = Vec3::Zero();
  std::size_t count = 0;   // measured pixels (the fit's points)
  std::size_t pixels = 0;  // all its pixels, filled dropouts included
  double rms = 0.0;        // rms point-to-plane distance, m
};

// Organised region growing (the paper's plane growing [6], after its refs [13], [14]). Seeds on
// a 4-pixel grid, in raster order, whose normal agrees with its neighbours' grow over 4-connected
// pixels whose normal is within the angle threshold of the region's plane and whose point is
// within the depth-dependent distance threshold of it; the plane is refitted (PCA) each time the
// region doubles past 1024 points. The top and bottom halves of the image grow in parallel and
// pieces that meet across the cut with agreeing planes are joined; regions under min_inliers are
// released. Then each region claims unassigned pixels with depth within the distance threshold
// of its plane, up to refine_steps pixels out. Threads <= 0: OpenMP's default.
//
// `normals` are per-pixel unit normals (NaN: undefined); `filled` (may be null) marks pixels
// whose depth was filled in: they join regions but seed none and do not enter the fits. On
// return `labels` holds, per pixel, the index of its region in the returned list, or kNoPlane.
// Deterministic.
std::vector<RegionFit> grow_planes(const OrganizedCloud& cloud, const std::vector<Vec3f>& normals,
                                   const std::vector<std::uint8_t>* filled,
                                   const PerceptionParams::Planes& params,
                                   std::vector<std::int32_t>* labels, int threads = 1);

}  // namespace sfnn::perception

#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "perception/region_growing.h"
#include "sensor/camera.h"

namespace sfnn::perception {

// Area of each plane as the sum of its inlier pixels' footprints on the fitted plane: the ray
// through pixel (u, v) is r = ((u - cx) / fx, (v - cy) / fy, 1), it meets the plane at depth
// z = offset / (n . r), and the pixel's 1/(fx fy) patch of the z = 1 image plane covers
// z^2 / (|n . r| fx fy) of the plane. Exact for a pixel centre's Voronoi cell to first order;
// O(pixels), no triangulation. Camera frame. The image is summed in a fixed number of row
// blocks, on `threads` threads (<= 0: OpenMP's default), and the blocks in order, so the sums do
// not depend on the thread count.
std::vector<double> footprint_areas(const std::vector<std::int32_t>& labels,
                                    const sensor::Intrinsics& intrinsics,
                                    const std::vector<RegionFit>& planes, int threads = 1);

// Area of each plane by triangulating its inliers, as the paper does: PCL's OrganizedFastMesh
// (two triangles per pixel quad, shadow test off) over the inlier pixels projected onto their
// fitted plane (so sensor noise does not roughen the surface), summing the triangles whose three
// vertices are inliers of the same plane. It covers the region between pixel centres, so it is
// about half a pixel short along the boundary. The mesher is kept alive across frames.
class MeshAreaEstimator {
 public:
  MeshAreaEstimator();
  ~MeshAreaEstimator();
  MeshAreaEstimator(const MeshAreaEstimator&) = delete;
  MeshAreaEstimator& operator=(const MeshAreaEstimator&) = delete;

  std::vector<double> areas(const std::vector<std::int32_t>& labels,
                            const sensor::Intrinsics& intrinsics,
                            const std::vector<RegionFit>& planes);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace sfnn::perception

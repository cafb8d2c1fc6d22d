#pragma once

#include <memory>
#include <string>
#include <vector>

#include "core/types.h"
#include "perception/organized_cloud.h"
#include "perception/perception_params.h"

namespace sfnn::perception {

// Per-pixel unit normals of an organised cloud in the camera frame by PCL's
// IntegralImageNormalEstimation (AVERAGE_3D_GRADIENT, depth-dependent smoothing off), flipped
// towards the camera; NaN where undefined (no depth, next to a depth edge). Near the image border
// a normal comes from the part of its window inside the image (the image is padded by
// replication before PCL sees it).
//
// The image is cut into `bands` horizontal bands that overlap by more than the smoothing window,
// each with its own estimator kept alive across frames (a new one costs ~100 ms). A pixel's normal
// depends only on a window around it, so the cut changes nothing but the work split, and the
// result is the same for any thread count.
class NormalEstimator {
 public:
  explicit NormalEstimator(const PerceptionParams::Normals& params);
  ~NormalEstimator();
  NormalEstimator(const NormalEstimator&) = delete;
  NormalEstimator& operator=(const NormalEstimator&) = delete;

  // threads <= 0: OpenMP's default.
  void compute(const OrganizedCloud& cloud, int threads, std::vector<Vec3f>* normals);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// The version of PCL, from its headers, for the provenance of results (run.yaml).
std::string pcl_version();

}  // namespace sfnn::perception

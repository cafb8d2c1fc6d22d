#pragma once

#include <vector>

#include "perception/perception_params.h"
#include "perception/plane.h"

namespace sfnn::perception {

// The planes the strategies and detectors work with, world frame. By default each scan replaces
// the set (the paper gives SFNN "the latest plane set"). With merging on, a new plane that
// matches a known one (normals within merge_angle_deg, each plane's point within merge_offset of
// the other plane) updates it: area-weighted point and normal, the larger area (overlap between
// scans is unknown, so the union's area is bounded below by the larger), summed inliers.
class PlaneSet {
 public:
  explicit PlaneSet(const PerceptionParams::PlaneSetParams& params = {});

  void add(const PlaneFrame& frame);
  void clear();

  const std::vector<Plane>& planes() const { return planes_; }
  int scans() const { return scans_; }

 private:
  PerceptionParams::PlaneSetParams params_;
  std::vector<Plane> planes_;
  int scans_ = 0;
};

}  // namespace sfnn::perception

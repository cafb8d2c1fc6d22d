#include "perception/plane_set.h"

#include <algorithm>
#include <cmath>

namespace sfnn::perception {

PlaneSet::PlaneSet(const PerceptionParams::PlaneSetParams& params) : params_(params) {
  require_valid_params(params, "PerceptionParams::PlaneSetParams");
}

void PlaneSet::clear() {
  planes_.clear();
  scans_ = 0;
}

void PlaneSet::add(const PlaneFrame& frame) {
  const int scan = scans_++;
  if (!params_.merge) planes_.clear();
  std::vector<std::size_t> updated;
  for (Plane plane : frame.planes) {
    plane.scan = scan;
    Plane* match = nullptr;
    double best = -1.0;
    if (params_.merge) {
      for (Plane& known : planes_) {
        if (known.scan == scan) continue;  // planes of one scan are distinct by construction
        const double cosine = known.normal.dot(plane.normal);
        if (cosine > best &&
            coplanar(known, plane, params_.merge_angle_deg, params_.merge_offset)) {
          best = cosine;
          match = &known;
        }
      }
    }
    if (!match) {
      plane.id = static_cast<int>(planes_.size());
      planes_.push_back(std::move(plane));
      continue;
    }
    updated.push_back(static_cast<std::size_t>(match - planes_.data()));
    const double wa = match->area, wb = plane.area;
    const double total = std::max(wa + wb, 1e-12);
    match->normal = (wa * match->normal + wb * plane.normal).normalized();
    match->point = (wa * match->point + wb * plane.point) / total;
    match->offset = match->normal.dot(match->point);
    match->area = std::max(wa, wb);
    match->area_footprint = std::max(match->area_footprint, plane.area_footprint);
    match->area_mesh = std::max(match->area_mesh, plane.area_mesh);
    match->rms = std::max(match->rms, plane.rms);
    match->inliers += plane.inliers;
    match->observations += plane.observations;
    match->boundary.clear();  // pixels of different images do not combine
    match->box = PixelBox{};
  }
  // Matches are searched among earlier scans' planes only, so an updated plane takes this scan's
  // index once all of this scan's planes are placed.
  for (const std::size_t i : updated) planes_[i].scan = scan;
}

}  // namespace sfnn::perception

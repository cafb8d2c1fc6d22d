#include "detection/scoring.h"

#include <algorithm>
#include <cmath>

namespace sfnn::detection {
namespace {

double axis_angle(const Vec3& a, const Vec3& b) {
  return std::acos(std::clamp(std::abs(a.normalized().dot(b.normalized())), 0.0, 1.0));
}

constexpr double kMinWallFraction = 0.01;
// A manhole is wholly in view when points around its hole, 10 % outside its edge, all project
// into the image and at least this fraction of them shows the plate with depth.
constexpr double kRingScale = 1.1;
constexpr int kRingPoints = 48;
constexpr double kMinRingOnPlate = 0.9;

}  // namespace

TunnelScore score_tunnel(const TunnelDetection& d, const world::GtTunnel& truth) {
  TunnelScore s;
  const Vec3 gt_height_axis = truth.axis.cross(truth.width_axis).normalized();
  double width = d.width, height = d.height;
  // Match the pairs to the truth by direction, not by the detector's horizontal-first rule.
  if (std::abs(d.width_axis.dot(truth.width_axis)) < std::abs(d.width_axis.dot(gt_height_axis))) {
    std::swap(width, height);
  }
  s.width_error = std::abs(width - truth.width) / truth.width;
  s.height_error = std::abs(height - truth.height) / truth.height;
  s.size_error = std::max(s.width_error, s.height_error);
  s.axis_angle_error = axis_angle(d.axis, truth.axis);
  const Vec3 offset = d.centre - truth.centre;
  s.centre_error = (offset - offset.dot(truth.axis) * truth.axis).norm();
  s.correct = d.found && s.size_error <= kMaxSizeError && s.centre_error <= kMaxCentreError;
  return s;
}

ManholeScore score_manhole(const ManholeDetection& d, const std::vector<world::GtManhole>& truth) {
  ManholeScore s;
  double nearest = 0.0;
  for (std::size_t i = 0; i < truth.size(); ++i) {
    const double distance = (truth[i].centre - d.centre).norm();
    if (s.manhole < 0 || distance < nearest) {
      s.manhole = static_cast<int>(i);
      nearest = distance;
    }
  }
  if (s.manhole < 0) return s;
  const world::GtManhole& m = truth[s.manhole];
  s.size_error = std::max(std::abs(d.semi_major - m.semi_major) / m.semi_major,
                          std::abs(d.semi_minor - m.semi_minor) / m.semi_minor);
  s.centre_error = nearest;
  s.axis_angle_error = axis_angle(d.major_axis, m.major_axis);
  s.normal_angle_error = axis_angle(d.normal, m.normal);
  s.correct = d.found() && s.size_error <= kMaxSizeError && s.centre_error <= kMaxCentreError;
  return s;
}

Visibility visible_features(const sensor::Scan& scan, const world::GroundTruth& truth) {
  Visibility vis;
  const auto& image = scan.image;
  const auto& k = image.intrinsics;
  if (truth.tunnel) {
    const world::GtTunnel& t = *truth.tunnel;
    const Vec3 h = t.axis.cross(t.width_axis).normalized();
    const Vec3 directions[4] = {t.width_axis, -t.width_axis, h, -h};
    // Wall of each part: the direction its plane's normal is closest to (within 10 degrees).
    std::vector<int> wall_of(truth.parts.size() + 1, -1);
    for (const world::Part& part : truth.parts) {
      const world::GtPlane* plane = truth.plane(part.plane_id);
      if (part.kind != world::PartKind::kWallPlate || !plane) continue;
      for (int w = 0; w < 4; ++w) {
        if (plane->normal.dot(directions[w]) > std::cos(deg_to_rad(10.0))) wall_of[part.id] = w;
      }
    }
    for (std::size_t i = 0; i < scan.labels.size(); ++i) {
      const std::uint16_t id = scan.labels[i];
      if (image.depth[i] > 0 && id < wall_of.size() && wall_of[id] >= 0)
        ++vis.wall_pixels[wall_of[id]];
    }
    const auto min_pixels = static_cast<std::size_t>(kMinWallFraction * k.pixel_count());
    vis.tunnel = std::all_of(vis.wall_pixels.begin(), vis.wall_pixels.end(),
                             [min_pixels](std::size_t n) { return n >= min_pixels; });
  }
  const Pose X_CW = image.X_WC.inverse();
  for (std::size_t i = 0; i < truth.manholes.size() && vis.manhole < 0; ++i) {
    const world::GtManhole& m = truth.manholes[i];
    const Vec3 minor_axis = m.normal.cross(m.major_axis).normalized();
    int on_plate = 0;
    bool in_image = true;
    for (int j = 0; j < kRingPoints && in_image; ++j) {
      const double t = 2 * kPi * j / kRingPoints;
      const Vec3 p = m.centre + kRingScale * (m.semi_major * std::cos(t) * m.major_axis +
                                              m.semi_minor * std::sin(t) * minor_axis);
      const Vec3 c = X_CW * p;
      if (c.z() <= 0) {
        in_image = false;
        break;
      }
      const long u = std::lround(k.fx * c.x() / c.z() + k.cx),
                 v = std::lround(k.fy * c.y() / c.z() + k.cy);
      if (u < 0 || v < 0 || u >= k.width || v >= k.height) {
        in_image = false;
        break;
      }
      const std::size_t index = static_cast<std::size_t>(v) * k.width + u;
      const world::Part* part = truth.part(scan.labels[index]);
      if (image.depth[index] > 0 && part && part->kind == world::PartKind::kManholePlate)
        ++on_plate;
    }
    if (in_image && on_plate >= kMinRingOnPlate * kRingPoints) vis.manhole = static_cast<int>(i);
  }
  return vis;
}

}  // namespace sfnn::detection

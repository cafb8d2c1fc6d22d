#include "detection/scoring.h"

#include <algorithm>
#include <cmath>

namespace sfnn::detection {
namespace {

double axis_angle(const Vec3& a, const Vec3& b) {
  return std::acos(std::clamp(std::abs(a.normalized().dot(b.normalized())), 0.0, 1.0));
}

// A manhole is wholly in view when points around its hole, 10 % outside its edge, all project
// into the image and at least this fraction of them shows its plate at their own depth.
constexpr double kRingScale = 1.1;
constexpr int kRingPoints = 48;
constexpr double kMinRingOnPlate = 0.9;
// A ring point's pixel shows its plate when the depth there is within this of the point's own
// (which is at mid-thickness): half the thickest plate a scene allows (0.2 m), while diaphragms
// stand metres apart.
constexpr double kRingDepthTolerance = 0.1;  // m

// From the centre line towards each wall, in Visibility's order.
std::array<Vec3, kWalls> wall_directions(const world::GtTunnel& t) {
  const Vec3 h = t.axis.cross(t.width_axis).normalized();
  return {t.width_axis, -t.width_axis, h, -h};
}

// Wall of each wall plate (index into the Visibility order), -1 for other parts: the direction
// its plane's normal is closest to, within 10 degrees.
std::vector<int> walls_of_parts(const world::GroundTruth& truth) {
  std::vector<int> wall_of(truth.parts.size() + 1, -1);
  if (!truth.tunnel) return wall_of;
  const std::array<Vec3, kWalls> directions = wall_directions(*truth.tunnel);
  for (const world::Part& part : truth.parts) {
    const world::GtPlane* plane = truth.plane(part.plane_id);
    if (part.kind != world::PartKind::kWallPlate || !plane) continue;
    for (int w = 0; w < kWalls; ++w) {
      if (plane->normal.dot(directions[w]) > std::cos(deg_to_rad(10.0))) wall_of[part.id] = w;
    }
  }
  return wall_of;
}

// Sum of each wall's pixel footprints: a pixel at depth z along a ray r (z = 1) meeting its
// surface at incidence cosine c covers z^2 / (fx fy |r| c) of it.
void measure_walls(const sensor::Scan& ideal, const std::vector<int>& wall_of, Visibility& vis) {
  auto& area = vis.wall_area;
  const auto& image = ideal.image;
  const auto& k = image.intrinsics;
  const double pixel = 1.0 / (k.fx * k.fy);
  for (int v = 0; v < k.height; ++v) {
    for (int u = 0; u < k.width; ++u) {
      const std::size_t i = static_cast<std::size_t>(v) * k.width + u;
      const std::uint16_t id = ideal.labels[i];
      const double z = image.depth[i];
      if (!(z > 0) || id >= wall_of.size() || wall_of[id] < 0) continue;
      const double c = std::abs(ideal.incidence_cos[i]);
      if (!(c > 1e-6)) continue;
      area[wall_of[id]] += z * z * pixel / (k.ray(u, v).norm() * c);
      ++vis.wall_pixels[wall_of[id]];
    }
  }
}

// Part ids of the faces of the plate `manhole` is cut in.
std::vector<std::uint16_t> plate_parts(const world::GroundTruth& truth,
                                       const world::GtManhole& manhole) {
  std::vector<std::uint16_t> parts;
  for (const world::Part& part : truth.parts) {
    const world::GtPlane* plane = truth.plane(part.plane_id);
    if (part.kind == world::PartKind::kManholePlate && plane && world::is_face_of(*plane, manhole))
      parts.push_back(static_cast<std::uint16_t>(part.id));
  }
  return parts;
}

bool manhole_in_view(const sensor::Scan& ideal, const world::GroundTruth& truth,
                     const world::GtManhole& m) {
  const auto& image = ideal.image;
  const auto& k = image.intrinsics;
  const Pose X_CW = image.X_WC.inverse();
  const std::vector<std::uint16_t> plate = plate_parts(truth, m);
  const Vec3 minor_axis = m.normal.cross(m.major_axis).normalized();
  int on_plate = 0;
  for (int j = 0; j < kRingPoints; ++j) {
    const double t = 2 * kPi * j / kRingPoints;
    const Vec3 p = m.centre + kRingScale * (m.semi_major * std::cos(t) * m.major_axis +
                                            m.semi_minor * std::sin(t) * minor_axis);
    const Vec3 c = X_CW * p;
    if (c.z() <= 0) return false;
    const long u = std::lround(k.fx * c.x() / c.z() + k.cx),
               v = std::lround(k.fy * c.y() / c.z() + k.cy);
    if (u < 0 || v < 0 || u >= k.width || v >= k.height) return false;
    const std::size_t index = static_cast<std::size_t>(v) * k.width + u;
    const bool on_this_plate =
        std::find(plate.begin(), plate.end(), ideal.labels[index]) != plate.end();
    if (on_this_plate && image.depth[index] > 0 &&
        std::abs(image.depth[index] - c.z()) <= kRingDepthTolerance) {
      ++on_plate;
    }
  }
  return on_plate >= kMinRingOnPlate * kRingPoints;
}

// The points p with n . p <= d.
struct HalfSpace {
  Vec3 n;
  double d;
};

// Whether the points within every half-space, a bounded set here (the frustum bounds it), are
// any: a bounded convex polytope that is not empty has a vertex, where three of its planes meet.
bool any_point_within(const std::vector<HalfSpace>& spaces) {
  const std::size_t m = spaces.size();
  for (std::size_t a = 0; a < m; ++a) {
    for (std::size_t b = a + 1; b < m; ++b) {
      for (std::size_t c = b + 1; c < m; ++c) {
        Mat3 A;
        A.row(0) = spaces[a].n.transpose();
        A.row(1) = spaces[b].n.transpose();
        A.row(2) = spaces[c].n.transpose();
        const double det = A.determinant();
        if (std::abs(det) < 1e-12) continue;
        const Vec3 p = A.inverse() * Vec3(spaces[a].d, spaces[b].d, spaces[c].d);
        const bool within = std::all_of(spaces.begin(), spaces.end(), [&](const HalfSpace& h) {
          return h.n.dot(p) <= h.d + 1e-9 * (1.0 + std::abs(h.d));
        });
        if (within) return true;
      }
    }
  }
  return false;
}

// The view's frustum in the world: the pixel rays' cone (to the outer edges of the border
// pixels) between min_range and max_range of depth along the optical axis.
std::vector<HalfSpace> frustum(const Pose& X_WC, const sensor::Intrinsics& k) {
  const double left = (-0.5 - k.cx) / k.fx, right = (k.width - 0.5 - k.cx) / k.fx;
  const double top = (-0.5 - k.cy) / k.fy, bottom = (k.height - 0.5 - k.cy) / k.fy;
  const HalfSpace camera[] = {{Vec3(0, 0, -1), -k.min_range}, {Vec3(0, 0, 1), k.max_range},
                              {Vec3(-1, 0, left), 0.0},       {Vec3(1, 0, -right), 0.0},
                              {Vec3(0, -1, top), 0.0},        {Vec3(0, 1, -bottom), 0.0}};
  // n . p_C <= d with p_C = R^T (p_W - t):  (R n) . p_W <= d + (R n) . t
  std::vector<HalfSpace> world;
  for (const HalfSpace& h : camera) {
    const Vec3 n = X_WC.linear() * h.n;
    world.push_back({n, h.d + n.dot(X_WC.translation())});
  }
  return world;
}

}  // namespace

bool tunnel_may_be_correct(const Pose& X_WC, const sensor::Intrinsics& k,
                           const world::GtTunnel& t) {
  const std::array<Vec3, kWalls> out = wall_directions(t);
  const double span[kWalls] = {t.width, t.width, t.height, t.height};
  const Vec3 eye = X_WC.translation() - t.centre;
  for (int w = 0; w < kWalls; ++w) {
    if (out[w].dot(eye) > span[w] / 2) return true;  // outside the cross-section: no bound
  }
  std::vector<HalfSpace> base = frustum(X_WC, k);
  // What the camera sees lies inside the walls' inner faces (lapped plates stand a plate's
  // thickness further out).
  for (int w = 0; w < kWalls; ++w) {
    base.push_back({out[w], span[w] / 2 + kMaxCentreError + kBoundSlack + out[w].dot(t.centre)});
  }
  // Each wall must show something within the band a correct detection's plane may lie in.
  for (int w = 0; w < kWalls; ++w) {
    const double margin = kMaxSizeError * span[w] + kMaxCentreError + kBoundSlack;
    std::vector<HalfSpace> spaces = base;
    spaces.push_back({-out[w], -(span[w] / 2 - margin + out[w].dot(t.centre))});
    if (!any_point_within(spaces)) return false;
  }
  return true;
}

bool manhole_may_be_correct(const Pose& X_WC, const sensor::Intrinsics& k,
                            const world::GtManhole& m) {
  // The plate's faces within the reach of a correct outline: its centre kMaxCentreError off,
  // its semi-axes kMaxSizeError larger; the faces within 0.1 m of mid-thickness (is_face_of).
  const double reach = (1 + kMaxSizeError) * m.semi_major + kMaxCentreError + kBoundSlack;
  const double thickness = 0.1 + kBoundSlack;
  const Vec3 minor_axis = m.normal.cross(m.major_axis).normalized();
  std::vector<HalfSpace> spaces = frustum(X_WC, k);
  const std::pair<Vec3, double> box[] = {
      {m.major_axis, reach}, {minor_axis, reach}, {m.normal, thickness}};
  for (const auto& [axis, half] : box) {
    spaces.push_back({axis, half + axis.dot(m.centre)});
    spaces.push_back({-axis, half - axis.dot(m.centre)});
  }
  return any_point_within(spaces);
}

FrameDetection moved(const FrameDetection& detection, const Pose& T) {
  FrameDetection d = detection;
  const Mat3 R = T.linear();
  d.tunnel.axis = R * d.tunnel.axis;
  d.tunnel.centre = T * d.tunnel.centre;
  d.tunnel.width_axis = R * d.tunnel.width_axis;
  d.tunnel.height_axis = R * d.tunnel.height_axis;
  d.manhole.centre = T * d.manhole.centre;
  d.manhole.normal = R * d.manhole.normal;
  d.manhole.major_axis = R * d.manhole.major_axis;
  for (Vec3& p : d.manhole.outline) p = T * p;
  return d;
}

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
  s.correct = d.found() && s.size_error <= kMaxSizeError && s.centre_error <= kMaxCentreError &&
              s.axis_angle_error <= deg_to_rad(kMaxAxisErrorDeg);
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
  s.correct = d.found() && s.size_error <= kMaxSizeError && s.centre_error <= kMaxCentreError &&
              s.normal_angle_error <= deg_to_rad(kMaxNormalErrorDeg);
  return s;
}

const char* wall_name(int wall) {
  static const char* const kNames[kWalls] = {"width_plus", "width_minus", "height_plus",
                                             "height_minus"};
  return wall >= 0 && wall < kWalls ? kNames[wall] : "?";
}

Visibility visible_features(const sensor::Scan& ideal, const world::GroundTruth& truth,
                            const WallMinimum& minimum) {
  Visibility vis;
  if (truth.tunnel) {
    measure_walls(ideal, walls_of_parts(truth), vis);
    vis.tunnel = true;
    for (int w = 0; w < kWalls; ++w) {
      vis.tunnel =
          vis.tunnel && vis.wall_area[w] >= minimum.area && vis.wall_pixels[w] >= minimum.pixels;
    }
  }
  const Vec3 eye = ideal.image.X_WC.translation();
  double nearest = 0.0;
  for (std::size_t i = 0; i < truth.manholes.size(); ++i) {
    const bool in_view = manhole_in_view(ideal, truth, truth.manholes[i]);
    vis.manhole_in_view.push_back(in_view);
    const double distance = (truth.manholes[i].centre - eye).norm();
    if (in_view && (vis.manhole < 0 || distance < nearest)) {
      vis.manhole = static_cast<int>(i);
      nearest = distance;
    }
  }
  return vis;
}

}  // namespace sfnn::detection

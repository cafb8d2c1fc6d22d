#include "perception/plane.h"

#include <cmath>

namespace sfnn::perception {

bool coplanar(const Vec3& normal_a, const Vec3& point_a, const Vec3& normal_b, const Vec3& point_b,
              double max_angle_deg, double max_offset) {
  if (normal_a.dot(normal_b) < std::cos(deg_to_rad(max_angle_deg))) return false;
  const Vec3 mean_normal = (normal_a + normal_b).normalized();
  return std::abs(mean_normal.dot(point_b - point_a)) <= max_offset;
}

std::vector<std::uint8_t> PlaneFrame::mask(int id) const {
  std::vector<std::uint8_t> out(labels.size(), 0);
  for (std::size_t i = 0; i < labels.size(); ++i) out[i] = labels[i] == id ? 1 : 0;
  return out;
}

bool PlaneFrame::ray_on_plane(double u, double v, const Plane& plane, Vec3* point_W) const {
  const Vec3 origin = X_WC.translation();
  const Vec3 direction = X_WC.linear() * intrinsics.ray(u, v);
  const double denominator = plane.normal.dot(direction);
  if (std::abs(denominator) < 1e-12) return false;
  const double t = (plane.offset - plane.normal.dot(origin)) / denominator;
  if (!(t > 0.0)) return false;
  *point_W = origin + t * direction;
  return true;
}

bool PlaneFrame::project(const Vec3& p_W, Vec2* pixel) const {
  const Vec3 p_C = X_WC.inverse() * p_W;
  if (!(p_C.z() > 1e-9)) return false;
  *pixel = Vec2(intrinsics.fx * p_C.x() / p_C.z() + intrinsics.cx,
                intrinsics.fy * p_C.y() / p_C.z() + intrinsics.cy);
  return true;
}

std::vector<Vec3> PlaneFrame::boundary_points(const Plane& plane) const {
  std::vector<Vec3> points;
  points.reserve(plane.boundary.size());
  const auto w = static_cast<std::uint32_t>(width());
  for (const std::uint32_t index : plane.boundary) {
    Vec3 p;
    if (ray_on_plane(index % w, index / w, plane, &p)) points.push_back(p);
  }
  return points;
}

}  // namespace sfnn::perception

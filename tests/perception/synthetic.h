#pragma once

// Analytic test geometry: rectangles rendered by the project's ray caster.

#include <algorithm>
#include <cmath>

#include "core/types.h"
#include "sensor/ray_caster.h"
#include "world/mesh.h"

namespace sfnn::test {

// A width x height rectangle centred at `centre` with unit normal `normal` and in-plane axis `u`.
inline void add_rectangle(world::TriangleMesh& mesh, const Vec3& centre, const Vec3& normal,
                          const Vec3& u, double width, double height, std::uint16_t part = 1) {
  const Vec3 n = normal.normalized();
  const Vec3 a = u.normalized();
  const Vec3 b = n.cross(a);
  world::MeshBuilder builder(mesh);
  const Vec3 du = 0.5 * width * a, dv = 0.5 * height * b;
  builder.add_quad(centre - du - dv, centre + du - dv, centre + du + dv, centre - du + dv, part);
}

// The camera (Structure Sensor intrinsics) at `eye` looking at `target`, noise-free.
inline sensor::DepthImage render(const world::TriangleMesh& mesh, const Vec3& eye,
                                 const Vec3& target, int threads = 1) {
  const sensor::RayCaster caster(mesh);
  return caster.render(sensor::Intrinsics::structure_sensor(), look_at(eye, target), threads).image;
}

inline double angle_deg(const Vec3& a, const Vec3& b) {
  return rad_to_deg(std::acos(std::clamp(a.normalized().dot(b.normalized()), -1.0, 1.0)));
}

}  // namespace sfnn::test

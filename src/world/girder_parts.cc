#include <algorithm>
#include <cmath>

#include "world/internal_girder_parts.h"

namespace sfnn::world::internal {

std::vector<Wall> walls_of(const BoxGirderParams& p) {
  const double w = p.width, h = p.height;
  return {
      {"floor", Vec3(0, 0, 1), Vec3(0, 0, 0), w},
      {"left_wall", Vec3(0, -1, 0), Vec3(0, w / 2, h / 2), h},
      {"roof", Vec3(0, 0, -1), Vec3(0, 0, h), w},
      {"right_wall", Vec3(0, 1, 0), Vec3(0, -w / 2, h / 2), h},
  };
}

GtPlane plane_of(const Rect& r, double area) {
  GtPlane plane;
  plane.normal = r.normal;
  plane.offset = r.normal.dot(r.centre);
  plane.centre = r.centre;
  plane.u_axis = r.u;
  plane.v_axis = r.v;
  plane.half_size = Vec2(r.half_u, r.half_v);
  plane.area = area;
  return plane;
}

Rect make_rect(const Vec3& centre, const Vec3& u, const Vec3& normal, double half_u,
               double half_v) {
  return Rect{centre, u, normal.cross(u), normal, half_u, half_v};
}

void add_rect(MeshBuilder& builder, const Rect& r, std::uint16_t part, double cell,
              const std::vector<RustPatch>& rust) {
  const int nu = cell > 0 ? std::max(1, static_cast<int>(std::ceil(2 * r.half_u / cell))) : 1;
  const int nv = cell > 0 ? std::max(1, static_cast<int>(std::ceil(2 * r.half_v / cell))) : 1;
  const double du = 2 * r.half_u / nu, dv = 2 * r.half_v / nv;
  for (int i = 0; i < nu; ++i) {
    for (int j = 0; j < nv; ++j) {
      const double u0 = -r.half_u + i * du, v0 = -r.half_v + j * dv;
      const Vec2 mid(u0 + du / 2, v0 + dv / 2);
      Material material = Material::kSteel;
      for (const RustPatch& patch : rust) {
        if ((mid - patch.centre).norm() <= patch.radius) material = Material::kRust;
      }
      builder.add_quad(r.at(u0, v0), r.at(u0 + du, v0), r.at(u0 + du, v0 + dv), r.at(u0, v0 + dv),
                       part, material);
    }
  }
}

void add_rivet(MeshBuilder& builder, const Vec3& base, const Vec3& normal, const Vec3& along,
               double radius, double height, std::uint16_t part) {
  constexpr int kSides = 8;
  const Vec3 a = along.normalized();
  const Vec3 b = normal.cross(a).normalized();
  const Vec3 bottom = base - kRivetSink * normal;
  const Vec3 top = base + height * normal;
  for (int k = 0; k < kSides; ++k) {
    const double t0 = 2 * kPi * k / kSides, t1 = 2 * kPi * (k + 1) / kSides;
    const Vec3 r0 = radius * (std::cos(t0) * a + std::sin(t0) * b);
    const Vec3 r1 = radius * (std::cos(t1) * a + std::sin(t1) * b);
    builder.add_quad(bottom + r0, bottom + r1, top + r1, top + r0, part);
    builder.add_triangle(top, top + r0, top + r1, part);
  }
}

}  // namespace sfnn::world::internal

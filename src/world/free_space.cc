#include "world/free_space.h"

#include <algorithm>
#include <cmath>
#include <optional>

namespace sfnn::world {
namespace {

// The body as c + L u, |u| <= 1.
Mat3 shape_of(const EllipsoidBody& body) { return body.rotation * body.semi_axes.asDiagonal(); }

// The point of the ellipsoid c + L u that minimises n . x.
Vec3 lowest_point(const Vec3& c, const Mat3& L, const Vec3& n) {
  const Vec3 g = L.transpose() * n;
  const double norm = g.norm();
  return norm > 0.0 ? Vec3(c - L * g / norm) : c;
}

// The point of the ellipsoid's cut by the plane a . x = level that minimises n . x, or nothing
// when the plane misses the ellipsoid. In u-coordinates the cut is the disc h . u = t, |u| <= 1.
std::optional<Vec3> lowest_point_on_cut(const Vec3& c, const Mat3& L, const Vec3& n, const Vec3& a,
                                        double level) {
  const Vec3 g = L.transpose() * n;
  const Vec3 h = L.transpose() * a;
  const double hh = h.squaredNorm();
  const double t = level - a.dot(c);
  if (hh <= 0.0 || t * t > hh) return std::nullopt;
  const Vec3 across = g - (g.dot(h) / hh) * h;  // g's part within the disc
  Vec3 u = (t / hh) * h;
  const double radius = std::sqrt(std::max(0.0, 1.0 - t * t / hh));
  if (across.norm() > 0.0) u -= radius * across.normalized();
  return c + L * u;
}

// Keeps in `best` the depth of `point` past `plane` when it is the smallest so far.
void keep_deepest(SurfaceDepth& best, const GtPlane& plane, const Vec3& point) {
  const double depth = plane.signed_distance(point);
  if (depth < best.depth) {
    best.depth = depth;
    best.plane_id = plane.id;
    best.deepest = point;
  }
}

}  // namespace

SurfaceDepth depth_past_plane(const EllipsoidBody& body, const GtPlane& plane) {
  SurfaceDepth result;
  result.plane_id = plane.id;
  result.deepest = lowest_point(body.centre, shape_of(body), plane.normal);
  result.depth = plane.signed_distance(result.deepest);
  return result;
}

TunnelWalls::TunnelWalls(const GroundTruth& truth) {
  if (!truth.tunnel) return;
  axis_ = truth.tunnel->axis.normalized();
  origin_ = truth.tunnel->centre;
  for (const Part& part : truth.parts) {
    const GtPlane* plane = truth.plane(part.plane_id);
    if (part.kind != PartKind::kWallPlate || plane == nullptr) continue;
    Plate plate;
    plate.plane = *plane;
    // The rectangle's extent along the axis: its centre plus the projections of both half axes.
    const double centre = axis_.dot(plane->centre - origin_);
    const double reach = std::abs(axis_.dot(plane->u_axis)) * plane->half_size.x() +
                         std::abs(axis_.dot(plane->v_axis)) * plane->half_size.y();
    plate.axial_min = centre - reach;
    plate.axial_max = centre + reach;
    plates_.push_back(plate);
  }
}

SurfaceDepth TunnelWalls::deepest(const EllipsoidBody& body) const {
  SurfaceDepth best;
  const Mat3 L = shape_of(body);
  for (const Plate& plate : plates_) {
    const Vec3& n = plate.plane.normal;
    Vec3 point = lowest_point(body.centre, L, n);
    const double s = axis_.dot(point - origin_);
    if (s < plate.axial_min || s > plate.axial_max) {
      // The body's lowest point lies outside this plate's stretch: the lowest point of the part
      // within it is on the cut at the nearer end of the stretch, if the body reaches it.
      const double end = s < plate.axial_min ? plate.axial_min : plate.axial_max;
      const auto cut = lowest_point_on_cut(body.centre, L, n, axis_, end + axis_.dot(origin_));
      if (!cut) continue;
      point = *cut;
    }
    keep_deepest(best, plate.plane, point);
  }
  return best;
}

SurfaceDepth TunnelWalls::at(const Vec3& point) const {
  SurfaceDepth best;
  const double s = axis_.dot(point - origin_);
  for (const Plate& plate : plates_) {
    if (s < plate.axial_min || s > plate.axial_max) continue;
    keep_deepest(best, plate.plane, point);
  }
  return best;
}

MeshCells::MeshCells(const TriangleMesh& mesh, const Vec3& origin, double cell,
                     const Eigen::Vector3i& dims)
    : dims_(dims) {
  touched_.assign(static_cast<std::size_t>(dims.x()) * dims.y() * dims.z(), false);
  const double reach = 0.5 * std::sqrt(3.0) * cell;
  for (std::size_t t = 0; t < mesh.triangle_count(); ++t) {
    const auto& tri = mesh.triangles[t];
    const Vec3 a = mesh.vertices[tri[0]].cast<double>();
    const Vec3 b = mesh.vertices[tri[1]].cast<double>();
    const Vec3 c = mesh.vertices[tri[2]].cast<double>();
    const Vec3 n = mesh.triangle_normal(t);
    Eigen::Vector3i lo, hi;
    for (int k = 0; k < 3; ++k) {
      // Grown by a micrometre: a surface on a cell face (as float vertices put it) touches both.
      const double mn = std::min({a[k], b[k], c[k]}) - 1e-6;
      const double mx = std::max({a[k], b[k], c[k]}) + 1e-6;
      lo[k] = std::max(0, static_cast<int>(std::floor((mn - origin[k]) / cell)));
      hi[k] = std::min(dims[k] - 1, static_cast<int>(std::floor((mx - origin[k]) / cell)));
    }
    for (int z = lo.z(); z <= hi.z(); ++z) {
      for (int y = lo.y(); y <= hi.y(); ++y) {
        for (int x = lo.x(); x <= hi.x(); ++x) {
          const Vec3 centre = origin + (Vec3(x, y, z) + Vec3::Constant(0.5)) * cell;
          // A degenerate triangle (no normal) marks its whole box.
          if (n.squaredNorm() > 0.0 && std::abs(n.dot(centre - a)) > reach) continue;
          touched_[(static_cast<std::size_t>(z) * dims.y() + y) * dims.x() + x] = true;
        }
      }
    }
  }
}

bool MeshCells::touched(const Eigen::Vector3i& c) const {
  if ((c.array() < 0).any() || (c.array() >= dims_.array()).any()) return false;
  return touched_[(static_cast<std::size_t>(c.z()) * dims_.y() + c.y()) * dims_.x() + c.x()];
}

std::size_t MeshCells::count() const {
  return static_cast<std::size_t>(std::count(touched_.begin(), touched_.end(), true));
}

}  // namespace sfnn::world

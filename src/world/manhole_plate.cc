#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "world/internal_girder_parts.h"

namespace sfnn::world::internal {
namespace {

// Segments of the polygon that approximates a manhole's ellipse (0.3 mm chord error at r = 0.35 m).
constexpr int kEllipseSegments = 96;

// The outline of a plate with an elliptical hole, in (y, z): for each direction from the hole's
// centre, the point on the ellipse and the point on the plate's rectangular edge.
struct HoleOutline {
  std::vector<Vec2> ellipse;
  std::vector<Vec2> boundary;
};

HoleOutline hole_outline(const Vec2& centre, double a, double b, const Vec2& lo, const Vec2& hi) {
  // Directions from the hole centre: uniform samples plus the four plate corners, so that the
  // strip between ellipse and rectangle has straight outer edges.
  std::vector<double> angles;
  for (int k = 0; k < kEllipseSegments; ++k) angles.push_back(2 * kPi * k / kEllipseSegments);
  for (const double cy : {lo.x(), hi.x()}) {
    for (const double cz : {lo.y(), hi.y()}) {
      double angle = std::atan2(cz - centre.y(), cy - centre.x());
      if (angle < 0) angle += 2 * kPi;
      angles.push_back(angle);
    }
  }
  std::sort(angles.begin(), angles.end());
  HoleOutline outline;
  for (const double angle : angles) {
    const Vec2 d(std::cos(angle), std::sin(angle));
    const double r_e = 1.0 / std::sqrt(d.x() * d.x() / (a * a) + d.y() * d.y() / (b * b));
    double r_b = std::numeric_limits<double>::infinity();
    if (d.x() > 1e-12) r_b = std::min(r_b, (hi.x() - centre.x()) / d.x());
    if (d.x() < -1e-12) r_b = std::min(r_b, (lo.x() - centre.x()) / d.x());
    if (d.y() > 1e-12) r_b = std::min(r_b, (hi.y() - centre.y()) / d.y());
    if (d.y() < -1e-12) r_b = std::min(r_b, (lo.y() - centre.y()) / d.y());
    outline.ellipse.push_back(centre + r_e * d);
    outline.boundary.push_back(centre + r_b * d);
  }
  return outline;
}

}  // namespace

void add_manhole_plate(const BoxGirderParams& p, const BoxGirderParams::ManholePlate& m, int index,
                       MeshBuilder& builder, GroundTruth& truth) {
  const double e = kCornerOverlap;
  const double y_lo = -p.width / 2 - e, y_hi = p.width / 2 + e;
  const double z_lo = -e, z_hi = p.height + e;
  const double yc = m.hole_offset.x(), zc = p.height / 2 + m.hole_offset.y();
  const double a = m.hole_width / 2, b = m.hole_height / 2;
  const HoleOutline outline = hole_outline(Vec2(yc, zc), a, b, Vec2(y_lo, z_lo), Vec2(y_hi, z_hi));
  const std::vector<Vec2>& ellipse = outline.ellipse;
  const std::vector<Vec2>& boundary = outline.boundary;

  const std::string name = "manhole_plate" + std::to_string(index + 1);
  const double inside_area = p.width * p.height - kPi * a * b;
  const double front_x = m.x - m.thickness / 2, back_x = m.x + m.thickness / 2;
  const Vec3 y = Vec3::UnitY();
  const Rect front = make_rect(Vec3(front_x, 0.5 * (y_lo + y_hi), 0.5 * (z_lo + z_hi)), y,
                               -Vec3::UnitX(), 0.5 * (y_hi - y_lo), 0.5 * (z_hi - z_lo));
  const Rect back = make_rect(Vec3(back_x, front.centre.y(), front.centre.z()), y, Vec3::UnitX(),
                              front.half_u, front.half_v);
  const int front_id =
      truth.add_part(name + ".front", PartKind::kManholePlate, plane_of(front, inside_area));
  const int back_id =
      truth.add_part(name + ".back", PartKind::kManholePlate, plane_of(back, inside_area));
  const int rim_id = truth.add_part(name + ".rim", PartKind::kManholeRim);
  const auto at = [](double x, const Vec2& yz) { return Vec3(x, yz.x(), yz.y()); };
  const std::size_t n = ellipse.size();
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t k1 = (k + 1) % n;
    if ((boundary[k] - boundary[k1]).norm() < 1e-9 && (ellipse[k] - ellipse[k1]).norm() < 1e-9) {
      continue;  // a corner direction that coincides with a uniform sample
    }
    for (const auto& [x, id] : {std::pair{front_x, front_id}, std::pair{back_x, back_id}}) {
      builder.add_quad(at(x, ellipse[k]), at(x, boundary[k]), at(x, boundary[k1]),
                       at(x, ellipse[k1]), static_cast<std::uint16_t>(id));
    }
    builder.add_quad(at(front_x, ellipse[k]), at(front_x, ellipse[k1]), at(back_x, ellipse[k1]),
                     at(back_x, ellipse[k]), static_cast<std::uint16_t>(rim_id));
  }

  GtManhole manhole;
  manhole.plate_plane_id = front_id;
  manhole.centre = Vec3(m.x, yc, zc);
  manhole.normal = Vec3::UnitX();
  manhole.major_axis = b >= a ? Vec3::UnitZ() : Vec3::UnitY();
  manhole.semi_major = std::max(a, b);
  manhole.semi_minor = std::min(a, b);
  truth.manholes.push_back(manhole);
}

}  // namespace sfnn::world::internal

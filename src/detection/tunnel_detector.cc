#include "detection/tunnel_detector.h"

#include <algorithm>
#include <cmath>

#include "core/format.h"

namespace sfnn::detection {

const NameTable<TunnelStatus>& tunnel_statuses() {
  static const NameTable<TunnelStatus> kNames = {{"none", TunnelStatus::kNone},
                                                 {"found", TunnelStatus::kFound}};
  return kNames;
}

const char* to_string(TunnelStatus status) { return name_of(tunnel_statuses(), status).c_str(); }

namespace {

// Parallel, coincident planes taken as one physical wall.
struct Wall {
  Vec3 normal = Vec3::Zero();
  Vec3 point = Vec3::Zero();  // area-weighted centroid
  double area = 0.0;
  std::vector<int> planes;
};

std::vector<Wall> group_walls(const std::vector<perception::Plane>& planes,
                              const TunnelParams& params) {
  std::vector<const perception::Plane*> big;
  for (const auto& p : planes) {
    if (p.area >= params.min_wall_area) big.push_back(&p);
  }
  std::stable_sort(big.begin(), big.end(),
                   [](const auto* a, const auto* b) { return a->area > b->area; });
  std::vector<Wall> walls;
  for (const perception::Plane* p : big) {
    Wall* home = nullptr;
    for (Wall& w : walls) {
      if (perception::coplanar(w.normal, w.point, p->normal, p->point, params.wall_merge_angle_deg,
                               params.wall_merge_offset)) {
        home = &w;
        break;
      }
    }
    if (!home) {
      walls.push_back(Wall{p->normal, p->point, p->area, {p->id}});
      continue;
    }
    const double total = home->area + p->area;
    home->normal = (home->area * home->normal + p->area * p->normal).normalized();
    home->point = (home->area * home->point + p->area * p->point) / total;
    home->area = total;
    home->planes.push_back(p->id);
  }
  return walls;
}

// Two walls facing each other across the tunnel.
struct Pair {
  int a = 0;
  int b = 0;
  Vec3 direction = Vec3::Zero();  // unit, from wall a towards wall b
  double separation = 0.0;
  double angle_error = 0.0;  // rad, from exactly anti-parallel
  double area = 0.0;
};

std::string metres(double x) { return format_number(x, 3) + " m"; }

// Pairs of walls facing each other (normals anti-parallel within tolerance, each on the inner
// side of the other) at a separation within the expected bounds of width or height.
std::vector<Pair> opposite_pairs(const std::vector<Wall>& walls, const TunnelParams& params) {
  const double lo = std::min(params.width.min, params.height.min);
  const double hi = std::max(params.width.max, params.height.max);
  const double opposite_tol = deg_to_rad(params.opposite_tolerance_deg);
  std::vector<Pair> pairs;
  for (std::size_t i = 0; i < walls.size(); ++i) {
    for (std::size_t j = i + 1; j < walls.size(); ++j) {
      const Wall& a = walls[i];
      const Wall& b = walls[j];
      const double angle = std::acos(std::clamp(-a.normal.dot(b.normal), -1.0, 1.0));
      if (angle > opposite_tol) continue;
      // Inward normals: each wall lies on the inner side of the other.
      if (a.normal.dot(b.point - a.point) <= 0 || b.normal.dot(a.point - b.point) <= 0) continue;
      Pair p;
      p.a = static_cast<int>(i);
      p.b = static_cast<int>(j);
      p.direction = (a.normal - b.normal).normalized();
      p.separation = p.direction.dot(b.point - a.point);
      p.angle_error = angle;
      p.area = a.area + b.area;
      if (p.separation >= lo && p.separation <= hi) pairs.push_back(p);
    }
  }
  return pairs;
}

// The tunnel of a width pair `w` and a height pair `h`: axis, sizes, walls, centre, confidence.
TunnelDetection tunnel_of(const Pair& w, const Pair& h, double perpendicular_error,
                          const std::vector<Wall>& walls, const Vec3& view_direction,
                          const TunnelParams& params) {
  const double opposite_tol = deg_to_rad(params.opposite_tolerance_deg);
  const double perpendicular_tol = deg_to_rad(params.perpendicular_tolerance_deg);
  TunnelDetection r;
  r.status = TunnelStatus::kFound;
  r.axis = w.direction.cross(h.direction).normalized();
  if (r.axis.dot(view_direction) < 0) r.axis = -r.axis;
  r.width_axis = w.direction;
  r.height_axis = r.axis.cross(r.width_axis);
  r.width = w.separation;
  r.height = h.separation;
  const Wall* four[4] = {&walls[w.a], &walls[w.b], &walls[h.a], &walls[h.b]};
  Vec3 along = Vec3::Zero();
  double total = 0.0;
  for (int k = 0; k < 4; ++k) {
    r.wall_planes[k] = four[k]->planes;
    along += four[k]->area * four[k]->point;
    total += four[k]->area;
  }
  along /= total;
  // The centre: mid-way between each pair, level with the walls' centroid along the axis.
  Mat3 system;
  system.row(0) = w.direction.transpose();
  system.row(1) = h.direction.transpose();
  system.row(2) = r.axis.transpose();
  const Vec3 rhs(w.direction.dot(0.5 * (four[0]->point + four[1]->point)),
                 h.direction.dot(0.5 * (four[2]->point + four[3]->point)), r.axis.dot(along));
  r.centre = system.colPivHouseholderQr().solve(rhs);
  r.confidence =
      std::clamp(std::min({1.0 - w.angle_error / std::max(opposite_tol, 1e-9),
                           1.0 - h.angle_error / std::max(opposite_tol, 1e-9),
                           1.0 - perpendicular_error / std::max(perpendicular_tol, 1e-9)}),
                 0.0, 1.0);
  return r;
}

}  // namespace

TunnelDetection detect_tunnel(const std::vector<perception::Plane>& planes,
                              const Vec3& view_direction, const TunnelParams& params) {
  require_valid_params(params, "TunnelParams");
  TunnelDetection result;
  const std::vector<Wall> walls = group_walls(planes, params);
  if (walls.size() < 4) {
    result.reason = std::to_string(walls.size()) + " wall(s) of at least " +
                    metres(params.min_wall_area) + "^2, 4 needed";
    return result;
  }
  const std::vector<Pair> pairs = opposite_pairs(walls, params);
  if (pairs.size() < 2) {
    result.reason = pairs.empty() ? "no pair of opposite walls within the expected bounds"
                                  : "one pair of opposite walls only";
    return result;
  }
  // Two disjoint, perpendicular pairs; of several, the one with the most wall area.
  const double perpendicular_tol = deg_to_rad(params.perpendicular_tolerance_deg);
  const Vec3 up = Vec3::UnitZ();
  double best_area = -1.0;
  std::string rejected;
  for (std::size_t i = 0; i < pairs.size(); ++i) {
    for (std::size_t j = i + 1; j < pairs.size(); ++j) {
      const Pair* w = &pairs[i];
      const Pair* h = &pairs[j];
      if (w->a == h->a || w->a == h->b || w->b == h->a || w->b == h->b) continue;
      const double perpendicular_error =
          std::abs(std::asin(std::clamp(w->direction.dot(h->direction), -1.0, 1.0)));
      if (perpendicular_error > perpendicular_tol) {
        if (rejected.empty()) rejected = "opposite wall pairs not perpendicular";
        continue;
      }
      if (std::abs(w->direction.dot(up)) > std::abs(h->direction.dot(up))) std::swap(w, h);
      if (!params.width.contains(w->separation) || !params.height.contains(h->separation)) {
        rejected = "width " + metres(w->separation) + " or height " + metres(h->separation) +
                   " outside the expected bounds";
        continue;
      }
      const double area = w->area + h->area;
      if (area <= best_area) continue;
      best_area = area;
      result = tunnel_of(*w, *h, perpendicular_error, walls, view_direction, params);
    }
  }
  if (!result.found())
    result.reason = rejected.empty() ? "no two disjoint pairs of opposite walls" : rejected;
  return result;
}

}  // namespace sfnn::detection

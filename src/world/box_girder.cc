#include "world/box_girder.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/random.h"
#include "world/internal_girder_parts.h"

namespace sfnn::world {
namespace {

using namespace internal;

// The plates of each wall, lap-jointed along the tunnel. Each plate is rolled (tilted about the
// tunnel axis) by up to max_tilt and runs between heights, measured along the wall's normal on its
// centre line, within +-max_offset of the nominal wall; the next plate starts on top of it (inward,
// as a lap joint does) by up to max_offset / 2, so neighbours meet within a few millimetres.
std::vector<Plate> make_wall_plates(const BoxGirderParams& p) {
  const auto& w = p.walls;
  Rng rng(w.seed);
  const double max_tilt = deg_to_rad(w.max_tilt_deg);
  std::vector<Plate> plates;
  for (const Wall& wall : walls_of(p)) {
    const Vec3 u0 = Vec3::UnitX();
    double start_height = rng.uniform(-w.max_offset, w.max_offset);
    for (int k = 0; k < w.plates_per_wall; ++k) {
      const double x0 = std::max(0.0, p.length * k / w.plates_per_wall - w.lap / 2);
      const double x1 = std::min(p.length, p.length * (k + 1) / w.plates_per_wall + w.lap / 2);
      const double end_height = rng.uniform(-w.max_offset, w.max_offset);
      const double roll = rng.uniform(-max_tilt, max_tilt);
      const Vec3 start = wall.point + x0 * u0 + start_height * wall.normal;
      const Vec3 end = wall.point + x1 * u0 + end_height * wall.normal;
      const Vec3 u = (end - start).normalized();
      const Vec3 normal =
          Eigen::AngleAxisd(roll, u) * (wall.normal - wall.normal.dot(u) * u).normalized();
      Plate plate;
      plate.name = wall.name + ".plate" + std::to_string(k + 1);
      plate.rect = make_rect(0.5 * (start + end), u, normal, 0.5 * (end - start).norm(),
                             wall.across / 2 + kCornerOverlap);
      plate.visible_area = (x1 - x0) * wall.across;
      plates.push_back(plate);
      // The next plate starts where this one is at the next plate's start, raised by the lap step.
      const double next_x0 = p.length * (k + 1) / w.plates_per_wall - w.lap / 2;
      const double along = (next_x0 - x0) / (x1 - x0);
      start_height = std::min(w.max_offset, start_height + along * (end_height - start_height) +
                                                rng.uniform(0.0, w.max_offset / 2));
    }
  }
  return plates;
}

// Imperfect walls leave cracks at lap joints that rays slip through; a backing plate behind each
// wall (the girder's outer skin, or a splice plate) gives such rays a surface, as in a real girder.
void add_backing(const BoxGirderParams& p, MeshBuilder& builder, GroundTruth& truth) {
  const auto& w = p.walls;
  if (w.plates_per_wall == 1 && w.max_tilt_deg == 0.0 && w.max_offset == 0.0) return;
  for (const Wall& wall : walls_of(p)) {
    const double half_across = wall.across / 2 + kCornerOverlap;
    const double gap = w.max_offset + half_across * std::sin(deg_to_rad(w.max_tilt_deg)) + 0.01;
    const Rect backing = make_rect(wall.point + 0.5 * p.length * Vec3::UnitX() - gap * wall.normal,
                                   Vec3::UnitX(), wall.normal, 0.5 * p.length, half_across);
    const int id = truth.add_part(wall.name + ".backing", PartKind::kOther,
                                  plane_of(backing, p.length * wall.across));
    add_rect(builder, backing, static_cast<std::uint16_t>(id), 0.0, {});
  }
}

void add_rust(const BoxGirderParams::Rust& rust, std::vector<Plate>& plates) {
  Rng rng(rust.seed);
  for (int k = 0; k < rust.patches; ++k) {
    Plate& plate = plates[rng.uniform_index(plates.size())];
    const double inside_v = plate.rect.half_v - kCornerOverlap;
    RustPatch patch;
    patch.centre =
        Vec2(rng.uniform(-plate.rect.half_u, plate.rect.half_u), rng.uniform(-inside_v, inside_v));
    patch.radius = rng.uniform(rust.min_radius, rust.max_radius);
    plate.rust.push_back(patch);
  }
}

void add_l_beams(const BoxGirderParams& p, MeshBuilder& builder, GroundTruth& truth) {
  const auto& beam = *p.l_beams;
  const auto walls = walls_of(p);
  const double t = beam.thickness, leg = beam.leg, half_length = p.length / 2;
  for (std::size_t i = 0; i < walls.size(); ++i) {
    const Wall& a = walls[i];
    const Wall& b = walls[(i + 1) % walls.size()];
    // The inside corner where walls a and b meet, in the cross-section at mid-length.
    Mat3 system;
    system.row(0) = a.normal.transpose();
    system.row(1) = b.normal.transpose();
    system.row(2) = Vec3::UnitX().transpose();
    const Vec3 rhs(a.normal.dot(a.point), b.normal.dot(b.point), half_length);
    const Vec3 c = system.colPivHouseholderQr().solve(rhs);
    const std::string name = "l_beam." + a.name + "-" + b.name;
    const Vec3 x = Vec3::UnitX();
    struct Leg {
      const Wall& on;     // the wall the leg lies against
      const Wall& other;  // the wall it runs away from
      const char* tag;
    };
    for (const Leg& l : {Leg{a, b, "a"}, Leg{b, a, "b"}}) {
      // Top face: a distance t inside the wall, from the other leg (s = t) to the tip (s = leg).
      const Rect top = make_rect(c + l.on.normal * t + l.other.normal * (0.5 * (t + leg)), x,
                                 l.on.normal, half_length, 0.5 * (leg - t));
      const int top_id = truth.add_part(name + "." + l.tag + ".face", PartKind::kLBeam,
                                        plane_of(top, p.length * (leg - t)));
      add_rect(builder, top, static_cast<std::uint16_t>(top_id), 0.0, {});
      // Edge face at the tip, facing along the other wall's normal.
      const Rect edge = make_rect(c + l.other.normal * leg + l.on.normal * (0.5 * t), x,
                                  l.other.normal, half_length, 0.5 * t);
      const int edge_id = truth.add_part(name + "." + l.tag + ".edge", PartKind::kLBeam,
                                         plane_of(edge, p.length * t));
      add_rect(builder, edge, static_cast<std::uint16_t>(edge_id), 0.0, {});
      if (p.rivets && p.rivets->l_beam_pitch > 0) {
        const auto& rv = *p.rivets;
        const int rivets_id = truth.add_part(name + "." + l.tag + ".rivets", PartKind::kRivets);
        for (double s = rv.l_beam_pitch / 2; s < p.length; s += rv.l_beam_pitch) {
          const Vec3 base = top.at(s - half_length, 0.0);
          add_rivet(builder, base, l.on.normal, x, rv.radius, rv.head_height,
                    static_cast<std::uint16_t>(rivets_id));
        }
      }
    }
  }
}

void add_joint_rivets(const BoxGirderParams& p, const std::vector<Plate>& plates,
                      MeshBuilder& builder, GroundTruth& truth) {
  const auto& rv = *p.rivets;
  const int per_wall = p.walls.plates_per_wall;
  const auto walls = walls_of(p);
  const double margin = std::max(rv.pitch / 2, p.l_beams ? p.l_beams->leg + 0.02 : 0.02);
  for (std::size_t w = 0; w < walls.size(); ++w) {
    const Wall& wall = walls[w];
    const Vec3 across = wall.normal.cross(Vec3::UnitX());
    const double span = wall.across - 2 * margin;
    if (span <= 0) continue;
    const int count = static_cast<int>(std::floor(span / rv.pitch)) + 1;
    const double first = -0.5 * (count - 1) * rv.pitch;
    for (int j = 0; j + 1 < per_wall; ++j) {
      const double joint_x = p.length * (j + 1) / per_wall;
      const int id = truth.add_part(wall.name + ".joint" + std::to_string(j + 1) + ".rivets",
                                    PartKind::kRivets);
      // One row on each plate of the lap joint.
      for (int side = 0; side < 2; ++side) {
        const Plate& plate = plates[w * per_wall + j + side];
        const double row_x = joint_x + (side == 0 ? -1.0 : 1.0) * p.walls.lap / 4;
        for (int k = 0; k < count; ++k) {
          const Vec3 nominal = wall.point + row_x * Vec3::UnitX() + (first + k * rv.pitch) * across;
          const Vec3 base = plate.rect.project_along(nominal, wall.normal);
          add_rivet(builder, base, plate.rect.normal, plate.rect.u, rv.radius, rv.head_height,
                    static_cast<std::uint16_t>(id));
        }
      }
    }
  }
}

}  // namespace

GeneratedScene generate_box_girder(const BoxGirderParams& p) {
  GeneratedScene scene;
  MeshBuilder builder(scene.mesh);
  GroundTruth& truth = scene.truth;

  std::vector<Plate> plates = make_wall_plates(p);
  if (p.rust) add_rust(*p.rust, plates);
  const double cell = p.rust ? p.rust->cell : 0.0;
  for (const Plate& plate : plates) {
    const int id =
        truth.add_part(plate.name, PartKind::kWallPlate, plane_of(plate.rect, plate.visible_area));
    add_rect(builder, plate.rect, static_cast<std::uint16_t>(id), cell, plate.rust);
  }
  add_backing(p, builder, truth);
  if (p.l_beams) add_l_beams(p, builder, truth);
  if (p.rivets) add_joint_rivets(p, plates, builder, truth);
  for (std::size_t i = 0; i < p.manhole_plates.size(); ++i) {
    add_manhole_plate(p, p.manhole_plates[i], static_cast<int>(i), builder, truth);
  }

  GtTunnel tunnel;
  tunnel.axis = Vec3::UnitX();
  tunnel.centre = Vec3(p.length / 2, 0, p.height / 2);
  tunnel.width_axis = Vec3::UnitY();
  tunnel.width = p.width;
  tunnel.height = p.height;
  tunnel.length = p.length;
  truth.tunnel = tunnel;
  return scene;
}

}  // namespace sfnn::world

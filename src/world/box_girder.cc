#include "world/box_girder.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "core/random.h"
#include "core/yaml_writer.h"

namespace sfnn::world {
namespace {

// Wall plates reach this far past the inside corners so that tilted plates still close the box.
constexpr double kCornerOverlap = 0.05;
// Rivet heads start this far below the plate surface so no crack shows between head and plate.
constexpr double kRivetSink = 0.002;
// Segments of the polygon that approximates a manhole's ellipse (0.3 mm chord error at r = 0.35 m).
constexpr int kEllipseSegments = 96;

struct Wall {
  std::string name;
  Vec3 normal;    // inward, towards the tunnel's inside
  Vec3 point;     // on the wall at x = 0, mid-way across
  double across;  // inside extent across the tunnel (width or height)
};

std::vector<Wall> walls_of(const BoxGirderParams& p) {
  const double w = p.width, h = p.height;
  return {
      {"floor", Vec3(0, 0, 1), Vec3(0, 0, 0), w},
      {"left_wall", Vec3(0, -1, 0), Vec3(0, w / 2, h / 2), h},
      {"roof", Vec3(0, 0, -1), Vec3(0, 0, h), w},
      {"right_wall", Vec3(0, 1, 0), Vec3(0, -w / 2, h / 2), h},
  };
}

// One rectangular plate: centre, in-plane unit axes u and v = normal x u, half sizes.
struct Rect {
  Vec3 centre;
  Vec3 u;
  Vec3 v;
  Vec3 normal;
  double half_u;
  double half_v;

  Vec3 at(double su, double sv) const { return centre + su * u + sv * v; }
  // The point of this plate's plane reached from `p` along `direction`.
  Vec3 project_along(const Vec3& p, const Vec3& direction) const {
    const double t = normal.dot(centre - p) / normal.dot(direction);
    return p + t * direction;
  }
};

struct RustPatch {
  Vec2 centre;  // in the plate's (u, v) coordinates
  double radius;
};

struct Plate {
  std::string name;
  Rect rect;
  double visible_area;
  std::vector<RustPatch> rust;
};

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

// Meshes a rectangle as a grid of cells no larger than `cell` (one quad when cell <= 0), each
// cell rusty when its centre lies in a patch.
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

// A rivet head: an octagonal prism of `radius` standing `height` above `base` along `normal`.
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

// ---------------------------------------------------------------------------------------------

// Limits on generated detail (README "Limits"): each rivet is about 40 triangles, so 10^6 rivets
// is 4 * 10^7 triangles, as large a mesh as Embree and the audit handle in a few GB.
constexpr double kMaxRivets = 1e6;
constexpr double kMaxRustCells = 2e7;  // two triangles each

BoxGirderParams::Walls read_walls(const ConfigNode& node) {
  BoxGirderParams::Walls walls;
  const MapReader w(node);
  walls.plates_per_wall =
      w.int_value_or("plates_per_wall", NumberRule::between(1, 100, "plates"), 1);
  walls.max_tilt_deg = w.number_or("max_tilt_deg", NumberRule::between(0, 5, "degrees"), 0);
  walls.max_offset = w.number_or("max_offset", NumberRule::between(0, 0.05, "metres"), 0);
  walls.lap = w.number_or("lap", NumberRule::between(0, 0.5, "metres"), 0.03);
  walls.seed = static_cast<std::uint64_t>(
      w.integer_or("seed", NumberRule::non_negative_integer("a seed"), 1));
  w.finish();
  return walls;
}

BoxGirderParams::LBeams read_l_beams(const ConfigNode& node, const BoxGirderParams& p) {
  const MapReader b(node);
  BoxGirderParams::LBeams l;
  l.leg = b.number("leg", NumberRule::positive("metres"));
  l.thickness = b.number("thickness", NumberRule::positive("metres"));
  if (l.thickness >= l.leg) b.get("thickness").fail_expected("a thickness smaller than 'leg'");
  if (l.leg >= 0.5 * std::min(p.width, p.height)) {
    b.get("leg").fail_expected("a leg shorter than half the tunnel's width and height");
  }
  b.finish();
  return l;
}

BoxGirderParams::Rivets read_rivets(const ConfigNode& node, const BoxGirderParams& p) {
  const MapReader r(node);
  BoxGirderParams::Rivets rv;
  rv.pitch = r.number("pitch", NumberRule::positive("metres"));
  rv.radius = r.number("radius", NumberRule::positive("metres"));
  rv.head_height = r.number("head_height", NumberRule::positive("metres"));
  rv.l_beam_pitch = r.number_or("l_beam_pitch", NumberRule::non_negative("metres"), 0.0);
  if (2 * rv.radius >= rv.pitch) r.get("radius").fail_expected("a radius below half the pitch");
  // Counted before generation (a 1e-6 m pitch asked for 10^13 rivets), as the generator lays
  // them: a row across every wall on each side of every lap joint, and one along each L-beam.
  const double joint_rivets =
      2.0 * (p.walls.plates_per_wall - 1) * (2 * (p.width + p.height) / rv.pitch + 4);
  const double beam_rivets = rv.l_beam_pitch > 0 ? 4 * p.length / rv.l_beam_pitch : 0.0;
  if (joint_rivets + beam_rivets > kMaxRivets) {
    r.get(beam_rivets > joint_rivets ? "l_beam_pitch" : "pitch")
        .fail("expected at most " + format_number(kMaxRivets, 3) + " rivets; these " +
              "pitches give " + format_number(joint_rivets + beam_rivets, 3));
  }
  if (rv.l_beam_pitch > 0 && 2 * rv.radius >= rv.l_beam_pitch) {
    r.get("l_beam_pitch").fail_expected("a pitch above the rivet diameter");
  }
  r.finish();
  return rv;
}

BoxGirderParams::Rust read_rust(const ConfigNode& node, const BoxGirderParams& p) {
  const MapReader r(node);
  BoxGirderParams::Rust rs;
  rs.patches = r.int_value("patches", NumberRule::between(0, 10000, "patches"));
  rs.min_radius = r.number("min_radius", NumberRule::positive("metres"));
  rs.max_radius = r.number("max_radius", NumberRule::positive("metres"));
  if (rs.max_radius < rs.min_radius) {
    r.get("max_radius").fail_expected("a radius >= 'min_radius'");
  }
  rs.cell = r.number_or("cell", NumberRule::between(0.005, 1.0, "metres"), 0.05);
  const double rust_cells = 2 * (p.width + p.height) * p.length / (rs.cell * rs.cell);
  if (rust_cells > kMaxRustCells) {
    r.get("cell").fail_expected(
        "a cell of at least " +
        format_number(std::sqrt(2 * (p.width + p.height) * p.length / kMaxRustCells), 3) +
        " m (at most " + format_number(kMaxRustCells, 3) + " rust cells over these walls)");
  }
  rs.seed = static_cast<std::uint64_t>(
      r.integer_or("seed", NumberRule::non_negative_integer("a seed"), 1));
  r.finish();
  return rs;
}

BoxGirderParams::ManholePlate read_manhole_plate(const ConfigNode& node, const BoxGirderParams& p) {
  const MapReader m(node);
  BoxGirderParams::ManholePlate mp;
  mp.x = m.number("x", NumberRule::between(0.0, p.length, "metres along the tunnel"));
  mp.thickness = m.number_or("thickness", NumberRule::between(0.001, 0.2, "metres"), 0.012);
  mp.hole_width = m.number("hole_width", NumberRule::positive("metres"));
  mp.hole_height = m.number("hole_height", NumberRule::positive("metres"));
  const auto offset = m.find("hole_offset");
  if (offset) {
    const auto v = read_numbers(*offset, NumberRule::any("metres"), 2);
    mp.hole_offset = Vec2(v[0], v[1]);
  }
  // The hole must leave a rim of plate all round it.
  constexpr double kRim = 0.05;
  if (std::abs(mp.hole_offset.x()) + mp.hole_width / 2 > p.width / 2 - kRim ||
      std::abs(mp.hole_offset.y()) + mp.hole_height / 2 > p.height / 2 - kRim) {
    (offset ? *offset : m.get("hole_width"))
        .fail("expected a hole that leaves at least 0.05 m of plate on every side inside a " +
              format_double(p.width) + " m x " + format_double(p.height) + " m tunnel");
  }
  if (mp.x - mp.thickness / 2 <= 0.0 || mp.x + mp.thickness / 2 >= p.length) {
    m.get("x").fail_expected("a position inside the tunnel's length");
  }
  m.finish();
  return mp;
}

BoxGirderParams read_box_girder_params(const ConfigNode& node) {
  const MapReader map(node);
  BoxGirderParams p;
  {
    const MapReader t(map.get("tunnel", "a map with width, height and length"));
    p.width = t.number("width", NumberRule::between(0.3, 20.0, "metres"));
    p.height = t.number("height", NumberRule::between(0.3, 20.0, "metres"));
    p.length = t.number("length", NumberRule::between(0.5, 500.0, "metres"));
    t.finish();
  }
  // In this order: each section's checks may use the sizes read before it.
  if (const auto walls = map.find("walls")) p.walls = read_walls(*walls);
  if (const auto beams = map.find("l_beams")) p.l_beams = read_l_beams(*beams, p);
  if (const auto rivets = map.find("rivets")) p.rivets = read_rivets(*rivets, p);
  if (const auto rust = map.find("rust")) p.rust = read_rust(*rust, p);
  if (const auto plates = map.find("manhole_plates")) {
    for (const ConfigNode& plate : plates->elements()) {
      p.manhole_plates.push_back(read_manhole_plate(plate, p));
    }
  }
  map.finish();
  return p;
}

}  // namespace sfnn::world

// A scene file's `box_girder:` section, read strictly with the limits on generated detail.

#include <cmath>
#include <string>

#include "core/format.h"
#include "world/box_girder.h"

namespace sfnn::world {
namespace {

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
  // The hole must leave a rim of plate all round it; the key blamed is the size that cannot,
  // else the offset that moves it too far.
  constexpr double kRim = 0.05;
  const bool wide = mp.hole_width / 2 > p.width / 2 - kRim;
  const bool tall = mp.hole_height / 2 > p.height / 2 - kRim;
  if (wide || tall || std::abs(mp.hole_offset.x()) + mp.hole_width / 2 > p.width / 2 - kRim ||
      std::abs(mp.hole_offset.y()) + mp.hole_height / 2 > p.height / 2 - kRim) {
    (wide   ? m.get("hole_width")
     : tall ? m.get("hole_height")
            : *offset)
        .fail("expected a hole that leaves at least 0.05 m of plate on every side inside a " +
              format_double(p.width) + " m x " + format_double(p.height) + " m tunnel");
  }
  if (mp.x - mp.thickness / 2 <= 0.0 || mp.x + mp.thickness / 2 >= p.length) {
    m.get("x").fail_expected("a position inside the tunnel's length");
  }
  m.finish();
  return mp;
}

}  // namespace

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
#include "world/scene_family.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>

#include "core/error.h"
#include "core/format.h"
#include "core/plain_name.h"
#include "core/random.h"
#include "core/yaml_writer.h"

namespace sfnn::world {
namespace {

// A number (a fixed value) or [lo, hi] with lo <= hi, each obeying `rule`; absent: `fallback`.
Range read_range(const MapReader& map, const std::string& key, const NumberRule& rule,
                 Range fallback) {
  const auto node = map.find(key);
  if (!node) return fallback;
  if (node->kind() == ConfigNode::Kind::kScalar) {
    const double v = node->to_number(rule);
    return {v, v};
  }
  if (node->kind() != ConfigNode::Kind::kSequence) {
    node->fail_expected("a number or a range [min, max] of " + rule.expected);
  }
  const std::vector<double> v = read_numbers(*node, rule, 2);
  if (v[1] < v[0]) node->fail_expected("[min, max] with min <= max");
  return {v[0], v[1]};
}

Range required_range(const MapReader& map, const std::string& key, const NumberRule& rule) {
  map.get(key, "a number or a range [min, max] of " + rule.expected);
  return read_range(map, key, rule, {});
}

void read_tunnel_and_walls(const MapReader& f, SceneFamily& s) {
  const MapReader t(f.get("tunnel", "a map with width, height and length"));
  const NumberRule metres = NumberRule::between(0.3, 20.0, "metres");
  s.width = required_range(t, "width", metres);
  s.height = required_range(t, "height", metres);
  s.length = required_range(t, "length", NumberRule::between(0.5, 500.0, "metres"));
  t.finish();
  if (const auto node = f.find("walls")) {
    const MapReader w(*node);
    s.plates_per_wall = read_range(w, "plates_per_wall",
                                   NumberRule::whole_between(1, 100, "plates"), s.plates_per_wall);
    s.max_tilt_deg =
        read_range(w, "max_tilt_deg", NumberRule::between(0, 5, "degrees"), s.max_tilt_deg);
    s.max_offset =
        read_range(w, "max_offset", NumberRule::between(0, 0.05, "metres"), s.max_offset);
    s.lap = read_range(w, "lap", NumberRule::between(0, 0.5, "metres"), s.lap);
    w.finish();
  }
}

void read_details(const MapReader& f, SceneFamily& s) {
  const NumberRule metres = NumberRule::positive("metres");
  if (const auto node = f.find("l_beams")) {
    const MapReader b(*node);
    s.l_beam_leg = read_range(b, "leg", metres, s.l_beam_leg);
    s.l_beam_thickness = read_range(b, "thickness", metres, s.l_beam_thickness);
    b.finish();
  }
  if (const auto node = f.find("rivets")) {
    s.rivets = true;
    const MapReader r(*node);
    s.rivet_pitch = read_range(r, "pitch", metres, s.rivet_pitch);
    s.rivet_radius = read_range(r, "radius", metres, s.rivet_radius);
    s.rivet_head_height = read_range(r, "head_height", metres, s.rivet_head_height);
    s.l_beam_pitch =
        read_range(r, "l_beam_pitch", NumberRule::non_negative("metres"), s.l_beam_pitch);
    r.finish();
  }
  if (const auto node = f.find("rust")) {
    s.rust = true;
    const MapReader r(*node);
    s.rust_patches =
        read_range(r, "patches", NumberRule::whole_between(0, 10000, "patches"), s.rust_patches);
    s.rust_min_radius = read_range(r, "min_radius", metres, s.rust_min_radius);
    s.rust_max_radius = read_range(r, "max_radius", metres, s.rust_max_radius);
    s.rust_cell = r.number_or("cell", NumberRule::between(0.005, 1.0, "metres"), s.rust_cell);
    r.finish();
  }
}

void read_plates(const ConfigNode& node, SceneFamily& s) {
  const NumberRule metres = NumberRule::positive("metres");
  const MapReader m(node);
  s.plates = read_range(m, "count", NumberRule::whole_between(1, 20, "plates"), {1, 1});
  s.first_plate_x = required_range(m, "first_x", metres);
  s.plate_spacing = read_range(m, "spacing", metres, s.plate_spacing);
  s.plate_thickness =
      read_range(m, "thickness", NumberRule::between(0.001, 0.2, "metres"), s.plate_thickness);
  s.hole_width = required_range(m, "hole_width", metres);
  s.hole_height = required_range(m, "hole_height", metres);
  if (const auto offset = m.find("hole_offset")) {
    const MapReader o(*offset);
    s.hole_offset_y = read_range(o, "y", NumberRule::any("metres"), s.hole_offset_y);
    s.hole_offset_z = read_range(o, "z", NumberRule::any("metres"), s.hole_offset_z);
    o.finish();
  }
  m.finish();
}

void read_plates_and_base(const MapReader& f, SceneFamily& s) {
  const NumberRule metres = NumberRule::positive("metres");
  const auto plates = f.find("manhole_plates");
  if (plates) read_plates(*plates, s);
  const ConfigNode base = f.get("base", "a map with before_first_plate or from_open_start");
  const MapReader b(base);
  const bool before = b.has("before_first_plate"), from_start = b.has("from_open_start");
  if (before == from_start) {
    base.fail_expected("exactly one of 'before_first_plate' and 'from_open_start'");
  }
  if (before && !plates) {
    b.get("before_first_plate")
        .fail("a family without 'manhole_plates' has no first plate: give 'from_open_start'");
  }
  s.base_rule =
      before ? SceneFamily::BaseRule::kBeforeFirstPlate : SceneFamily::BaseRule::kFromOpenStart;
  s.base_distance = required_range(b, before ? "before_first_plate" : "from_open_start",
                                   NumberRule::non_negative("metres"));
  b.finish();
  if (const auto folded = f.find("folded_robot")) {
    const MapReader r(*folded);
    s.folded_width = r.number_or("width", metres, s.folded_width);
    s.folded_height = r.number_or("height", metres, s.folded_height);
    r.finish();
  }
}

}  // namespace

SceneFamily read_scene_family(const ConfigNode& root) {
  const ConfigNode node = read_section(root, "family");
  const MapReader f(node);
  SceneFamily s;
  s.source = root.file();
  s.name = plain_name(f, "name");  // a map label by default
  s.description = f.string_or("description", "");
  s.seed = static_cast<std::uint64_t>(
      f.integer_or("seed", NumberRule::non_negative_integer("a seed"), 1));
  read_tunnel_and_walls(f, s);
  read_details(f, s);
  read_plates_and_base(f, s);
  f.finish();
  // Ranges no draw could keep a rule in: refused now, at their keys.
  if (s.width.hi < s.folded_width || s.height.hi < s.folded_height) {
    node.fail("no tunnel of this family holds the robot folded (" + format_double(s.folded_width) +
              " m wide, " + format_double(s.folded_height) + " m tall): widen 'tunnel'");
  }
  const bool has_plates = s.plates.hi > 0;
  if (has_plates &&
      (s.hole_width.lo + 0.1 >= s.width.hi || s.hole_height.lo + 0.1 >= s.height.hi)) {
    node.fail(
        "no hole of this family leaves 0.05 m of plate round it in any of its tunnels: "
        "narrow 'manhole_plates.hole_width' or 'hole_height', or widen 'tunnel'");
  }
  if (has_plates && s.first_plate_x.lo >= s.length.hi) {
    node.fail("'manhole_plates.first_x' lies beyond every tunnel of this family");
  }
  if (s.base_rule == SceneFamily::BaseRule::kFromOpenStart &&
      s.base_distance.lo + 0.3 > s.length.hi) {
    node.fail("'base.from_open_start' lies beyond every tunnel of this family");
  }
  return s;
}

SceneFamily load_scene_family(const std::string& path) {
  require_readable_file(path, "scene family");
  return read_scene_family(ConfigNode::parse_file(path));
}

namespace {

// The girder a draw makes, before it is written out as a scene file.
struct Draw {
  double width = 0, height = 0, length = 0;
  int plates_per_wall = 1;
  double tilt = 0, offset = 0, lap = 0, leg = 0, leg_thickness = 0;
  double pitch = 0, radius = 0, head = 0, beam_pitch = 0;
  int rust_patches = 0;
  double rust_min = 0, rust_max = 0;
  struct Plate {
    double x = 0, thickness = 0, hole_width = 0, hole_height = 0, hole_y = 0, hole_z = 0;
  };
  std::vector<Plate> plates;
  double base_x = 0;
  std::uint64_t wall_seed = 0, rust_seed = 0;
};

// Drawn to 0.1 mm (and 0.0001 degree): finer than any tolerance of rolled plate, and a scene file
// a person can read. Rounding stays inside [lo, hi] when the range's ends are given to 0.1 mm.
double draw(Rng& rng, const Range& r) {
  if (r.lo == r.hi) return r.lo;
  const double v = std::round(rng.uniform(r.lo, r.hi) * 1e4) / 1e4;
  return std::clamp(v, r.lo, r.hi);
}
int draw_int(Rng& rng, const Range& r) {
  const auto lo = static_cast<std::int64_t>(std::llround(r.lo));
  const auto hi = static_cast<std::int64_t>(std::llround(r.hi));
  return static_cast<int>(
      lo + static_cast<std::int64_t>(rng.uniform_index(static_cast<std::uint64_t>(hi - lo + 1))));
}

// Draws `part` until `holds`, recording each redraw under `rule`; refuses past kMaxRedraws.
void draw_until(const SceneFamily& f, int index, const std::string& rule,
                std::vector<std::string>& redrawn, const std::function<void()>& part,
                const std::function<bool()>& holds) {
  part();
  for (int redraws = 0; !holds(); ++redraws) {
    if (redraws == kMaxRedraws) {
      throw DataError(f.source + ": family '" + f.name + "', scene " + std::to_string(index) +
                      ": " + std::to_string(kMaxRedraws) + " redraws in a row break the rule '" +
                      rule + "': its ranges leave too little room for it");
    }
    redrawn.push_back(rule);
    part();
  }
}

Draw draw_girder(const SceneFamily& f, int index, Rng& rng, std::vector<std::string>& redrawn) {
  Draw d;
  draw_until(
      f, index, "the robot folded fits the cross-section", redrawn,
      [&] { d.width = draw(rng, f.width), d.height = draw(rng, f.height); },
      [&] { return d.width >= f.folded_width && d.height >= f.folded_height; });
  d.length = draw(rng, f.length);
  d.plates_per_wall = draw_int(rng, f.plates_per_wall);
  d.tilt = draw(rng, f.max_tilt_deg), d.offset = draw(rng, f.max_offset), d.lap = draw(rng, f.lap);
  d.leg = draw(rng, f.l_beam_leg), d.leg_thickness = draw(rng, f.l_beam_thickness);
  d.pitch = draw(rng, f.rivet_pitch), d.radius = draw(rng, f.rivet_radius);
  d.head = draw(rng, f.rivet_head_height), d.beam_pitch = draw(rng, f.l_beam_pitch);
  d.rust_patches = draw_int(rng, f.rust_patches);
  d.rust_min = draw(rng, f.rust_min_radius);
  d.rust_max = std::max(d.rust_min, draw(rng, f.rust_max_radius));
  // Seeds a scene file holds exactly (integers a double keeps).
  d.wall_seed = rng.uniform_index(1000000000), d.rust_seed = rng.uniform_index(1000000000);
  if (f.plates.hi > 0) {
    draw_until(
        f, index, "each plate lies inside the tunnel", redrawn,
        [&] {
          d.plates.assign(static_cast<std::size_t>(draw_int(rng, f.plates)), {});
          double x = draw(rng, f.first_plate_x);
          for (Draw::Plate& p : d.plates) {
            p.x = x;
            p.thickness = draw(rng, f.plate_thickness);
            x += draw(rng, f.plate_spacing);
          }
        },
        [&] { return d.plates.back().x + d.plates.back().thickness / 2 + 0.1 < d.length; });
  }
  for (Draw::Plate& p : d.plates) {
    draw_until(
        f, index, "each hole leaves 0.05 m of plate round it", redrawn,
        [&] {
          p.hole_width = draw(rng, f.hole_width), p.hole_height = draw(rng, f.hole_height);
          p.hole_y = draw(rng, f.hole_offset_y), p.hole_z = draw(rng, f.hole_offset_z);
        },
        [&] {
          return std::abs(p.hole_y) + p.hole_width / 2 <= d.width / 2 - 0.05 &&
                 std::abs(p.hole_z) + p.hole_height / 2 <= d.height / 2 - 0.05;
        });
  }
  // The footpad is 0.28 m across: clear of the plate's face and of the open start by 0.3 m.
  if (f.base_rule == SceneFamily::BaseRule::kBeforeFirstPlate) {
    const Draw::Plate& first = d.plates.front();
    draw_until(
        f, index, "the base stands on the floor, clear of every plate by 0.3 m", redrawn,
        [&] { d.base_x = first.x - draw(rng, f.base_distance); },
        [&] { return d.base_x >= 0.3 && first.x - first.thickness / 2 - d.base_x >= 0.3; });
  } else {
    draw_until(
        f, index, "the base stands on the floor, 0.3 m inside the tunnel's ends", redrawn,
        [&] { d.base_x = draw(rng, f.base_distance); },
        [&] {
          const bool clear = std::all_of(d.plates.begin(), d.plates.end(), [&](const auto& p) {
            return std::abs(p.x - d.base_x) - p.thickness / 2 >= 0.3;
          });
          return clear && d.base_x >= 0.3 && d.base_x <= d.length - 0.3;
        });
  }
  return d;
}

}  // namespace

std::string scene_name(const SceneFamily& family, int index) {
  char digits[16];
  std::snprintf(digits, sizeof digits, "%03d", index);
  return family.name + "_" + digits;
}

namespace {

std::string scene_yaml(const SceneFamily& f, int index, const Draw& d) {
  const std::string name = scene_name(f, index);
  YamlWriter out;
  out.comment("Scene " + std::to_string(index) + " of the family '" + f.name + "' (" + f.source +
              ", seed " + std::to_string(f.seed) + ")");
  out.begin_map().key("scene").begin_map();
  out.key("name").value(name);
  out.key("description").value("drawn from the family " + f.name);
  const double eye_z = std::min(0.75, 0.5 * d.height);
  out.key("default_view").begin_map();
  // Looking down the tunnel from the base, at the first plate or the far end.
  const double target_x = d.plates.empty() ? d.length : d.plates[0].x;
  out.key("eye").numbers({d.base_x, 0.0, eye_z}).key("target").numbers({target_x, 0.0, eye_z});
  out.end_map();
  const bool before_plate = f.base_rule == SceneFamily::BaseRule::kBeforeFirstPlate;
  out.key("bases").begin_list().begin_map().key("name").value(
      std::string(before_plate ? "floor_before_manhole" : "floor_on_centre_line"));
  out.key("point").numbers({d.base_x, 0.0, 0.0}).key("normal").numbers({0.0, 0.0, 1.0});
  out.key("heading_deg").value(0.0).end_map().end_list();
  out.key("box_girder").begin_map();
  out.key("tunnel").begin_map().key("width").value(d.width).key("height").value(d.height);
  out.key("length").value(d.length).end_map();
  out.key("walls").begin_map().key("plates_per_wall").value(d.plates_per_wall);
  out.key("max_tilt_deg").value(d.tilt).key("max_offset").value(d.offset).key("lap").value(d.lap);
  out.key("seed").value(static_cast<std::int64_t>(d.wall_seed)).end_map();
  out.key("l_beams").begin_map().key("leg").value(d.leg).key("thickness").value(d.leg_thickness);
  out.end_map();
  if (f.rivets) {
    out.key("rivets").begin_map().key("pitch").value(d.pitch).key("radius").value(d.radius);
    out.key("head_height").value(d.head).key("l_beam_pitch").value(d.beam_pitch).end_map();
  }
  if (f.rust) {
    out.key("rust").begin_map().key("patches").value(d.rust_patches);
    out.key("min_radius").value(d.rust_min).key("max_radius").value(d.rust_max);
    out.key("cell").value(f.rust_cell).key("seed").value(static_cast<std::int64_t>(d.rust_seed));
    out.end_map();
  }
  if (!d.plates.empty()) {
    out.key("manhole_plates").begin_list();
    for (const Draw::Plate& p : d.plates) {
      out.begin_map().key("x").value(p.x).key("thickness").value(p.thickness);
      out.key("hole_width").value(p.hole_width).key("hole_height").value(p.hole_height);
      out.key("hole_offset").numbers({p.hole_y, p.hole_z}).end_map();
    }
    out.end_list();
  }
  out.end_map();
  out.end_map().end_map();
  return out.str();
}

}  // namespace

DrawnScene draw_scene(const SceneFamily& family, int index) {
  if (index < 0) throw UsageError("scene index " + std::to_string(index) + ": expected 0 or more");
  Rng rng(derive_seed(family.seed, static_cast<std::uint64_t>(index)));
  DrawnScene drawn;
  const Draw d = draw_girder(family, index, rng, drawn.redrawn);
  drawn.yaml = scene_yaml(family, index, d);
  // The scene reader checks the draw as it checks any scene file (rivet counts, the L-beams'
  // size against the tunnel, and the rest); a draw it refuses is refused with its message.
  const std::string where = family.source + "#scene_" + std::to_string(index);
  drawn.scene = read_scene(ConfigNode::parse_string(drawn.yaml, where));
  drawn.scene.source = where;
  return drawn;
}

}  // namespace sfnn::world

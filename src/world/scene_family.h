#pragma once

// A family of box girders (`family:` files, families/*.yaml): every parameter of a girder a fixed
// value or a range, and a rule for the base. Scene i of a family is drawn from its own random
// stream (the family's seed, i), so it is the same scene on any machine and in any order. A draw
// that breaks a physical rule is redrawn by that rule's own redraw (stated with the rule below),
// and a family whose ranges keep breaking it is refused with the rule; nothing is clipped
// silently.

#include <cstdint>
#include <string>
#include <vector>

#include "core/config.h"
#include "world/scene.h"

namespace sfnn::world {

// [lo, hi], drawn uniformly; lo == hi for a fixed value.
struct Range {
  double lo = 0.0;
  double hi = 0.0;
};

struct SceneFamily {
  std::string name;
  std::string source;  // the family file
  std::string description;
  std::uint64_t seed = 1;
  Range width, height, length;  // inside, m
  Range plates_per_wall{1, 1}, max_tilt_deg, max_offset, lap{0.03, 0.03};
  Range l_beam_leg{0.10, 0.10}, l_beam_thickness{0.01, 0.01};
  bool rivets = false;  // a family without `rivets:` draws girders without rivets
  Range rivet_pitch{0.08, 0.08}, rivet_radius{0.008, 0.008}, rivet_head_height{0.007, 0.007};
  Range l_beam_pitch;  // 0: no rivets along the L-beams
  bool rust = false;   // and without `rust:`, girders without rust
  Range rust_patches, rust_min_radius{0.08, 0.08}, rust_max_radius{0.3, 0.3};
  double rust_cell = 0.05;
  // The manhole plates: how many, the first's distance from the open start, the spacing of the
  // rest, their thickness, and each one's hole (its size, and its centre's offset from the
  // tunnel's centre line across and up). A family without `manhole_plates:` has none: a plain
  // tunnel, as the paper's map (a).
  Range plates{0, 0}, first_plate_x, plate_spacing{3, 3}, plate_thickness{0.012, 0.012};
  Range hole_width, hole_height, hole_offset_y, hole_offset_z;
  // The base, on the floor's centre line facing down the tunnel: this far before the first plate
  // (`before_first_plate`, the base site floor_before_manhole), or this far from the open start
  // (`from_open_start`, the base site floor_on_centre_line); a family gives one of the two.
  enum class BaseRule { kBeforeFirstPlate, kFromOpenStart };
  BaseRule base_rule = BaseRule::kBeforeFirstPlate;
  Range base_distance;
  // The robot at its default pose, facing down the tunnel, must fit the cross-section:
  // robots/climber.yaml's stands 0.9 m tall (the top of shank_b's ellipsoid) and 0.28 m across
  // (its footpads), 0.3 m with a margin.
  double folded_width = 0.3, folded_height = 0.9;
};

// Reads a family file; every error names the file, line and key. A range that cannot give a
// valid girder at all (a hole wider than any tunnel it may be in, say) is refused here.
SceneFamily read_scene_family(const ConfigNode& root);
SceneFamily load_scene_family(const std::string& path);

struct DrawnScene {
  std::string yaml;                  // the scene file of the draw (a box_girder scene)
  Scene scene;                       // read from it by the scene reader, with all its checks
  std::vector<std::string> redrawn;  // each redraw: the rule that forced it
};

// The physical rules a draw must keep, each with the part it redraws (DrawnScene::redrawn and
// the refusal name them):
//   "the robot folded fits the cross-section"     redraws the tunnel's width and height
//   "each plate lies inside the tunnel"           redraws the plates' count, first place, spacing
//   "each hole leaves 0.05 m of plate round it"   redraws that plate's hole
//   "the base stands on the floor, clear of every plate by 0.3 m"  redraws the base's distance
//   "the base stands on the floor, 0.3 m inside the tunnel's ends"  redraws the base's distance
// At most kMaxRedraws redraws per rule and scene; past them the family is refused.
constexpr int kMaxRedraws = 200;

// The name of scene `index` of the family: <family>_<index>, the index in three digits or more.
std::string scene_name(const SceneFamily& family, int index);

// Scene `index` (>= 0) of the family, named by scene_name; throws DataError naming the family
// file and the rule a draw kept breaking.
DrawnScene draw_scene(const SceneFamily& family, int index);

}  // namespace sfnn::world

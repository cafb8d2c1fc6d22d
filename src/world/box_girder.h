#pragma once

// Procedural steel box girder: four walls of (optionally tilted, offset) plates, L-beams along the
// corners, rivet rows, rust patches and manhole plates (diaphragms with an elliptical hole).
//
// World frame (REP-103): x along the tunnel from its open start at x = 0, z up, the floor at
// z = 0, the side walls at y = +-width/2, the roof at z = height.

#include <cstdint>
#include <optional>
#include <vector>

#include "core/config.h"
#include "world/ground_truth.h"
#include "world/mesh.h"

namespace sfnn::world {

struct BoxGirderParams {
  double width = 1.8;   // inside, wall to wall, m
  double height = 1.5;  // inside, floor to roof, m
  double length = 10.0;

  struct Walls {
    int plates_per_wall = 1;    // plates along the tunnel on each wall
    double max_tilt_deg = 0.0;  // each plate rolled about the tunnel axis by up to this much
    double max_offset = 0.0;    // plate ends lie within this distance of the nominal wall, m
    double lap = 0.03;          // overlap of neighbouring plates, m
    std::uint64_t seed = 1;     // draws the tilts and offsets
  } walls;

  struct LBeams {
    double leg = 0.10;        // m
    double thickness = 0.01;  // m
  };
  std::optional<LBeams> l_beams;

  struct Rivets {
    double pitch = 0.08;         // spacing along a row, m
    double radius = 0.011;       // head radius, m
    double head_height = 0.008;  // m
    double l_beam_pitch = 0.0;   // rivets along every L-beam leg at this spacing; 0 = none
  };
  std::optional<Rivets> rivets;  // rows on both sides of every plate joint

  struct Rust {
    int patches = 0;
    double min_radius = 0.05;
    double max_radius = 0.3;
    double cell = 0.05;  // plates are meshed in cells of this size so patches have a boundary
    std::uint64_t seed = 1;
  };
  std::optional<Rust> rust;

  struct ManholePlate {
    double x = 5.0;                   // position along the tunnel of its mid-plane, m
    double thickness = 0.012;         // m
    double hole_width = 0.5;          // full width of the oval hole, across the tunnel, m
    double hole_height = 0.7;         // full height, m
    Vec2 hole_offset = Vec2::Zero();  // hole centre relative to the tunnel centre line (y, z), m
  };
  std::vector<ManholePlate> manhole_plates;
};

// Reads the `box_girder` map of a scene file; every error names the file, line and key.
BoxGirderParams read_box_girder_params(const ConfigNode& node);

struct GeneratedScene {
  TriangleMesh mesh;
  GroundTruth truth;
};

GeneratedScene generate_box_girder(const BoxGirderParams& params);

}  // namespace sfnn::world

#pragma once

// The parts a box girder is built of (world/box_girder.h): its walls, plates as rectangles with
// rust patches, and the meshing of a rectangle, a rivet head and a manhole plate. Internal to
// world/.

#include <cstdint>
#include <string>
#include <vector>

#include "world/box_girder.h"

namespace sfnn::world::internal {

// Wall plates reach this far past the inside corners so that tilted plates still close the box.
constexpr double kCornerOverlap = 0.05;
// Rivet heads start this far below the plate surface so no crack shows between head and plate.
constexpr double kRivetSink = 0.002;

struct Wall {
  std::string name;
  Vec3 normal;    // inward, towards the tunnel's inside
  Vec3 point;     // on the wall at x = 0, mid-way across
  double across;  // inside extent across the tunnel (width or height)
};

// The four walls, floor first, going round the tunnel.
std::vector<Wall> walls_of(const BoxGirderParams& p);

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

// The ground truth's plane of a rectangle with `area` of it in view.
GtPlane plane_of(const Rect& r, double area);
Rect make_rect(const Vec3& centre, const Vec3& u, const Vec3& normal, double half_u, double half_v);
// Meshes a rectangle as a grid of cells no larger than `cell` (one quad when cell <= 0), each
// cell rusty when its centre lies in a patch.
void add_rect(MeshBuilder& builder, const Rect& r, std::uint16_t part, double cell,
              const std::vector<RustPatch>& rust);
// A rivet head: an octagonal prism of `radius` standing `height` above `base` along `normal`.
void add_rivet(MeshBuilder& builder, const Vec3& base, const Vec3& normal, const Vec3& along,
               double radius, double height, std::uint16_t part);
// Manhole plate `index` (a diaphragm across the tunnel with an elliptical hole): its front, back
// and rim, and the manhole in the ground truth.
void add_manhole_plate(const BoxGirderParams& p, const BoxGirderParams::ManholePlate& m, int index,
                       MeshBuilder& builder, GroundTruth& truth);

}  // namespace sfnn::world::internal

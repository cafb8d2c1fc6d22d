#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/config.h"
#include "core/types.h"
#include "world/mesh.h"

namespace sfnn::world {

enum class PartKind { kWallPlate, kLBeam, kRivets, kManholePlate, kManholeRim, kOther };

const char* to_string(PartKind kind);
// Throws std::invalid_argument for an unknown name.
PartKind part_kind_from_string(const std::string& name);
std::vector<std::string> part_kind_names();

// A planar rectangle of the scene (a hole, if any, is recorded in its manhole).
struct GtPlane {
  int id = 0;                     // equals the part id of its triangles
  Vec3 normal = Vec3::UnitZ();    // unit, pointing to the side the camera can be on
  double offset = 0.0;            // the plane is {x : normal . x = offset}
  Vec3 centre = Vec3::Zero();     // centre of the rectangle
  Vec3 u_axis = Vec3::UnitX();    // unit, in the plane
  Vec3 v_axis = Vec3::UnitY();    // unit, in the plane, normal x u
  Vec2 half_size = Vec2::Zero();  // half extents along u and v
  double area = 0.0;              // of the surface, holes excluded

  double signed_distance(const Vec3& p) const { return normal.dot(p) - offset; }
  // True if p is within `tolerance` of the plane and inside its rectangle grown by `tolerance`.
  bool contains(const Vec3& p, double tolerance) const;
};

struct Part {
  int id = 0;
  std::string name;
  PartKind kind = PartKind::kOther;
  int plane_id = -1;  // the GtPlane of this part, -1 when the part is not planar
};

// The tunnel: a rectangular cross-section swept along an axis.
struct GtTunnel {
  Vec3 axis = Vec3::UnitX();        // unit, along the tunnel
  Vec3 centre = Vec3::Zero();       // a point on the centre line
  Vec3 width_axis = Vec3::UnitY();  // unit, across the tunnel, horizontal
  double width = 0.0;               // wall to wall along width_axis
  double height = 0.0;              // floor to roof
  double length = 0.0;
};

// An elliptical manhole in a plate across the tunnel.
struct GtManhole {
  int plate_plane_id = -1;          // the face of the plate that looks towards the tunnel start
  Vec3 centre = Vec3::Zero();       // centre of the hole, mid-thickness
  Vec3 normal = Vec3::UnitX();      // unit, the hole's axis
  Vec3 major_axis = Vec3::UnitZ();  // unit, along the longer semi-axis
  double semi_major = 0.0;
  double semi_minor = 0.0;
};

// True when `plane` is a face of the plate `manhole` is cut in: across the hole's axis and within
// half the thickest plate a scene allows (0.1 m) of the hole's mid-thickness centre.
bool is_face_of(const GtPlane& plane, const GtManhole& manhole);

struct GroundTruth {
  std::vector<Part> parts;  // parts[i].id == i + 1
  std::vector<GtPlane> planes;
  std::optional<GtTunnel> tunnel;
  std::vector<GtManhole> manholes;

  const Part* part(int id) const;
  const GtPlane* plane(int id) const;
  // Adds a part (and its plane, if given) and returns the part id.
  int add_part(const std::string& name, PartKind kind, std::optional<GtPlane> plane = {});
};

// Ground truth as YAML (the sidecar of a user mesh, and what `sfnn-bench scene` exports).
std::string ground_truth_to_yaml(const GroundTruth& truth);
GroundTruth read_ground_truth(const ConfigNode& root);

// Assigns each triangle of an imported mesh to the ground-truth plane it lies on (all three
// vertices within `tolerance` and inside the plane's rectangle), else to one part of kind "other".
void label_mesh_by_planes(TriangleMesh& mesh, GroundTruth& truth, double tolerance);

}  // namespace sfnn::world

#pragma once

// Where the robot may be, as the ground truth says: inside the tunnel, in front of the inner
// (tunnel-side) face of every wall plate. The collision audit uses it to find links that lie
// wholly beyond a wall, which a triangle-overlap test cannot see, and to measure how deep a link
// reaches past a surface from the surface's own plane rather than from whichever small triangle
// or backing skin a contact happens to report. Only the simulator's audit may use it.
//
// "Beyond the surface" is decided from the ground truth's planes, never from the mesh's
// topology: a wall plate's free side is the side its normal points to (into the tunnel), and the
// plate bounds the free space along the stretch of the tunnel axis its rectangle covers, across
// the whole cross-section. The same holds for a generated girder and for a user mesh, open (bare
// surfaces) or closed (plates as solids), as long as its sidecar lists the tunnel and the inner
// faces of its wall plates (kind wall_plate). A scene whose ground truth has no tunnel or no wall
// plate has no free-space model: only overlaps with its triangles are found.

#include <limits>
#include <vector>

#include "core/types.h"
#include "world/ground_truth.h"
#include "world/mesh.h"

namespace sfnn::world {

// A solid ellipsoid {centre + rotation diag(semi_axes) u : |u| <= 1}, world frame.
struct EllipsoidBody {
  Vec3 centre = Vec3::Zero();
  Mat3 rotation = Mat3::Identity();  // columns: the semi-axes' directions
  Vec3 semi_axes = Vec3::Ones();     // m
};

// How far a body reaches towards, or past, one plane.
struct SurfaceDepth {
  // Signed, along the plane's normal, m: the clearance (> 0) between the body and the plane, or
  // minus the depth (< 0) by which it reaches past the plane to its steel side. +inf: no plane.
  double depth = std::numeric_limits<double>::infinity();
  int plane_id = -1;            // GtPlane::id
  Vec3 deepest = Vec3::Zero();  // the body's point nearest to (or farthest past) the plane

  bool beyond() const { return depth < 0.0; }
};

// The body's depth past the whole (unbounded) plane: min over the body of normal . x - offset.
SurfaceDepth depth_past_plane(const EllipsoidBody& body, const GtPlane& plane);

// The tunnel's free space, bounded by the inner faces of its wall plates.
class TunnelWalls {
 public:
  // Empty when the truth has no tunnel or no planar part of kind wall_plate.
  explicit TunnelWalls(const GroundTruth& truth);

  bool empty() const { return plates_.empty(); }
  std::size_t size() const { return plates_.size(); }

  // Of the wall plates that cover some of the body's stretch of the tunnel axis, the one it reaches
  // nearest to or farthest past, measured over the part of the body within that plate's stretch.
  // Where plates overlap (a lap joint), the innermost decides, as it should: the space between
  // two lapped plates is steel. +inf depth when no plate covers the body's stretch.
  SurfaceDepth deepest(const EllipsoidBody& body) const;
  // The same for one point: > 0 in the free space, < 0 beyond a wall by that much.
  SurfaceDepth at(const Vec3& point) const;

 private:
  struct Plate {
    GtPlane plane;
    double axial_min = 0.0;  // stretch of the tunnel axis the plate covers, m from the centre
    double axial_max = 0.0;
  };
  Vec3 axis_ = Vec3::UnitX();
  Vec3 origin_ = Vec3::Zero();  // a point on the axis
  std::vector<Plate> plates_;
};

// The cells of a grid (cubes of edge `cell` from `origin`) that the mesh's surfaces pass
// through, conservatively: a cell is marked when it overlaps a triangle's bounding box and the
// triangle's plane passes within half its diagonal of the cell's centre.
class MeshCells {
 public:
  MeshCells(const TriangleMesh& mesh, const Vec3& origin, double cell, const Eigen::Vector3i& dims);

  bool touched(const Eigen::Vector3i& c) const;
  std::size_t count() const;

 private:
  Eigen::Vector3i dims_;
  std::vector<bool> touched_;
};

}  // namespace sfnn::world

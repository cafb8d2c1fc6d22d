#pragma once

#include <string>
#include <vector>

#include "core/name_table.h"
#include "core/types.h"
#include "detection/detection_params.h"
#include "perception/plane.h"

namespace sfnn::detection {

enum class TunnelStatus {
  kNone,   // no two perpendicular pairs of opposite walls with sizes within the bounds
  kFound,  // the template fitted
};
const NameTable<TunnelStatus>& tunnel_statuses();
const char* to_string(TunnelStatus status);

// The tunnel template fitted to one frame's planes, world frame.
struct TunnelDetection {
  TunnelStatus status = TunnelStatus::kNone;
  double confidence = 0.0;  // [0, 1]: the smallest angular margin left to the template's tolerances
  Vec3 axis = Vec3::UnitX();         // unit, along the tunnel, pointing away from the camera
  Vec3 centre = Vec3::Zero();        // on the centre line, level with the walls' centroids
  Vec3 width_axis = Vec3::UnitY();   // unit, normal of the more horizontal pair of walls
  Vec3 height_axis = Vec3::UnitZ();  // unit, axis x width_axis
  double width = 0.0;                // m, between the walls of the width pair
  double height = 0.0;               // m, between the walls of the height pair
  std::vector<int> wall_planes[4];  // plane ids of each wall: width pair (0, 1), height pair (2, 3)
  std::string reason;               // why not found, or "" when found

  bool found() const { return status == TunnelStatus::kFound; }
};

// The paper's template (after its ref [6]): group parallel, coincident planes into walls; find
// pairs of opposite walls (normals anti-parallel within tolerance, facing each other, separation
// within the expected bounds); take two pairs perpendicular to each other, the pair whose normal
// is more horizontal giving the width. Of several fits, the one with the most wall area wins.
// `view_direction` (the camera's optical axis, world frame) only orients the axis.
TunnelDetection detect_tunnel(const std::vector<perception::Plane>& planes,
                              const Vec3& view_direction, const TunnelParams& params);

}  // namespace sfnn::detection

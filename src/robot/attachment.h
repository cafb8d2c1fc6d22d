#pragma once

// Attaching the robot: the pose of its base footpad on a surface.

#include "core/types.h"
#include "world/scene.h"

namespace sfnn::robot {

// The base footpad frame X_WB for a footpad pressed on a surface at `point` with unit outward
// `normal`: origin at the point, z along the normal, x along the heading (the angle about the
// normal from world +x projected into the surface, or world +z when the normal is along x; see
// world::BaseSite). Throws std::invalid_argument for a zero normal.
Pose attach_base(const Vec3& point, const Vec3& normal, double heading);
Pose attach_base(const world::BaseSite& site);

}  // namespace sfnn::robot

#pragma once

#include <Eigen/Geometry>

namespace sfnn {

using Vec2 = Eigen::Vector2d;
using Vec3 = Eigen::Vector3d;
using Vec3f = Eigen::Vector3f;
using Vec3i = Eigen::Vector3i;
using Mat3 = Eigen::Matrix3d;
using Mat4 = Eigen::Matrix4d;
// A rigid transform. Named X_AB: the pose of frame B expressed in frame A (Drake's notation).
using Pose = Eigen::Isometry3d;

constexpr double kPi = 3.14159265358979323846;

constexpr double deg_to_rad(double degrees) { return degrees * kPi / 180.0; }
constexpr double rad_to_deg(double radians) { return radians * 180.0 / kPi; }

// Camera optical frame (REP-103: z forward, x right, y down) at `eye` looking at `target`,
// with image "up" as close to `world_up` as the viewing direction allows.
Pose look_at(const Vec3& eye, const Vec3& target, const Vec3& world_up = Vec3::UnitZ());

}  // namespace sfnn

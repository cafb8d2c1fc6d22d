#pragma once

// Forward kinematics of the chain (the paper's eq. 1 and 2) as free functions on the immutable
// RobotModel. Frames are placed in the world by the base pose X_WB (the paper's 0Tb).

#include <vector>

#include "core/types.h"
#include "robot/robot_model.h"

namespace sfnn::robot {

// X_WL of every link, in the order of model.links(): X_WL[0] = X_WB, X_WL[i + 1] = X_WL[i] *
// joints()[i].X_PJ * rotation(axis, q[i]). Throws std::invalid_argument unless q has dof() values.
std::vector<Pose> link_poses(const RobotModel& model, const Pose& X_WB, const JointVector& q);
// The same into `X_WL`, reusing its storage (for loops over many poses).
void link_poses(const RobotModel& model, const Pose& X_WB, const JointVector& q,
                std::vector<Pose>& X_WL);

// The hand footpad in the world (eq. 1 placed by 0Tb: 0Tb bTf(q)).
Pose hand_pose(const RobotModel& model, const Pose& X_WB, const JointVector& q);
// A camera in the world (eq. 2: X_WC = X_WB bTf(q) fTc).
Pose camera_pose(const RobotModel& model, const Pose& X_WB, const JointVector& q,
                 Camera camera = Camera::kDepth);

// The camera centre p_c and its viewing direction n_c (unit, the optical z axis).
struct CameraRay {
  Vec3 centre = Vec3::Zero();
  Vec3 direction = Vec3::UnitZ();
};
CameraRay camera_ray(const Pose& X_WC);

// Bound on how far any point of the robot's ellipsoids moves per radian of each joint (m/rad):
// for joint i, the farthest any ellipsoid it moves can lie from its axis, from the link offsets
// and the ellipsoids. A motion dq moves no point farther than reach.dot(|dq|).
Eigen::VectorXd reach_per_joint(const RobotModel& model);

// Joint angles from degrees (CLI and YAML boundary).
JointVector q_from_degrees(const std::vector<double>& degrees);
std::vector<double> q_to_degrees(const JointVector& q);

}  // namespace sfnn::robot

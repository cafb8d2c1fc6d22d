#include "robot/kinematics.h"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace sfnn::robot {
namespace {

void require_size(const RobotModel& model, const JointVector& q) {
  if (q.size() != model.dof()) {
    throw std::invalid_argument("forward kinematics: q has " + std::to_string(q.size()) +
                                " values but robot '" + model.name() + "' has " +
                                std::to_string(model.dof()) + " joints");
  }
}

}  // namespace

void link_poses(const RobotModel& model, const Pose& X_WB, const JointVector& q,
                std::vector<Pose>& X_WL) {
  require_size(model, q);
  const auto& joints = model.joints();
  X_WL.resize(joints.size() + 1);
  X_WL[0] = X_WB;
  for (std::size_t i = 0; i < joints.size(); ++i) {
    const Joint& joint = joints[i];
    const Eigen::AngleAxisd rotation(q[static_cast<Eigen::Index>(i)], joint.axis);
    X_WL[i + 1] = X_WL[i] * joint.X_PJ * rotation;
  }
}

std::vector<Pose> link_poses(const RobotModel& model, const Pose& X_WB, const JointVector& q) {
  std::vector<Pose> X_WL;
  link_poses(model, X_WB, q, X_WL);
  return X_WL;
}

Pose hand_pose(const RobotModel& model, const Pose& X_WB, const JointVector& q) {
  require_size(model, q);
  Pose X_WL = X_WB;
  const auto& joints = model.joints();
  for (std::size_t i = 0; i < joints.size(); ++i) {
    X_WL =
        X_WL * joints[i].X_PJ * Eigen::AngleAxisd(q[static_cast<Eigen::Index>(i)], joints[i].axis);
  }
  return X_WL;
}

Pose camera_pose(const RobotModel& model, const Pose& X_WB, const JointVector& q, Camera camera) {
  return hand_pose(model, X_WB, q) * model.X_HC(camera);
}

CameraRay camera_ray(const Pose& X_WC) {
  return CameraRay{X_WC.translation(), X_WC.linear().col(2)};
}

Eigen::VectorXd reach_per_joint(const RobotModel& model) {
  // A point of link l > i is at most the joint offsets from link i + 1 to link l plus its
  // ellipsoid's extent away from joint i's axis.
  const auto& joints = model.joints();
  const auto& ellipsoids = model.ellipsoids();
  Eigen::VectorXd reach = Eigen::VectorXd::Zero(model.dof());
  for (int i = 0; i < model.dof(); ++i) {
    double offsets = 0.0;
    for (int l = i + 1; l < static_cast<int>(ellipsoids.size()); ++l) {
      const Ellipsoid& e = ellipsoids[static_cast<std::size_t>(l)];
      reach[i] = std::max(reach[i], offsets + e.centre.norm() + e.semi_axes.maxCoeff());
      if (l < model.dof()) offsets += joints[static_cast<std::size_t>(l)].X_PJ.translation().norm();
    }
  }
  return reach;
}

JointVector q_from_degrees(const std::vector<double>& degrees) {
  JointVector q(static_cast<Eigen::Index>(degrees.size()));
  for (std::size_t i = 0; i < degrees.size(); ++i)
    q[static_cast<Eigen::Index>(i)] = deg_to_rad(degrees[i]);
  return q;
}

std::vector<double> q_to_degrees(const JointVector& q) {
  std::vector<double> degrees;
  for (Eigen::Index i = 0; i < q.size(); ++i) degrees.push_back(rad_to_deg(q[i]));
  return degrees;
}

}  // namespace sfnn::robot

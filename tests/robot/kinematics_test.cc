#include "robot/kinematics.h"

#include <gtest/gtest.h>

#include <stdexcept>

#include "robot/attachment.h"
#include "robot_test_util.h"

namespace sfnn::robot {
namespace {

// Heights of the link frames above the base with every joint at 0, from the URDF's joint
// origins: 0.05 (toes + plate), 0.10 (turret), 0.30, 0.22, 0.22, 0.30 (the four links), 0.10.
const double kFrameHeights[8] = {0.0, 0.05, 0.15, 0.45, 0.67, 0.89, 1.19, 1.29};

Mat3 rot_y(double angle) { return Eigen::AngleAxisd(angle, Vec3::UnitY()).toRotationMatrix(); }
Mat3 rot_z(double angle) { return Eigen::AngleAxisd(angle, Vec3::UnitZ()).toRotationMatrix(); }

JointVector degrees(std::initializer_list<double> values) {
  return q_from_degrees(std::vector<double>(values));
}

void expect_pose(const Pose& actual, const Vec3& origin, const Mat3& rotation,
                 const std::string& what) {
  EXPECT_TRUE(actual.translation().isApprox(origin, 1e-12) ||
              (actual.translation() - origin).norm() < 1e-12)
      << what << ": origin " << actual.translation().transpose() << ", expected "
      << origin.transpose();
  EXPECT_LT((actual.linear() - rotation).norm(), 1e-12) << what;
}

TEST(Kinematics, StretchedStraightUp) {
  const RobotModel model = test::climber();
  const auto X_WL = link_poses(model, Pose::Identity(), JointVector::Zero(7));
  ASSERT_EQ(X_WL.size(), 8u);
  for (int i = 0; i < 8; ++i) {
    expect_pose(X_WL[static_cast<std::size_t>(i)], Vec3(0, 0, kFrameHeights[i]), Mat3::Identity(),
                model.links()[static_cast<std::size_t>(i)].name);
  }
  // Camera on the housing, 0.03 m above the hand frame, looking straight up; image right = -y.
  const Pose X_WC = camera_pose(model, Pose::Identity(), JointVector::Zero(7));
  Mat3 R_WC;
  R_WC.col(0) = -Vec3::UnitY();
  R_WC.col(1) = Vec3::UnitX();
  R_WC.col(2) = Vec3::UnitZ();
  expect_pose(X_WC, Vec3(0.12, -0.03, 1.32), R_WC, "depth camera");
  const CameraRay ray = camera_ray(X_WC);
  EXPECT_TRUE(ray.centre.isApprox(Vec3(0.12, -0.03, 1.32)));
  EXPECT_TRUE(ray.direction.isApprox(Vec3::UnitZ()));
  const Pose X_WC_rgb = camera_pose(model, Pose::Identity(), JointVector::Zero(7), Camera::kRgb);
  expect_pose(X_WC_rgb, Vec3(0.12, 0.03, 1.32), R_WC, "rgb camera");
  expect_pose(hand_pose(model, Pose::Identity(), JointVector::Zero(7)), Vec3(0, 0, 1.29),
              Mat3::Identity(), "hand");
}

TEST(Kinematics, BasePitchLaysTheRobotDownTowardsX) {
  const RobotModel model = test::climber();
  // +90 deg about y at the base pitch joint (0.15 m up) turns "up" into +x.
  const auto X_WL = link_poses(model, Pose::Identity(), degrees({0, 90, 0, 0, 0, 0, 0}));
  for (int i = 2; i < 8; ++i) {
    expect_pose(X_WL[static_cast<std::size_t>(i)], Vec3(kFrameHeights[i] - 0.15, 0, 0.15),
                rot_y(kPi / 2), model.links()[static_cast<std::size_t>(i)].name);
  }
  const CameraRay ray =
      camera_ray(camera_pose(model, Pose::Identity(), degrees({0, 90, 0, 0, 0, 0, 0})));
  // Hand x (where the camera sits, 0.12 m out) now points down.
  EXPECT_LT((ray.centre - Vec3(1.32 - 0.15, -0.03, 0.15 - 0.12)).norm(), 1e-12);
  EXPECT_LT((ray.direction - Vec3::UnitX()).norm(), 1e-12);
}

TEST(Kinematics, BaseYawTurnsThePlaneOfThePitchJoints) {
  const RobotModel model = test::climber();
  const auto X_WL = link_poses(model, Pose::Identity(), degrees({90, 90, 0, 0, 0, 0, 0}));
  // Leaning along +y now; the pitch axes are along -x.
  expect_pose(X_WL[7], Vec3(0, 1.29 - 0.15, 0.15), rot_z(kPi / 2) * rot_y(kPi / 2), "hand");
}

TEST(Kinematics, DefaultPoseByHand) {
  const RobotModel model = test::climber();
  const JointVector q = model.default_q();  // 0, 0, 0, 45, 50, 0, 0 deg
  // In the x-z plane: straight up to the middle joint, then 45 deg, then 95 deg from vertical.
  const double a4 = deg_to_rad(45);
  const double a5 = deg_to_rad(95);
  const Vec3 j4(0, 0, 0.67);
  const Vec3 j5 = j4 + 0.22 * Vec3(std::sin(a4), 0, std::cos(a4));
  const Vec3 j6 = j5 + 0.30 * Vec3(std::sin(a5), 0, std::cos(a5));
  const Vec3 j7 = j6 + 0.10 * Vec3(std::sin(a5), 0, std::cos(a5));
  const Pose X_WB = attach_base(Vec3(1.0, 0.0, 0.0), Vec3::UnitZ(), 0.0);
  const Vec3 base(1.0, 0.0, 0.0);
  const auto X_WL = link_poses(model, X_WB, q);
  expect_pose(X_WL[4], base + j4, rot_y(a4), "thigh_b");
  expect_pose(X_WL[5], base + j5, rot_y(a5), "shank_b");
  expect_pose(X_WL[7], base + j7, rot_y(a5), "hand_footpad");
  const Pose X_WC = camera_pose(model, X_WB, q);
  const Vec3 p_c = base + j7 + rot_y(a5) * Vec3(0.12, -0.03, 0.03);
  EXPECT_LT((X_WC.translation() - p_c).norm(), 1e-12);
  // Looking down the tunnel, 5 deg below the horizontal, image upright (y down, x right = -y).
  const CameraRay ray = camera_ray(X_WC);
  EXPECT_LT((ray.direction - Vec3(std::cos(deg_to_rad(5)), 0, -std::sin(deg_to_rad(5)))).norm(),
            1e-12);
  EXPECT_LT((X_WC.linear().col(0) - -Vec3::UnitY()).norm(), 1e-12);
  EXPECT_LT(X_WC.linear().col(1).z(), -0.99);
  // About 0.67 m above the floor, as robots/climber.yaml says.
  EXPECT_NEAR(p_c.z(), 0.6685, 1e-4);
}

TEST(Kinematics, AtTheJointLimits) {
  const RobotModel model = test::climber();
  const JointVector upper = model.upper_limits();
  const JointVector lower = model.lower_limits();
  EXPECT_TRUE(model.within_limits(upper));
  EXPECT_TRUE(model.within_limits(lower));
  // j4 at +135 deg and everything else at 0: thigh_b folds back over thigh_a.
  JointVector q = JointVector::Zero(7);
  q[3] = upper[3];
  const auto X_WL = link_poses(model, Pose::Identity(), q);
  const double a = deg_to_rad(135);
  expect_pose(X_WL[5], Vec3(0.22 * std::sin(a), 0, 0.67 + 0.22 * std::cos(a)), rot_y(a), "shank_b");
  expect_pose(X_WL[7], Vec3(0.62 * std::sin(a), 0, 0.67 + 0.62 * std::cos(a)), rot_y(a), "hand");
  // Yaw at its lower limit, -175 deg, turns the hand frame with it.
  q = JointVector::Zero(7);
  q[6] = lower[6];
  expect_pose(hand_pose(model, Pose::Identity(), q), Vec3(0, 0, 1.29), rot_z(deg_to_rad(-175)),
              "hand");

  JointVector beyond = upper;
  beyond[3] += 0.01;
  EXPECT_FALSE(model.within_limits(beyond));
  EXPECT_EQ(model.check_q(beyond),
            "joint 'j4_middle_pitch' at 135.573 deg is outside its limits [-135, 135] deg");
  beyond = lower;
  beyond[0] -= 0.01;
  EXPECT_EQ(model.check_q(beyond),
            "joint 'j1_base_yaw' at -175.573 deg is outside its limits [-175, 175] deg");
  EXPECT_EQ(model.check_q(JointVector::Zero(6)),
            "expected 7 joint angles for robot 'climber', got 6");
}

TEST(Kinematics, WrongNumberOfJointsIsAProgrammingError) {
  const RobotModel model = test::climber();
  try {
    link_poses(model, Pose::Identity(), JointVector::Zero(6));
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "forward kinematics: q has 6 values but robot 'climber' has 7 joints");
  }
}

TEST(Attachment, FloorWallAndHeading) {
  // On the floor facing +x: the identity rotation.
  expect_pose(attach_base(Vec3(1, 0, 0), Vec3::UnitZ(), 0.0), Vec3(1, 0, 0), Mat3::Identity(),
              "floor");
  // Heading 90 deg about the normal: forward is +y.
  expect_pose(attach_base(Vec3(1, 0, 0), Vec3::UnitZ(), kPi / 2), Vec3(1, 0, 0), rot_z(kPi / 2),
              "floor, heading 90");
  // On the left wall (y = 0.9, normal -y into the tunnel), forward still +x: y_B = z_B x x_B = +z.
  Mat3 wall;
  wall.col(0) = Vec3::UnitX();
  wall.col(1) = Vec3::UnitZ();
  wall.col(2) = -Vec3::UnitY();
  const Pose X_WB = attach_base(Vec3(2, 0.9, 0.75), Vec3(0, -2, 0), 0.0);
  expect_pose(X_WB, Vec3(2, 0.9, 0.75), wall, "wall");
  // Standing straight out of the wall, the hand is 1.29 m into the tunnel.
  const RobotModel model = test::climber();
  EXPECT_LT((hand_pose(model, X_WB, JointVector::Zero(7)).translation() - Vec3(2, 0.9 - 1.29, 0.75))
                .norm(),
            1e-12);
  // A scene's base site gives the same pose.
  world::BaseSite site;
  site.point = Vec3(2, 0.9, 0.75);
  site.normal = Vec3(0, -1, 0);
  EXPECT_TRUE(attach_base(site).isApprox(X_WB));
  EXPECT_THROW(attach_base(Vec3::Zero(), Vec3::Zero(), 0.0), std::invalid_argument);
}

}  // namespace
}  // namespace sfnn::robot

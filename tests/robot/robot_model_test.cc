#include "robot/robot_model.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "robot_test_util.h"

namespace sfnn::robot {
namespace {

using test::climber_config;
using test::climber_xml;
using test::error_of;
using test::line_of;
using test::replace_once;

// The model from a URDF text, named "test.urdf" in messages, with the climber's YAML.
RobotModel from_xml(const std::string& xml, const RobotConfig& config = climber_config()) {
  return RobotModel::from_urdf_string(xml, "test.urdf", config);
}

std::string error_of_xml(const std::string& xml, const RobotConfig& config = climber_config()) {
  return error_of([&] { from_xml(xml, config); });
}

// The climber's YAML text with one edit, read as "test_robot.yaml".
RobotConfig config_with(const std::string& from, const std::string& to) {
  const std::string text = replace_once(sfnn::test::read_file(test::kClimberYaml), from, to);
  return read_robot_config(ConfigNode::parse_string(text, "test_robot.yaml"));
}

std::string joint_line(const std::string& xml, const std::string& joint) {
  return "test.urdf:" + std::to_string(line_of(xml, "<joint name=\"" + joint + "\"")) + ": ";
}

std::string link_line(const std::string& xml, const std::string& link) {
  return "test.urdf:" + std::to_string(line_of(xml, "<link name=\"" + link + "\"")) + ": ";
}

TEST(RobotModel, LoadsTheClimberChain) {
  const RobotModel model = test::climber();
  EXPECT_EQ(model.name(), "climber");
  EXPECT_EQ(model.source(), "robots/climber.urdf");
  ASSERT_EQ(model.dof(), 7);
  const std::vector<std::string> links = {"base_footpad", "base_turret", "shank_a",
                                          "thigh_a",      "thigh_b",     "shank_b",
                                          "hand_turret",  "hand_footpad"};
  ASSERT_EQ(model.links().size(), links.size());
  for (std::size_t i = 0; i < links.size(); ++i) {
    EXPECT_EQ(model.links()[i].name, links[i]);
    EXPECT_EQ(model.link_index(links[i]), static_cast<int>(i));
    EXPECT_FALSE(model.links()[i].collision.empty()) << links[i];
  }
  EXPECT_EQ(model.link_index("depth_camera_optical_frame"), -1);
  // Yaw, five pitches, yaw; limits as the URDF comments give them in degrees.
  const std::vector<std::string> joints = {"j1_base_yaw",     "j2_base_pitch", "j3_knee_a",
                                           "j4_middle_pitch", "j5_knee_b",     "j6_hand_pitch",
                                           "j7_hand_yaw"};
  const std::vector<double> limit_deg = {175, 100, 120, 135, 120, 100, 175};
  for (int i = 0; i < 7; ++i) {
    const Joint& joint = model.joints()[static_cast<std::size_t>(i)];
    EXPECT_EQ(joint.name, joints[static_cast<std::size_t>(i)]);
    const Vec3 axis = (i == 0 || i == 6) ? Vec3::UnitZ() : Vec3::UnitY();
    EXPECT_TRUE(joint.axis.isApprox(axis)) << joint.name;
    EXPECT_NEAR(rad_to_deg(joint.upper), limit_deg[static_cast<std::size_t>(i)], 1e-5);
    EXPECT_NEAR(rad_to_deg(joint.lower), -limit_deg[static_cast<std::size_t>(i)], 1e-5);
  }
  // Stretched length, toe tips to toe tips: the joint offsets (the first is the base footpad's
  // 0.05 m) and the hand footpad's 0.05 m.
  double length = 0.05;
  for (const Joint& joint : model.joints()) length += joint.X_PJ.translation().norm();
  EXPECT_NEAR(length, 1.34, 1e-12);
  // fTc: the depth camera 0.12 m along hand x, looking along hand z, image down = hand x.
  const Pose& X_HC = model.X_HC(Camera::kDepth);
  EXPECT_TRUE(X_HC.translation().isApprox(Vec3(0.12, -0.03, 0.03)));
  EXPECT_TRUE(X_HC.linear().col(0).isApprox(-Vec3::UnitY(), 1e-12));
  EXPECT_TRUE(X_HC.linear().col(1).isApprox(Vec3::UnitX(), 1e-12));
  EXPECT_TRUE(X_HC.linear().col(2).isApprox(Vec3::UnitZ(), 1e-12));
  EXPECT_TRUE(model.X_HC(Camera::kRgb).translation().isApprox(Vec3(0.12, 0.03, 0.03)));
  // One ellipsoid per link, in link order.
  ASSERT_EQ(model.ellipsoids().size(), 8u);
  for (int i = 0; i < 8; ++i) EXPECT_EQ(model.ellipsoids()[static_cast<std::size_t>(i)].link, i);
  EXPECT_TRUE(model.ellipsoids()[2].semi_axes.isApprox(Vec3(0.07, 0.07, 0.19)));
  const std::vector<double> default_deg = {0, 0, 0, 45, 50, 0, 0};
  for (int i = 0; i < 7; ++i) {
    EXPECT_NEAR(rad_to_deg(model.default_q()[i]), default_deg[static_cast<std::size_t>(i)], 1e-12);
  }
}

// A robot YAML based on another: the other's keys with its own in their place. The climber with
// its tilted camera mount: the same chain, the depth camera 22.5 degrees off the hand's axis.
TEST(RobotModel, AConfigBasedOnAnotherTakesItsKeysAndChangesSome) {
  const RobotModel upright = test::climber();
  const RobotModel tilted =
      load_robot(sfnn::test::source_path("robots/climber.urdf"),
                 sfnn::test::source_path("robots/climber_tilted_camera.yaml"));
  EXPECT_EQ(tilted.dof(), upright.dof());
  EXPECT_EQ(tilted.ellipsoids().size(), upright.ellipsoids().size());
  const Vec3 axis = upright.X_HC().linear().col(2);  // the hand's normal: the roll axis
  const Vec3 view = tilted.X_HC().linear().col(2);
  EXPECT_NEAR(rad_to_deg(std::acos(std::clamp(axis.dot(view), -1.0, 1.0))), 22.5, 1e-9);
  EXPECT_TRUE(tilted.X_HC().translation().isApprox(upright.X_HC().translation()));
  // The keys it gives are read like the base file's, with their own place in messages.
  const std::string dir = sfnn::test::fresh_temp_dir();
  sfnn::test::write_file(dir + "/bad.yaml",
                         "robot:\n  based_on: " + sfnn::test::source_path("robots/climber.yaml") +
                             "\n  frames:\n    depth_cam: x\n");
  EXPECT_EQ(error_of([&] {
              load_robot(sfnn::test::source_path("robots/climber.urdf"), dir + "/bad.yaml");
            }),
            dir +
                "/bad.yaml:4:16: unknown key 'robot.frames.depth_cam' (expected one of: base, "
                "depth_camera, hand, rgb_camera)");
  sfnn::test::write_file(
      dir + "/extra.yaml",
      "robot:\n  based_on: " + sfnn::test::source_path("robots/climber.yaml") + "\nextra: 1\n");
  EXPECT_NE(error_of([&] {
              load_robot(sfnn::test::source_path("robots/climber.urdf"), dir + "/extra.yaml");
            }).find("extra.yaml:3:1: unknown key 'extra'"),
            std::string::npos);
}

TEST(RobotModel, EveryEllipsoidEnclosesItsLink) {
  const RobotModel model = test::climber();
  for (const Ellipsoid& e : model.ellipsoids()) {
    for (const CollisionSolid& solid : model.links()[static_cast<std::size_t>(e.link)].collision) {
      for (const Vec3& p : solid.hull_points()) {
        EXPECT_LE((p - e.centre).cwiseQuotient(e.semi_axes).squaredNorm(), 1.0)
            << model.links()[static_cast<std::size_t>(e.link)].name;
      }
    }
  }
}

TEST(RobotModel, CylinderHullContainsTheCylinder) {
  CollisionSolid cylinder;
  cylinder.kind = CollisionSolid::Kind::kCylinder;
  cylinder.size = Vec3(0.04, 0.04, 0.30);
  const auto points = cylinder.hull_points(8);
  ASSERT_EQ(points.size(), 16u);
  // An octagon whose edges touch the circle: vertices at r / cos(22.5 deg).
  EXPECT_NEAR(points[0].head<2>().norm(), 0.04 / std::cos(kPi / 8), 1e-15);
  EXPECT_NEAR(std::abs(points[0].z()), 0.15, 1e-15);
}

// --- URDF validation: each message names the file, line, joint or link. ---

TEST(RobotModelErrors, MalformedXml) {
  EXPECT_EQ(error_of_xml("<robot name=\"r\">\n  <link name=\"a\">\n</robot>\n"),
            "test.urdf:3:1: malformed XML: Error reading end tag.");
  EXPECT_EQ(error_of_xml(""),
            "test.urdf: not XML: expected a URDF, an XML file whose first element is <robot "
            "name=\"...\">");
}

TEST(RobotModelErrors, NotARobot) {
  EXPECT_EQ(error_of_xml("<model name=\"r\"/>"),
            "test.urdf: expected a <robot> element at the top, got <model>");
  EXPECT_EQ(error_of_xml("<robot>\n</robot>"), "test.urdf:1: <robot> has no 'name'");
}

TEST(RobotModelErrors, RevoluteJointWithoutLimit) {
  const std::string xml =
      replace_once(climber_xml(),
                   "<limit lower=\"-2.356194490192345\" upper=\"2.356194490192345\" effort=\"30\" "
                   "velocity=\"1.0\"/>",
                   "");
  EXPECT_EQ(error_of_xml(xml), joint_line(xml, "j4_middle_pitch") +
                                   "joint 'j4_middle_pitch' is revolute but has no <limit>; give "
                                   "lower and upper in radians");
}

TEST(RobotModelErrors, LimitWithoutUpperOrEffort) {
  const std::string xml =
      replace_once(climber_xml(), "upper=\"2.356194490192345\" effort=\"30\"", "effort=\"30\"");
  EXPECT_EQ(error_of_xml(xml), joint_line(xml, "j4_middle_pitch") +
                                   "joint 'j4_middle_pitch': <limit> has no 'upper' (urdfdom would "
                                   "read it as 0)");
  const std::string no_effort = replace_once(
      climber_xml(), "upper=\"2.356194490192345\" effort=\"30\"", "upper=\"2.356194490192345\"");
  EXPECT_EQ(error_of_xml(no_effort), joint_line(no_effort, "j4_middle_pitch") +
                                         "joint 'j4_middle_pitch': <limit> has no 'effort' "
                                         "(urdfdom requires it)");
}

TEST(RobotModelErrors, LowerLimitAboveUpper) {
  const std::string xml =
      replace_once(climber_xml(), "lower=\"-2.356194490192345\" upper=\"2.356194490192345\"",
                   "lower=\"2.356194490192345\" upper=\"-2.356194490192345\"");
  EXPECT_EQ(error_of_xml(xml), joint_line(xml, "j4_middle_pitch") +
                                   "joint 'j4_middle_pitch': lower limit 2.35619 rad is above "
                                   "upper limit -2.35619 rad");
  const std::string equal =
      replace_once(climber_xml(), "lower=\"-2.356194490192345\" upper=\"2.356194490192345\"",
                   "lower=\"0.5\" upper=\"0.5\"");
  EXPECT_EQ(error_of_xml(equal), joint_line(equal, "j4_middle_pitch") +
                                     "joint 'j4_middle_pitch': lower and upper limits are both "
                                     "0.5 rad, so it cannot move");
}

TEST(RobotModelErrors, JointNamesAnUnknownLink) {
  const std::string xml =
      replace_once(climber_xml(), "<child link=\"thigh_b\"/>", "<child link=\"thigh_c\"/>");
  EXPECT_EQ(error_of_xml(xml), joint_line(xml, "j4_middle_pitch") +
                                   "joint 'j4_middle_pitch': child link 'thigh_c' is not defined");
}

TEST(RobotModelErrors, LinkOrJointDefinedTwice) {
  const std::string xml = replace_once(climber_xml(), "<link name=\"depth_camera_optical_frame\"/>",
                                       "<link name=\"depth_camera_optical_frame\"/>\n"
                                       "  <link name=\"shank_a\"/>");
  EXPECT_EQ(error_of_xml(xml),
            "test.urdf:" + std::to_string(line_of(xml, "<link name=\"shank_a\"/>")) +
                ": link 'shank_a' is defined twice (first on line " +
                std::to_string(line_of(xml, "<link name=\"shank_a\"")) + ")");
}

TEST(RobotModelErrors, BranchIsNotAChain) {
  const std::string xml =
      replace_once(climber_xml(), "</robot>",
                   "  <joint name=\"antenna_joint\" type=\"revolute\">\n"
                   "    <parent link=\"thigh_a\"/>\n    <child link=\"antenna\"/>\n"
                   "    <limit lower=\"-1\" upper=\"1\" effort=\"1\" velocity=\"1\"/>\n  </joint>\n"
                   "  <link name=\"antenna\"/>\n</robot>");
  EXPECT_EQ(error_of_xml(xml), joint_line(xml, "antenna_joint") +
                                   "not a chain: joint 'antenna_joint' (revolute) branches off "
                                   "link 'thigh_a'; only fixed frames may hang off the chain from "
                                   "'base_footpad' to 'hand_footpad'");
}

TEST(RobotModelErrors, TwoRootsIsNotATree) {
  const std::string xml =
      replace_once(climber_xml(), "</robot>", "  <link name=\"spare\"/>\n</robot>");
  EXPECT_EQ(error_of_xml(xml),
            "test.urdf: not a tree: links 'base_footpad' and 'spare' have no "
            "parent joint (one root link expected)");
}

TEST(RobotModelErrors, LinkWithTwoParents) {
  const std::string xml = replace_once(
      climber_xml(),
      "<parent link=\"hand_footpad\"/>\n    <child link=\"rgb_camera_optical_frame\"/>",
      "<parent link=\"hand_footpad\"/>\n    <child link=\"depth_camera_optical_frame\"/>");
  EXPECT_EQ(error_of_xml(xml),
            joint_line(xml, "rgb_camera_joint") +
                "link 'depth_camera_optical_frame' is the child of two joints, "
                "'depth_camera_joint' (line " +
                std::to_string(line_of(xml, "<joint name=\"depth_camera_joint\"")) +
                ") and 'rgb_camera_joint'");
}

TEST(RobotModelErrors, FixedOrContinuousJointOnTheChain) {
  const std::string fixed =
      replace_once(climber_xml(), "<joint name=\"j3_knee_a\" type=\"revolute\">",
                   "<joint name=\"j3_knee_a\" type=\"fixed\">");
  EXPECT_EQ(error_of_xml(fixed), joint_line(fixed, "j3_knee_a") +
                                     "joint 'j3_knee_a' on the chain from 'base_footpad' to "
                                     "'hand_footpad' is fixed; the chain must be revolute joints "
                                     "only");
  const std::string continuous =
      replace_once(climber_xml(), "<joint name=\"j3_knee_a\" type=\"revolute\">",
                   "<joint name=\"j3_knee_a\" type=\"continuous\">");
  EXPECT_EQ(error_of_xml(continuous),
            joint_line(continuous, "j3_knee_a") +
                "joint 'j3_knee_a' is continuous; the chain needs revolute joints with limits");
}

TEST(RobotModelErrors, UnknownJointType) {
  const std::string xml =
      replace_once(climber_xml(), "<joint name=\"j3_knee_a\" type=\"revolute\">",
                   "<joint name=\"j3_knee_a\" type=\"hinge\">");
  EXPECT_EQ(error_of_xml(xml), joint_line(xml, "j3_knee_a") +
                                   "joint 'j3_knee_a' has an unknown type 'hinge' (expected one "
                                   "of revolute, continuous, prismatic, fixed, floating, planar)");
}

TEST(RobotModelErrors, MissingCameraFrame) {
  std::string xml = climber_xml();
  const std::string frame = "<link name=\"depth_camera_optical_frame\"/>";
  const std::size_t begin = xml.find("  <joint name=\"depth_camera_joint\"");
  const std::size_t end = xml.find(frame);
  ASSERT_NE(begin, std::string::npos);
  ASSERT_NE(end, std::string::npos);
  xml.erase(begin, end + frame.size() - begin);
  EXPECT_EQ(error_of_xml(xml),
            "test.urdf: the depth camera frame 'depth_camera_optical_frame' is not a link of the "
            "URDF (robots/climber.yaml: key 'robot.frames.depth_camera')");
}

TEST(RobotModelErrors, CameraNotFixedToTheHand) {
  const std::string xml = replace_once(
      climber_xml(),
      "<parent link=\"hand_footpad\"/>\n    <child link=\"depth_camera_optical_frame\"/>",
      "<parent link=\"shank_b\"/>\n    <child link=\"depth_camera_optical_frame\"/>");
  EXPECT_EQ(error_of_xml(xml), link_line(xml, "depth_camera_optical_frame") +
                                   "the depth camera frame 'depth_camera_optical_frame' must be "
                                   "fixed to the hand link 'hand_footpad', but it hangs off link "
                                   "'shank_b'");
}

TEST(RobotModelErrors, LinkWithoutCollisionGeometry) {
  std::string xml = climber_xml();
  const std::size_t link = xml.find("<link name=\"thigh_b\">");
  const std::size_t begin = xml.find("<collision>", link);
  const std::size_t end = xml.find("</collision>", link) + std::string("</collision>").size();
  xml.erase(begin, end - begin);
  const std::string message = link_line(xml, "thigh_b") +
                              "link 'thigh_b' has no <collision> geometry that urdfdom could read "
                              "(every link of the chain needs a box, cylinder or sphere, each size "
                              "a positive number)";
  EXPECT_EQ(error_of_xml(xml), message);
  // urdfdom drops a collision whose size is no number (radius="nan"), so the link has none.
  std::string nan_radius = climber_xml();
  const std::size_t at = nan_radius.find("radius=\"", nan_radius.find("<link name=\"thigh_b\">"));
  ASSERT_NE(at, std::string::npos);
  nan_radius.replace(at + 8, nan_radius.find('"', at + 8) - at - 8, "nan");
  EXPECT_EQ(error_of_xml(nan_radius), message);
}

TEST(RobotModelErrors, WhatOnlyUrdfdomRefusesKeepsItsReason) {
  const std::string xml =
      replace_once(climber_xml(), "lower=\"-2.356194490192345\"", "lower=\"wide\"");
  const std::string message = error_of_xml(xml);
  EXPECT_EQ(message.rfind("test.urdf: urdfdom refused the file: ", 0), 0u) << message;
  EXPECT_NE(message.find("wide"), std::string::npos) << message;
}

TEST(RobotModelErrors, MissingFile) {
  EXPECT_EQ(error_of([] { RobotModel::load("robots/nope.urdf", climber_config()); }),
            "URDF 'robots/nope.urdf' does not exist");
  try {
    RobotModel::load("robots/nope.urdf", climber_config());
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ExitCode::kNoInput);
  }
}

TEST(RobotModelErrors, ElementsWithoutNamesTypesOrLinks) {
  EXPECT_EQ(error_of_xml("<robot name=\"r\">\n  <link/>\n</robot>"),
            "test.urdf:2: a <link> has no 'name'");
  EXPECT_EQ(
      error_of_xml("<robot name=\"r\">\n  <link name=\"a\"/>\n  <joint type=\"fixed\"/>\n</robot>"),
      "test.urdf:3: a <joint> has no 'name'");
  const std::string untyped = replace_once(
      climber_xml(), "<joint name=\"j3_knee_a\" type=\"revolute\">", "<joint name=\"j3_knee_a\">");
  EXPECT_EQ(error_of_xml(untyped),
            joint_line(untyped, "j3_knee_a") + "joint 'j3_knee_a' has no 'type'");
  const std::string orphan = replace_once(climber_xml(), "<parent link=\"shank_a\"/>", "");
  EXPECT_EQ(error_of_xml(orphan),
            joint_line(orphan, "j3_knee_a") + "joint 'j3_knee_a' has no <parent link=\"...\"/>");
}

TEST(RobotModelErrors, JointDefinedTwice) {
  const std::string xml = replace_once(climber_xml(), "<joint name=\"rgb_camera_joint\"",
                                       "<joint name=\"depth_camera_joint\"");
  const int first = line_of(xml, "<joint name=\"depth_camera_joint\"");
  const int second =
      line_of(xml.substr(0, xml.rfind("<joint name=\"depth_camera_joint\"")) + "@", "@");
  EXPECT_EQ(error_of_xml(xml), "test.urdf:" + std::to_string(second) +
                                   ": joint 'depth_camera_joint' is defined twice (first on line " +
                                   std::to_string(first) + ")");
}

TEST(RobotModelErrors, JointsThatFormALoop) {
  // The hand holding the base: every link now has a parent.
  const std::string closed =
      replace_once(climber_xml(), "</robot>",
                   "  <joint name=\"grip\" type=\"fixed\">\n    <parent link=\"hand_footpad\"/>\n"
                   "    <child link=\"base_footpad\"/>\n  </joint>\n</robot>");
  EXPECT_EQ(error_of_xml(closed),
            "test.urdf: not a tree: every link has a parent joint (the joints form a loop)");
  // Two links holding each other, apart from the robot.
  const std::string apart = replace_once(
      climber_xml(), "</robot>",
      "  <link name=\"x\"/>\n  <link name=\"y\"/>\n"
      "  <joint name=\"xy\" type=\"fixed\"><parent link=\"x\"/><child link=\"y\"/></joint>\n"
      "  <joint name=\"yx\" type=\"fixed\"><parent link=\"y\"/><child link=\"x\"/></joint>\n"
      "</robot>");
  EXPECT_EQ(error_of_xml(apart), link_line(apart, "x") +
                                     "link 'x' is not connected to the root link 'base_footpad' "
                                     "(its joints form a loop)");
}

TEST(RobotModelErrors, ZeroAxis) {
  const std::string xml =
      replace_once(climber_xml(),
                   "<origin xyz=\"0 0 0.22\"/>\n    <axis xyz=\"0 1 0\"/>\n    <!-- +-135 deg -->",
                   "<origin xyz=\"0 0 0.22\"/>\n    <axis xyz=\"0 0 0\"/>\n    <!-- +-135 deg -->");
  EXPECT_EQ(error_of_xml(xml),
            joint_line(xml, "j4_middle_pitch") + "joint 'j4_middle_pitch' has a zero axis");
}

TEST(RobotModelErrors, MeshCollisionGeometry) {
  const std::string xml =
      replace_once(climber_xml(),
                   "<geometry><cylinder radius=\"0.04\" length=\"0.30\"/></geometry>\n    "
                   "</collision>\n  </link>\n\n  <joint name=\"j3_knee_a\"",
                   "<geometry><mesh filename=\"shank.stl\"/></geometry>\n    </collision>\n  "
                   "</link>\n\n  <joint name=\"j3_knee_a\"");
  EXPECT_EQ(error_of_xml(xml), link_line(xml, "shank_a") +
                                   "link 'shank_a' has <mesh> collision geometry, which the model "
                                   "cannot use (give boxes, cylinders or spheres)");
}

// --- The robot YAML against the URDF. ---

TEST(RobotModelErrors, FrameNamesAnUnknownLink) {
  EXPECT_EQ(error_of_xml(climber_xml(), config_with("hand: hand_footpad", "hand: base_footpad")),
            "test.urdf: the hand link 'base_footpad' is the base link (test_robot.yaml: key "
            "'robot.frames.hand')");
  EXPECT_EQ(error_of_xml(climber_xml(), config_with("hand: hand_footpad", "hand: hand")),
            "test.urdf: the hand link 'hand' is not a link of the URDF (test_robot.yaml: key "
            "'robot.frames.hand')");
  const std::string xml = climber_xml();
  EXPECT_EQ(error_of_xml(xml, config_with("base: base_footpad", "base: shank_a")),
            link_line(xml, "shank_a") +
                "the base link 'shank_a' must be the root of the tree, but joint 'j2_base_pitch' "
                "has it as its child (the root is 'base_footpad')");
}

TEST(RobotModelErrors, EllipsoidOfAnUnknownLink) {
  EXPECT_EQ(error_of_xml(climber_xml(), config_with("- link: shank_a", "- link: shank")),
            "test_robot.yaml:27:13: key 'robot.ellipsoids[2].link': no link 'shank' in test.urdf");
  EXPECT_EQ(error_of_xml(climber_xml(),
                         config_with("- link: shank_a", "- link: depth_camera_optical_frame")),
            "test_robot.yaml:27:13: key 'robot.ellipsoids[2].link': link "
            "'depth_camera_optical_frame' is not on the chain from 'base_footpad' to "
            "'hand_footpad'");
}

TEST(RobotModelErrors, EllipsoidMissingOrTwice) {
  EXPECT_EQ(error_of_xml(climber_xml(),
                         config_with("    - link: hand_turret\n      centre: [0, 0, 0.05]\n"
                                     "      semi_axes: [0.07, 0.07, 0.075]\n",
                                     "")),
            "test_robot.yaml:21:5: key 'robot.ellipsoids': no ellipsoid for link 'hand_turret'");
  EXPECT_EQ(error_of_xml(climber_xml(), config_with("- link: shank_a", "- link: thigh_a")),
            "test_robot.yaml:30:13: key 'robot.ellipsoids[3].link': link 'thigh_a' already has an "
            "ellipsoid (ellipsoids[2])");
}

TEST(RobotModelErrors, EllipsoidThatDoesNotEncloseItsLink) {
  // shank_a is a 0.30 m tube: a 0.15 m semi-axis along it leaves its end caps out. The first
  // point checked is on the bottom rim, 0.04 m out (pushed out by 1 / cos(pi / 64) so that the
  // 64-gon holds the circle): 1 + (0.0400482 / 0.07)^2.
  const RobotConfig config = config_with("semi_axes: [0.07, 0.07, 0.19]\n    - link: thigh_a",
                                         "semi_axes: [0.07, 0.07, 0.15]\n    - link: thigh_a");
  EXPECT_EQ(error_of_xml(climber_xml(), config),
            "test_robot.yaml:27:7: key 'robot.ellipsoids[2]': does not enclose the collision "
            "geometry of link 'shank_a': its point (0.0400482, 0, 0) has algebraic distance "
            "1.32732");
}

TEST(RobotModelErrors, DefaultPose) {
  EXPECT_EQ(error_of_xml(climber_xml(), config_with("[0, 0, 0, 45, 50, 0, 0]", "[0, 0, 45, 50]")),
            "test_robot.yaml:19:18: key 'robot.default_q_deg': expected 7 angles (one per joint of "
            "test.urdf), got 4");
  EXPECT_EQ(error_of_xml(climber_xml(),
                         config_with("[0, 0, 0, 45, 50, 0, 0]", "[0, 0, 0, 145, 50, 0, 0]")),
            "test_robot.yaml:19:18: key 'robot.default_q_deg': joint 'j4_middle_pitch' at 145 deg "
            "is outside its limits [-135, 135] deg");
}

TEST(RobotConfig, StrictKeys) {
  EXPECT_EQ(
      error_of([] { config_with("  urdf: climber.urdf", "  urdf: climber.urdf\n  colour: red"); }),
      "test_robot.yaml:12:3: unknown key 'robot.colour' (expected one of: default_q_deg, "
      "ellipsoids, frames, urdf)");
  EXPECT_EQ(error_of([] {
              config_with("semi_axes: [0.07, 0.07, 0.19]\n    - link: thigh_a",
                          "semi_axes: [0.07, 0, 0.19]\n    - link: thigh_a");
            }),
            "test_robot.yaml:29:25: key 'robot.ellipsoids[2].semi_axes[1]': expected a positive "
            "number in metres, got 0");
}

TEST(RobotConfig, ResolvesTheUrdfBesideTheYaml) {
  EXPECT_EQ(climber_config().urdf, "robots/climber.urdf");
  EXPECT_EQ(default_config_path("robots/climber.urdf"), "robots/climber.yaml");
}

}  // namespace
}  // namespace sfnn::robot

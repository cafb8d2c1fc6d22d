// sfnn-bench robot and scan --robot, run as a user would (the README's examples).

#include <gtest/gtest.h>

#include <filesystem>

#include "support/test_support.h"

namespace sfnn::test {
namespace {

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

TEST(RobotCli, PrintsLinkFramesCameraAndClearance) {
  const CommandResult r = run_cli(
      "robot --urdf robots/climber.urdf --scene scenes/girder_b.yaml --base floor_centre "
      "--q 0,0,0,45,50,0,0");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(contains(r.output, "base: floor_centre")) << r.output;
  EXPECT_TRUE(contains(r.output, "q_deg: [0, 0, 0, 45, 50, 0, 0]")) << r.output;
  // The base footpad on the site (1, 0, 0); thigh_b's frame at the middle joint, 0.67 m up.
  EXPECT_TRUE(contains(r.output, "  base_footpad:\n    origin: [1, 0, 0]\n    rpy_deg: [0, 0, 0]"))
      << r.output;
  EXPECT_TRUE(contains(r.output, "  thigh_b:\n    origin: [1, 0, 0.67]\n    rpy_deg: [0, 45, 0]"))
      << r.output;
  // Camera 5 deg below the horizontal (kinematics_test derives the numbers).
  EXPECT_TRUE(contains(r.output, "n_c: [0.996195, 0, -0.087156]")) << r.output;
  EXPECT_TRUE(contains(r.output, "contacts:\n    []")) << r.output;
  EXPECT_TRUE(contains(r.output, "nearest: \"base_turret - scene part 'floor.")) << r.output;
}

TEST(RobotCli, ReportsContacts) {
  // Leaning right back lays the body on the floor.
  const CommandResult r =
      run_cli("robot --urdf robots/climber.urdf --scene scenes/girder_b.yaml --q 0,-100,0,0,0,0,0");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(contains(r.output, "    - \"shank_b - scene part 'floor.")) << r.output;
  EXPECT_TRUE(contains(r.output, "warning: robot 'climber' is in contact: shank_b - scene"))
      << r.output;
}

TEST(RobotCli, WithoutASceneOnlyItsOwnLinks) {
  const CommandResult r = run_cli("robot --urdf robots/climber.urdf --q 0,0,120,135,0,0,0");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(contains(r.output, "scene: none (base at the world origin)")) << r.output;
  EXPECT_TRUE(contains(r.output, "    - \"shank_a - thigh_b: ")) << r.output;
}

TEST(RobotCli, BadJointAnglesAreUsageErrors) {
  CommandResult r = run_cli("robot --urdf robots/climber.urdf --q 0,0,0");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(contains(r.output,
                       "sfnn-bench: error: --q: expected 7 joint angles in degrees (base "
                       "to hand) for robot 'climber', got 3"))
      << r.output;
  r = run_cli("robot --urdf robots/climber.urdf --q 0,0,0,140,0,0,0");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(contains(r.output,
                       "sfnn-bench: error: --q: joint 'j4_middle_pitch' at 140 deg is "
                       "outside its limits [-135, 135] deg"))
      << r.output;
  r = run_cli("robot --urdf robots/climber.urdf --q 0,0,x,0,0,0,0");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(contains(r.output, "sfnn-bench: error: --q: 'x' is not a number of degrees"))
      << r.output;
  r = run_cli("robot --urdf robots/climber.urdf --q 0,0,0,0,0,0,0,");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(contains(r.output, "sfnn-bench: error: --q: trailing comma in '0,0,0,0,0,0,0,'"))
      << r.output;
  r = run_cli("robot --urdf robots/climber.urdf --scene scenes/girder_b.yaml --base roof");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(contains(r.output,
                       "sfnn-bench: error: scene 'girder_b' has no base 'roof' (known: "
                       "floor_centre, floor_before_manhole)"))
      << r.output;
  r = run_cli("robot --urdf robots/climber.urdf --base floor_centre");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(contains(r.output, "sfnn-bench: error: --base needs --scene")) << r.output;
}

TEST(RobotCli, MissingOrBadFiles) {
  CommandResult r = run_cli("robot --urdf robots/nope.urdf");
  EXPECT_EQ(r.exit_code, 66);
  EXPECT_TRUE(contains(r.output, "sfnn-bench: error: URDF 'robots/nope.urdf' does not exist"))
      << r.output;
  r = run_cli("robot --urdf robots/climber.urdf --robot-config robots/nope.yaml");
  EXPECT_EQ(r.exit_code, 66);
  EXPECT_TRUE(
      contains(r.output, "sfnn-bench: error: config file 'robots/nope.yaml' does not exist"))
      << r.output;
  const std::string dir = fresh_temp_dir();
  write_file(dir + "/broken.urdf", "<robot name=\"broken\">\n<link name=\"a\">\n</robot>\n");
  r = run_cli("robot --urdf " + dir + "/broken.urdf --robot-config robots/climber.yaml");
  EXPECT_EQ(r.exit_code, 65);
  EXPECT_TRUE(contains(r.output, "sfnn-bench: error: " + dir +
                                     "/broken.urdf:3:1: malformed XML: "
                                     "Error reading end tag."))
      << r.output;
}

TEST(RobotCli, ValidateKnowsTheRobotConfig) {
  const CommandResult r = run_cli("validate robots/climber.yaml");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(contains(r.output,
                       "robots/climber.yaml: ok, robot 'climber' (robots/climber.urdf): 7 "
                       "joints, 8 link ellipsoids"))
      << r.output;
}

TEST(RobotCli, ScanFromTheRobotCamera) {
  const std::string out = fresh_temp_dir();
  const CommandResult r = run_cli(
      "scan --scene scenes/girder_b.yaml --robot robots/climber.urdf "
      "--q 0,0,0,45,50,0,0 --threads 1 --out " +
      out);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(contains(r.output, "girder_b, camera of robot 'climber': ")) << r.output;
  // camera.yaml holds X_WC of eq. 2 at the default pose.
  const std::string camera = read_file(out + "/camera.yaml");
  EXPECT_TRUE(contains(camera, "translation: [1.57346852291077")) << camera;
  EXPECT_TRUE(std::filesystem::exists(out + "/depth_preview.png"));
}

TEST(RobotCli, ScanTakesTheRobotOrAnEyeNotBoth) {
  CommandResult r = run_cli(
      "scan --scene scenes/girder_b.yaml --robot robots/climber.urdf "
      "--eye 1,0,1 --target 2,0,1 --out " +
      fresh_temp_dir());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(contains(r.output,
                       "sfnn-bench: error: --robot and --eye/--target exclude each other: "
                       "the robot's camera gives the view"))
      << r.output;
  r = run_cli("scan --scene scenes/girder_b.yaml --q 0,0,0,0,0,0,0 --out " + fresh_temp_dir());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(contains(r.output, "sfnn-bench: error: --q needs --robot")) << r.output;
}

}  // namespace
}  // namespace sfnn::test

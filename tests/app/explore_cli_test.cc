// End-to-end tests of `sfnn-bench explore`: the files, their bytes across thread counts, the exit
// codes and messages.

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

#include "support/test_support.h"

namespace sfnn {
namespace {

using test::read_file;
using test::run_cli;
using test::source_path;

const std::string kLab = " --scenario " + source_path("configs/scenarios/lab_c.yaml");

TEST(ExploreCli, WritesTheTrialsFilesTheSameForAnyThreadCount) {
  const std::string dir = test::fresh_temp_dir();
  const auto a =
      run_cli("explore" + kLab + " --strategy sfnn --start 1 --threads 1 --out " + dir + "/a");
  ASSERT_EQ(a.exit_code, 0) << a.output;
  EXPECT_NE(a.output.find("lab_c sfnn from start 1: "), std::string::npos) << a.output;
  ASSERT_EQ(run_cli("explore" + kLab + " --strategy sfnn --start 1 --threads 2 --out " + dir + "/b")
                .exit_code,
            0);
  for (const char* name : {"steps.csv", "candidates.csv", "trial.yaml"}) {
    EXPECT_EQ(read_file(dir + "/a/" + name), read_file(dir + "/b/" + name)) << name;
  }
  EXPECT_TRUE(std::filesystem::exists(dir + "/a/timing.csv"));
  const std::string steps = read_file(dir + "/a/steps.csv");
  EXPECT_EQ(steps.rfind("scan,q1_deg,q2_deg,q3_deg,q4_deg,q5_deg,q6_deg,q7_deg,camera_x,", 0), 0u);
  const std::string yaml = read_file(dir + "/a/trial.yaml");
  for (const char* key : {"strategy: sfnn", "start: 1", "scans: ", "end: ", "collisions: 0",
                          "first_correct_detection: "}) {
    EXPECT_NE(yaml.find(key), std::string::npos) << key << "\n" << yaml;
  }
}

// A trial of a run over a family, replayed: `--scene FAMILY.yaml#I` puts the family's scenario on
// scene I, and `--start k` is the scene's start k, so the replay is the run's trial, file for
// file (the run numbers it start I * M + k over the scenes).
TEST(ExploreCli, ReplaysARunsTrialOnAFamilysScene) {
  const std::string dir = test::fresh_temp_dir();
  const std::string family = source_path("families/tunnel_a_like.yaml");
  const std::string scenario = source_path("configs/scenarios/tunnel_a_like.yaml");
  test::write_file(dir + "/run.yaml",
                   "experiment:\n  name: f\n  seed: 4\n  maps:\n    - {family: " + family +
                       ", scenes: 2, starts: 2, scenario: " + scenario +
                       ", set: {starts.difficulty_depth: 0}}\n  strategies: [sfnn]\n");
  ASSERT_EQ(run_cli("-q run " + dir + "/run.yaml --out " + dir + "/run").exit_code, 0);
  const auto replay = run_cli("explore --scenario " + scenario + " --scene '" + family +
                              "#1' --strategy sfnn --start 1 --seed 4 --out " + dir + "/replay");
  ASSERT_EQ(replay.exit_code, 0) << replay.output;
  EXPECT_NE(replay.output.find("tunnel_a_like_001 sfnn from start 1: "), std::string::npos)
      << replay.output;
  const std::string trial = dir + "/run/trials/tunnel_a_like/sfnn/start_3/";
  for (const char* name : {"steps.csv", "candidates.csv", "trial.yaml"}) {
    EXPECT_EQ(read_file(dir + "/replay/" + name), read_file(trial + name)) << name;
  }
  const auto missing = run_cli("explore --scenario " + scenario + " --scene '" + dir +
                               "/none.yaml#1' --strategy sfnn --start 1 --out " + dir + "/x");
  EXPECT_EQ(missing.exit_code, 66) << missing.output;
  EXPECT_NE(missing.output.find("--scene: scene family '" + dir + "/none.yaml' does not exist"),
            std::string::npos)
      << missing.output;
}

// The same start pose given in degrees gives the same trial, on an ideal sensor (a noisy one
// draws its noise from the start's own stream, which a pose given by hand has not).
TEST(ExploreCli, AStartGivenInDegreesIsTheSameTrial) {
  const std::string dir = test::fresh_temp_dir();
  const std::string tunnel = " --scenario " + source_path("configs/scenarios/tunnel_a.yaml");
  const auto a = run_cli("explore" + tunnel + " --strategy sfnn --start 1 --out " + dir + "/a");
  ASSERT_EQ(a.exit_code, 0) << a.output;
  const std::string yaml = read_file(dir + "/a/trial.yaml");
  const std::string q = yaml.substr(yaml.find("q_start_deg: [") + 14);
  std::string degrees = q.substr(0, q.find(']'));
  degrees.erase(std::remove(degrees.begin(), degrees.end(), ' '), degrees.end());
  const auto c =
      run_cli("explore" + tunnel + " --strategy sfnn --q " + degrees + " --out " + dir + "/c");
  ASSERT_EQ(c.exit_code, 0) << c.output;
  EXPECT_EQ(read_file(dir + "/a/steps.csv"), read_file(dir + "/c/steps.csv"));
  EXPECT_GT(std::count(degrees.begin(), degrees.end(), ','), 5);
}

TEST(ExploreCli, KeepsScansAndSavesTheMap) {
  const std::string dir = test::fresh_temp_dir();
  const auto r =
      run_cli("explore" + kLab + " --strategy nn --start 0 --keep-scans --save-map --out " + dir);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* name :
       {"scan_00_depth.png", "scan_00_depth_preview.png", "scan_00_planes.png", "map.ply"}) {
    EXPECT_TRUE(std::filesystem::exists(dir + "/" + name)) << name;
  }
  EXPECT_EQ(read_file(dir + "/map.ply").rfind("ply\nformat binary_little_endian 1.0\n", 0), 0u);
}

TEST(ExploreCli, ErrorsGiveTheirExitCodeAndMessage) {
  const std::string dir = test::fresh_temp_dir();
  auto r = run_cli("explore" + kLab + " --strategy sfnn --out " + dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("give one of --start K and --q DEG,..."), std::string::npos) << r.output;
  r = run_cli("explore" + kLab + " --strategy fastest --start 0 --out " + dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("unknown strategy 'fastest' (known: sfnn, rand, nn, nnb, sampled_nbv"),
            std::string::npos)
      << r.output;
  r = run_cli("explore" + kLab + " --strategy sfnn --start 10 --out " + dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("start 10: scenario 'lab_c' has starts 0 to 9"), std::string::npos)
      << r.output;
  r = run_cli("explore" + kLab + " --strategy sfnn --q 0,0,0 --out " + dir);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  test::write_file(
      dir + "/bad.yaml",
      "scenario:\n  name: bad\n  scene: " + source_path("scenes/lab_c.yaml") +
          "\n  robot: " + source_path("robots/climber.urdf") +
          "\n  c_max: many\n  starts: {protocol: listed, poses: [[0, 0, 0, 45, 50, 0, 0]]}\n");
  r = run_cli("explore --scenario " + dir + "/bad.yaml --strategy sfnn --start 0 --out " + dir);
  EXPECT_EQ(r.exit_code, 65) << r.output;
  EXPECT_NE(r.output.find("bad.yaml:5:10: key 'scenario.c_max': expected"), std::string::npos)
      << r.output;
  r = run_cli("explore --scenario " + dir + "/none.yaml --strategy sfnn --start 0 --out " + dir);
  EXPECT_EQ(r.exit_code, 66) << r.output;
  r = run_cli("validate " + source_path("configs/scenarios/girder_b.yaml"));
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("scenario 'girder_b': scene 'girder_b', base 'floor_before_manhole', 20 "
                          "starts (near_feature, the first in "),
            std::string::npos)
      << r.output;
}

}  // namespace
}  // namespace sfnn

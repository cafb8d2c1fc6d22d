// End-to-end tests of `sfnn-bench scan` and `sfnn-bench scene`: the files a user gets, the exit
// codes and the messages.

#include <gtest/gtest.h>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <map>

#include "render/image_io.h"
#include "support/test_support.h"

namespace sfnn {
namespace {

namespace fs = std::filesystem;
using test::run_cli;
using test::source_path;

TEST(ScanCli, AScanKilledAtAnyMomentLeavesWholeFilesAndItsManifestOnlyWhenDone) {
  const std::string dir = test::fresh_temp_dir();
  const std::string scene = source_path("scenes/girder_b.yaml");
  const char* const outputs[] = {"depth.png",          "depth_preview.png", "labels.png",
                                 "labels_preview.png", "cloud.pcd",         "camera.yaml"};
  ASSERT_EQ(run_cli("-q scan --scene " + scene + " --out " + dir + "/reference").exit_code, 0);
  std::map<std::string, std::string> reference;
  for (const char* name : outputs) reference[name] = test::read_file(dir + "/reference/" + name);
  const std::string out = dir + "/killed";
  // The same scan again and again into one folder, killed after 0 to 1.5 s (start-up, render,
  // perception of the cloud, writing): whatever is there is a whole file of that scan.
  for (int delay_ms = 0; delay_ms <= 1500; delay_ms += 100) {
    const pid_t child = test::spawn_cli({"-q", "scan", "--scene", scene, "--out", out});
    ASSERT_GT(child, 0);
    usleep(delay_ms * 1000);
    kill(child, SIGKILL);
    waitpid(child, nullptr, 0);
    for (const char* name : outputs) {
      if (fs::exists(out + "/" + name)) {
        EXPECT_EQ(test::read_file(out + "/" + name), reference[name])
            << name << " is not whole after a kill at " << delay_ms << " ms";
      } else {
        EXPECT_FALSE(fs::exists(out + "/scan.yaml"))
            << "scan.yaml without " << name << " after a kill at " << delay_ms << " ms";
      }
    }
  }
  // The next scan clears what a killed one left (its temporaries too) and finishes.
  ASSERT_EQ(run_cli("-q scan --scene " + scene + " --out " + out).exit_code, 0);
  for (const char* name : outputs) EXPECT_EQ(test::read_file(out + "/" + name), reference[name]);
  for (const auto& entry : fs::directory_iterator(out)) {
    EXPECT_EQ(entry.path().filename().string().rfind(".tmp-", 0), std::string::npos)
        << entry.path();
  }
}

TEST(ScanCli, WritesEveryOutputFile) {
  const std::string out = test::fresh_temp_dir();
  const auto r = run_cli("scan --scene " + source_path("scenes/girder_b.yaml") + " --out " + out);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* name : {"depth.png", "depth_preview.png", "labels.png", "labels_preview.png",
                           "cloud.pcd", "camera.yaml", "scan.yaml"}) {
    EXPECT_TRUE(fs::exists(out + "/" + name)) << name;
  }
  int w = 0, h = 0;
  const auto depth = render::read_depth_png(out + "/depth.png", &w, &h);
  EXPECT_EQ(w, 640);
  EXPECT_EQ(h, 480);
  // The centre ray from (1.8, 0, 0.75) meets the manhole plate's front face at x = 4.494: through
  // the hole, so the centre pixel reads the far tunnel beyond range; a pixel on the plate just
  // below the hole reads the plate's distance (2.694 m along the axis) to the millimetre.
  EXPECT_EQ(depth[240 * 640 + 320], 0.0f);
  EXPECT_NEAR(depth[380 * 640 + 320], 2.694, 1e-3);
  const std::string pcd = test::read_file(out + "/cloud.pcd");
  EXPECT_NE(pcd.find("WIDTH 640\nHEIGHT 480\n"), std::string::npos);
  EXPECT_NE(pcd.find("VERSION 0.7"), std::string::npos);
  const std::string camera = test::read_file(out + "/camera.yaml");
  EXPECT_NE(camera.find("translation: [1.8, 0, 0.75]"), std::string::npos) << camera;
}

TEST(ScanCli, EyeAndTargetOverrideTheDefaultView) {
  const std::string out = test::fresh_temp_dir();
  // Straight down at the floor from 1.2 m: every pixel of the centre row reads about 1.2 m.
  const auto r = run_cli("scan --scene " + source_path("scenes/lab_c.yaml") +
                         " --eye 2,0,0.9 --target 2,0,0 --out " + out);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  int w = 0, h = 0;
  const auto depth = render::read_depth_png(out + "/depth.png", &w, &h);
  EXPECT_NEAR(depth[240 * 640 + 320], 0.9, 1e-3);
}

TEST(ScanCli, SameSeedGivesTheSameBytesForAnyThreadCount) {
  const std::string dir = test::fresh_temp_dir();
  const std::string common =
      "scan --scene " + source_path("scenes/girder_b.yaml") + " --noise structured_light --seed 5";
  ASSERT_EQ(run_cli(common + " --threads 1 --out " + dir + "/a").exit_code, 0);
  ASSERT_EQ(run_cli(common + " --threads 2 --out " + dir + "/b").exit_code, 0);
  ASSERT_EQ(run_cli("scan --scene " + source_path("scenes/girder_b.yaml") +
                    " --noise structured_light --seed 6 --out " + dir + "/c")
                .exit_code,
            0);
  for (const char* name : {"depth.png", "labels.png", "cloud.pcd", "camera.yaml", "scan.yaml"}) {
    EXPECT_EQ(test::read_file(dir + "/a/" + name), test::read_file(dir + "/b/" + name)) << name;
  }
  EXPECT_NE(test::read_file(dir + "/a/depth.png"), test::read_file(dir + "/c/depth.png"));
}

TEST(ScanCli, PlyMeshSceneRendersLikeTheGeneratedOne) {
  const std::string dir = test::fresh_temp_dir();
  ASSERT_EQ(
      run_cli("scene --scene " + source_path("scenes/tunnel_a.yaml") + " --out " + dir + "/mesh")
          .exit_code,
      0);
  const auto a = run_cli("scan --scene " + dir + "/mesh/tunnel_a.yaml --out " + dir + "/ply");
  ASSERT_EQ(a.exit_code, 0) << a.output;
  ASSERT_EQ(
      run_cli("scan --scene " + source_path("scenes/tunnel_a.yaml") + " --out " + dir + "/gen")
          .exit_code,
      0);
  int w = 0, h = 0;
  const auto ply = render::read_depth_png(dir + "/ply/depth.png", &w, &h);
  const auto gen = render::read_depth_png(dir + "/gen/depth.png", &w, &h);
  std::size_t same = 0;
  for (std::size_t i = 0; i < ply.size(); ++i) same += std::abs(ply[i] - gen[i]) <= 0.0011f;
  EXPECT_GE(same, ply.size() * 999 / 1000);
}

TEST(ScanCli, ShippedPlySceneScans) {
  const std::string out = test::fresh_temp_dir();
  const auto r = run_cli("scan --scene " + source_path("scenes/lab_c_mesh.yaml") + " --out " + out);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("lab_c_mesh: "), std::string::npos) << r.output;
}

TEST(ScanCli, MissingSceneIsExit66) {
  const auto r = run_cli("scan --scene /nonexistent.yaml --out " + test::fresh_temp_dir());
  EXPECT_EQ(r.exit_code, 66);
  EXPECT_NE(r.output.find("sfnn-bench: error: config file '/nonexistent.yaml' does not exist"),
            std::string::npos)
      << r.output;
}

TEST(ScanCli, BadSceneIsExit65WithTheKey) {
  const std::string dir = test::fresh_temp_dir();
  const std::string scene = dir + "/bad.yaml";
  test::write_file(
      scene,
      "scene:\n  name: bad\n  default_view: {eye: [0.5, 0, 0.5], target: [3, 0, 0.5]}\n"
      "  box_girder:\n    tunnel: {width: 1.2, height: 1.0, length: four}\n");
  const auto r = run_cli("scan --scene " + scene + " --out " + dir + "/out");
  EXPECT_EQ(r.exit_code, 65);
  EXPECT_NE(r.output.find(scene + ":5:47: key 'scene.box_girder.tunnel.length': expected a "
                                  "number from 0.5 to 500 in metres, got \"four\""),
            std::string::npos)
      << r.output;
}

TEST(ScanCli, UsageErrorsAreExit2) {
  const std::string scene = source_path("scenes/lab_c.yaml");
  const std::string out = test::fresh_temp_dir();
  auto r = run_cli("scan --scene " + scene);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("--out is required"), std::string::npos) << r.output;
  r = run_cli("scan --scene " + scene + " --eye 1,0,0.5 --out " + out);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("--eye and --target go together"), std::string::npos) << r.output;
  r = run_cli("scan --scene " + scene + " --eye 1,0 --target 2,0,0 --out " + out);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("--eye: expected X,Y,Z (three numbers in metres), got \"1,0\""),
            std::string::npos)
      << r.output;
  r = run_cli("scan --scene " + scene + " --noise kinect --out " + out);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("unknown noise model 'kinect' (known: none, structured_light)"),
            std::string::npos)
      << r.output;
  r = run_cli("frobnicate");
  EXPECT_EQ(r.exit_code, 2);
}

TEST(ScanCli, UnwritableOutputIsExit74) {
  const std::string dir = test::fresh_temp_dir();
  test::write_file(dir + "/file", "not a folder");
  const auto r =
      run_cli("scan --scene " + source_path("scenes/lab_c.yaml") + " --out " + dir + "/file/out");
  EXPECT_EQ(r.exit_code, 74);
  EXPECT_NE(r.output.find(dir + "/file/out: cannot create output folder"), std::string::npos)
      << r.output;
}

TEST(ScanCli, HelpIsExit0) {
  for (const char* command : {"--help", "scan --help", "scene --help", "validate --help"}) {
    const auto r = run_cli(command);
    EXPECT_EQ(r.exit_code, 0) << command;
    EXPECT_NE(r.output.find("Usage:"), std::string::npos) << command;
  }
}

}  // namespace
}  // namespace sfnn

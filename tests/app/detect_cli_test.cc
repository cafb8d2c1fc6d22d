// End-to-end tests of `sfnn-bench detect` and `detect-sweep`: the files, exit codes and messages.

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <sstream>

#include "support/test_support.h"

namespace sfnn {
namespace {

namespace fs = std::filesystem;
using test::read_file;
using test::run_cli;
using test::source_path;

TEST(DetectCli, WritesPlanesAndScoredDetections) {
  const std::string out = test::fresh_temp_dir();
  const auto r = run_cli("detect --scene " + source_path("scenes/girder_b.yaml") + " --out " + out);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("tunnel found (1.8 x 1.5 m); manhole found"), std::string::npos)
      << r.output;
  const std::string csv = read_file(out + "/planes.csv");
  EXPECT_EQ(csv.find("id,point_x,point_y,point_z,normal_x,normal_y,normal_z,offset,area,"), 0u);
  // The largest plane is the manhole plate's front face at x = 4.494, facing -x.
  EXPECT_NE(csv.find("\n0,4.49"), std::string::npos) << csv;
  EXPECT_NE(csv.find(",-1.000000,"), std::string::npos) << csv;
  const std::string png = read_file(out + "/planes.png");
  ASSERT_GT(png.size(), 24u);
  EXPECT_EQ(png.substr(1, 3), "PNG");
  const std::string yaml = read_file(out + "/detection.yaml");
  for (const char* text : {"tunnel:\n    found: true", "manhole:\n    status: found",
                           "visible: true", "correct: true"}) {
    EXPECT_NE(yaml.find(text), std::string::npos) << text << "\n" << yaml;
  }
  EXPECT_EQ(yaml.find("correct: false"), std::string::npos) << yaml;
  // Stage times live apart, so that the results are the same bytes on every run.
  EXPECT_EQ(yaml.find("time_ms"), std::string::npos) << yaml;
  EXPECT_NE(read_file(out + "/timing.yaml").find("time_ms:\n  cloud: "), std::string::npos);
}

TEST(DetectCli, LookingAtAWallFindsNothing) {
  const std::string out = test::fresh_temp_dir();
  const auto r = run_cli("detect --scene " + source_path("scenes/girder_b.yaml") +
                         " --eye 2,0,0.75 --target 2,1,0.75 --out " + out);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string yaml = read_file(out + "/detection.yaml");
  EXPECT_NE(
      yaml.find("tunnel:\n    found: false\n    reason: 1 wall(s) of at least 0.15 m^2, 4 needed"),
      std::string::npos)
      << yaml;
  EXPECT_NE(yaml.find("status: none"), std::string::npos) << yaml;
}

TEST(DetectCli, ErrorsGiveTheirExitCodeAndMessage) {
  const std::string dir = test::fresh_temp_dir();
  const std::string scene =
      " --scene " + source_path("scenes/girder_b.yaml") + " --out " + dir + "/o";
  auto r = run_cli("detect" + scene + " --eye 1,0,0.7");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("--eye and --target go together"), std::string::npos) << r.output;
  r = run_cli("detect" + scene + " --perception-config " + dir + "/none.yaml");
  EXPECT_EQ(r.exit_code, 66) << r.output;
  test::write_file(dir + "/bad.yaml", "perception:\n  planes:\n    min_inliers: many\n");
  r = run_cli("detect" + scene + " --perception-config " + dir + "/bad.yaml");
  EXPECT_EQ(r.exit_code, 65) << r.output;
  EXPECT_NE(r.output.find("bad.yaml:3:18: key 'perception.planes.min_inliers': expected a positive "
                          "integer (pixels), got \"many\""),
            std::string::npos)
      << r.output;
  test::write_file(dir + "/bad_detection.yaml", "detection:\n  tunnel:\n    width: [2, 1]\n");
  r = run_cli("detect" + scene + " --detection-config " + dir + "/bad_detection.yaml");
  EXPECT_EQ(r.exit_code, 65) << r.output;
  EXPECT_NE(r.output.find("key 'detection.tunnel.width': expected [min, max] with min <= max"),
            std::string::npos)
      << r.output;
  r = run_cli("detect-sweep" + scene + " --views 0");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  r = run_cli("detect-sweep" + scene);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("--views is required"), std::string::npos) << r.output;
  r = run_cli("detect-sweep" + scene + " --views 2 --margin 1");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("--margin 1 leaves no room inside the tunnel"), std::string::npos)
      << r.output;
}

TEST(DetectCli, TheRobotsCameraGivesTheView) {
  const std::string out = test::fresh_temp_dir();
  auto r = run_cli("detect --scene " + source_path("scenes/girder_b.yaml") + " --robot " +
                   source_path("robots/climber.urdf") + " --out " + out);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("girder_b, camera of robot 'climber': "), std::string::npos) << r.output;
  EXPECT_NE(read_file(out + "/detection.yaml").find("robot: climber"), std::string::npos);
  r = run_cli("detect --scene " + source_path("scenes/girder_b.yaml") + " --q 1,2 --out " + out);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("--q needs --robot"), std::string::npos) << r.output;
  r = run_cli("detect --scene " + source_path("scenes/girder_b.yaml") + " --robot " +
              source_path("robots/climber.urdf") + " --eye 1,0,1 --target 2,0,1 --out " + out);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("--robot and --eye/--target exclude each other"), std::string::npos);
}

TEST(DetectCli, SweepNeedsATunnelInTheGroundTruth) {
  // lab_c's mesh with a sidecar that has no tunnel.
  const std::string dir = test::fresh_temp_dir();
  fs::copy_file(source_path("scenes/meshes/lab_c.ply"), dir + "/lab_c.ply");
  std::istringstream truth(read_file(source_path("scenes/meshes/lab_c.gt.yaml")));
  std::string line, kept;
  bool skipping = false;
  while (std::getline(truth, line)) {
    if (line == "  tunnel:")
      skipping = true;
    else if (skipping && line.rfind("    ", 0) != 0)
      skipping = false;
    if (!skipping) kept += line + "\n";
  }
  test::write_file(dir + "/lab_c.gt.yaml", kept);
  std::string scene = read_file(source_path("scenes/lab_c_mesh.yaml"));
  for (const char* name : {"lab_c.ply", "lab_c.gt.yaml"}) {
    scene.replace(scene.find(std::string("meshes/") + name), 7, "");
  }
  test::write_file(dir + "/scene.yaml", scene);
  const auto r =
      run_cli("detect-sweep --scene " + dir + "/scene.yaml --views 2 --out " + dir + "/o");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(
      r.output.find("scene 'lab_c_mesh' has no tunnel in its ground truth: detect-sweep draws "
                    "its views inside the tunnel"),
      std::string::npos)
      << r.output;
}

TEST(DetectCli, ValidateKnowsBothConfigs) {
  const auto r = run_cli("validate " + source_path("configs/perception.yaml") + " " +
                         source_path("configs/detection.yaml"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("perception.yaml: ok, perception: area by footprint"), std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("detection.yaml: ok, detection: tunnel width 0.8-3 m, height 0.8-3 m"),
            std::string::npos)
      << r.output;
}

TEST(DetectCli, SweepTablesAreTheSameForAnyThreadCount) {
  const std::string dir = test::fresh_temp_dir();
  const std::string common = "detect-sweep --scene " + source_path("scenes/girder_b.yaml") +
                             " --views 12 --seed 4 --max-yaw-deg 20 --noise structured_light";
  const auto a = run_cli(common + " --threads 1 --out " + dir + "/a");
  ASSERT_EQ(a.exit_code, 0) << a.output;
  ASSERT_EQ(run_cli(common + " --threads 2 --out " + dir + "/b").exit_code, 0);
  EXPECT_NE(a.output.find("girder_b: tunnel 12 views"), std::string::npos) << a.output;
  for (const char* name :
       {"views.csv", "precision_recall.csv", "errors.csv", "timing.csv", "sweep.yaml"}) {
    EXPECT_TRUE(fs::exists(dir + "/a/" + name)) << name;
  }
  // Every result file is the same bytes; only timing.csv holds measurements that vary.
  for (const char* name : {"views.csv", "precision_recall.csv", "errors.csv", "sweep.yaml"}) {
    EXPECT_EQ(read_file(dir + "/a/" + name), read_file(dir + "/b/" + name)) << name;
  }
  const std::string pr = read_file(dir + "/a/precision_recall.csv");
  EXPECT_EQ(pr.find("feature,views,visible,found,true_positives,false_positives,precision,recall\n"
                    "tunnel,12,"),
            0u)
      << pr;
  // Views down the tunnel within 20 degrees: most see the whole tunnel.
  const auto views = read_file(dir + "/a/views.csv");
  EXPECT_EQ(std::count(views.begin(), views.end(), '\n'), 13);
}

// Splits one CSV line into its cells.
std::vector<std::string> cells(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream in(line);
  std::string cell;
  while (std::getline(in, cell, ',')) out.push_back(cell);
  if (!line.empty() && line.back() == ',') out.emplace_back();
  return out;
}

// The value after "key: " in a YAML text (the first occurrence after `after`).
std::string yaml_value(const std::string& yaml, const std::string& key, const std::string& after) {
  const std::size_t from = yaml.find(after);
  const std::size_t at = yaml.find(key + ": ", from == std::string::npos ? 0 : from);
  if (at == std::string::npos) return "";
  const std::size_t start = at + key.size() + 2;
  return yaml.substr(start, yaml.find('\n', start) - start);
}

TEST(DetectCli, ASweepsViewIsReplayedExactlyNoiseIncluded) {
  const std::string dir = test::fresh_temp_dir();
  const auto sweep = run_cli(
      "detect-sweep --scene " + source_path("scenes/girder_b.yaml") +
      " --views 8 --seed 3 --max-yaw-deg 20 --noise structured_light --out " + dir + "/sweep");
  ASSERT_EQ(sweep.exit_code, 0) << sweep.output;
  std::stringstream rows(read_file(dir + "/sweep/views.csv"));
  std::string line;
  std::getline(rows, line);
  const std::vector<std::string> header = cells(line);
  const auto column = [&header](const std::string& name) {
    return static_cast<std::size_t>(std::find(header.begin(), header.end(), name) - header.begin());
  };
  int replayed = 0, with_detections = 0;
  while (std::getline(rows, line)) {
    const std::vector<std::string> row = cells(line);
    with_detections +=
        row[column("tunnel_found")] == "1" || row[column("manhole_status")] != "none";
    const std::string view = row[column("view")];
    const auto r = run_cli("detect --sweep " + dir + "/sweep --view " + view + " --out " + dir +
                           "/view" + view);
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const std::string yaml = read_file(dir + "/view" + view + "/detection.yaml");
    EXPECT_EQ(yaml_value(yaml, "noise", ""), "structured_light");
    EXPECT_EQ(yaml_value(yaml, "view", ""), view);
    EXPECT_EQ(yaml_value(yaml, "planes", ""), row[column("planes")]) << "view " << view;
    EXPECT_EQ(yaml_value(yaml, "found", "tunnel:"),
              row[column("tunnel_found")] == "1" ? "true" : "false");
    if (row[column("tunnel_found")] == "1") {
      EXPECT_NEAR(std::stod(yaml_value(yaml, "width", "tunnel:")),
                  std::stod(row[column("tunnel_width")]), 1e-5);
    }
    EXPECT_EQ(yaml_value(yaml, "status", "manhole:"), row[column("manhole_status")]);
    ++replayed;
  }
  EXPECT_EQ(replayed, 8);
  EXPECT_GT(with_detections, 0);

  auto r = run_cli("detect --sweep " + dir + "/sweep --view 8 --out " + dir + "/x");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("--view 8: the sweep in '" + dir + "/sweep' has views 0 to 7"),
            std::string::npos)
      << r.output;
  r = run_cli("detect --sweep " + dir + "/sweep --view 1 --seed 4 --out " + dir + "/x");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("--seed cannot go with --sweep"), std::string::npos) << r.output;
  r = run_cli("detect --sweep " + dir + "/sweep --out " + dir + "/x");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("--sweep and --view go together"), std::string::npos) << r.output;
  r = run_cli("detect --sweep " + dir + "/nowhere --view 0 --out " + dir + "/x");
  EXPECT_EQ(r.exit_code, 66) << r.output;
}

}  // namespace
}  // namespace sfnn

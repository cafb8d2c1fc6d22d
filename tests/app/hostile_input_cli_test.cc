// Issue 10's hostile inputs through the CLI: each once crashed, aborted, hung or was wrongly
// accepted; each must now give one line naming the file (and line, key or option), what was
// expected, and the documented exit code (2 usage, 65 bad data, 66 missing input).

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <algorithm>
#include <cerrno>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <regex>
#include <string>
#include <vector>

#include "support/test_support.h"

namespace sfnn {
namespace {

using test::run_cli;
using test::source_path;

// The first line of the output, after sfnn-bench's "sfnn-bench: error: " prefix if any.
std::string first_line(const std::string& output) {
  std::string line = output.substr(0, output.find('\n'));
  const std::string prefix = "sfnn-bench: error: ";
  return line.rfind(prefix, 0) == 0 ? line.substr(prefix.size()) : line;
}

struct Expected {
  int exit_code;
  std::string message;
};

void expect_refused(const std::string& arguments, const Expected& expected) {
  const test::CommandResult r = run_cli("-q " + arguments);
  EXPECT_EQ(r.exit_code, expected.exit_code) << arguments << "\n" << r.output;
  EXPECT_EQ(first_line(r.output), expected.message) << arguments;
}

// A copy of `source` (a shipped file) with `from` replaced by `to`, in `dir`.
std::string edited_copy(const std::string& source, const std::string& dir, const std::string& name,
                        const std::string& from, const std::string& to) {
  std::string text = test::read_file(source_path(source));
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from << " not in " << source;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  test::write_file(dir + "/" + name, text);
  return dir + "/" + name;
}

TEST(HostileInputCli, ThreadCountsAndSeedsOutOfRangeAreUsageErrors) {
  const std::string scan =
      "scan --scene " + source_path("scenes/lab_c.yaml") + " --out " + test::fresh_temp_dir();
  // --threads 100000 segfaulted in libgomp; 10000 failed with exit 1.
  for (const char* threads : {"100000", "10000", "-1"}) {
    expect_refused(
        scan + " --threads " + threads,
        {2, std::string("--threads: expected a thread count from 0 (every core) to 256, got ") +
                threads});
  }
  // -1 and 2^64 were accepted as 2^64 - 1 and recorded as "seed: -1".
  for (const char* seed : {"-1", "18446744073709551616", "+3", "1e3"}) {
    expect_refused(
        scan + " --seed " + seed,
        {2, std::string("--seed: expected a seed from 0 to 18446744073709551615, got \"") + seed +
                "\""});
  }
  // An explicit --noise none was silently overridden by --noise-config.
  expect_refused(
      scan + " --noise none --noise-config " + source_path("configs/noise/structured_light.yaml"),
      {2, "--noise excludes --noise-config"});
  // CLI11's NonNegativeNumber printed a 309-digit bound for --start -1.
  expect_refused("explore --scenario " + source_path("configs/scenarios/lab_c.yaml") +
                     " --strategy sfnn --start -1 --out " + test::fresh_temp_dir(),
                 {2, "--start: expected a whole number from 0, got \"-1\""});
  const std::string run =
      "run " + source_path("configs/table2_ci.yaml") + " --out " + test::fresh_temp_dir() + "/run";
  expect_refused(run + " --threads 100000",
                 {2, "--threads: expected a thread count from 0 (every core) to 256, got 100000"});
}

TEST(HostileInputCli, PosesThatAreNotFiniteOrFarOutsideTheSceneAreRefused) {
  const std::string dir = test::fresh_temp_dir();
  const std::string lab = source_path("scenes/lab_c.yaml");
  // Embree aborted (exit 134) on these.
  expect_refused("scan --scene " + lab + " --eye 1e20,0,0.5 --target 1,0,0.5 --out " + dir,
                 {2,
                  "--eye: expected a point within 5 m of scene 'lab_c' (x -5 to 9, y -5.65 to "
                  "5.65, z -5.05 to 6.05)"});
  expect_refused("scan --scene " + lab + " --eye 1,0,0.5 --target nan,0,0.5 --out " + dir,
                 {2, "--target: expected X,Y,Z (three numbers in metres), got \"nan,0,0.5\""});
  const std::string eye = edited_copy("scenes/lab_c.yaml", dir, "eye.yaml", "eye: [0.5, 0.0, 0.5]",
                                      "eye: [1e308, 0, 0.5]");
  expect_refused("validate " + eye,
                 {65, eye + ":8:10: key 'scene.default_view.eye': expected a point within 5 m of "
                            "scene 'lab_c' (x -5 to 9, y -5.65 to 5.65, z -5.05 to 6.05)"});
  const std::string base = edited_copy("scenes/lab_c.yaml", dir, "base.yaml",
                                       "point: [0.6, 0.0, 0.0]", "point: [0.6, 1e308, 0.0]");
  expect_refused("validate " + base,
                 {65, base + ":12:14: key 'scene.bases[0].point': expected a point within 5 m of "
                             "scene 'lab_c' (x -5 to 9, y -5.65 to 5.65, z -5.05 to 6.05)"});
  // The range checks of detect-sweep let NaN through before.
  const std::string sweep = "detect-sweep --scene " + lab + " --views 2 --out " + dir + "/sweep";
  // CLI11 said "Could not convert: --views = 1e9" before.
  const std::string sweep_views =
      "detect-sweep --scene " + lab + " --out " + dir + "/sweep --views ";
  expect_refused(sweep_views + "1e9",
                 {2, "--views: expected a whole number of views from 1 to 1000000, got \"1e9\""});
  expect_refused(
      sweep_views + "99999999999",
      {2, "--views: expected a whole number of views from 1 to 1000000, got \"99999999999\""});
  expect_refused(sweep + " --margin nan", {2, "--margin must be a positive number of metres"});
  expect_refused(sweep + " --max-yaw-deg nan",
                 {2, "--max-yaw-deg must be a number of degrees from 0 to 180"});
  expect_refused(sweep + " --max-pitch-deg nan",
                 {2, "--max-pitch-deg must be a number of degrees from 0 to 89"});
}

TEST(HostileInputCli, GeneratedDetailAndMapsAreBoundedBeforeWorkStarts) {
  // A girder at every allowed maximum ended in std::bad_alloc after several GB, or ran minutes.
  const std::string dir = test::fresh_temp_dir();
  const std::string big = edited_copy("scenes/girder_b.yaml", dir, "big.yaml",
                                      "width: 1.8\n      height: 1.5\n      length: 12.0",
                                      "width: 20\n      height: 20\n      length: 500");
  const std::string rust =
      edited_copy("scenes/girder_b.yaml", dir, "rust.yaml", "cell: 0.05", "cell: 0.005");
  std::string text = test::read_file(rust);
  text.replace(text.find("width: 1.8\n      height: 1.5\n      length: 12.0"), 45,
               "width: 20\n      height: 20\n      length: 500");
  test::write_file(rust, text);
  const test::CommandResult r = run_cli("validate " + rust);
  EXPECT_EQ(r.exit_code, 65) << r.output;
  EXPECT_TRUE(std::regex_search(
      first_line(r.output), std::regex(":[0-9]+:[0-9]+: key 'scene.box_girder.rust.cell': expected "
                                       "a cell of at least 0.0447 m \\(at most 2e\\+07 rust "
                                       "cells over these walls\\), got 0.005$")))
      << r.output;
  const std::string rivets = dir + "/rivets.yaml";
  text = test::read_file(big);
  text.replace(text.find("pitch: 0.08 "), 12, "pitch: 0.0001 ");
  text.replace(text.find("radius: 0.008"), 13, "radius: 0.00001");
  test::write_file(rivets, text);
  const test::CommandResult many = run_cli("validate " + rivets);
  EXPECT_EQ(many.exit_code, 65) << many.output;
  EXPECT_TRUE(std::regex_search(first_line(many.output),
                                std::regex("key 'scene.box_girder.rivets.pitch': expected at most "
                                           "1e\\+06 rivets; these pitches give [0-9.]+e\\+06$")))
      << many.output;
  // The map of a scenario over the big girder at 2 cm cells: 25 * 10^9 cells.
  std::string scenario_text = test::read_file(source_path("configs/scenarios/girder_b.yaml"));
  scenario_text.replace(scenario_text.find("../../scenes/girder_b.yaml"), 26, big);
  for (std::size_t at; (at = scenario_text.find("../../")) != std::string::npos;) {
    scenario_text.replace(at, 6, source_path("") + "/");
  }
  const std::string scenario = dir + "/scenario.yaml";
  test::write_file(scenario, scenario_text);
  const test::CommandResult map = run_cli("validate " + scenario);
  EXPECT_EQ(map.exit_code, 65) << map.output;
  EXPECT_TRUE(std::regex_search(first_line(map.output),
                                std::regex("^" + scenario +
                                           ": key 'scenario.map.resolution': a 0.0[0-9]+ "
                                           "m grid over .* cells, more than the limit of 2\\^32")))
      << map.output;
}

TEST(HostileInputCli, ASceneNameCannotWriteOutsideTheOutputFolder) {
  const std::string dir = test::fresh_temp_dir();
  for (const char* name : {"../escaped", "/tmp/absolute", ".hidden", ""}) {
    const std::string scene = edited_copy("scenes/lab_c.yaml", dir, "named.yaml", "name: lab_c",
                                          std::string("name: \"") + name + "\"");
    expect_refused("scene --scene " + scene + " --out " + dir + "/out",
                   {65, scene +
                            ":5:9: key 'scene.name': expected a name of letters, digits, '_', "
                            "'-' and '.' (not first), at most 100 characters, got \"" +
                            name + "\""});
  }
  EXPECT_FALSE(std::filesystem::exists(dir + "/escaped.ply"));
}

TEST(HostileInputCli, FilesThatAreNotRegularFilesAreMissingInput) {
  const std::string dir = test::fresh_temp_dir();
  // /dev/zero was read until memory ran out; a FIFO blocked forever; a folder was "bad data".
  expect_refused("validate /dev/zero",
                 {66, "config file '/dev/zero' is not a regular file (a device, FIFO or socket)"});
  ASSERT_EQ(mkfifo((dir + "/fifo.yaml").c_str(), 0600), 0) << std::strerror(errno);
  expect_refused("validate " + dir + "/fifo.yaml",
                 {66, "config file '" + dir +
                          "/fifo.yaml' is not a regular file (a device, FIFO "
                          "or socket)"});
  expect_refused("validate " + dir, {66, "config file '" + dir + "' is a folder, not a file"});
}

TEST(HostileInputCli, ASecondYamlDocumentIsRefused) {
  const std::string path = test::fresh_temp_dir() + "/two.yaml";
  test::write_file(path, test::read_file(source_path("configs/cameras/structure_sensor.yaml")) +
                             "---\ncamera: {}\n");
  const test::CommandResult r = run_cli("validate " + path);
  EXPECT_EQ(r.exit_code, 65) << r.output;
  EXPECT_TRUE(std::regex_search(
      first_line(r.output),
      std::regex("^" + path + ":[0-9]+: a second YAML document; a config file holds one")))
      << r.output;
}

TEST(HostileInputCli, ADocumentStartingWithACommaEndsWithAMessage) {
  // Found by the config fuzzer: yaml-cpp's LoadAll looped here, growing past 3 GB.
  const std::string path = test::fresh_temp_dir() + "/comma.yaml";
  test::write_file(path, ", 0.11]\n");
  const test::CommandResult r = run_cli("validate " + path);
  EXPECT_EQ(r.exit_code, 65) << r.output;
  EXPECT_NE(r.output.find(path + ":1:1: expected a config file with one of the top-level keys"),
            std::string::npos)
      << r.output;
}

TEST(HostileInputCli, UrdfsThatOverflowedOrWereWronglyAcceptedAreRefused) {
  const std::string dir = test::fresh_temp_dir();
  test::write_file(dir + "/climber.yaml", test::read_file(source_path("robots/climber.yaml")));
  const std::string urdf = test::read_file(source_path("robots/climber.urdf"));
  auto robot = [&](const std::string& name, const std::string& text) {
    test::write_file(dir + "/" + name, text);
    return "robot --urdf " + dir + "/" + name + " --robot-config " + dir + "/climber.yaml";
  };
  auto replaced = [&](const std::string& from, const std::string& to) {
    std::string text = urdf;
    const std::size_t at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    return at == std::string::npos ? text : text.replace(at, from.size(), to);
  };
  // TinyXML overflowed the stack on this.
  std::string deep = "<robot name=\"deep\">";
  for (int i = 0; i < 100000; ++i) deep += "<a>";
  for (int i = 0; i < 100000; ++i) deep += "</a>";
  expect_refused(robot("deep.urdf", deep + "</robot>"),
                 {65, dir + "/deep.urdf:1: elements nested more than 32 deep; a URDF needs 5"});
  // Markup after the root is kept by TinyXML as another node; text ends its parse silently, so
  // the climber was accepted with "junk" after </robot>.
  const std::string after_urdf =
      ":" + std::to_string(std::count(urdf.begin(), urdf.end(), '\n') + 1) +
      ": content after the <robot> element; a URDF holds one <robot> and nothing after it";
  expect_refused(robot("junk.urdf", urdf + "<junk/>\n"), {65, dir + "/junk.urdf" + after_urdf});
  expect_refused(robot("text_after.urdf", urdf + "\t junk\n"),
                 {65, dir + "/text_after.urdf" + after_urdf});
  expect_refused(robot("text_at_end.urdf", urdf + "  </robot>"),
                 {65, dir + "/text_at_end.urdf" + after_urdf});
  // "document empty" before.
  expect_refused(robot("text.urdf", "not xml at all\n"),
                 {65, dir + "/text.urdf: not XML: expected a URDF, an XML file whose first element "
                            "is <robot name=\"...\">"});
  // Passed urdfdom and made Embree abort later.
  const std::size_t origin = urdf.find("<joint");
  const std::size_t origin_xyz = urdf.find("<origin xyz=\"", origin);
  const std::string joint_origin =
      urdf.substr(origin_xyz, urdf.find('"', origin_xyz + 13) + 1 - origin_xyz);
  const std::string far = replaced(joint_origin, "<origin xyz=\"1e308 0 0\"");
  const int far_line = static_cast<int>(std::count(urdf.begin(), urdf.begin() + origin, '\n')) + 1;
  const test::CommandResult r = run_cli(robot("far.urdf", far));
  EXPECT_EQ(r.exit_code, 65) << r.output;
  EXPECT_TRUE(std::regex_search(first_line(r.output),
                                std::regex("^" + dir + "/far.urdf:" + std::to_string(far_line) +
                                           ": joint '[a-z_0-9]+': origin: expected finite xyz "
                                           "within 100 m and finite rpy$")))
      << r.output;
  const std::size_t cylinder = urdf.find("radius=\"");
  const std::string radius = urdf.substr(cylinder, urdf.find('"', cylinder + 8) + 1 - cylinder);
  for (const auto& [name, text] :
       {std::pair{"negative.urdf", replaced(radius, "radius=\"-0.05\"")},
        std::pair{"zero_box.urdf",
                  std::regex_replace(urdf, std::regex("<cylinder [^/]*/>"), "<box size=\"0 0 0\"/>",
                                     std::regex_constants::format_first_only)}}) {
    const test::CommandResult bad = run_cli(robot(name, text));
    EXPECT_EQ(bad.exit_code, 65) << bad.output;
    EXPECT_TRUE(std::regex_search(
        first_line(bad.output),
        std::regex(": link '[a-z_]+': collision geometry needs positive finite sizes")))
        << name << ": " << bad.output;
  }
}

TEST(HostileInputCli, ABrokenMeshInASceneIsBadDataNotACrash) {
  // A binary PLY cut short segfaulted Assimp; tests/world/mesh_check_test.cc has every case.
  const std::string dir = test::fresh_temp_dir();
  const std::string ply = test::read_file(source_path("scenes/meshes/lab_c.ply"));
  test::write_file(dir + "/lab_c.ply", ply.substr(0, ply.size() - 7));
  test::write_file(dir + "/lab_c.gt.yaml",
                   test::read_file(source_path("scenes/meshes/lab_c.gt.yaml")));
  const std::string scene = edited_copy("scenes/lab_c_mesh.yaml", dir, "scene.yaml",
                                        "file: meshes/lab_c.ply", "file: lab_c.ply");
  std::string text = test::read_file(scene);
  text.replace(text.find("meshes/lab_c.gt.yaml"), 20, "lab_c.gt.yaml");
  test::write_file(scene, text);
  const test::CommandResult r = run_cli("validate " + scene);
  EXPECT_EQ(r.exit_code, 65) << r.output;
  EXPECT_EQ(first_line(r.output).rfind(dir + "/lab_c.ply:", 0), 0u) << r.output;
}

TEST(HostileInputCli, AFailedWriteIsExit74AndLeavesNoFileOfTheEarlierRun) {
  // A full disk while writing cloud.pcd was an internal error (70) after PCL's own line, and left
  // the new PNGs beside the old scan.yaml naming the old seed.
  const std::string dir = test::fresh_temp_dir();
  const std::string scan = "scan --scene " + source_path("scenes/girder_b.yaml") + " --out " + dir;
  ASSERT_EQ(run_cli(scan + " --seed 9").exit_code, 0);
  // 1000 KiB: room for the PNGs (under 130 KB each), not for the 3.7 MB cloud.
  const test::CommandResult r = test::run_cli_with_file_size_limit(scan + " --seed 10", 1000);
  EXPECT_EQ(r.exit_code, 74) << r.output;
  EXPECT_EQ(first_line(r.output).rfind(dir + "/cloud.pcd: cannot write PCD file: ", 0), 0u)
      << r.output;
  std::vector<std::string> left;
  for (const auto& entry : std::filesystem::directory_iterator(dir))
    left.push_back(entry.path().filename());
  std::sort(left.begin(), left.end());
  EXPECT_EQ(left, (std::vector<std::string>{"depth.png", "depth_preview.png", "labels.png",
                                            "labels_preview.png"}));
  // `scene` exited 0 when Assimp could not write the mesh (it reports success on a full device).
  const test::CommandResult mesh = test::run_cli_with_file_size_limit(
      "scene --scene " + source_path("scenes/girder_b.yaml") + " --out " + dir + "/export", 8);
  EXPECT_EQ(mesh.exit_code, 74) << mesh.output;
  EXPECT_EQ(first_line(mesh.output), dir + "/export/girder_b.ply: write failed: File too large");
  EXPECT_TRUE(std::filesystem::is_empty(dir + "/export"));
}

}  // namespace
}  // namespace sfnn

#include "perception/perception_params.h"

#include <gtest/gtest.h>

#include "core/error.h"
#include "perception/perception.h"
#include "perception/plane_set.h"
#include "support/error_matchers.h"
#include "support/test_support.h"

namespace sfnn::perception {
namespace {

using test::error_of;

PerceptionParams parse(const std::string& text) {
  const ConfigNode root = ConfigNode::parse_string(text, "perception.yaml");
  return read_perception_params(MapReader(root).get("perception"));
}

void expect_equal(const PerceptionParams& a, const PerceptionParams& b) {
  EXPECT_TRUE(a == b) << perception_params_yaml(a) << "\nis not\n" << perception_params_yaml(b);
  EXPECT_EQ(perception_params_yaml(a), perception_params_yaml(b));
}

TEST(PerceptionParams, ShippedConfigIsTheBuiltInDefault) {
  expect_equal(load_perception_params(test::source_path("configs/perception.yaml")),
               PerceptionParams{});
}

TEST(PerceptionParams, WrittenYamlReadsBackTheSame) {
  PerceptionParams p;
  p.normals.smoothing_size = 12.5;
  p.normals.decimation = 3;
  p.planes.min_inliers = 99;
  p.area.method = AreaMethod::kBoth;
  p.plane_set.merge = true;
  p.dropouts.fill = false;
  const std::string yaml = perception_params_yaml(p);
  expect_equal(parse(yaml), p);
  EXPECT_EQ(perception_params_yaml(parse(yaml)), yaml);
}

TEST(PerceptionParams, ErrorsNameFileLineKeyAndExpectation) {
  EXPECT_EQ(error_of([] { parse("perception:\n  planes:\n    min_inliers: many\n"); }),
            "perception.yaml:3:18: key 'perception.planes.min_inliers': expected a positive "
            "integer (pixels), got \"many\"");
  EXPECT_EQ(error_of([] { parse("perception:\n  area:\n    method: triangles\n"); }),
            "perception.yaml:3:13: key 'perception.area.method': expected one of footprint, mesh, "
            "both, got \"triangles\"");
  EXPECT_EQ(error_of([] { parse("perception:\n  normals:\n    bands: 40\n"); }),
            "perception.yaml:3:12: key 'perception.normals.bands': expected a whole number of "
            "bands from 1 "
            "to 16, got 40");
  EXPECT_EQ(error_of([] { parse("perception:\n  normals:\n    decimation: 5\n"); }),
            "perception.yaml:3:17: key 'perception.normals.decimation': expected a number from 1 "
            "to 4 in pixels, got 5");
  EXPECT_EQ(error_of([] {
              parse("perception:\n  normals:\n    smoothing_size: 8\n    decimation: 4\n");
            }),
            "perception.yaml:4:17: key 'perception.normals.decimation': expected a decimation "
            "that leaves a window of 3 samples or more, got 4");
  EXPECT_EQ(error_of([] { parse("perception:\n  planes:\n    angle_threshold_deg: 90\n"); }),
            "perception.yaml:3:26: key 'perception.planes.angle_threshold_deg': expected a number "
            "from 0.1 to 45 in degrees, got 90");
  EXPECT_NE(error_of([] {
              parse("perception:\n  planes:\n    min_inlier: 5\n");
            }).find("perception.yaml:3:5: unknown key 'perception.planes.min_inlier'"),
            std::string::npos);
}

TEST(PerceptionParams, EqualityAndTheWriterSeeEveryFieldOfTheList) {
  const PerceptionParams defaults;
  PerceptionParams p;
  p.plane_set.merge_offset = 0.031;
  EXPECT_FALSE(p == defaults);
  EXPECT_NE(perception_params_yaml(p), perception_params_yaml(defaults));
  p = defaults;
  p.area.method = AreaMethod::kMesh;
  EXPECT_FALSE(p == defaults);
  EXPECT_NE(perception_params_yaml(p).find("method: mesh"), std::string::npos);
}

TEST(PerceptionParams, ParamsBuiltInCodeAreCheckedByTheSameRules) {
  EXPECT_EQ(PerceptionParams{}.check(), "");
  PerceptionParams p;
  p.planes.min_inliers = 0;
  EXPECT_EQ(p.check(), "planes.min_inliers: expected a positive integer (pixels), got 0");
  p = PerceptionParams{};
  p.normals.smoothing_size = 6;
  p.normals.decimation = 4;
  EXPECT_EQ(p.check(),
            "normals.decimation: expected a decimation that leaves a window of 3 samples or more, "
            "got otherwise");
  EXPECT_THROW(Perception{p}, std::invalid_argument);
  PerceptionParams::PlaneSetParams merge;
  merge.merge_angle_deg = 120;
  EXPECT_THROW(PlaneSet{merge}, std::invalid_argument);
  // A rule across keys whose key was left at its default fails at the map, saying so.
  EXPECT_EQ(error_of([] { parse("perception:\n  normals:\n    smoothing_size: 5\n"); }),
            "perception.yaml:3:5: key 'perception.normals': 'decimation' at its default: expected "
            "a decimation that leaves a window of 3 samples or more");
}

TEST(PerceptionParams, MissingFileAndWrongTopLevelKey) {
  const std::string dir = test::fresh_temp_dir();
  EXPECT_EQ(test::exit_code_of([&] { load_perception_params(dir + "/none.yaml"); }),
            static_cast<int>(ExitCode::kNoInput));
  test::write_file(dir + "/p.yaml", "detection:\n  tunnel: {}\n");
  EXPECT_EQ(error_of([&] { load_perception_params(dir + "/p.yaml"); }).find(dir + "/p.yaml:1:1: "),
            0u);
}

}  // namespace
}  // namespace sfnn::perception

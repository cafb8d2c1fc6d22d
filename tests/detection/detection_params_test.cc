#include "detection/detection_params.h"

#include <gtest/gtest.h>

#include "detection/detector.h"
#include "detection/manhole_detector.h"
#include "detection/tunnel_detector.h"
#include "support/error_matchers.h"
#include "support/test_support.h"

namespace sfnn::detection {
namespace {

using test::error_of;

DetectionParams parse(const std::string& text) {
  const ConfigNode root = ConfigNode::parse_string(text, "detection.yaml");
  return read_detection_params(MapReader(root).get("detection"));
}

void expect_equal(const DetectionParams& a, const DetectionParams& b) {
  EXPECT_TRUE(a == b) << detection_params_yaml(a) << "\nis not\n" << detection_params_yaml(b);
  EXPECT_EQ(detection_params_yaml(a), detection_params_yaml(b));  // every field, shortest digits
}

TEST(DetectionParams, ShippedConfigIsTheBuiltInDefault) {
  expect_equal(load_detection_params(test::source_path("configs/detection.yaml")),
               DetectionParams{});
}

TEST(DetectionParams, WrittenYamlReadsBackTheSame) {
  DetectionParams p;
  p.tunnel.width = Range{1.0, 2.0};
  p.manhole.min_edge_points = 12;
  p.manhole.semi_minor = Range{0.1, 0.2};
  const std::string yaml = detection_params_yaml(p);
  const DetectionParams back = parse(yaml);
  EXPECT_EQ(back.tunnel.width.min, 1.0);
  EXPECT_EQ(back.tunnel.width.max, 2.0);
  EXPECT_EQ(back.manhole.min_edge_points, 12);
  EXPECT_EQ(detection_params_yaml(back), yaml);
}

TEST(DetectionParams, ErrorsNameFileLineKeyAndExpectation) {
  EXPECT_EQ(error_of([] { parse("detection:\n  tunnel:\n    width: [3, 1]\n"); }),
            "detection.yaml:3:12: key 'detection.tunnel.width': expected [min, max] with min <= "
            "max, got [3, 1]");
  EXPECT_EQ(
      error_of([] { parse("detection:\n  tunnel:\n    height: [1, 2, 3]\n"); }),
      "detection.yaml:3:13: key 'detection.tunnel.height': expected a list of 2 numbers, got 3");
  EXPECT_EQ(error_of([] { parse("detection:\n  manhole:\n    min_edge_points: 4\n"); }),
            "detection.yaml:3:22: key 'detection.manhole.min_edge_points': expected at least 5 "
            "points (an ellipse has 5 parameters), got 4");
  EXPECT_EQ(error_of([] { parse("detection:\n  manhole:\n    max_residual: -1\n"); }),
            "detection.yaml:3:19: key 'detection.manhole.max_residual': expected a positive number "
            "in metres, got -1");
  EXPECT_EQ(error_of([] { parse("detection:\n  manhole:\n    plate_merge_angle_deg: 50\n"); }),
            "detection.yaml:3:28: key 'detection.manhole.plate_merge_angle_deg': expected a number "
            "from 0 to 45 in degrees, got 50");
  EXPECT_EQ(error_of([] {
              parse("detection:\n  tunel: {}\n");
            }).find("detection.yaml:2:3: unknown key 'detection.tunel'"),
            0u);
}

TEST(DetectionParams, ParamsBuiltInCodeAreCheckedByTheSameRules) {
  EXPECT_EQ(DetectionParams{}.check(), "");
  DetectionParams p;
  p.tunnel.width = Range{2.0, 1.0};
  EXPECT_EQ(p.check(), "tunnel.width: expected [min, max] with min <= max, got 2, 1");
  EXPECT_FALSE(p == DetectionParams{});
  p = DetectionParams{};
  p.manhole.min_edge_points = 4;
  EXPECT_EQ(p.check(),
            "manhole.min_edge_points: expected at least 5 points (an ellipse has 5 parameters), "
            "got otherwise");
  EXPECT_THROW(detect(perception::PlaneFrame{}, p, std::nullopt), std::invalid_argument);
  EXPECT_THROW(detect_manhole(perception::PlaneFrame{}, std::nullopt, p.manhole),
               std::invalid_argument);
  TunnelParams t;
  t.opposite_tolerance_deg = -1;
  EXPECT_THROW(detect_tunnel({}, Vec3::UnitX(), t), std::invalid_argument);
}

}  // namespace
}  // namespace sfnn::detection

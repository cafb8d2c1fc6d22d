#include "detection/manhole_detector.h"

#include <gtest/gtest.h>

#include "detection/scoring.h"
#include "scene_views.h"
#include "support/name_tables.h"

namespace sfnn::detection {
namespace {

double angle_deg(const Vec3& a, const Vec3& b) {
  return rad_to_deg(std::acos(std::min(1.0, std::abs(a.normalized().dot(b.normalized())))));
}

void expect_matches_truth(const ManholeDetection& d, const world::GtManhole& m, double tolerance) {
  EXPECT_NEAR(d.semi_major / m.semi_major, 1.0, tolerance);
  EXPECT_NEAR(d.semi_minor / m.semi_minor, 1.0, tolerance);
  // The fit lies on the plate's face, half the plate's thickness (6 mm) from the true centre.
  EXPECT_LT((d.centre - m.centre).norm(), 0.02);
  EXPECT_LT(angle_deg(d.major_axis, m.major_axis), 2.0);
  EXPECT_LT(angle_deg(d.normal, m.normal), 1.0);
}

// The pixels of the plate's box whose rays meet the plate inside the true manhole.
std::vector<std::pair<int, int>> true_hole_pixels(const test::DetectedView& v, int plate) {
  const world::GtManhole& m = v.scene.truth.manholes[0];
  const Vec3 minor = m.normal.cross(m.major_axis).normalized();
  const perception::Plane& face = v.frame.planes[plate];
  std::vector<std::pair<int, int>> hole;
  for (int y = face.box.v_min; y <= face.box.v_max; ++y) {
    for (int x = face.box.u_min; x <= face.box.u_max; ++x) {
      Vec3 p;
      EXPECT_TRUE(v.frame.ray_on_plane(x, y, face, &p));
      const double a = (p - m.centre).dot(m.major_axis) / m.semi_major;
      const double b = (p - m.centre).dot(minor) / m.semi_minor;
      if (a * a + b * b <= 1.0) hole.emplace_back(x, y);
    }
  }
  return hole;
}

// The plate made to fill its pixel box but for `holes`.
void fill_plate_but(test::DetectedView& v, int plate,
                    const std::vector<std::pair<int, int>>& holes) {
  const perception::PixelBox& box = v.frame.planes[plate].box;
  const int w = v.frame.width();
  for (int y = box.v_min; y <= box.v_max; ++y) {
    for (int x = box.u_min; x <= box.u_max; ++x) {
      v.frame.labels[static_cast<std::size_t>(y) * w + x] = plate;
    }
  }
  for (const auto& [x, y] : holes) {
    v.frame.labels[static_cast<std::size_t>(y) * w + x] = perception::kNoPlane;
  }
}

TEST(ManholeDetector, StatusNamesBothWays) {
  test::expect_two_way_names(manhole_statuses(), ManholeStatus::kFound,
                             [](ManholeStatus s) { return to_string(s); });
}

TEST(ManholeDetector, FoundInFrontOfEachManholePlate) {
  for (const std::string noise : {"none", "structured_light"}) {
    for (const char* name : {"girder_b", "replica_d"}) {
      const auto v = test::detect_default_view(name, noise);
      const ManholeDetection& d = v.found.manhole;
      ASSERT_EQ(d.status, ManholeStatus::kFound) << name << " " << noise << ": " << d.reason;
      expect_matches_truth(d, v.scene.truth.manholes[0], 0.03);
      EXPECT_TRUE(d.size_ok && d.inside_image && d.residual_ok);
      EXPECT_GT(d.coverage, 0.95);
      EXPECT_LT(d.residual, 0.005);
      EXPECT_GT(d.edge_points, 200);
      EXPECT_TRUE(score_manhole(d, v.scene.truth.manholes).correct);
    }
  }
}

TEST(ManholeDetector, FoundAcrossTheViewBeforeAnyTunnelIsKnown) {
  const auto v = test::detect_default_view("girder_b");
  const ManholeDetection d = detect_manhole(v.frame, std::nullopt, ManholeParams{});
  ASSERT_TRUE(d.found()) << d.reason;
  expect_matches_truth(d, v.scene.truth.manholes[0], 0.03);
}

TEST(ManholeDetector, NoneWithoutAPlate) {
  const auto tunnel = test::detect_default_view("tunnel_a");
  EXPECT_EQ(tunnel.found.manhole.status, ManholeStatus::kNone);
  EXPECT_EQ(tunnel.found.manhole.reason, "no plate across the tunnel");
  const auto wall = test::detect_view("girder_b", Vec3(2, 0, 0.75), Vec3(2, 1, 0.75));
  EXPECT_EQ(wall.found.manhole.status, ManholeStatus::kNone);
  // Across the view there is a plate (the wall itself), but it has no hole.
  EXPECT_EQ(wall.found.manhole.reason, "no hole in the plate");
}

TEST(ManholeDetector, HoleCutByTheImageBorderIsACandidateWithItsCentre) {
  // 1.3 m in front of girder_b's plate, turned so that the hole's edge leaves the image.
  const auto v = test::detect_view("girder_b", Vec3(3.2, 0, 0.75), Vec3(4.5, 0.6, 0.75));
  const ManholeDetection& d = v.found.manhole;
  ASSERT_EQ(d.status, ManholeStatus::kCandidate) << d.reason;
  EXPECT_FALSE(d.inside_image);
  EXPECT_EQ(d.reason, "hole cut by the image border");
  // p_mc for the manhole objective (eq. 10).
  EXPECT_LT((d.centre - v.scene.truth.manholes[0].centre).norm(), 0.05);
  EXPECT_LT(d.coverage, 0.95);
  EXPECT_FALSE(score_manhole(d, v.scene.truth.manholes).correct);  // not found, so not a detection
}

TEST(ManholeDetector, SizeOutsideTheExpectedRangeFailsTheConfidenceTestOnly) {
  const auto v = test::detect_default_view("girder_b");
  ManholeParams params;
  params.semi_major = Range{0.4, 0.6};  // the hole's is 0.35 m
  const ManholeDetection d = detect_manhole(v.frame, Vec3::UnitX(), params);
  ASSERT_EQ(d.status, ManholeStatus::kCandidate);
  EXPECT_FALSE(d.size_ok);
  EXPECT_TRUE(d.inside_image && d.residual_ok);
  EXPECT_EQ(d.reason, "size outside the expected range");
  expect_matches_truth(d, v.scene.truth.manholes[0], 0.03);
}

TEST(ManholeDetector, GuardsRejectTooFewEdgePointsAndAPlateAlongTheTunnel) {
  const auto v = test::detect_default_view("girder_b");
  ManholeParams params;
  params.min_edge_points = 100000;
  const ManholeDetection few = detect_manhole(v.frame, Vec3::UnitX(), params);
  EXPECT_EQ(few.status, ManholeStatus::kNone);
  EXPECT_EQ(few.reason.find("hole edge of "), 0u) << few.reason;
  EXPECT_NE(few.reason.find(" points, fewer than 100000"), std::string::npos) << few.reason;
  // With the tunnel running along y the plate (normal x) is not across it.
  const ManholeDetection along = detect_manhole(v.frame, Vec3::UnitY(), ManholeParams{});
  EXPECT_EQ(along.status, ManholeStatus::kNone);
}

TEST(ManholeDetector, PiecesOfThePlateMergeByTheCoplanarRuleInTheParams) {
  auto v = test::detect_default_view("girder_b");
  const int plate = v.found.manhole.plate;
  ASSERT_GE(plate, 0);
  // The region growing's split under noise, made by hand: the plate's pixels left of the
  // image's centre become a piece of their own, 1 degree off the plate and 1 cm in front of it.
  perception::Plane piece = v.frame.planes[plate];
  piece.id = static_cast<int>(v.frame.planes.size());
  piece.normal = (Eigen::AngleAxisd(deg_to_rad(1.0), Vec3::UnitZ()) * piece.normal).normalized();
  piece.point += 0.01 * piece.normal;
  piece.offset = piece.normal.dot(piece.point);
  const int w = v.frame.width();
  for (std::size_t i = 0; i < v.frame.labels.size(); ++i) {
    if (v.frame.labels[i] == plate && static_cast<int>(i % w) < w / 2) v.frame.labels[i] = piece.id;
  }
  v.frame.planes.push_back(piece);
  const ManholeDetection merged = detect_manhole(v.frame, Vec3::UnitX(), ManholeParams{});
  ASSERT_TRUE(merged.found()) << merged.reason;
  expect_matches_truth(merged, v.scene.truth.manholes[0], 0.03);
  ManholeParams strict;
  strict.plate_merge_angle_deg = 0.5;
  EXPECT_FALSE(detect_manhole(v.frame, Vec3::UnitX(), strict).found());
  strict = ManholeParams{};
  strict.plate_merge_offset = 0.005;
  EXPECT_FALSE(detect_manhole(v.frame, Vec3::UnitX(), strict).found());
}

TEST(ManholeDetector, AHoleOfMinHolePixelsCountsWhenItIsAllThePlateLacks) {
  // girder_b's plate made to fill its pixel box but for the true hole: every other pixel of the
  // box becomes plate, so the hole is all that the plate's hull lacks, and its pixels are the
  // holes' whole count, the bound the detector skips the labelling by.
  auto v = test::detect_default_view("girder_b");
  const int plate = v.found.manhole.plate;
  ASSERT_GE(plate, 0);
  const world::GtManhole& m = v.scene.truth.manholes[0];
  const std::vector<std::pair<int, int>> hole = true_hole_pixels(v, plate);
  ASSERT_GT(hole.size(), 200u);
  fill_plate_but(v, plate, hole);
  ManholeParams params;
  params.min_hole_pixels = static_cast<int>(hole.size());
  const ManholeDetection at = detect_manhole(v.frame, Vec3::UnitX(), params);
  ASSERT_TRUE(at.found()) << at.reason;
  expect_matches_truth(at, m, 0.03);
  params.min_hole_pixels = static_cast<int>(hole.size()) + 1;
  const ManholeDetection above = detect_manhole(v.frame, Vec3::UnitX(), params);
  EXPECT_EQ(above.status, ManholeStatus::kNone);
  EXPECT_EQ(above.reason, "no hole in the plate");
}

TEST(ManholeDetector, OfTwoEqualHolesTheFirstInRasterOrderWins) {
  // girder_b's plate made to fill its pixel box but for two holes of one pixel shape: the true
  // hole, and its copy moved sideways past it and by `rows` rows. Their fits tie (whole coverage,
  // the same edge points), and the tie goes to the hole whose first pixel comes first in raster
  // order: the one higher up, or the left one of two with the same top row.
  const auto v0 = test::detect_default_view("girder_b");
  const int plate = v0.found.manhole.plate;
  ASSERT_GE(plate, 0);
  const world::GtManhole& m = v0.scene.truth.manholes[0];
  const perception::PixelBox& box = v0.frame.planes[plate].box;
  const std::vector<std::pair<int, int>> hole = true_hole_pixels(v0, plate);
  ASSERT_GT(hole.size(), 200u);
  int x_min = box.u_max, x_max = box.u_min;
  for (const auto& [x, y] : hole) {
    x_min = std::min(x_min, x);
    x_max = std::max(x_max, x);
  }
  const int gap = x_max - x_min + 20;
  // The copy goes to whichever side has room for it.
  const int dx = x_max + gap <= box.u_max - 5 ? gap : -gap;
  ASSERT_GE(x_min + dx, box.u_min + 5);
  for (const int rows : {0, -1, 1}) {
    std::vector<std::pair<int, int>> holes = hole;
    for (const auto& [x, y] : hole) {
      ASSERT_TRUE(x + dx > box.u_min && x + dx < box.u_max && y + rows > box.v_min &&
                  y + rows < box.v_max);
      holes.emplace_back(x + dx, y + rows);
    }
    auto v = v0;
    fill_plate_but(v, plate, holes);
    const ManholeDetection d = detect_manhole(v.frame, Vec3::UnitX(), ManholeParams{});
    ASSERT_TRUE(d.found()) << d.reason;
    EXPECT_EQ(d.coverage, 1.0);
    const bool copy_first = rows < 0 || (rows == 0 && dx < 0);
    if (copy_first) {
      EXPECT_GT((d.centre - m.centre).norm(), 0.1) << "rows " << rows;
    } else {
      expect_matches_truth(d, m, 0.03);
    }
  }
}

}  // namespace
}  // namespace sfnn::detection

#include "detection/scoring.h"

#include <gtest/gtest.h>

#include "scene_views.h"

namespace sfnn::detection {
namespace {

world::GtTunnel truth_tunnel() {
  world::GtTunnel t;
  t.axis = Vec3::UnitX();
  t.centre = Vec3(5, 0, 0.75);
  t.width_axis = Vec3::UnitY();
  t.width = 1.8;
  t.height = 1.5;
  t.length = 10;
  return t;
}

TunnelDetection detection(double width, double height, const Vec3& centre) {
  TunnelDetection d;
  d.status = TunnelStatus::kFound;
  d.axis = -Vec3::UnitX();
  d.width_axis = Vec3::UnitY();
  d.width = width;
  d.height = height;
  d.centre = centre;
  return d;
}

TEST(Scoring, TunnelSizeAndCentreDecideCorrectness) {
  const auto t = truth_tunnel();
  // Along the axis the centre may be anywhere: only the distance to the centre line counts.
  const TunnelScore exact = score_tunnel(detection(1.8, 1.5, Vec3(2, 0, 0.75)), t);
  EXPECT_EQ(exact.size_error, 0.0);
  EXPECT_EQ(exact.centre_error, 0.0);
  EXPECT_EQ(exact.axis_angle_error, 0.0);  // either sense
  EXPECT_TRUE(exact.correct);
  const TunnelScore wide = score_tunnel(detection(1.8 * 1.11, 1.5, Vec3(2, 0, 0.75)), t);
  EXPECT_NEAR(wide.width_error, 0.11, 1e-12);
  EXPECT_FALSE(wide.correct);
  EXPECT_TRUE(score_tunnel(detection(1.8 * 1.09, 1.5 * 0.91, Vec3(2, 0, 0.75)), t).correct);
  const TunnelScore off = score_tunnel(detection(1.8, 1.5, Vec3(2, 0.06, 0.75 + 0.09)), t);
  EXPECT_NEAR(off.centre_error, std::hypot(0.06, 0.09), 1e-12);
  EXPECT_FALSE(off.correct);
  // Width and height matched by direction: a detection that calls the vertical pair its width.
  TunnelDetection swapped = detection(1.5, 1.8, Vec3(2, 0, 0.75));
  swapped.width_axis = Vec3::UnitZ();
  EXPECT_EQ(score_tunnel(swapped, t).size_error, 0.0);
  TunnelDetection not_found = detection(1.8, 1.5, Vec3(2, 0, 0.75));
  not_found.status = TunnelStatus::kNone;
  EXPECT_FALSE(score_tunnel(not_found, t).correct);
}

// A detection placed by a camera pose that is off by 4 degrees (the robot's belief, after an
// encoder error) is moved back by X_WC(real) X_WC(believed)^-1 before it is judged.
TEST(Scoring, ADetectionIsJudgedFromWhereTheCameraReallyWas) {
  const auto t = truth_tunnel();
  Pose real = Pose::Identity();
  real.translation() = Vec3(1, 0, 0.7);
  Pose believed = real;
  believed.linear() = Eigen::AngleAxisd(deg_to_rad(4.0), Vec3::UnitZ()).toRotationMatrix();
  // What the detector made, in the camera frame, placed by each pose.
  const TunnelDetection in_camera = detection(1.8, 1.5, Vec3(2, 0, 0.05));
  FrameDetection by_belief;
  by_belief.tunnel = in_camera;
  by_belief.tunnel.axis = believed.linear() * in_camera.axis;
  by_belief.tunnel.width_axis = believed.linear() * in_camera.width_axis;
  by_belief.tunnel.centre = believed * in_camera.centre;
  by_belief.manhole.centre = believed * Vec3(1, 0, 0);
  EXPECT_FALSE(score_tunnel(by_belief.tunnel, t).correct);  // 4 degrees off the axis
  const FrameDetection judged = moved(by_belief, real * believed.inverse());
  const TunnelScore s = score_tunnel(judged.tunnel, t);
  EXPECT_NEAR(s.axis_angle_error, 0.0, 1e-12);
  EXPECT_NEAR(s.centre_error, 0.0, 1e-12);
  EXPECT_TRUE(s.correct);
  EXPECT_TRUE(judged.manhole.centre.isApprox(Vec3(2, 0, 0.7)));
  EXPECT_EQ(judged.tunnel.width, 1.8);  // sizes are the frame's own
}

TEST(Scoring, ATiltedTunnelAxisIsNotCorrect) {
  const auto t = truth_tunnel();
  for (const double degrees : {2.9, 3.1}) {
    TunnelDetection d = detection(1.8, 1.5, Vec3(2, 0, 0.75));
    d.axis = Vec3(std::cos(deg_to_rad(degrees)), std::sin(deg_to_rad(degrees)), 0);
    const TunnelScore s = score_tunnel(d, t);
    EXPECT_NEAR(rad_to_deg(s.axis_angle_error), degrees, 1e-9);
    EXPECT_EQ(s.correct, degrees <= kMaxAxisErrorDeg) << degrees;
  }
}

TEST(Scoring, ATiltedPlateNormalIsNotCorrect) {
  std::vector<world::GtManhole> truth(1);
  truth[0].centre = Vec3(4.5, 0, 0.75);
  truth[0].semi_major = 0.35;
  truth[0].semi_minor = 0.25;
  for (const double degrees : {2.9, 3.1}) {
    ManholeDetection d;
    d.status = ManholeStatus::kFound;
    d.centre = truth[0].centre;
    d.semi_major = 0.35;
    d.semi_minor = 0.25;
    d.normal = -Vec3(std::cos(deg_to_rad(degrees)), 0, std::sin(deg_to_rad(degrees)));
    const ManholeScore s = score_manhole(d, truth);
    EXPECT_NEAR(rad_to_deg(s.normal_angle_error), degrees, 1e-9);
    EXPECT_EQ(s.correct, degrees <= kMaxNormalErrorDeg) << degrees;
  }
}

// A made-up 100 x 60 image: the first `floor` pixels see the floor, the rest each of the other
// three walls in turn, every pixel at depth 2 m head-on (footprint 4 / (fx fy) m^2).
sensor::Scan synthetic_scan(const world::GroundTruth& truth, std::size_t floor_pixels, double fx) {
  sensor::Scan scan;
  auto& k = scan.image.intrinsics;
  k.width = 100;
  k.height = 60;
  k.fx = k.fy = fx;
  k.cx = k.cy = 0.0;  // every ray near the axis is fine: |r| is taken into account
  scan.image.depth.assign(k.pixel_count(), 2.0f);
  scan.incidence_cos.assign(k.pixel_count(), 1.0f);
  scan.labels.resize(k.pixel_count());
  std::vector<int> walls;
  for (const world::Part& part : truth.parts) walls.push_back(part.id);
  for (std::size_t i = 0; i < scan.labels.size(); ++i) {
    scan.labels[i] =
        static_cast<std::uint16_t>(i < floor_pixels ? walls[0] : walls[1 + (i - floor_pixels) % 3]);
  }
  return scan;
}

TEST(Scoring, AWallNeedsThePipelinesAreaAndPixels) {
  world::GroundTruth truth;
  truth.tunnel = truth_tunnel();
  const Vec3 normals[4] = {Vec3::UnitZ(), Vec3::UnitY(), -Vec3::UnitZ(), -Vec3::UnitY()};
  for (const Vec3& n : normals) {
    world::GtPlane plane;
    plane.normal = n;
    truth.add_part("wall", world::PartKind::kWallPlate, plane);
  }
  WallMinimum minimum;
  minimum.area = 0.15;
  minimum.pixels = 1000;
  // Every pixel's footprint: 4 / fx^2 / |r|, |r| from its ray (cx = cy = 0).
  const auto area_of = [](const sensor::Scan& scan, std::uint16_t id) {
    double a = 0.0;
    const auto& k = scan.image.intrinsics;
    for (int v = 0; v < k.height; ++v) {
      for (int u = 0; u < k.width; ++u) {
        if (scan.labels[static_cast<std::size_t>(v) * k.width + u] == id)
          a += 4.0 / (k.fx * k.fy) / k.ray(u, v).norm();
      }
    }
    return a;
  };
  // Enough pixels, too little area (fx large: small footprints).
  const sensor::Scan small = synthetic_scan(truth, 1200, 400.0);
  const Visibility a = visible_features(small, truth, minimum);
  EXPECT_EQ(a.wall_pixels[2], 1200u);  // the floor: normal +height
  EXPECT_NEAR(a.wall_area[2], area_of(small, 1), 1e-12);
  EXPECT_LT(a.wall_area[2], 0.15);
  EXPECT_FALSE(a.tunnel);
  // Area enough, too few pixels (fx small: large footprints).
  const sensor::Scan few = synthetic_scan(truth, 900, 40.0);
  const Visibility b = visible_features(few, truth, minimum);
  EXPECT_GT(b.wall_area[2], 0.15);
  EXPECT_EQ(b.wall_pixels[2], 900u);
  EXPECT_FALSE(b.tunnel);
  // Both enough: visible.
  const Visibility c = visible_features(synthetic_scan(truth, 1200, 40.0), truth, minimum);
  EXPECT_TRUE(c.tunnel);
}

TEST(Scoring, ManholeAgainstTheNearestTrueManhole) {
  std::vector<world::GtManhole> truth(2);
  truth[0].centre = Vec3(2, 0, 0.75);
  truth[1].centre = Vec3(6, 0, 0.75);
  for (auto& m : truth) {
    m.semi_major = 0.35;
    m.semi_minor = 0.25;
  }
  ManholeDetection d;
  d.status = ManholeStatus::kFound;
  d.centre = Vec3(6.05, 0, 0.75);
  d.semi_major = 0.35 * 1.05;
  d.semi_minor = 0.25;
  d.major_axis = Vec3::UnitZ();
  d.normal = -Vec3::UnitX();
  ManholeScore s = score_manhole(d, truth);
  EXPECT_EQ(s.manhole, 1);
  EXPECT_NEAR(s.centre_error, 0.05, 1e-12);
  EXPECT_NEAR(s.size_error, 0.05, 1e-12);
  EXPECT_TRUE(s.correct);
  d.semi_minor = 0.25 * 0.89;
  EXPECT_FALSE(score_manhole(d, truth).correct);
  d.semi_minor = 0.25;
  d.centre = Vec3(6, 0.11, 0.75);
  EXPECT_FALSE(score_manhole(d, truth).correct);
  d.centre = Vec3(6, 0, 0.75);
  d.status = ManholeStatus::kCandidate;  // failed its confidence test: no detection
  EXPECT_FALSE(score_manhole(d, truth).correct);
  EXPECT_EQ(score_manhole(d, {}).manhole, -1);
}

TEST(Scoring, TheTunnelBoundNeedsEveryWallsBandInTheFrustum) {
  const auto t = truth_tunnel();  // walls at y = +-0.9, floor z = 0, roof z = 1.5
  const sensor::Intrinsics k = sensor::Intrinsics::structure_sensor();
  const Vec3 centre(5, 0, 0.75);
  // Along the axis every wall is in view.
  EXPECT_TRUE(tunnel_may_be_correct(look_at(Vec3(1, 0, 0.75), centre), k, t));
  // Straight down at the floor from 0.6 m: no ray rises to the roof.
  EXPECT_FALSE(tunnel_may_be_correct(look_at(Vec3(5, 0, 0.6), Vec3(5, 0, 0), Vec3::UnitX()), k, t));
  // At one wall from the centre line: the other wall is behind the camera.
  EXPECT_FALSE(tunnel_may_be_correct(look_at(centre, Vec3(5, 1, 0.75)), k, t));
  // Tilted up along the axis: at 10 degrees the lowest rays (22.6 below the optical axis) fall to
  // the floor's band (0.3 m above it) 2 m on; at 40 degrees every ray rises.
  const Vec3 eye(1, 0, 0.75);
  const auto tilted = [&](double deg) {
    return look_at(eye, eye + Vec3(std::cos(deg_to_rad(deg)), 0, std::sin(deg_to_rad(deg))));
  };
  EXPECT_TRUE(tunnel_may_be_correct(tilted(10), k, t));
  EXPECT_FALSE(tunnel_may_be_correct(tilted(40), k, t));
  // Beyond max_range nothing is measured: a camera in a wide tunnel looking at a wall 4 m away
  // sees no other wall.
  world::GtTunnel wide = t;
  wide.width = 8.0;
  EXPECT_FALSE(tunnel_may_be_correct(look_at(centre, Vec3(5, 1, 0.75)), k, wide));
  // Outside the cross-section the bound says nothing.
  EXPECT_TRUE(tunnel_may_be_correct(look_at(Vec3(5, 0, 2.0), Vec3(5, 0, 3)), k, t));
}

TEST(Scoring, TheManholeBoundNeedsThePlateAroundTheHoleInTheFrustum) {
  world::GtManhole m;
  m.centre = Vec3(6, 0, 0.75);
  m.normal = Vec3::UnitX();
  m.major_axis = Vec3::UnitZ();
  m.semi_major = 0.35;
  m.semi_minor = 0.25;
  const sensor::Intrinsics k = sensor::Intrinsics::structure_sensor();
  EXPECT_TRUE(manhole_may_be_correct(look_at(Vec3(4, 0, 0.75), m.centre), k, m));
  EXPECT_FALSE(manhole_may_be_correct(look_at(Vec3(4, 0, 0.75), Vec3(0, 0, 0.75)), k, m));
  // Off to the side: 56 degrees from the optical axis, half the field of view is 29.
  EXPECT_FALSE(manhole_may_be_correct(look_at(Vec3(4, 0, 0.75), Vec3(6, 3, 0.75)), k, m));
  // The plate's faces (within 0.15 m of its mid-thickness) begin 3.55 m from x = 2.3, past
  // max_range (3.5 m), and 3.35 m from x = 2.5.
  EXPECT_FALSE(manhole_may_be_correct(look_at(Vec3(2.3, 0, 0.75), m.centre), k, m));
  EXPECT_TRUE(manhole_may_be_correct(look_at(Vec3(2.5, 0, 0.75), m.centre), k, m));
  // Nearer than min_range (0.4 m) nothing is measured either: 0.1 m before the plate, looking
  // through the hole, the camera measures nothing of it.
  EXPECT_FALSE(manhole_may_be_correct(look_at(Vec3(5.9, 0, 0.75), Vec3(8, 0, 0.75)), k, m));
}

TEST(Scoring, VisibilityFromTheScansLabels) {
  const WallMinimum min_area;  // the pipeline's defaults
  const auto down = test::detect_default_view("girder_b");
  const Visibility a = visible_features(down.scan, down.scene.truth, min_area);
  EXPECT_TRUE(a.tunnel);
  EXPECT_EQ(a.manhole, 0);
  ASSERT_EQ(a.manhole_in_view.size(), 1u);
  EXPECT_TRUE(a.manhole_in_view[0]);
  const auto wall = test::detect_view("girder_b", Vec3(2, 0, 0.75), Vec3(2, 1, 0.75));
  const Visibility b = visible_features(wall.scan, wall.scene.truth, min_area);
  EXPECT_FALSE(b.tunnel);
  EXPECT_EQ(b.manhole, -1);
  EXPECT_GT(b.wall_area[1], 0.5);  // the wall facing -y, at +y, fills the view
  EXPECT_EQ(b.wall_area[0], 0.0);
  const auto partial = test::detect_view("girder_b", Vec3(3.2, 0, 0.75), Vec3(4.5, 0.6, 0.75));
  EXPECT_EQ(visible_features(partial.scan, partial.scene.truth, min_area).manhole, -1);
}

}  // namespace
}  // namespace sfnn::detection

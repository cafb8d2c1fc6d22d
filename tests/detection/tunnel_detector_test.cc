#include "detection/tunnel_detector.h"

#include <gtest/gtest.h>

#include "detection/scoring.h"
#include "scene_views.h"
#include "support/name_tables.h"

namespace sfnn::detection {
namespace {

perception::Plane plane(int id, const Vec3& normal, const Vec3& point, double area = 1.0) {
  perception::Plane p;
  p.id = id;
  p.normal = normal.normalized();
  p.point = point;
  p.offset = p.normal.dot(point);
  p.area = area;
  return p;
}

// The four inward-facing walls of a w x h tunnel along `axis` through `centre`, `side` across.
std::vector<perception::Plane> tunnel(const Vec3& axis, const Vec3& side, const Vec3& centre,
                                      double w, double h) {
  const Vec3 up = axis.cross(side).normalized();
  return {plane(0, -side, centre + 0.5 * w * side + 0.7 * axis),
          plane(1, side, centre - 0.5 * w * side + 1.1 * axis),
          plane(2, -up, centre + 0.5 * h * up + 0.4 * axis, 2.0),
          plane(3, up, centre - 0.5 * h * up + 0.9 * axis, 2.0)};
}

TEST(TunnelDetector, StatusNamesBothWays) {
  test::expect_two_way_names(tunnel_statuses(), TunnelStatus::kFound,
                             [](TunnelStatus s) { return to_string(s); });
}

TEST(TunnelDetector, FitsTheTemplateToFourAnalyticWalls) {
  const auto planes = tunnel(Vec3::UnitX(), Vec3::UnitY(), Vec3(3, 0.1, 0.8), 2.0, 1.2);
  const TunnelDetection d = detect_tunnel(planes, -Vec3::UnitX(), TunnelParams{});
  ASSERT_TRUE(d.found()) << d.reason;
  EXPECT_NEAR(d.width, 2.0, 1e-12);
  EXPECT_NEAR(d.height, 1.2, 1e-12);
  EXPECT_NEAR(d.axis.dot(-Vec3::UnitX()), 1.0, 1e-12);  // oriented along the view
  EXPECT_NEAR(std::abs(d.width_axis.y()), 1.0, 1e-12);
  EXPECT_NEAR(d.centre.y(), 0.1, 1e-12);
  EXPECT_NEAR(d.centre.z(), 0.8, 1e-12);
  EXPECT_NEAR(d.confidence, 1.0, 1e-9);
  EXPECT_TRUE(d.reason.empty());
}

TEST(TunnelDetector, WidthIsTheMoreHorizontalPairWhateverTheOrientation) {
  // A tunnel along world y, rolled by 3 degrees; 1.0 wide, 1.6 high.
  const Vec3 axis = Vec3::UnitY();
  const Vec3 side = Eigen::AngleAxisd(deg_to_rad(3), axis) * Vec3::UnitX();
  const TunnelDetection d =
      detect_tunnel(tunnel(axis, side, Vec3::Zero(), 1.0, 1.6), axis, TunnelParams{});
  ASSERT_TRUE(d.found()) << d.reason;
  EXPECT_NEAR(d.width, 1.0, 1e-12);
  EXPECT_NEAR(d.height, 1.6, 1e-12);
  EXPECT_NEAR(std::abs(d.width_axis.dot(side)), 1.0, 1e-12);
}

TEST(TunnelDetector, SaysWhyTheTemplateDoesNotFit) {
  const TunnelParams params;
  auto planes = tunnel(Vec3::UnitX(), Vec3::UnitY(), Vec3::Zero(), 2.0, 1.2);
  auto three = planes;
  three.pop_back();
  EXPECT_EQ(detect_tunnel(three, Vec3::UnitX(), params).reason,
            "3 wall(s) of at least 0.15 m^2, 4 needed");
  auto small = planes;
  small[3].area = 0.1;
  EXPECT_FALSE(detect_tunnel(small, Vec3::UnitX(), params).found());
  // 4 m wide: beyond every bound, so one pair is left.
  const auto wide = tunnel(Vec3::UnitX(), Vec3::UnitY(), Vec3::Zero(), 4.0, 1.2);
  EXPECT_EQ(detect_tunnel(wide, Vec3::UnitX(), params).reason, "one pair of opposite walls only");
  // Walls facing away from each other (seen from outside) are no pair.
  auto outside = planes;
  for (auto& p : outside) p.normal = -p.normal;
  EXPECT_EQ(detect_tunnel(outside, Vec3::UnitX(), params).reason,
            "no pair of opposite walls within the expected bounds");
  // Pairs at 70 degrees.
  auto skew = planes;
  const Eigen::AngleAxisd turn(deg_to_rad(20), Vec3::UnitX());
  for (int k : {2, 3}) skew[k] = plane(k, turn * planes[k].normal, turn * planes[k].point, 2.0);
  EXPECT_EQ(detect_tunnel(skew, Vec3::UnitX(), params).reason,
            "opposite wall pairs not perpendicular");
  // A height outside its own bounds.
  TunnelParams low = params;
  low.height = Range{0.8, 1.0};
  EXPECT_EQ(detect_tunnel(planes, Vec3::UnitX(), low).reason,
            "width 2 m or height 1.2 m outside the expected bounds");
}

TEST(TunnelDetector, CoplanarPlatesAreOneWall) {
  auto planes = tunnel(Vec3::UnitX(), Vec3::UnitY(), Vec3::Zero(), 2.0, 1.2);
  // The floor in two plates, 1 degree and 3 mm apart.
  const Vec3 tilted = Eigen::AngleAxisd(deg_to_rad(1), Vec3::UnitY()) * planes[3].normal;
  planes.push_back(plane(4, tilted, planes[3].point + Vec3(1.0, 0, 0.003), 1.0));
  const TunnelDetection d = detect_tunnel(planes, Vec3::UnitX(), TunnelParams{});
  ASSERT_TRUE(d.found()) << d.reason;
  EXPECT_EQ(d.wall_planes[3].size() + d.wall_planes[2].size(), 3u);
}

// Looking down each scene's tunnel, the template is found and its sizes are within 3 %.
TEST(TunnelDetector, FoundLookingDownEachScenesTunnel) {
  for (const std::string noise : {"none", "structured_light"}) {
    for (const char* name : {"tunnel_a", "girder_b", "lab_c", "replica_d"}) {
      const auto v = test::detect_default_view(name, noise);
      const TunnelDetection& d = v.found.tunnel;
      ASSERT_TRUE(d.found()) << name << " " << noise << ": " << d.reason;
      const auto& truth = *v.scene.truth.tunnel;
      EXPECT_NEAR(d.width / truth.width, 1.0, 0.03) << name << " " << noise;
      EXPECT_NEAR(d.height / truth.height, 1.0, 0.03) << name << " " << noise;
      const TunnelScore s = score_tunnel(d, truth);
      EXPECT_LT(rad_to_deg(s.axis_angle_error), 2.0) << name << " " << noise;
      EXPECT_LT(s.centre_error, 0.05) << name << " " << noise;
      EXPECT_TRUE(s.correct);
    }
  }
}

TEST(TunnelDetector, NotFoundLookingAtOneWall) {
  // From the centre line of girder_b straight at the left wall, 0.9 m away.
  const auto v = test::detect_view("girder_b", Vec3(2, 0, 0.75), Vec3(2, 1, 0.75));
  EXPECT_FALSE(v.found.tunnel.found());
  EXPECT_EQ(v.found.tunnel.reason, "1 wall(s) of at least 0.15 m^2, 4 needed");
  // And at the floor of lab_c from above.
  const auto floor = test::detect_view("lab_c", Vec3(2, 0, 0.9), Vec3(2, 0, 0));
  EXPECT_FALSE(floor.found.tunnel.found());
}

}  // namespace
}  // namespace sfnn::detection

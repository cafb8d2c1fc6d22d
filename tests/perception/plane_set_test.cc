#include "perception/plane_set.h"

#include <gtest/gtest.h>

#include <cmath>

namespace sfnn::perception {
namespace {

Plane plane(const Vec3& normal, const Vec3& point, double area) {
  Plane p;
  p.normal = normal.normalized();
  p.point = point;
  p.offset = p.normal.dot(point);
  p.area = area;
  p.inliers = 100;
  return p;
}

PlaneFrame frame_of(std::vector<Plane> planes) {
  PlaneFrame f;
  for (std::size_t i = 0; i < planes.size(); ++i) planes[i].id = static_cast<int>(i);
  f.planes = std::move(planes);
  return f;
}

TEST(Coplanar, NormalsWithinTheAngleAndPointsWithinTheOffsetAlongTheMeanNormal) {
  const Plane floor = plane(Vec3::UnitZ(), Vec3::Zero(), 1.0);
  const Vec3 tilted_2deg(std::sin(deg_to_rad(2.0)), 0.0, std::cos(deg_to_rad(2.0)));
  EXPECT_TRUE(coplanar(floor, plane(tilted_2deg, Vec3(0, 0, 0.02), 1.0), 3.0, 0.03));
  EXPECT_FALSE(coplanar(floor, plane(tilted_2deg, Vec3(0, 0, 0.02), 1.0), 1.9, 0.03));
  EXPECT_FALSE(coplanar(floor, plane(Vec3::UnitZ(), Vec3(0, 0, 0.031), 1.0), 3.0, 0.03));
  EXPECT_FALSE(coplanar(floor, plane(-Vec3::UnitZ(), Vec3::Zero(), 1.0), 3.0, 0.03));
  // Two plates of one wall, 5 m apart, each tilted 1 degree about its own centre the other way:
  // 87 mm apart measured along either plate's normal, 0 along the mean one.
  const double t = deg_to_rad(1.0);
  const Plane a = plane(Vec3(std::sin(t), 0, std::cos(t)), Vec3(-2.5, 0, 0), 1.0);
  const Plane b = plane(Vec3(-std::sin(t), 0, std::cos(t)), Vec3(2.5, 0, 0), 1.0);
  EXPECT_GT(std::abs(a.signed_distance(b.point)), 0.08);
  EXPECT_TRUE(coplanar(a, b, 3.0, 0.03));
  EXPECT_TRUE(coplanar(b, a, 3.0, 0.03));
}

TEST(PlaneSet, ByDefaultHoldsTheLatestScanOnly) {
  PlaneSet set;
  set.add(frame_of(
      {plane(Vec3::UnitZ(), Vec3::Zero(), 1.0), plane(Vec3::UnitY(), Vec3(0, -1, 0), 2.0)}));
  set.add(frame_of({plane(-Vec3::UnitX(), Vec3(4, 0, 0), 3.0)}));
  ASSERT_EQ(set.planes().size(), 1u);
  EXPECT_EQ(set.planes()[0].area, 3.0);
  EXPECT_EQ(set.planes()[0].scan, 1);
  EXPECT_EQ(set.scans(), 2);
}

TEST(PlaneSet, MergesTheSamePlaneSeenTwice) {
  PerceptionParams::PlaneSetParams params;
  params.merge = true;
  PlaneSet set(params);
  // The floor twice (1 degree and 1 cm apart), then a wall.
  set.add(frame_of({plane(Vec3::UnitZ(), Vec3(1, 0, 0), 1.0)}));
  const Vec3 tilted(std::sin(deg_to_rad(1.0)), 0, std::cos(deg_to_rad(1.0)));
  set.add(frame_of(
      {plane(tilted, Vec3(1.5, 0, 0.01), 3.0), plane(Vec3::UnitY(), Vec3(2, -0.9, 0.7), 2.0)}));
  ASSERT_EQ(set.planes().size(), 2u);
  const Plane& floor = set.planes()[0];
  EXPECT_EQ(floor.observations, 2);
  EXPECT_EQ(floor.scan, 1);
  EXPECT_EQ(floor.area, 3.0);  // the larger: the overlap is unknown
  EXPECT_EQ(floor.inliers, 200u);
  EXPECT_NEAR(floor.point.x(), (1.0 * 1 + 3.0 * 1.5) / 4.0, 1e-12);
  EXPECT_NEAR(floor.normal.dot(floor.point), floor.offset, 1e-12);
  EXPECT_EQ(set.planes()[1].observations, 1);
  // Too far apart (5 cm) or too tilted (5 degrees): a different plane.
  set.add(frame_of({plane(Vec3::UnitZ(), Vec3(1, 0, 0.05), 1.0)}));
  set.add(frame_of(
      {plane(Vec3(std::sin(deg_to_rad(5.0)), 0, std::cos(deg_to_rad(5.0))), Vec3(1, 0, 0), 1.0)}));
  EXPECT_EQ(set.planes().size(), 4u);
}

}  // namespace
}  // namespace sfnn::perception

#include "perception/plane_set.h"

#include <gtest/gtest.h>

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

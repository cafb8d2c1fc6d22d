// Normals of analytic planes rendered by the ray caster.

#include "perception/normals.h"

#include <gtest/gtest.h>

#include <cstring>

#include "perception/organized_cloud.h"
#include "synthetic.h"

namespace sfnn::perception {
namespace {

using test::angle_deg;

struct NormalStats {
  std::size_t points = 0;
  std::size_t with_normal = 0;
  double worst_deg = 0.0;
};

// Normals of every pixel with depth compared with the true normal in the camera frame.
NormalStats check(const sensor::DepthImage& image, const Vec3& normal_W, int bands, int threads,
                  int decimation = PerceptionParams::Normals{}.decimation) {
  PerceptionParams::Normals params;
  params.bands = bands;
  params.decimation = decimation;
  NormalEstimator estimator(params);
  const OrganizedCloud cloud = depth_to_cloud(image);
  std::vector<Vec3f> normals;
  estimator.compute(cloud, threads, &normals);
  const Vec3 expected = image.X_WC.linear().transpose() * normal_W;
  NormalStats s;
  for (std::size_t i = 0; i < normals.size(); ++i) {
    if (!OrganizedCloud::is_valid(cloud.points[i])) continue;
    ++s.points;
    if (!std::isfinite(normals[i].x())) continue;
    ++s.with_normal;
    s.worst_deg = std::max(s.worst_deg, angle_deg(normals[i].cast<double>(), expected));
  }
  return s;
}

// Back-projection: each pixel's point is its depth along its ray, p = d K^-1 [u, v, 1], NaN where
// there is no reading; the reused, threaded form gives the same bytes as the one-off.
TEST(OrganizedCloud, EachPointIsItsDepthAlongItsPixelsRayOnAnyThreadCount) {
  world::TriangleMesh mesh;
  test::add_rectangle(mesh, Vec3(1.5, 0, 1), Vec3(-1, 0, 0), Vec3(0, 1, 0), 1.0, 0.8);
  const auto image = test::render(mesh, Vec3(0, 0, 1), Vec3(1, 0, 1));
  const auto& k = image.intrinsics;
  const OrganizedCloud one = depth_to_cloud(image);
  OrganizedCloud two;
  std::vector<double> column_rays;
  depth_to_cloud(image, 2, &two, &column_rays);
  depth_to_cloud(image, 2, &two, &column_rays);  // reused buffers give the same again
  ASSERT_EQ(one.width, k.width);
  ASSERT_EQ(one.height, k.height);
  std::size_t with_depth = 0;
  for (int v = 0; v < k.height; ++v) {
    for (int u = 0; u < k.width; ++u) {
      const std::size_t i = static_cast<std::size_t>(v) * k.width + u;
      const float d = image.depth[i];
      if (d > 0.0f) {
        ++with_depth;
        const Vec3 expected =
            static_cast<double>(d) * Vec3((u - k.cx) / k.fx, (v - k.cy) / k.fy, 1);
        ASSERT_NEAR((one.points[i].cast<double>() - expected).norm(), 0.0, 1e-6) << u << "," << v;
      } else {
        ASSERT_FALSE(OrganizedCloud::is_valid(one.points[i])) << u << "," << v;
      }
    }
  }
  EXPECT_GT(with_depth, image.depth.size() / 10);
  EXPECT_LT(with_depth, image.depth.size());  // the rectangle leaves pixels without a reading
  ASSERT_EQ(two.points.size(), one.points.size());
  EXPECT_EQ(std::memcmp(two.points.data(), one.points.data(), one.points.size() * sizeof(Vec3f)),
            0);
}

TEST(Normals, FrontoParallelPlaneWithinOneDegreeUpToTheImageBorder) {
  // A 4 x 3 m wall 1.5 m in front of the camera fills the whole image.
  world::TriangleMesh mesh;
  test::add_rectangle(mesh, Vec3(1.5, 0, 1), Vec3(-1, 0, 0), Vec3(0, 1, 0), 4.0, 3.0);
  const auto image = test::render(mesh, Vec3(0, 0, 1), Vec3(1, 0, 1));
  const NormalStats s = check(image, Vec3(-1, 0, 0), 2, 1);
  EXPECT_EQ(s.points, image.depth.size());
  EXPECT_EQ(s.with_normal, s.points);  // the padding gives border pixels a normal too
  EXPECT_LT(s.worst_deg, 1.0);
}

TEST(Normals, TiltedPlaneWithinOneDegree) {
  // Turned 50 degrees about the vertical: depth runs from about 1 m to 3 m across the image.
  world::TriangleMesh mesh;
  const Vec3 n(-std::cos(deg_to_rad(50)), std::sin(deg_to_rad(50)), 0);
  test::add_rectangle(mesh, Vec3(1.8, 0, 1), n, Vec3(0, 0, 1).cross(n), 8.0, 4.0);
  const auto image = test::render(mesh, Vec3(0, 0, 1), Vec3(1, 0, 1));
  const NormalStats s = check(image, n, 2, 1);
  EXPECT_GT(s.points, image.depth.size() * 8 / 10);  // the far side is beyond the 3.5 m range
  EXPECT_GT(s.with_normal, s.points * 99 / 100);
  EXPECT_LT(s.worst_deg, 1.0);
}

TEST(Normals, FullResolutionTiltedPlaneWithinOneDegree) {
  world::TriangleMesh mesh;
  const Vec3 n(-std::cos(deg_to_rad(50)), std::sin(deg_to_rad(50)), 0);
  test::add_rectangle(mesh, Vec3(1.8, 0, 1), n, Vec3(0, 0, 1).cross(n), 8.0, 4.0);
  const auto image = test::render(mesh, Vec3(0, 0, 1), Vec3(1, 0, 1));
  const NormalStats s = check(image, n, 2, 2, 1);
  EXPECT_GT(s.with_normal, s.points * 99 / 100);
  EXPECT_LT(s.worst_deg, 1.0);
}

TEST(Normals, DecimatedPixelsTakeTheirSamplesNormal) {
  // A cube face in front of a wall, both tilted: every 2x2 block whose pixels all have depth
  // shares one normal (its sample's, or beside a depth edge the next sample's).
  world::TriangleMesh mesh;
  const Vec3 wall(-1, 0.2, 0);
  test::add_rectangle(mesh, Vec3(2.5, 0, 1), wall, Vec3(0, 0, 1).cross(wall), 4, 3);
  test::add_rectangle(mesh, Vec3(1.5, 0.2, 1), Vec3(-1, 0.4, 0.1),
                      Vec3(0, 0, 1).cross(Vec3(-1, 0.4, 0.1)), 0.5, 0.5, 2);
  const auto image = test::render(mesh, Vec3(0, 0, 1), Vec3(1, 0, 1));
  const OrganizedCloud cloud = depth_to_cloud(image);
  PerceptionParams::Normals params;
  params.decimation = 2;
  std::vector<Vec3f> normals;
  NormalEstimator(params).compute(cloud, 2, &normals);
  std::size_t blocks = 0, distinct = 0;
  for (int v = 0; v + 1 < cloud.height; v += 2) {
    for (int u = 0; u + 1 < cloud.width; u += 2) {
      const std::size_t first = static_cast<std::size_t>(v) * cloud.width + u;
      const std::size_t block[] = {first, first + 1, first + cloud.width, first + cloud.width + 1};
      bool all_valid = true;
      for (const auto i : block) all_valid = all_valid && OrganizedCloud::is_valid(cloud.points[i]);
      if (!all_valid || !std::isfinite(normals[first].x())) continue;
      ++blocks;
      for (const auto i : block) distinct += !(normals[i] == normals[first]);
    }
  }
  EXPECT_GT(blocks, 70000u);
  EXPECT_EQ(distinct, 0u);
}

TEST(Normals, BandsAndThreadsDoNotChangeTheResult) {
  world::TriangleMesh mesh;
  test::add_rectangle(mesh, Vec3(2.0, 0, 1), Vec3(-1, 0.3, 0.2),
                      Vec3(0, 0, 1).cross(Vec3(-1, 0.3, 0.2)), 3, 3);
  test::add_rectangle(mesh, Vec3(1.2, 0.3, 1), Vec3(-1, 0, 0), Vec3(0, 1, 0), 0.4, 0.4, 2);
  const auto image = test::render(mesh, Vec3(0, 0, 1), Vec3(1, 0, 1));
  const OrganizedCloud cloud = depth_to_cloud(image);
  std::vector<Vec3f> one, two_serial, two_parallel;
  PerceptionParams::Normals params;
  params.bands = 1;
  NormalEstimator(params).compute(cloud, 1, &one);
  params.bands = 2;
  NormalEstimator banded(params);
  banded.compute(cloud, 1, &two_serial);
  banded.compute(cloud, 2, &two_parallel);
  ASSERT_EQ(one.size(), two_serial.size());
  std::size_t differing = 0;
  for (std::size_t i = 0; i < one.size(); ++i) {
    // Same bytes whatever the thread count.
    ASSERT_EQ(std::memcmp(&two_serial[i], &two_parallel[i], sizeof(Vec3f)), 0) << i;
    // The cut only changes the integral images' rounding.
    const bool a = std::isfinite(one[i].x()), b = std::isfinite(two_serial[i].x());
    if (a != b || (a && (one[i] - two_serial[i]).norm() > 1e-4f)) ++differing;
  }
  EXPECT_EQ(differing, 0u);
}

}  // namespace
}  // namespace sfnn::perception

#include "sensor/ray_caster.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

#include "support/test_support.h"
#include "world/box_girder.h"
#include "world/scene.h"

namespace sfnn::sensor {
namespace {

// Closed-form depth along the optical axis at pixel (u, v) inside an axis-aligned box tunnel
// y in [-w/2, w/2], z in [0, h]: the nearest positive ray-plane distance.
double box_depth(const Intrinsics& k, const Pose& X_WC, int u, int v, double w, double h) {
  const Vec3 d = X_WC.rotation() * k.ray(u, v);  // camera-frame z = 1, so t is the depth
  const Vec3 o = X_WC.translation();
  double t = std::numeric_limits<double>::infinity();
  const auto consider = [&](double position, double origin, double direction) {
    if (std::abs(direction) < 1e-12) return;
    const double s = (position - origin) / direction;
    if (s > 0) t = std::min(t, s);
  };
  consider(w / 2, o.y(), d.y());
  consider(-w / 2, o.y(), d.y());
  consider(0.0, o.z(), d.z());
  consider(h, o.z(), d.z());
  return t;
}

TEST(RayCaster, DepthOfAnalyticBoxTunnelWithinOneMillimetre) {
  world::BoxGirderParams p;
  p.width = 1.8;
  p.height = 1.5;
  p.length = 40.0;  // long enough that no chosen ray leaves through an open end
  const auto girder = world::generate_box_girder(p);
  const RayCaster caster(girder.mesh);
  const Intrinsics k = Intrinsics::structure_sensor();

  const Pose views[] = {
      look_at(Vec3(5, 0, 0.75), Vec3(10, 0, 0.75)),      // down the centre line
      look_at(Vec3(5, 0.4, 0.3), Vec3(8, -0.9, 1.2)),    // oblique, towards a corner
      look_at(Vec3(5, -0.5, 1.0), Vec3(5.5, 0.9, 0.5)),  // across, at a side wall
  };
  const int pixels[][2] = {{0, 0},     {639, 0},  {0, 479}, {639, 479}, {320, 240},
                           {100, 400}, {500, 77}, {317, 5}, {13, 250},  {600, 333}};
  for (const Pose& X_WC : views) {
    const Scan scan = caster.render(k, X_WC);
    for (const auto& px : pixels) {
      const double expected = box_depth(k, X_WC, px[0], px[1], p.width, p.height);
      const float got = scan.image.at(px[0], px[1]);
      if (expected < k.min_range || expected > k.max_range) {
        EXPECT_EQ(got, 0.0f) << "out of range at " << px[0] << "," << px[1];
      } else {
        EXPECT_NEAR(got, expected, 1e-3) << "pixel " << px[0] << "," << px[1];
      }
    }
  }
}

// Down a 40 m girder, the walls beyond the camera's range are not measured, and the render does
// not follow a ray that far: its label and incidence say nothing was hit. Nearer than min_range
// they still say what was hit, though the depth is 0.
TEST(RayCaster, NothingBeyondTheCamerasRangeIsHit) {
  world::BoxGirderParams p;
  p.length = 40.0;
  const auto girder = world::generate_box_girder(p);
  const RayCaster caster(girder.mesh);
  Intrinsics k = Intrinsics::structure_sensor();
  const Scan scan = caster.render(k, look_at(Vec3(5, 0, 0.75), Vec3(10, 0, 0.75)));
  // 40 pixels off the centre a ray meets a side wall some 13 m away.
  const std::size_t centre = static_cast<std::size_t>(240) * k.width + 320;
  const std::size_t pixel = centre + 40;
  EXPECT_EQ(scan.image.depth[pixel], 0.0f);
  EXPECT_EQ(scan.labels[pixel], 0);
  EXPECT_TRUE(std::isnan(scan.incidence_cos[pixel]));
  std::size_t near = 0, far = 0;
  for (std::size_t i = 0; i < scan.labels.size(); ++i) {
    far += scan.labels[i] == 0;
    near += scan.labels[i] != 0 && scan.image.depth[i] > 0;
  }
  EXPECT_GT(far, scan.labels.size() / 100);
  EXPECT_GT(near, scan.labels.size() / 2);
  // With the range out to the girder's end the same ray measures the wall.
  k.max_range = 50.0;
  const Scan deep = caster.render(k, look_at(Vec3(5, 0, 0.75), Vec3(10, 0, 0.75)));
  EXPECT_NE(deep.labels[pixel], 0);
  EXPECT_GT(deep.image.depth[pixel], 10.0f);
  EXPECT_LT(deep.image.depth[pixel], 30.0f);
  EXPECT_GT(deep.incidence_cos[pixel], 0.0f);
  // A wall 0.2 m away, nearer than min_range: no reading, but the label says what is there.
  const Scan close = caster.render(k, look_at(Vec3(5, p.width / 2 - 0.2, 0.75), Vec3(5, 1, 0.75)));
  EXPECT_EQ(close.image.depth[centre], 0.0f);
  EXPECT_NE(close.labels[centre], 0);
  EXPECT_NEAR(close.incidence_cos[centre], 1.0, 1e-3);
}

TEST(RayCaster, SingleRayHitsTheFloor) {
  world::BoxGirderParams p;
  const auto girder = world::generate_box_girder(p);
  const RayCaster caster(girder.mesh);
  const auto hit = caster.cast(Vec3(2, 0, 0.75), Vec3(0, 0, -1));
  ASSERT_TRUE(hit.has_value());
  EXPECT_NEAR(hit->distance, 0.75, 1e-6);
  EXPECT_TRUE(hit->normal.isApprox(Vec3::UnitZ(), 1e-6));
  EXPECT_FALSE(caster.cast(Vec3(2, 0, 0.75), Vec3(0, 0, -1), 0.5).has_value());
}

TEST(RayCaster, IncidenceIsTheAngleToTheSurfaceNormal) {
  world::BoxGirderParams p;
  const auto girder = world::generate_box_girder(p);
  const RayCaster caster(girder.mesh);
  const Intrinsics k = Intrinsics::structure_sensor();
  // Looking straight down at the floor from 1.2 m: the centre ray meets the floor head-on.
  const Scan scan = caster.render(k, look_at(Vec3(3, 0, 1.2), Vec3(3, 0, 0), Vec3::UnitX()));
  const std::size_t centre = 240 * 640 + 320;
  const Vec3 ray = k.ray(320, 240);
  EXPECT_NEAR(scan.incidence_angle(centre), std::acos(1.0 / ray.norm()), 1e-4);
  const std::size_t corner = 0;
  EXPECT_NEAR(scan.incidence_angle(corner), std::acos(1.0 / k.ray(0, 0).norm()), 1e-4);
}

// Every pixel labelled with a planar part has its back-projected point on that part's
// ground-truth plane (and inside its rectangle), so labels and ground truth agree.
TEST(RayCaster, LabelsAgreeWithGroundTruthPlanesInEveryScene) {
  const Intrinsics k = Intrinsics::structure_sensor();
  for (const char* name : {"tunnel_a", "girder_b", "lab_c", "replica_d"}) {
    const world::Scene scene =
        world::load_scene(test::source_path(std::string("scenes/") + name + ".yaml"));
    const RayCaster caster(scene.mesh);
    const Pose X_WC = look_at(scene.default_view.eye, scene.default_view.target);
    const Scan scan = caster.render(k, X_WC);
    std::size_t planar = 0, agreeing = 0, labelled = 0;
    for (int v = 0; v < k.height; ++v) {
      for (int u = 0; u < k.width; ++u) {
        const std::size_t i = static_cast<std::size_t>(v) * k.width + u;
        const float d = scan.image.depth[i];
        if (scan.labels[i] != world::kNoPart) ++labelled;
        if (d <= 0.0f) continue;
        EXPECT_NE(scan.labels[i], world::kNoPart) << "depth without a label";
        const world::Part* part = scene.truth.part(scan.labels[i]);
        ASSERT_NE(part, nullptr);
        const world::GtPlane* plane = scene.truth.plane(part->plane_id);
        if (!plane) continue;
        ++planar;
        const Vec3 p = X_WC * (static_cast<double>(d) * k.ray(u, v));
        if (plane->contains(p, 1e-3)) ++agreeing;
      }
    }
    EXPECT_GT(planar, k.pixel_count() / 2) << name;
    EXPECT_EQ(agreeing, planar) << name;
    EXPECT_GE(labelled, scan.image.valid_count()) << name;
  }
}

TEST(RayCaster, GirderBDefaultViewSeesWallsAndTheManholePlate) {
  const world::Scene scene = world::load_scene(test::source_path("scenes/girder_b.yaml"));
  const RayCaster caster(scene.mesh);
  const Intrinsics k = Intrinsics::structure_sensor();
  const Scan scan = caster.render(k, look_at(scene.default_view.eye, scene.default_view.target));
  std::size_t manhole = 0, walls = 0;
  for (std::size_t i = 0; i < scan.labels.size(); ++i) {
    if (scan.image.depth[i] <= 0) continue;
    const auto kind = scene.truth.part(scan.labels[i])->kind;
    if (kind == world::PartKind::kManholePlate) ++manhole;
    if (kind == world::PartKind::kWallPlate) ++walls;
  }
  EXPECT_GT(manhole, k.pixel_count() / 10);
  EXPECT_GT(walls, k.pixel_count() / 3);
}

TEST(RayCaster, OneAndTwoThreadsGiveTheSameBytes) {
  const world::Scene scene = world::load_scene(test::source_path("scenes/girder_b.yaml"));
  const RayCaster caster(scene.mesh);
  const Intrinsics k = Intrinsics::structure_sensor();
  const Pose X_WC = look_at(Vec3(1.0, 0.3, 0.4), Vec3(4, -0.2, 1.0));
  const Scan one = caster.render(k, X_WC, 1);
  const Scan two = caster.render(k, X_WC, 2);
  ASSERT_EQ(one.image.depth.size(), two.image.depth.size());
  EXPECT_EQ(std::memcmp(one.image.depth.data(), two.image.depth.data(),
                        one.image.depth.size() * sizeof(float)),
            0);
  EXPECT_EQ(one.labels, two.labels);
  EXPECT_EQ(std::memcmp(one.incidence_cos.data(), two.incidence_cos.data(),
                        one.incidence_cos.size() * sizeof(float)),
            0);
  // A second build of the same scene renders the same bytes too.
  const RayCaster again(scene.mesh);
  const Scan three = again.render(k, X_WC, 2);
  EXPECT_EQ(std::memcmp(one.image.depth.data(), three.image.depth.data(),
                        one.image.depth.size() * sizeof(float)),
            0);
}

TEST(RayCaster, RenderingIntoAReusedScanOverwritesEveryPixel) {
  const world::Scene scene = world::load_scene(test::source_path("scenes/girder_b.yaml"));
  const RayCaster caster(scene.mesh);
  const Intrinsics k = Intrinsics::structure_sensor();
  const Pose first = look_at(scene.default_view.eye, scene.default_view.target);
  // The second view looks out of the open start: many pixels hit nothing.
  const Pose second = look_at(Vec3(1.0, 0, 0.75), Vec3(-2, 0, 0.75));
  Scan reused;
  caster.render(k, first, reused);
  caster.render(k, second, reused);
  const Scan fresh = caster.render(k, second);
  EXPECT_EQ(reused.image.depth, fresh.image.depth);
  EXPECT_EQ(reused.labels, fresh.labels);
  EXPECT_EQ(reused.material, fresh.material);
  EXPECT_EQ(std::memcmp(reused.incidence_cos.data(), fresh.incidence_cos.data(),
                        fresh.incidence_cos.size() * sizeof(float)),
            0);
  EXPECT_GT(std::count(fresh.labels.begin(), fresh.labels.end(), world::kNoPart), 1000);
  // A ray that hits nothing has no depth, no part, no material and no incidence.
  for (std::size_t i = 0; i < fresh.labels.size(); ++i) {
    if (fresh.labels[i] != world::kNoPart) {
      EXPECT_GE(fresh.incidence_cos[i], 0.0f);
      EXPECT_LE(fresh.incidence_cos[i], 1.0f);
      continue;
    }
    EXPECT_EQ(fresh.image.depth[i], 0.0f);
    EXPECT_EQ(fresh.material[i], 0);
    EXPECT_TRUE(std::isnan(fresh.incidence_cos[i])) << i;
  }
}

TEST(RayCaster, OddImageSizesAreFullyRendered) {
  // 4x4 packets over a 7x5 image: the partial tiles must be rendered and nothing written outside.
  world::BoxGirderParams p;
  const auto girder = world::generate_box_girder(p);
  const RayCaster caster(girder.mesh);
  const Intrinsics k = Intrinsics::from_horizontal_fov(7, 5, deg_to_rad(60), 0.1, 10.0);
  const Scan scan = caster.render(k, look_at(Vec3(3, 0, 0.75), Vec3(3, 0.9, 0.75)));
  ASSERT_EQ(scan.image.depth.size(), 35u);
  for (const float d : scan.image.depth) EXPECT_GT(d, 0.0f);
  EXPECT_NEAR(scan.image.at(3, 2), 0.9, 1e-4);  // the centre pixel, straight at the wall
}

}  // namespace
}  // namespace sfnn::sensor

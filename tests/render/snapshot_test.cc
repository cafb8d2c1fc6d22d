// OSMesa snapshots checked against the scene's geometry: where a body, a wall, a point and the
// open end must appear, each judged over a small window with a tolerance (after Drake's render
// tests), not byte for byte.

#include "render/snapshot.h"

#include <gtest/gtest.h>

#include <functional>

#include "core/error.h"
#include "support/test_support.h"
#include "world/scene.h"

namespace sfnn::render {
namespace {

struct Image {
  std::vector<std::uint8_t> rgb;
  int width = 0;
  int height = 0;
  Rgb at(int u, int v) const {
    const std::size_t i = (static_cast<std::size_t>(v) * width + u) * 3;
    return {rgb[i], rgb[i + 1], rgb[i + 2]};
  }
};

// The fraction of the (2r+1)^2 pixels around where p projects that satisfy `like`.
double conforming(const Image& image, const sensor::Intrinsics& k, const Pose& X_WC, const Vec3& p,
                  int r, const std::function<bool(const Rgb&)>& like) {
  const Vec3 c = X_WC.inverse() * p;
  EXPECT_GT(c.z(), 0.0);
  const int u0 = static_cast<int>(std::lround(k.fx * c.x() / c.z() + k.cx));
  const int v0 = static_cast<int>(std::lround(k.fy * c.y() / c.z() + k.cy));
  int yes = 0, all = 0;
  for (int v = v0 - r; v <= v0 + r; ++v) {
    for (int u = u0 - r; u <= u0 + r; ++u) {
      if (u < 0 || v < 0 || u >= image.width || v >= image.height) continue;
      ++all;
      yes += like(image.at(u, v));
    }
  }
  return all ? static_cast<double>(yes) / all : 0.0;
}

bool orange(const Rgb& c) { return c[0] > 100 && c[0] > c[1] + 40 && c[1] > c[2] + 20; }
bool grey(const Rgb& c) {
  return c[0] > 40 && std::abs(c[0] - c[1]) < 20 && std::abs(c[1] - c[2]) < 25;
}
bool background(const Rgb& c) { return c[0] < 35 && c[1] < 35 && c[2] < 40; }
bool magenta(const Rgb& c) { return c[0] > 200 && c[1] < 60 && c[2] > 200; }

TEST(Snapshot, BodyWallPointAndOpenEndAppearWhereTheGeometryPutsThem) {
  const world::Scene lab = world::load_scene(test::source_path("scenes/lab_c.yaml"));  // 4 m long
  SnapshotScene scene;
  scene.mesh = &lab.mesh;
  SnapshotScene::Body ball;
  ball.centre = Vec3(1.5, 0.0, 0.5);
  ball.semi_axes = Vec3(0.15, 0.15, 0.15);
  scene.bodies.push_back(ball);
  scene.points.push_back({Vec3(1.0, -0.3, 0.3), {255, 0, 255}});
  const sensor::Intrinsics k =
      sensor::Intrinsics::from_horizontal_fov(320, 240, deg_to_rad(70), 0.05, 20);
  const Pose X_WC = look_at(Vec3(0.3, 0.0, 0.5), Vec3(2.0, 0.0, 0.5));
  Image image{render_snapshot(scene, k, X_WC), k.width, k.height};
  ASSERT_EQ(image.rgb.size(), 320u * 240u * 3u);
  EXPECT_GE(conforming(image, k, X_WC, ball.centre, 4, orange), 0.95);
  EXPECT_GE(conforming(image, k, X_WC, Vec3(2.5, 0.6, 0.8), 3, grey), 0.95);   // left wall
  EXPECT_GE(conforming(image, k, X_WC, Vec3(2.5, -0.2, 0.0), 3, grey), 0.95);  // floor
  // Out through the open end at x = 4, 10 degrees off the axis (clear of the ball's 7).
  EXPECT_GE(conforming(image, k, X_WC, Vec3(6.0, 0.80, 1.10), 1, background), 0.95);
  EXPECT_GE(conforming(image, k, X_WC, Vec3(1.0, -0.3, 0.3), 0, magenta), 1.0);
  // The ball hides what lies behind it.
  EXPECT_GE(conforming(image, k, X_WC, Vec3(3.5, 0.05, 0.55), 2, orange), 0.95);
  // Nothing drawn: background everywhere.
  const Image empty{render_snapshot(SnapshotScene{}, k, X_WC), k.width, k.height};
  EXPECT_GE(conforming(empty, k, X_WC, Vec3(2, 0.2, 0.6), 10, background), 1.0);
}

TEST(Snapshot, TheFrustumsLinesRunFromTheCamerasCentre) {
  const sensor::Intrinsics k =
      sensor::Intrinsics::from_horizontal_fov(64, 48, deg_to_rad(60), 0.4, 3.5);
  const Pose X_WC = look_at(Vec3(1, 2, 3), Vec3(2, 2, 3));
  const auto lines = frustum_lines(k, X_WC, 1.0, {255, 255, 0});
  ASSERT_EQ(lines.size(), 8u);
  for (int i = 0; i < 8; i += 2) {
    EXPECT_TRUE(lines[static_cast<std::size_t>(i)].a.isApprox(Vec3(1, 2, 3)));
    // Each corner lies at depth 1 along the view (x here).
    EXPECT_NEAR(lines[static_cast<std::size_t>(i)].b.x(), 2.0, 1e-12);
  }
}

TEST(Snapshot, FilmstripRowsStackSnapshotAndDepth) {
  const std::string dir = test::fresh_temp_dir();
  FilmstripFrame frame;
  frame.snapshot.assign(80 * 60 * 3, 128);
  frame.snapshot_width = 80;
  frame.snapshot_height = 60;
  frame.depth.intrinsics = sensor::Intrinsics::from_horizontal_fov(40, 30, 1.0, 0.4, 3.5);
  frame.depth.depth.assign(40 * 30, 1.0f);
  frame.caption = "scan 1";
  write_filmstrip_png({frame, frame, frame}, 0.4, 3.5, 100, dir + "/strip.png");
  const std::string png = test::read_file(dir + "/strip.png");
  ASSERT_GT(png.size(), 24u);
  // PNG IHDR: width and height, big-endian, at bytes 16-23: 2 tiles of 100 x 75, three rows.
  const auto be32 = [&png](std::size_t at) {
    return (static_cast<unsigned>(static_cast<unsigned char>(png[at])) << 24) |
           (static_cast<unsigned>(static_cast<unsigned char>(png[at + 1])) << 16) |
           (static_cast<unsigned>(static_cast<unsigned char>(png[at + 2])) << 8) |
           static_cast<unsigned>(static_cast<unsigned char>(png[at + 3]));
  };
  EXPECT_EQ(be32(16), 200u);
  EXPECT_EQ(be32(20), 225u);
  EXPECT_THROW(write_filmstrip_png({}, 0.4, 3.5, 100, dir + "/none.png"), Error);
}

}  // namespace
}  // namespace sfnn::render

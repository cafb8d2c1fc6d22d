#include "sensor/camera.h"

#include <gtest/gtest.h>

#include "support/error_matchers.h"
#include "support/test_support.h"

namespace sfnn::sensor {
namespace {

using test::error_of;

Intrinsics read(const std::string& text) {
  return read_intrinsics(ConfigNode::parse_string(text, "camera.yaml"));
}

TEST(Camera, StructureSensorDefaults) {
  const Intrinsics k = Intrinsics::structure_sensor();
  EXPECT_EQ(k.width, 640);
  EXPECT_EQ(k.height, 480);
  EXPECT_NEAR(rad_to_deg(k.horizontal_fov()), 58.0, 1e-9);
  EXPECT_DOUBLE_EQ(k.cx, 319.5);
  EXPECT_DOUBLE_EQ(k.min_range, 0.4);
  EXPECT_DOUBLE_EQ(k.max_range, 3.5);
}

TEST(Camera, ShippedConfigEqualsTheDefaults) {
  const Intrinsics file =
      load_intrinsics(test::source_path("configs/cameras/structure_sensor.yaml"));
  const Intrinsics builtin = Intrinsics::structure_sensor();
  EXPECT_DOUBLE_EQ(file.fx, builtin.fx);
  EXPECT_DOUBLE_EQ(file.cy, builtin.cy);
  EXPECT_EQ(file.width, builtin.width);
}

TEST(Camera, KRowMajor) {
  const Intrinsics k = read(
      "width: 32\nheight: 24\nK: [100, 0, 1.5, 0, 110, 1, 0, 0, 1]\n"
      "min_range: 0.2\nmax_range: 5\n");
  EXPECT_DOUBLE_EQ(k.fx, 100);
  EXPECT_DOUBLE_EQ(k.fy, 110);
  EXPECT_DOUBLE_EQ(k.cx, 1.5);
  EXPECT_DOUBLE_EQ(k.cy, 1);
  EXPECT_TRUE(k.ray(1.5, 1).isApprox(Vec3(0, 0, 1)));
}

TEST(Camera, WrittenCameraYamlReadsBack) {
  const Intrinsics k = Intrinsics::structure_sensor();
  const std::string text = camera_yaml(k, look_at(Vec3(1, 0, 0.5), Vec3(3, 0, 0.5)));
  const std::string path = test::fresh_temp_dir() + "/camera.yaml";
  test::write_file(path, text);
  const Intrinsics back = load_intrinsics(path);
  EXPECT_DOUBLE_EQ(back.fx, k.fx);
  EXPECT_DOUBLE_EQ(back.cx, k.cx);
  EXPECT_DOUBLE_EQ(back.max_range, k.max_range);
}

TEST(Camera, Errors) {
  EXPECT_EQ(error_of([] { read("width: 640\nheight: 480\nmin_range: 0.4\nmax_range: 3.5\n"); }),
            "camera.yaml:1:1: expected exactly one of 'K' (9 numbers, row-major) or "
            "'horizontal_fov_deg'");
  EXPECT_EQ(
      error_of([] {
        read("width: 640\nheight: 480\nmin_range: 0.4\nmax_range: 0.3\nhorizontal_fov_deg: 58\n");
      }),
      "camera.yaml:4:12: key 'max_range': expected a range above 'min_range', got 0.3");
  EXPECT_EQ(error_of([] {
              read(
                  "width: 640\nheight: 480\nmin_range: 0.4\nmax_range: 3\nK: [1, 0, 0, 0, 1, 0, 0, "
                  "0, 2]\n");
            }),
            "camera.yaml:5:4: key 'K': expected [fx, 0, cx, 0, fy, cy, 0, 0, 1] with fx, fy > 0");
  EXPECT_EQ(
      error_of([] {
        read("width: 640.5\nheight: 480\nmin_range: 0.4\nmax_range: 3\nhorizontal_fov_deg: 58\n");
      }),
      "camera.yaml:1:8: key 'width': expected a number from 32 to 4096 in pixels, got 640.5");
  // A 16384 x 16384 camera ended in std::bad_alloc after several GB; a 1 x 1 one "saw" the tunnel.
  EXPECT_EQ(
      error_of([] {
        read("width: 16384\nheight: 16384\nmin_range: 0.4\nmax_range: 3\nhorizontal_fov_deg: 58\n");
      }),
      "camera.yaml:1:8: key 'width': expected a number from 32 to 4096 in pixels, got 16384");
  EXPECT_EQ(error_of([] {
              read("width: 640\nheight: 1\nmin_range: 0.4\nmax_range: 3\nhorizontal_fov_deg: 58\n");
            }),
            "camera.yaml:2:9: key 'height': expected a number from 24 to 4096 in pixels, got 1");
}

}  // namespace
}  // namespace sfnn::sensor

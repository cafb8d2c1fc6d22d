#include "world/scene.h"

#include <gtest/gtest.h>

#include "support/error_matchers.h"
#include "support/test_support.h"

namespace sfnn::world {
namespace {

using test::error_of;

Scene scene_from(const std::string& text) {
  return read_scene(ConfigNode::parse_string(text, "scene.yaml"));
}

const char* kMinimal = R"(scene:
  name: box
  default_view: {eye: [0.5, 0, 0.5], target: [3, 0, 0.5]}
  box_girder:
    tunnel: {width: 1.2, height: 1.0, length: 4.0}
)";

TEST(Scene, MinimalBoxGirder) {
  const Scene scene = scene_from(kMinimal);
  EXPECT_EQ(scene.name, "box");
  EXPECT_EQ(scene.mesh.triangle_count(), 8u);
  EXPECT_EQ(scene.truth.planes.size(), 4u);
  EXPECT_TRUE(scene.default_view.target.isApprox(Vec3(3, 0, 0.5)));
}

TEST(Scene, EveryShippedSceneLoads) {
  for (const char* name : {"tunnel_a", "girder_b", "lab_c", "replica_d"}) {
    const Scene scene = load_scene(test::source_path(std::string("scenes/") + name + ".yaml"));
    EXPECT_EQ(scene.name, name);
    ASSERT_FALSE(scene.bases.empty()) << name;
    EXPECT_TRUE(scene.bases[0].normal.isApprox(Vec3::UnitZ())) << name;
    EXPECT_NEAR(scene.bases[0].point.z(), 0.0, 1e-12) << name;  // on the floor
  }
}

TEST(Scene, UnknownKeyInTunnel) {
  const std::string text = std::string(kMinimal) + "    widht: 3\n";
  EXPECT_EQ(error_of([&] { scene_from(text); }),
            "scene.yaml:6:5: unknown key 'scene.box_girder.widht' (expected one of: l_beams, "
            "manhole_plates, rivets, rust, tunnel, walls)");
}

TEST(Scene, NonNumericWidth) {
  const std::string text = R"(scene:
  name: box
  default_view: {eye: [0.5, 0, 0.5], target: [3, 0, 0.5]}
  box_girder:
    tunnel: {width: wide, height: 1.0, length: 4.0}
)";
  EXPECT_EQ(error_of([&] { scene_from(text); }),
            "scene.yaml:5:21: key 'scene.box_girder.tunnel.width': expected a number from 0.3 to "
            "20 in metres, got \"wide\"");
}

TEST(Scene, MissingDefaultView) {
  EXPECT_EQ(
      error_of([] {
        scene_from(
            "scene:\n  name: box\n  box_girder:\n    tunnel: {width: 1, height: 1, length: 2}\n");
      }),
      "scene.yaml:2:3: missing required key 'scene.default_view' (expected a map with eye "
      "and target)");
}

TEST(Scene, NeitherOrBothSources) {
  EXPECT_EQ(
      error_of([] {
        scene_from("scene:\n  name: box\n  default_view: {eye: [0, 0, 0], target: [1, 0, 0]}\n");
      }),
      "scene.yaml:2:3: key 'scene': expected exactly one of 'box_girder' (a generated "
      "scene) or 'mesh' (a mesh file with ground truth)");
}

TEST(Scene, HoleTooBigForPlate) {
  const std::string text =
      std::string(kMinimal) +
      "    manhole_plates:\n      - {x: 2, hole_width: 1.2, hole_height: 0.5}\n";
  EXPECT_EQ(error_of([&] { scene_from(text); }),
            "scene.yaml:7:28: key 'scene.box_girder.manhole_plates[0].hole_width': expected a "
            "hole that leaves at least 0.05 m of plate on every side inside a 1.2 m x 1 m tunnel");
  // The size that cannot fit is blamed, though an offset is given; the offset when it moves a
  // hole that fits too far.
  const std::string rule =
      "expected a hole that leaves at least 0.05 m of plate on every side inside a 1.2 m x 1 m "
      "tunnel";
  const std::string plate = std::string(kMinimal) + "    manhole_plates:\n      - {x: 2, ";
  EXPECT_EQ(error_of([&] {
              scene_from(plate + "hole_width: 0.5, hole_height: 0.95, hole_offset: [0, 0]}\n");
            }),
            "scene.yaml:7:46: key 'scene.box_girder.manhole_plates[0].hole_height': " + rule);
  EXPECT_EQ(error_of([&] {
              scene_from(plate + "hole_width: 0.5, hole_height: 0.5, hole_offset: [0.4, 0]}\n");
            }),
            "scene.yaml:7:64: key 'scene.box_girder.manhole_plates[0].hole_offset': " + rule);
}

TEST(Scene, BaseNormalMustBeUnit) {
  const std::string text =
      std::string(kMinimal) + "  bases:\n    - {name: b, point: [1, 0, 0], normal: [0, 0, 2]}\n";
  EXPECT_EQ(error_of([&] { scene_from(text); }),
            "scene.yaml:7:43: key 'scene.bases[0].normal': expected a unit vector, got one of "
            "length 2");
}

TEST(Scene, BaseForwardFollowsHeading) {
  BaseSite site;
  site.normal = Vec3::UnitZ();
  site.heading = deg_to_rad(90);
  EXPECT_TRUE(site.forward().isApprox(Vec3::UnitY()));
  // On a side wall (normal -y) the reference is still +x.
  site.normal = -Vec3::UnitY();
  site.heading = 0;
  EXPECT_TRUE(site.forward().isApprox(Vec3::UnitX()));
  // On a manhole plate (normal -x) the reference is +z.
  site.normal = -Vec3::UnitX();
  EXPECT_TRUE(site.forward().isApprox(Vec3::UnitZ()));
}

TEST(Scene, UnknownBaseListsTheKnownOnes) {
  const Scene scene = load_scene(test::source_path("scenes/lab_c.yaml"));
  EXPECT_EQ(error_of([&] { scene.base("roof"); }),
            "scene 'lab_c' has no base 'roof' (known: floor_centre, right_wall)");
}

TEST(Scene, MissingSceneFile) {
  EXPECT_EQ(test::exit_code_of([] { load_scene("/nonexistent/scene.yaml"); }), 66);
}

}  // namespace
}  // namespace sfnn::world

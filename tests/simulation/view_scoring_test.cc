// Scoring of one view: visibility from the ideal render (wall areas, each manhole on its own
// plate), and correctness with the axis and normal bounds.

#include <gtest/gtest.h>

#include <cmath>

#include "detection/scoring.h"
#include "simulation/view_pipeline.h"
#include "support/test_support.h"
#include "world/box_girder.h"

namespace sfnn::experiment {
namespace {

world::Scene scene_of(const world::BoxGirderParams& params, const std::string& name) {
  world::GeneratedScene generated = world::generate_box_girder(params);
  world::Scene scene;
  scene.name = name;
  scene.mesh = std::move(generated.mesh);
  scene.truth = std::move(generated.truth);
  return scene;
}

struct Harness {
  world::Scene scene;
  sensor::NoNoise none;
  perception::PerceptionParams perception;
  detection::DetectionParams detection;
  ViewPipeline pipeline;

  explicit Harness(world::Scene s, const sensor::NoiseModel* noise = nullptr)
      : scene(std::move(s)),
        pipeline(scene, sensor::Intrinsics::structure_sensor(), noise ? *noise : none, perception,
                 detection, 1) {}
};

TEST(ViewScoring, TheWallMinimumIsThePipelinesOwn) {
  perception::PerceptionParams perception;
  perception.planes.min_inliers = 1234;
  detection::DetectionParams detection;
  detection.tunnel.min_wall_area = 0.2;
  const detection::WallMinimum m = wall_minimum(perception, detection);
  EXPECT_EQ(m.pixels, 1234u);
  EXPECT_EQ(m.area, 0.2);
  // The defaults agree with the pipeline's defaults.
  const detection::WallMinimum d = wall_minimum({}, {});
  EXPECT_EQ(d.pixels, detection::WallMinimum{}.pixels);
  EXPECT_EQ(d.area, detection::WallMinimum{}.area);
}

// The set-up checks' view is run()'s with an ideal sensor: the same planes, detections and
// score, on views that find the tunnel, the manhole, both or neither.
TEST(ViewScoring, TheSetUpChecksViewDetectsAndScoresAsTheFullOne) {
  const world::Scene scene = world::load_scene(test::source_path("scenes/girder_b.yaml"));
  Harness full(scene), setup(scene);
  const Pose views[] = {
      look_at(scene.default_view.eye, scene.default_view.target),
      look_at(Vec3(1, 0, 0.75), Vec3(4, 0.1, 0.8)),
      look_at(Vec3(2, 0.3, 0.4), Vec3(2.5, 1, 0.4)),
      look_at(Vec3(2, 0, 0.75), Vec3(2, 0, 0)),
  };
  int tunnels = 0, manholes = 0;
  for (const Pose& X_WC : views) {
    const ViewResult& a = full.pipeline.run(X_WC, 7);
    const ViewResult& b = setup.pipeline.detect_ideal(X_WC);
    ASSERT_EQ(a.frame.planes.size(), b.frame.planes.size());
    EXPECT_EQ(a.frame.labels, b.frame.labels);
    EXPECT_EQ(a.found.tunnel.found(), b.found.tunnel.found());
    EXPECT_EQ(a.found.manhole.found(), b.found.manhole.found());
    EXPECT_EQ(a.score.tunnel_correct(a.found), b.score.tunnel_correct(b.found));
    EXPECT_EQ(a.score.manhole_correct(a.found), b.score.manhole_correct(b.found));
    EXPECT_EQ(a.score.tunnel.size_error, b.score.tunnel.size_error);
    EXPECT_EQ(a.score.manhole_scored, b.score.manhole_scored);
    tunnels += a.score.tunnel_correct(a.found);
    manholes += a.score.manhole_correct(a.found);
  }
  EXPECT_GE(tunnels, 1);
  EXPECT_GE(manholes, 1);
  EXPECT_LT(tunnels + manholes, 2 * 4);
}

// Two diaphragms on the centre line: a 0.4 x 0.5 m hole at x = 3 m and a 0.5 x 0.7 m hole at
// x = 3.6 m. From x = 1 m the far one's ring lies just outside the near hole's outline: its rays
// hit the near plate, so the far manhole is hidden, and only the near one is in view.
TEST(ViewScoring, AManholeHiddenBehindAnotherPlateIsNotInView) {
  world::BoxGirderParams params;
  params.length = 8.0;
  world::BoxGirderParams::ManholePlate near_plate;
  near_plate.x = 3.0;
  near_plate.hole_width = 0.4;
  near_plate.hole_height = 0.5;
  world::BoxGirderParams::ManholePlate far_plate;
  far_plate.x = 3.6;
  far_plate.hole_width = 0.5;
  far_plate.hole_height = 0.7;
  params.manhole_plates = {near_plate, far_plate};
  Harness h(scene_of(params, "two_diaphragms"));
  const ViewResult& r = h.pipeline.run(look_at(Vec3(1, 0, 0.75), Vec3(2, 0, 0.75)), 1);
  const detection::Visibility& vis = r.score.visibility;
  ASSERT_EQ(vis.manhole_in_view.size(), 2u);
  EXPECT_TRUE(vis.manhole_in_view[0]);
  EXPECT_FALSE(vis.manhole_in_view[1]);
  EXPECT_EQ(vis.manhole, 0);
  // The detector finds the near one, which is the one the view shows: a hit, not a miss.
  ASSERT_TRUE(r.found.manhole.found()) << r.found.manhole.reason;
  EXPECT_EQ(r.score.manhole.manhole, 0);
  EXPECT_TRUE(r.score.manhole_correct(r.found));
}

// A wall filling the view head-on is measured by its pixels' footprints: 640 x 480 pixels at
// 0.9 m cover (640 * 0.9 / fx) x (480 * 0.9 / fy) of it.
TEST(ViewScoring, WallAreaOfAHeadOnWallIsTheImagesFootprint) {
  const world::Scene scene = world::load_scene(test::source_path("scenes/tunnel_a.yaml"));
  Harness h(scene);
  const ViewResult& r = h.pipeline.run(look_at(Vec3(2, 0, 0.75), Vec3(2, 1, 0.75)), 1);
  const sensor::Intrinsics k = sensor::Intrinsics::structure_sensor();
  const double expected = (k.width * 0.9 / k.fx) * (k.height * 0.9 / k.fy);
  EXPECT_NEAR(r.score.visibility.wall_area[1], expected, 1e-3 * expected);  // facing -y
  EXPECT_EQ(r.score.visibility.wall_area[0], 0.0);
  EXPECT_FALSE(r.score.visibility.tunnel);
}

// Looking down at the floor from 0.5 m up and 0.18 m from a side wall, the wall's foot shows
// along the image's edge: many pixels (the old 1 % rule called it visible), little area (under the
// detector's 0.15 m^2), so it is not a wall the detector could have used.
TEST(ViewScoring, ASliverOfWallAtTheImageEdgeIsNotVisible) {
  const world::Scene scene = world::load_scene(test::source_path("scenes/lab_c.yaml"));
  Harness h(scene);
  const Vec3 eye(2.0, -0.42, 0.5);  // lab_c: walls at y = +-0.6, floor at z = 0
  const ViewResult& r = h.pipeline.run(look_at(eye, eye - Vec3::UnitZ(), Vec3::UnitX()), 1);
  std::size_t right_wall_pixels = 0;
  const world::Part* right = nullptr;
  for (const world::Part& part : scene.truth.parts) {
    if (part.name == "right_wall.plate1") right = &part;
  }
  ASSERT_NE(right, nullptr);
  for (std::size_t i = 0; i < r.ideal.labels.size(); ++i) {
    right_wall_pixels += r.ideal.labels[i] == right->id && r.ideal.image.depth[i] > 0;
  }
  EXPECT_GT(right_wall_pixels, r.ideal.labels.size() / 100);  // over 1 % of the image
  const double area = r.score.visibility.wall_area[0];        // the wall facing +y
  EXPECT_GT(area, 0.0);
  EXPECT_LT(area, h.detection.tunnel.min_wall_area);
}

// Dropout that erases every reading leaves the view's visibility as the ideal render has it:
// the view stays in the recall denominator and the detector's miss counts.
TEST(ViewScoring, DropoutDoesNotTakeAViewOutOfTheDenominator) {
  const world::Scene scene = world::load_scene(test::source_path("scenes/girder_b.yaml"));
  sensor::StructuredLightNoise::Params blind;
  blind.random_dropout = 1.0;
  const sensor::StructuredLightNoise noise(blind);
  Harness h(scene, &noise);
  const ViewResult& r =
      h.pipeline.run(look_at(scene.default_view.eye, scene.default_view.target), 3);
  EXPECT_EQ(r.measured.image.valid_count(), 0u);
  EXPECT_GT(r.ideal.image.valid_count(), r.ideal.image.depth.size() / 2);
  EXPECT_TRUE(r.score.visibility.tunnel);
  EXPECT_EQ(r.score.visibility.manhole, 0);
  EXPECT_FALSE(r.found.tunnel.found());
  EXPECT_FALSE(r.score.tunnel_correct(r.found));
}

// Grazing dropout of the real noise model: the floor, seen at a shallow angle from 0.15 m up,
// loses most of its readings; the ideal render still shows it.
TEST(ViewScoring, GrazingDropoutErasesTheFloorButNotItsVisibility) {
  const world::Scene scene = world::load_scene(test::source_path("scenes/girder_b.yaml"));
  const sensor::StructuredLightNoise noise;
  Harness h(scene, &noise);
  const ViewResult& r = h.pipeline.run(look_at(Vec3(0.6, 0, 0.15), Vec3(4, 0, 0.25)), 5);
  std::size_t ideal_floor = 0, measured_floor = 0;
  for (std::size_t i = 0; i < r.ideal.labels.size(); ++i) {
    const world::Part* part = scene.truth.part(r.ideal.labels[i]);
    if (!part || part->name.rfind("floor.plate", 0) != 0) continue;
    ideal_floor += r.ideal.image.depth[i] > 0;
    measured_floor += r.measured.image.depth[i] > 0;
  }
  EXPECT_GT(ideal_floor, 10000u);
  EXPECT_LT(measured_floor, ideal_floor / 2);
  EXPECT_GT(r.score.visibility.wall_area[2], h.detection.tunnel.min_wall_area);  // the floor
}

}  // namespace
}  // namespace sfnn::experiment

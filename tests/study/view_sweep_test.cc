#include "study/view_sweep.h"

#include <gtest/gtest.h>

#include "support/test_support.h"

namespace sfnn::experiment {
namespace {

SweepSettings settings_for(const std::string& scene, int views) {
  SweepSettings s;
  s.scene_file = test::source_path("scenes/" + scene + ".yaml");
  s.views = views;
  s.max_yaw_deg = 20;
  s.seed = 9;
  s.threads = 1;
  return s;
}

TEST(ViewSweep, ViewsAreInsideTheTunnelAndDependOnlyOnTheirIndex) {
  const world::Scene scene = world::load_scene(test::source_path("scenes/girder_b.yaml"));
  const SweepSettings s = settings_for("girder_b", 50);
  for (int i = 0; i < 50; ++i) {
    const world::View v = sample_view(scene, s, i);
    EXPECT_GE(v.eye.x(), s.margin);
    EXPECT_LE(v.eye.x(), 12.0 - s.margin);
    EXPECT_LE(std::abs(v.eye.y()), 0.9 - s.margin + 1e-12);
    EXPECT_GE(v.eye.z(), s.margin - 1e-12);
    EXPECT_LE(v.eye.z(), 1.5 - s.margin + 1e-12);
    EXPECT_GE(std::abs(v.eye.x() - 4.5), s.margin);  // clear of the diaphragm
    const world::View again = sample_view(scene, s, i);
    EXPECT_EQ(v.eye, again.eye);
    EXPECT_EQ(v.target, again.target);
  }
  EXPECT_NE(sample_view(scene, s, 0).eye, sample_view(scene, s, 1).eye);
}

TEST(ViewSweep, SettingsAreCheckedNaNIncluded) {
  SweepSettings s = settings_for("girder_b", 1);
  EXPECT_EQ(s.check(), "");
  s.margin = std::nan("");
  EXPECT_EQ(s.check(), "--margin must be a positive number of metres");
  s = settings_for("girder_b", 1);
  s.max_yaw_deg = std::nan("");
  EXPECT_EQ(s.check(), "--max-yaw-deg must be a number of degrees from 0 to 180");
  s = settings_for("girder_b", 1);
  s.max_pitch_deg = 90;
  EXPECT_EQ(s.check(), "--max-pitch-deg must be a number of degrees from 0 to 89");
  s = settings_for("girder_b", 0);
  EXPECT_EQ(s.check(), "--views must be a whole number of views from 1 to 1000000");
}

// The tallies are counts of the per-view verdicts: recall's denominator is every view whose
// ideal render shows the feature.
TEST(ViewSweep, TalliesCountTheViews) {
  const world::Scene scene = world::load_scene(test::source_path("scenes/girder_b.yaml"));
  const SweepResult r = run_sweep(scene, settings_for("girder_b", 12));
  ASSERT_EQ(r.views.size(), 12u);
  std::size_t visible = 0, found = 0, hits = 0;
  for (const SweepView& v : r.views) {
    visible += v.score.visibility.tunnel;
    found += v.found.tunnel.found();
    hits += v.score.visibility.tunnel && v.score.tunnel_correct(v.found);
  }
  EXPECT_EQ(r.tunnel.visible, visible);
  EXPECT_EQ(r.tunnel.found, found);
  EXPECT_EQ(r.tunnel.visible_found_correct, hits);
  EXPECT_GT(visible, 0u);
  EXPECT_DOUBLE_EQ(r.tunnel.recall(), static_cast<double>(hits) / static_cast<double>(visible));
}

TEST(ViewSweep, SettingsRoundTripThroughSweepYaml) {
  const std::string dir = test::fresh_temp_dir();
  SweepSettings s = settings_for("lab_c", 3);
  s.seed = 18446744073709551615ull;  // the largest seed survives the trip
  s.max_pitch_deg = 12.5;
  s.pipeline.noise = "structured_light";
  s.pipeline.perception_config = test::source_path("configs/perception.yaml");
  const world::Scene scene = world::load_scene(s.scene_file);
  write_sweep(s, run_sweep(scene, s), dir);
  const SweepSettings back = read_sweep_settings(dir);
  EXPECT_EQ(back.scene_file, s.scene_file);
  EXPECT_EQ(back.views, 3);
  EXPECT_EQ(back.seed, s.seed);
  EXPECT_EQ(back.max_pitch_deg, 12.5);
  EXPECT_EQ(back.max_yaw_deg, 20);
  EXPECT_EQ(back.margin, s.margin);
  EXPECT_EQ(back.pipeline.noise, "structured_light");
  EXPECT_EQ(back.pipeline.perception_config, s.pipeline.perception_config);
  EXPECT_EQ(back.pipeline.camera_file, "");
}

}  // namespace
}  // namespace sfnn::experiment

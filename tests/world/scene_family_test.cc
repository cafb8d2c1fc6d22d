// Scene families: a scene is its (family seed, index) stream's alone, every drawn value lies in
// its range, a draw that breaks a physical rule is redrawn by that rule (and said), and a family
// that cannot keep one is refused with it.

#include "world/scene_family.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "support/error_matchers.h"
#include "support/test_support.h"

namespace sfnn::world {
namespace {

SceneFamily shipped() {
  return load_scene_family(test::source_path("families/girder_b_like.yaml"));
}

// families/girder_b_like.yaml with `replace` applied to its text.
SceneFamily edited(const std::string& from, const std::string& to) {
  std::string text = test::read_file(test::source_path("families/girder_b_like.yaml"));
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  text.replace(at, from.size(), to);
  return read_scene_family(ConfigNode::parse_string(text, "family.yaml"));
}

TEST(SceneFamily, SceneIIsItsOwnStreamsOnAnyOrder) {
  const SceneFamily f = shipped();
  const std::string third = draw_scene(f, 3).yaml;
  for (int i = 0; i < 3; ++i) draw_scene(f, i);
  EXPECT_EQ(draw_scene(f, 3).yaml, third);  // drawn after others, the same bytes
  EXPECT_NE(draw_scene(f, 4).yaml, third);
  EXPECT_EQ(draw_scene(f, 3).scene.name, "girder_b_like_003");
  SceneFamily reseeded = f;
  reseeded.seed = 12;
  EXPECT_NE(draw_scene(reseeded, 3).yaml, third);
  EXPECT_THROW(draw_scene(f, -1), UsageError);
}

TEST(SceneFamily, EveryDrawnValueLiesInItsRange) {
  const SceneFamily f = shipped();
  std::set<std::size_t> plate_counts;
  for (int i = 0; i < 12; ++i) {
    const Scene s = draw_scene(f, i).scene;
    ASSERT_TRUE(s.truth.tunnel) << i;
    const GtTunnel& t = *s.truth.tunnel;
    EXPECT_GE(t.width, f.width.lo);
    EXPECT_LE(t.width, f.width.hi);
    EXPECT_GE(t.height, f.height.lo);
    EXPECT_LE(t.height, f.height.hi);
    EXPECT_GE(t.length, f.length.lo);
    EXPECT_LE(t.length, f.length.hi);
    plate_counts.insert(s.truth.manholes.size());
    const GtManhole& first = s.truth.manholes.front();
    EXPECT_GE(first.centre.x(), f.first_plate_x.lo);
    EXPECT_LE(first.centre.x(), f.first_plate_x.hi);
    EXPECT_LE(2 * first.semi_minor, f.hole_width.hi + 1e-9);
    EXPECT_GE(2 * first.semi_major, f.hole_height.lo - 1e-9);
    ASSERT_EQ(s.bases.size(), 1u);
    const double before = first.centre.x() - s.bases[0].point.x();
    EXPECT_GE(before, f.base_distance.lo - 1e-9);
    EXPECT_LE(before, f.base_distance.hi + 1e-9);
  }
  EXPECT_EQ(plate_counts, (std::set<std::size_t>{1, 2}));  // both counts in 12 draws
}

// Holes up to 1.4 m wide in a 1.5 m tunnel: the draws that leave no rim are redrawn, said so,
// and every hole kept leaves 0.05 m of plate on each side.
TEST(SceneFamily, ADrawThatBreaksARuleIsRedrawnAndSaysWhich) {
  const SceneFamily f = edited("    width: [1.5, 2.4]", "    width: 1.5");
  SceneFamily wide = f;
  wide.hole_width = {0.3, 1.4};
  int redraws = 0;
  for (int i = 0; i < 6; ++i) {
    const DrawnScene d = draw_scene(wide, i);
    for (const std::string& rule : d.redrawn) {
      EXPECT_EQ(rule, "each hole leaves 0.05 m of plate round it");
      ++redraws;
    }
    for (const GtManhole& m : d.scene.truth.manholes) {
      const bool upright = std::abs(m.major_axis.z()) > 0.5;  // the longer axis vertical
      const double half_width = upright ? m.semi_minor : m.semi_major;
      EXPECT_LE(std::abs(m.centre.y()) + half_width, 0.75 - 0.05 + 1e-9) << i;
    }
  }
  EXPECT_GT(redraws, 0);
}

TEST(SceneFamily, AFamilyThatCannotKeepARuleIsRefusedWithIt) {
  // Every base within 0.3 m of the first plate: refused after the bound of redraws.
  SceneFamily close = shipped();
  close.base_distance = {0.0, 0.1};
  EXPECT_NE(test::error_of([&] { draw_scene(close, 0); })
                .find("redraws in a row break the rule 'the base stands on the floor, clear of "
                      "every plate by 0.3 m'"),
            std::string::npos);
  // Ranges no draw could keep a rule in are refused when the file is read.
  EXPECT_NE(test::error_of([] {
              edited("    height: [1.2, 2.0]", "    height: [0.5, 0.8]");
            }).find("no tunnel of this family holds the robot folded"),
            std::string::npos);
  EXPECT_NE(test::error_of([] {
              edited("hole_width: [0.45, 0.60]", "hole_width: [2.5, 3]");
            }).find("no hole of this family leaves 0.05 m of plate round it"),
            std::string::npos);
  EXPECT_EQ(test::error_of([] { edited("    length: [9.0, 15.0]", "    length: [9.0, 8.0]"); }),
            "family.yaml:21:13: key 'family.tunnel.length': expected [min, max] with min <= max, "
            "got [9.0, 8.0]");
  EXPECT_NE(test::error_of([] {
              edited("  seed: 11\n", "  seed: 11\n  colour: red\n");
            }).find("unknown key 'family.colour'"),
            std::string::npos);
}

// A family without manhole plates, rivets or rust (families/tunnel_a_like.yaml, like map (a)):
// plain tunnels, the base on the floor's centre line at its drawn distance from the open start.
TEST(SceneFamily, APlainTunnelFamilyDrawsNoPlatesRivetsOrRust) {
  const SceneFamily f = load_scene_family(test::source_path("families/tunnel_a_like.yaml"));
  EXPECT_EQ(f.base_rule, SceneFamily::BaseRule::kFromOpenStart);
  for (int i = 0; i < 8; ++i) {
    const DrawnScene d = draw_scene(f, i);
    for (const char* part : {"rivets", "rust", "manhole_plates"}) {
      EXPECT_EQ(d.yaml.find(part), std::string::npos) << part << "\n" << d.yaml;
    }
    ASSERT_TRUE(d.scene.truth.tunnel) << i;
    EXPECT_TRUE(d.scene.truth.manholes.empty());
    EXPECT_LT(d.scene.mesh.triangles.size(), 100u);  // walls and L-beams only
    ASSERT_EQ(d.scene.bases.size(), 1u);
    EXPECT_EQ(d.scene.bases[0].name, "floor_on_centre_line");
    const double x = d.scene.bases[0].point.x();
    EXPECT_GE(x, f.base_distance.lo);
    EXPECT_LE(x, f.base_distance.hi);
  }
}

TEST(SceneFamily, TheBaseRuleIsOneOfTwoAndNeedsWhatItNames) {
  EXPECT_NE(test::error_of([] {
              edited("    before_first_plate: [1.0, 3.0]",
                     "    before_first_plate: [1.0, 3.0]\n    from_open_start: 2");
            }).find("expected exactly one of 'before_first_plate' and 'from_open_start'"),
            std::string::npos);
  const std::string text = test::read_file(test::source_path("families/tunnel_a_like.yaml"));
  const auto read = [&](const std::string& from, const std::string& to) {
    std::string t = text;
    t.replace(t.find(from), from.size(), to);
    return test::error_of([&] { read_scene_family(ConfigNode::parse_string(t, "a.yaml")); });
  };
  EXPECT_NE(read("    from_open_start: [2.5, 6.0]", "    before_first_plate: 1")
                .find("a family without 'manhole_plates' has no first plate"),
            std::string::npos);
  EXPECT_NE(read("    from_open_start: [2.5, 6.0]", "    from_open_start: 20")
                .find("'base.from_open_start' lies beyond every tunnel of this family"),
            std::string::npos);
}

// "FAMILY.yaml#I" names scene I of a family wherever a scene file is read.
TEST(SceneFamily, ASceneReferenceLoadsTheDrawnScene) {
  EXPECT_FALSE(family_scene("scenes/girder_b.yaml"));
  EXPECT_FALSE(family_scene("a.yaml#"));
  EXPECT_FALSE(family_scene("a.yaml#x1"));
  EXPECT_FALSE(family_scene("#3"));
  const auto ref = family_scene("dir/f.yaml#12");
  ASSERT_TRUE(ref);
  EXPECT_EQ(ref->family_file, "dir/f.yaml");
  EXPECT_EQ(ref->index, 12);
  const std::string file = test::source_path("families/girder_b_like.yaml");
  const Scene loaded = load_scene(file + "#2");
  const DrawnScene drawn = draw_scene(shipped(), 2);
  EXPECT_EQ(loaded.name, "girder_b_like_002");
  EXPECT_EQ(loaded.mesh.triangles.size(), drawn.scene.mesh.triangles.size());
  EXPECT_NE(test::error_of([&] { load_scene(file + ".missing#2"); }).find("scene family"),
            std::string::npos);
}

}  // namespace
}  // namespace sfnn::world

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
    EXPECT_GE(before, f.base_before_plate.lo - 1e-9);
    EXPECT_LE(before, f.base_before_plate.hi + 1e-9);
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
  close.base_before_plate = {0.0, 0.1};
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
            "got a list");
  EXPECT_NE(test::error_of([] {
              edited("  seed: 11\n", "  seed: 11\n  colour: red\n");
            }).find("unknown key 'family.colour'"),
            std::string::npos);
}

}  // namespace
}  // namespace sfnn::world

// `sfnn-bench scene --family FILE --index I --out DIR` and `validate FAMILY`: scene I exported
// and loadable back, the same bytes on a second export, and clear errors for wrong use.

#include <gtest/gtest.h>

#include "support/test_support.h"

namespace sfnn {
namespace {

using test::run_cli;
using test::source_path;

TEST(SceneCli, AFamilysSceneIsExportedAndLoadsBack) {
  const std::string family = source_path("families/girder_b_like.yaml");
  const std::string dir = test::fresh_temp_dir();
  const auto r = run_cli("scene --family " + family + " --index 7 --out " + dir + "/a");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("girder_b_like_007: "), std::string::npos) << r.output;
  // Both scene files load: the exported mesh scene and the drawn box_girder one.
  const auto back = run_cli("validate " + dir + "/a/girder_b_like_007.yaml " + dir +
                            "/a/girder_b_like_007.girder.yaml");
  EXPECT_EQ(back.exit_code, 0) << back.output;
  EXPECT_NE(back.output.find("ok, scene 'girder_b_like_007'"), std::string::npos) << back.output;
  ASSERT_EQ(run_cli("scene --family " + family + " --index 7 --out " + dir + "/b").exit_code, 0);
  EXPECT_EQ(test::read_file(dir + "/a/girder_b_like_007.girder.yaml"),
            test::read_file(dir + "/b/girder_b_like_007.girder.yaml"));
  const auto valid = run_cli("validate " + family);
  EXPECT_EQ(valid.exit_code, 0) << valid.output;
  EXPECT_NE(
      valid.output.find("ok, scene family 'girder_b_like': scene 0 'girder_b_like_000' drawn"),
      std::string::npos)
      << valid.output;
}

TEST(SceneCli, WrongUseOfAFamilyIsAUsageErrorAndABadFileNamesItsKey) {
  const std::string family = source_path("families/girder_b_like.yaml");
  const std::string dir = test::fresh_temp_dir();
  const auto no_index = run_cli("scene --family " + family + " --out " + dir);
  EXPECT_EQ(no_index.exit_code, 2) << no_index.output;
  EXPECT_NE(no_index.output.find("--family needs --index"), std::string::npos) << no_index.output;
  const auto both = run_cli("scene --scene " + source_path("scenes/girder_b.yaml") + " --family " +
                            family + " --index 0 --out " + dir);
  EXPECT_NE(both.exit_code, 0) << both.output;
  test::write_file(dir + "/bad.yaml",
                   "family:\n  name: bad\n  tunnel: {width: [2, 1], height: 1.5, length: 9}\n"
                   "  manhole_plates: {first_x: 4, hole_width: 0.5, hole_height: 0.7}\n"
                   "  base: {before_first_plate: 1}\n");
  const auto bad = run_cli("validate " + dir + "/bad.yaml");
  EXPECT_EQ(bad.exit_code, 65) << bad.output;
  EXPECT_NE(bad.output.find(dir + "/bad.yaml:3:19: key 'family.tunnel.width': expected [min, "
                                  "max] with min <= max"),
            std::string::npos)
      << bad.output;
}

// -v prints the debug lines, a family scene's redraws among them; without it they stay quiet.
TEST(SceneCli, VerboseListsTheRedraws) {
  std::string text = test::read_file(source_path("families/girder_b_like.yaml"));
  text.replace(text.find("width: [1.5, 2.4]"), 17, "width: 1.5");
  text.replace(text.find("hole_width: [0.45, 0.60]"), 24, "hole_width: [0.3, 1.4]");
  const std::string dir = test::fresh_temp_dir();
  test::write_file(dir + "/wide_holes.yaml", text);
  int redrawn = 0;
  for (int i = 0; i < 6; ++i) {
    const std::string args = "scene --family " + dir + "/wide_holes.yaml --index " +
                             std::to_string(i) + " --out " + dir + "/" + std::to_string(i);
    const auto verbose = run_cli("-v " + args);
    ASSERT_EQ(verbose.exit_code, 0) << verbose.output;
    redrawn += verbose.output.find("debug: redrawn: each hole leaves 0.05 m of plate round it") !=
               std::string::npos;
    const auto plain = run_cli(args);
    EXPECT_EQ(plain.output.find("debug:"), std::string::npos) << plain.output;
  }
  EXPECT_GT(redrawn, 0);
  EXPECT_EQ(run_cli("-q -v validate " + dir + "/wide_holes.yaml").exit_code, 2);
}

}  // namespace
}  // namespace sfnn

#include <gtest/gtest.h>

#include "support/test_support.h"

namespace sfnn {
namespace {

using test::run_cli;
using test::source_path;

TEST(ValidateCli, ShippedConfigsAreValid) {
  const auto r =
      run_cli("validate " + source_path("scenes/tunnel_a.yaml") + " " +
              source_path("scenes/girder_b.yaml") + " " + source_path("scenes/lab_c.yaml") + " " +
              source_path("scenes/replica_d.yaml") + " " + source_path("scenes/lab_c_mesh.yaml") +
              " " + source_path("configs/cameras/structure_sensor.yaml") + " " +
              source_path("configs/noise/structured_light.yaml"));
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("girder_b.yaml: ok, scene 'girder_b'"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("structured_light.yaml: ok, noise model structured_light"),
            std::string::npos)
      << r.output;
}

TEST(ValidateCli, ShippedExperimentsAndThresholdsAreValid) {
  std::string files;
  for (const char* f : {"table2", "table2_ci", "ablation_dq", "ablation_objective", "thresholds",
                        "thresholds_full", "fidelity", "calibration", "generalisation"}) {
    files += " " + source_path("configs/" + std::string(f) + ".yaml");
  }
  for (const char* f :
       {"families/girder_b_like.yaml", "families/tunnel_a_like.yaml",
        "configs/scenarios/girder_b_like.yaml", "configs/scenarios/tunnel_a_like.yaml"}) {
    files += " " + source_path(f);
  }
  const auto r = run_cli("validate" + files);
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("table2.yaml: ok, experiment 'Table II': 8 maps, 5 strategies or "
                          "variants, 600 trials"),
            std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("ablation_dq.yaml: ok, experiment 'SFNN joint step ablation': 4 maps, 3 "
                          "strategies or variants, 180 trials"),
            std::string::npos)
      << r.output;
  // The factors' variants run on their maps only: 12 maps x 20 starts x 5 strategies, and
  // 2 maps x 20 starts x 17 factor levels' variants.
  EXPECT_NE(r.output.find("fidelity.yaml: ok, experiment 'Fidelity study': 12 maps, 22 strategies "
                          "or variants, 1880 trials"),
            std::string::npos)
      << r.output;
  // 2 families x 30 scenes x 3 starts x 5 strategies.
  EXPECT_NE(r.output.find("generalisation.yaml: ok, experiment 'Generalisation over drawn "
                          "girders': 2 maps, 5 strategies or variants, 900 trials"),
            std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("tunnel_a_like.yaml: ok, scenario 'tunnel_a_like': scene "
                          "'tunnel_a_like_000', base 'floor_on_centre_line'"),
            std::string::npos)
      << r.output;
}

// A family map's scenario is loaded on the family's scene 0: a base the drawn scenes lack is the
// scenario's error, at its key, before any trial.
TEST(ValidateCli, AFamilyMapsScenarioMustFitTheDrawnScenes) {
  const std::string path = test::fresh_temp_dir() + "/family.yaml";
  test::write_file(
      path, "experiment:\n  name: f\n  maps:\n    - {family: " +
                source_path("families/tunnel_a_like.yaml") + ", scenes: 2, starts: 1, scenario: " +
                source_path("configs/scenarios/girder_b.yaml") + "}\n  strategies: [sfnn]\n");
  const auto r = run_cli("validate " + path);
  EXPECT_EQ(r.exit_code, 65) << r.output;
  EXPECT_NE(r.output.find("girder_b.yaml: key 'scenario.base': scene 'tunnel_a_like_000' has no "
                          "base 'floor_before_manhole' (known: floor_on_centre_line)"),
            std::string::npos)
      << r.output;
}

TEST(ValidateCli, AWeightedVariantWithoutTermsNamesWhereItWasGiven) {
  const std::string path = test::fresh_temp_dir() + "/weighted.yaml";
  test::write_file(path, "experiment:\n  name: w\n  maps:\n    - {scenario: " +
                             source_path("configs/scenarios/girder_b.yaml") +
                             "}\n  variants:\n    - name: sfnn_w\n      strategy: sfnn\n"
                             "      set: {exploration.objective: weighted,\n"
                             "            exploration.objectives.weighted.terms: []}\n");
  const auto r = run_cli("validate " + path);
  EXPECT_EQ(r.exit_code, 65) << r.output;
  EXPECT_NE(r.output.find(path + ":8:36: key 'scenario.exploration.objective': expected terms "
                                 "in objectives.weighted.terms for the objective 'weighted'"),
            std::string::npos)
      << r.output;
}

TEST(ValidateCli, UnknownKeyIsExit65) {
  const std::string path = test::fresh_temp_dir() + "/camera.yaml";
  test::write_file(path,
                   "camera:\n  width: 640\n  height: 480\n  horizontal_fov_deg: 58\n"
                   "  min_range: 0.4\n  max_range: 3.5\n  focal: 3\n");
  const auto r = run_cli("validate " + path);
  EXPECT_EQ(r.exit_code, 65);
  EXPECT_NE(r.output.find(path + ":7:3: unknown key 'camera.focal' (expected one of: K, "
                                 "height, horizontal_fov_deg, max_range, min_range, width)"),
            std::string::npos)
      << r.output;
}

TEST(ValidateCli, UnknownKindOfFile) {
  const std::string path = test::fresh_temp_dir() + "/what.yaml";
  test::write_file(path, "planner: {}\n");
  const auto r = run_cli("validate " + path);
  EXPECT_EQ(r.exit_code, 65);
  EXPECT_NE(r.output.find(path + ":1:1: expected a config file with one of the top-level keys"),
            std::string::npos)
      << r.output;
}

TEST(ValidateCli, MissingFileIsExit66) {
  const auto r = run_cli("validate /nonexistent/config.yaml");
  EXPECT_EQ(r.exit_code, 66);
}

}  // namespace
}  // namespace sfnn

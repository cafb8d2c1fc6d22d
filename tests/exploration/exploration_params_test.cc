// ExplorationParams: one set of rules for the `exploration:` map and for params built in code.

#include "exploration/exploration_params.h"

#include <gtest/gtest.h>

#include <limits>

#include "support/error_matchers.h"
#include "support/name_tables.h"
#include "support/test_support.h"

namespace sfnn::exploration {
namespace {

ExplorationParams read(const std::string& yaml) {
  return read_exploration_params(ConfigNode::parse_string(yaml, "exploration.yaml"));
}

TEST(ExplorationParams, DefaultsAndEveryShippedScenarioPassTheirCheck) {
  EXPECT_EQ(ExplorationParams{}.check(), "");
  for (const char* scenario : {"girder_b", "lab_c", "replica_d"}) {
    const ConfigNode file = ConfigNode::parse_file(
        test::source_path("configs/scenarios/" + std::string(scenario) + ".yaml"));
    const ConfigNode body = MapReader(file).get("scenario");
    const ExplorationParams p = read_exploration_params(MapReader(body).get("exploration"));
    EXPECT_EQ(p.check(), "") << scenario;
  }
}

TEST(ExplorationParams, CheckNamesTheFieldAndWhatWasExpected) {
  ExplorationParams p;
  p.delta_q_deg = 0.05;  // check() allowed anything above 0; the reader, 0.1 on
  EXPECT_EQ(p.check(), "delta_q_deg: expected a number from 0.1 to 90 in degrees, got 0.05");
  p = ExplorationParams{};
  p.safety.cell_margin = 0.6;
  EXPECT_EQ(p.check(),
            "safety.cell_margin: expected a number of metres up to 0.5 (below 0: half a map "
            "cell's diagonal), got 0.6");
  p = ExplorationParams{};
  p.objectives.manhole.d_star = 0.0;  // not checked at all before
  EXPECT_EQ(p.check(), "objectives.manhole.d_star: expected a positive number in metres, got 0");
  p = ExplorationParams{};
  p.gain.ray_stride = 0;
  EXPECT_EQ(p.check(), "gain.ray_stride: expected a number from 1 to 64 in pixels, got 0");
  p = ExplorationParams{};
  p.sampled_nbv.samples = 100001;
  EXPECT_EQ(p.check(),
            "sampled_nbv.samples: expected a number from 1 to 100000 in poses, got 100001");
  p = ExplorationParams{};
  p.objective = "tunel";
  EXPECT_EQ(p.check(),
            "objective: expected one of " + join(objective_choices()) + ", got \"tunel\"");
  p = ExplorationParams{};
  p.objective = "weighted";
  p.objectives.weighted.terms.clear();
  EXPECT_EQ(p.check(),
            "objective: expected terms in objectives.weighted.terms for the objective 'weighted', "
            "got otherwise");
  p.objectives.weighted.terms = {{"weighted", 1.0}};
  EXPECT_EQ(p.check(), "objectives.weighted.terms[0].objective: expected one of " +
                           join(term_objective_choices()) + ", got \"weighted\"");
  p.objectives.weighted.terms = {{"tunnel", 1.0},
                                 {"manhole", std::numeric_limits<double>::infinity()}};
  EXPECT_EQ(p.check(), "objectives.weighted.terms[1].weight: expected a number, got .inf");
}

TEST(ExplorationParams, TheReaderAppliesTheSameRulesWithFileLineAndKey) {
  EXPECT_EQ(test::error_of([] { read("delta_q_deg: 0.05\n"); }),
            "exploration.yaml:1:14: key 'delta_q_deg': expected a number from 0.1 to 90 in "
            "degrees, got 0.05");
  EXPECT_EQ(test::error_of([] { read("gain:\n  ray_stride: 0\n"); }),
            "exploration.yaml:2:15: key 'gain.ray_stride': expected a number from 1 to 64 in "
            "pixels, got 0");
  EXPECT_EQ(test::error_of([] { read("objectives:\n  manhole:\n    d_max: -1\n"); }),
            "exploration.yaml:3:12: key 'objectives.manhole.d_max': expected a positive number in "
            "metres, got -1");
  EXPECT_NE(test::error_of([] { read("safety:\n  margin: 0.1\n"); }).find("margin"),
            std::string::npos);
  // What the reader accepts, check() accepts: the sentinel margin included.
  const ExplorationParams p = read(
      "delta_q_deg: 0.1\nsafety: {cell_margin: -1, self_margin: 0.1, self_collision: false}\n"
      "objectives: {manhole: {theta_ignore_deg: 90, d_max: 3, d_star: 1}}\n"
      "gain: {ray_stride: 64, min_gain_fraction: 1}\nsampled_nbv: {samples: 1}\n");
  EXPECT_EQ(p.check(), "");
  EXPECT_EQ(p.safety.cell_margin, -1.0);
  EXPECT_FALSE(p.safety.self_collision);
  EXPECT_EQ(p.objectives.manhole.d_star, 1.0);
  EXPECT_EQ(p.gain.ray_stride, 64);
  EXPECT_EQ(p.sampled_nbv.samples, 1);
}

// The one field list also writes the map back: what it writes reads back as the same params.
TEST(ExplorationParams, WhatTheWriterWritesReadsBackTheSame) {
  ExplorationParams p;
  p.delta_q_deg = 7.5;
  p.merge_planes = true;
  p.objective = "weighted";
  p.objectives.weighted.terms = {{"manhole", 0.25}};
  p.ties.rule = TieRule::kViewChange;
  p.safety.unknown_cells = UnknownCells::kObservedRegion;
  p.sampled_nbv.samples = 7;
  const std::string yaml = params_yaml("exploration", p);
  EXPECT_NE(yaml.find("plane_set: merged"), std::string::npos) << yaml;
  EXPECT_NE(yaml.find("objective: manhole"), std::string::npos) << yaml;
  const ConfigNode root = ConfigNode::parse_string(yaml, "written.yaml");
  const ExplorationParams back = read_exploration_params(MapReader(root).get("exploration"));
  EXPECT_TRUE(same_params(back, p));
  EXPECT_FALSE(same_params(back, ExplorationParams{}));
  ExplorationParams other_name = p;
  other_name.objectives.weighted.terms[0].objective = "tunnel";  // a name, not a number
  EXPECT_FALSE(same_params(other_name, p));
}

TEST(ExplorationParams, TheWeightedTermsAreReadAsAListOfMaps) {
  const ExplorationParams p = read(
      "objective: weighted\nobjectives:\n  weighted:\n    terms:\n"
      "      - {objective: tunnel, weight: 1.4}\n      - {objective: manhole}\n");
  ASSERT_EQ(p.objectives.weighted.terms.size(), 2u);
  EXPECT_EQ(p.objectives.weighted.terms[0].weight, 1.4);
  EXPECT_EQ(p.objectives.weighted.terms[1].objective, "manhole");
  EXPECT_EQ(p.objectives.weighted.terms[1].weight, 1.0);  // the default weight
  EXPECT_EQ(test::error_of([] { read("objectives: {weighted: {terms: {objective: tunnel}}}\n"); }),
            "exploration.yaml:1:32: key 'objectives.weighted.terms': expected a list of "
            "{objective, weight}, got a map");
  EXPECT_EQ(test::error_of([] { read("objectives: {weighted: {terms: [{weight: 2}]}}\n"); }),
            "exploration.yaml:1:33: missing required key "
            "'objectives.weighted.terms[0].objective' (expected one of " +
                join(term_objective_choices()) + ")");
  EXPECT_NE(
      test::error_of([] { read("objective: weighted\nobjectives: {weighted: {terms: []}}\n"); })
          .find("exploration.yaml:1:12: key 'objective': expected terms in "
                "objectives.weighted.terms for the objective 'weighted'"),
      std::string::npos);
  EXPECT_EQ(test::error_of([] { read("plane_set: all\n"); }),
            "exploration.yaml:1:12: key 'plane_set': expected one of latest, merged, got \"all\"");
}

// The fidelity study's readings are keys of their sections, read and checked like the rest.
TEST(ExplorationParams, TheFidelityReadingsAreKeysOfTheirSections) {
  const ExplorationParams p = read(
      "ties: {rule: view_change, tolerance: 0.05}\nsafety: {unknown_cells: observed_region}\n"
      "objectives: {manhole: {eq7: printed, eq8_10: printed}}\n");
  EXPECT_EQ(p.check(), "");
  EXPECT_EQ(p.ties.rule, TieRule::kViewChange);
  EXPECT_EQ(p.ties.tolerance, 0.05);
  EXPECT_EQ(p.safety.unknown_cells, UnknownCells::kObservedRegion);
  EXPECT_EQ(p.objectives.manhole.eq7, Reading::kPrinted);
  EXPECT_EQ(p.objectives.manhole.eq8_10, Reading::kPrinted);
  const ExplorationParams defaults;  // the paper's readings, as the code had them
  EXPECT_EQ(defaults.ties.rule, TieRule::kFirst);
  EXPECT_EQ(defaults.safety.unknown_cells, UnknownCells::kAll);
  EXPECT_EQ(defaults.objectives.manhole.eq7, Reading::kSentence);
  EXPECT_EQ(test::error_of([] { read("ties: {rule: random}\n"); }),
            "exploration.yaml:1:14: key 'ties.rule': expected one of first, view_change, got "
            "\"random\"");
  EXPECT_EQ(test::error_of([] { read("ties: {tolerance: 2}\n"); }),
            "exploration.yaml:1:19: key 'ties.tolerance': expected a number from 0 to 1 in a "
            "fraction of the best score, got 2");
  ExplorationParams bad;
  bad.ties.tolerance = -1;
  EXPECT_EQ(
      bad.check(),
      "ties.tolerance: expected a number from 0 to 1 in a fraction of the best score, got -1");
  test::expect_two_way_names(tie_rules(), TieRule::kViewChange,
                             [](TieRule r) { return name_of(tie_rules(), r); });
  test::expect_two_way_names(readings(), Reading::kPrinted,
                             [](Reading r) { return name_of(readings(), r); });
  test::expect_two_way_names(unknown_cells_choices(), UnknownCells::kObservedRegion,
                             [](UnknownCells u) { return name_of(unknown_cells_choices(), u); });
}

}  // namespace
}  // namespace sfnn::exploration

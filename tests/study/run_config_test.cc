// Run configs: a map or a variant changes scenario keys by their key paths (read by the
// scenario's own reader), maps carry labels and tables, factors become variants on their maps,
// and every mistake names its place.

#include "study/run_config.h"

#include <gtest/gtest.h>

#include "exploration/strategy.h"
#include "study/records.h"
#include "support/error_matchers.h"
#include "support/name_tables.h"
#include "support/test_support.h"

namespace sfnn::experiment {
namespace {

class RunConfigTest : public ::testing::Test {
 protected:
  RunConfig read(const std::string& body) {
    test::write_file(dir_ + "/c.yaml", "experiment:\n  name: x\n" + body);
    return load_run_config(dir_ + "/c.yaml");
  }
  std::string error(const std::string& body) {
    return test::error_of([&] { read(body); });
  }
  std::string map(const std::string& name, const std::string& rest = "") const {
    return "    - {scenario: " + test::source_path("configs/scenarios/" + name + ".yaml") + rest +
           "}\n";
  }
  std::string dir_ = test::fresh_temp_dir();
};

TEST(RunConfigNames, ReportsBothWays) {
  test::expect_two_way_names(reports(), Report::kCalibration,
                             [](Report r) { return to_string(r); });
}

TEST_F(RunConfigTest, AMapsSetChangesItsScenarioAndALabelNamesIt) {
  const RunConfig c = read("  maps:\n" + map("tunnel_a") +
                           map("tunnel_a",
                               ", label: a_uniform, set: {starts.protocol: uniform, "
                               "exploration.delta_q_deg: 5}") +
                           "  strategies: [sfnn]\n");
  const std::vector<RunMap> maps = run_maps(c);
  ASSERT_EQ(maps.size(), 2u);
  EXPECT_EQ(maps[0].label, "tunnel_a");
  EXPECT_EQ(maps[0].scenario.starts.kind, StartProtocolKind::kNearFeature);
  EXPECT_EQ(maps[1].label, "a_uniform");
  EXPECT_EQ(maps[1].scenario.starts.kind, StartProtocolKind::kUniform);
  EXPECT_EQ(maps[1].scenario.exploration.delta_q_deg, 5.0);
  EXPECT_EQ(maps[1].scenario.name, "tunnel_a");  // the scenario is still the same map
}

// A family map: scenes 0 .. N - 1 of the family, each under the scenario with its scene replaced,
// `starts` on each, numbered over the scenes; labelled by the family's name.
TEST_F(RunConfigTest, AFamilyMapRunsEachOfItsScenesUnderTheScenario) {
  const std::string family = test::source_path("families/girder_b_like.yaml");
  const RunConfig c =
      read("  maps:\n" + map("girder_b_like", ", family: " + family + ", scenes: 3, starts: 2") +
           "  strategies: [sfnn]\n");
  const std::vector<RunMap> maps = run_maps(c);
  ASSERT_EQ(maps.size(), 1u);
  EXPECT_EQ(maps[0].label, "girder_b_like");
  EXPECT_EQ(maps[0].scenes, 3);
  EXPECT_EQ(maps[0].starts_per_scene, 2);
  EXPECT_EQ(maps[0].starts, 6);
  EXPECT_EQ(maps[0].scene_of(5), 2);
  EXPECT_EQ(maps[0].start_in_scene(5), 1);
  const Scenario second = scene_scenario(maps[0].scenario, c.maps[0], 1);
  EXPECT_EQ(second.scene_file, family + "#1");
  EXPECT_EQ(second.name, "girder_b_like_001");
  EXPECT_EQ(second.exploration.objective, "tunnel_then_manhole");  // the rest is the scenario's
  EXPECT_EQ(scene_scenario(maps[0].scenario, MapEntry{}, 1).scene_file,
            maps[0].scenario.scene_file);  // a map of one scene keeps it
  EXPECT_NE(error("  maps:\n" + map("girder_b", ", family: " + family) + "  strategies: [sfnn]\n")
                .find("a family map gives 'scenes: N'"),
            std::string::npos);
  EXPECT_NE(error("  maps:\n" + map("girder_b", ", scenes: 2") + "  strategies: [sfnn]\n")
                .find("key 'experiment.maps[0].scenes': 'scenes' counts a family's scenes: "
                      "give the family file in 'family:'"),
            std::string::npos);
  EXPECT_NE(error("  maps:\n" + map("girder_b", ", family: nowhere.yaml, scenes: 2") +
                  "  strategies: [sfnn]\n")
                .find("key 'experiment.maps[0].family'"),
            std::string::npos);
}

TEST_F(RunConfigTest, MapsOfOneScenarioNeedTheirOwnLabels) {
  EXPECT_NE(error("  maps:\n" + map("tunnel_a") + map("tunnel_a", ", set: {starts.count: 3}") +
                  "  strategies: [sfnn]\n")
                .find("c.yaml: two maps are labelled 'tunnel_a': give each map of one scenario "
                      "its own label:"),
            std::string::npos);
}

TEST_F(RunConfigTest, AVariantRunsWhereItSaysAndNamesOnlyMapsTheRunHas) {
  const RunConfig c = read("  maps:\n" + map("tunnel_a") + map("lab_c") +
                           "  variants:\n    - {name: v, strategy: nn, maps: [lab_c]}\n");
  EXPECT_FALSE(c.variants[0].runs_on("tunnel_a"));
  EXPECT_TRUE(c.variants[0].runs_on("lab_c"));
  EXPECT_NE(error("  maps:\n" + map("tunnel_a") +
                  "  variants:\n    - {name: v, strategy: nn, maps: [girder_b]}\n")
                .find("variant 'v' names map 'girder_b', which the run has not (its maps: "
                      "tunnel_a)"),
            std::string::npos);
}

TEST_F(RunConfigTest, FactorsBecomeVariantsOnTheirMaps) {
  const RunConfig c =
      read("  maps:\n" + map("tunnel_a") + map("lab_c") +
           "  strategies: [sfnn, nn]\n  factors:\n    maps: [tunnel_a]\n    strategies: [sfnn, "
           "nn]\n    list:\n      - name: ties\n        default: the first wins\n        levels:\n"
           "          - {name: view, reading: the view changes, set: {exploration.ties.rule: "
           "view_change}}\n      - name: count\n        default: c_max\n        strategies: "
           "[sfnn]\n        levels:\n          - {name: scans, reading: as taken, "
           "count_no_candidate_as: scans}\n");
  ASSERT_EQ(c.variants.size(), 4u);  // sfnn, nn, and ties' level for each; the count runs nothing
  EXPECT_EQ(c.variants[2].name, "sfnn@ties=view");
  EXPECT_EQ(c.variants[3].name, "nn@ties=view");
  EXPECT_EQ(c.variants[3].factor, "ties");
  EXPECT_EQ(c.variants[3].level, "view");
  EXPECT_TRUE(c.variants[3].runs_on("tunnel_a"));
  EXPECT_FALSE(c.variants[3].runs_on("lab_c"));
  ASSERT_EQ(c.factors.size(), 2u);
  EXPECT_TRUE(c.factors[1].levels[0].count_no_candidate_as_scans);
  EXPECT_EQ(c.factors[1].strategies, std::vector<std::string>{"sfnn"});
  EXPECT_TRUE(c.reports_on(Report::kFactors));  // asked for by having factors
}

TEST_F(RunConfigTest, FactorMistakesNameTheirPlace) {
  const std::string head = "  maps:\n" + map("tunnel_a") + "  strategies: [sfnn]\n  factors:\n";
  EXPECT_NE(error(head + "    maps: [tunnel_a]\n    strategies: [nn]\n    list:\n      - {name: "
                         "f, default: d, levels: [{name: l, reading: r, set: "
                         "{exploration.delta_q_deg: 5}}]}\n")
                .find("factor 'f' needs strategy 'nn' in the run's strategies"),
            std::string::npos);
  EXPECT_NE(error(head + "    maps: [tunnel_a]\n    strategies: [sfnn]\n    list:\n      - {name: "
                         "f, default: d, levels: [{name: l, reading: r}]}\n")
                .find("a level gives either set: (scenario keys) or count_no_candidate_as: scans"),
            std::string::npos);
  EXPECT_NE(error(head + "    maps: [tunnel_b]\n    strategies: [sfnn]\n    list:\n      - {name: "
                         "f, default: d, levels: [{name: l, reading: r, set: "
                         "{exploration.delta_q_deg: 5}}]}\n")
                .find("factors names map 'tunnel_b', which the run has not"),
            std::string::npos);
  // A level's value is read by the scenario's reader, at the level.
  const std::string message =
      error(head +
            "    maps: [tunnel_a]\n    strategies: [sfnn]\n    list:\n      - {name: f, "
            "default: d, levels: [{name: l, reading: r, set: "
            "{exploration.safety.unknown_cells: some}}]}\n");
  EXPECT_NE(message.find("c.yaml:10:102: "), std::string::npos) << message;
  EXPECT_NE(message.find("key 'scenario.exploration.safety.unknown_cells': expected one of all, "
                         "observed_region, got \"some\""),
            std::string::npos)
      << message;
}

TEST_F(RunConfigTest, TablesAndReportsAreChecked) {
  const RunConfig c = read("  maps:\n" + map("tunnel_a", ", table: t") +
                           "  tables: [{name: t, title: The table, note: Why}]\n"
                           "  strategies: [sfnn]\n  reports: [table2, difficulty]\n");
  ASSERT_EQ(c.tables.size(), 1u);
  EXPECT_EQ(c.tables[0].title, "The table");
  EXPECT_TRUE(c.reports_on(Report::kDifficulty));
  EXPECT_FALSE(c.reports_on(Report::kCalibration));
  EXPECT_NE(error("  maps:\n" + map("tunnel_a", ", table: u") +
                  "  tables: [{name: t, title: T}]\n  strategies: [sfnn]\n")
                .find("table 't' has no map: give it in a map's table:"),
            std::string::npos);
  EXPECT_NE(error("  maps:\n" + map("tunnel_a", ", table: u") + "  strategies: [sfnn]\n")
                .find("key 'experiment.maps[0].table': expected the name of one of the run's "
                      "tables:, got \"u\""),
            std::string::npos);
  EXPECT_NE(error("  maps:\n" + map("tunnel_a") + "  strategies: [sfnn]\n  reports: [pictures]\n")
                .find("key 'experiment.reports[0]': expected one of table2, difficulty, factors, "
                      "calibration"),
            std::string::npos);
}

// A strategy from outside the build (SCHEME:PATH:FUNCTION) runs under its file's stem, and the
// function's name when it is not `choose`; a scheme nobody registered is an unknown strategy.
TEST_F(RunConfigTest, AStrategyOfARegisteredSchemeRunsUnderItsFilesStem) {
  exploration::register_strategy_scheme(
      "test_scheme", "test_scheme:FILE:FUNCTION",
      [](const std::string&, const exploration::ExplorationParams& params, const std::string&) {
        return exploration::make_strategy("rand", params);
      });
  const RunConfig c = read("  maps:\n" + map("tunnel_a") +
                           "  strategies: [sfnn, \"test_scheme:policies/frontier.py:choose\", "
                           "\"test_scheme:other.py:pick\"]\n");
  ASSERT_EQ(c.variants.size(), 3u);
  EXPECT_EQ(c.variants[1].name, "frontier");
  EXPECT_EQ(c.variants[1].strategy, "test_scheme:policies/frontier.py:choose");
  EXPECT_EQ(c.variants[2].name, "other.pick");
  EXPECT_NE(error("  maps:\n" + map("tunnel_a") + "  strategies: [\"nobody:p.py:choose\"]\n")
                .find("nobody:p.py:choose"),
            std::string::npos);
  // A stem that is no plain name (trials/<map>/<name>/, and a CSV field) is refused.
  EXPECT_NE(error("  maps:\n" + map("tunnel_a") + "  strategies: [\"test_scheme:a,b.py:choose\"]\n")
                .find("strategy 'test_scheme:a,b.py:choose' would run under the name 'a,b', which "
                      "is not a name of letters"),
            std::string::npos);
}

// More starts than the scenario makes was quietly the scenario's count.
TEST_F(RunConfigTest, AMapAsksForNoMoreStartsThanItsScenarioMakes) {
  EXPECT_EQ(error("  maps:\n" + map("lab_c", ", starts: 50") + "  strategies: [sfnn]\n"),
            dir_ +
                "/c.yaml: map 'lab_c' asks for starts: 50, and its scenario makes 10 (its set: "
                "may give more: {starts.count: 50})");
  const RunConfig more = read("  maps:\n" + map("lab_c", ", starts: 50, set: {starts.count: 50}") +
                              "  strategies: [sfnn]\n");
  EXPECT_EQ(run_maps(more).front().starts, 50);
  const std::string listed =
      ", starts: 3, set: {starts: {protocol: listed, poses: [[0, 0, 0, 0, 0, 0, 0], "
      "[0, 0, 0, 0, 0, 0, 10]]}}";
  EXPECT_EQ(error("  maps:\n" + map("lab_c", listed) + "  strategies: [sfnn]\n"),
            dir_ +
                "/c.yaml: map 'lab_c' asks for starts: 3, and its scenario makes 2 (its listed "
                "protocol makes one start a pose given)");
}

// The paper's table is read by the reports after every trial: a bad one is refused at once.
TEST_F(RunConfigTest, APaperTableIsReadBeforeAnyTrial) {
  test::write_file(dir_ + "/paper.csv", "strategy,map,mean,sd\nsfnn,a,9.8\n");
  EXPECT_EQ(error("  maps:\n" + map("tunnel_a") + "  strategies: [sfnn]\n  paper_table: " + dir_ +
                  "/paper.csv\n"),
            dir_ + "/paper.csv:2: expected strategy,map,mean,sd");
}

// Every name that becomes a folder or file of the run, or an unquoted CSV field, is one plain
// path component: the scenario's (through a map's set: as well), a map's label, a variant's, a
// factor's and its levels'. Refused at its key before any work, so nothing lands outside --out.
TEST_F(RunConfigTest, NamesThatBecomeFoldersArePlainNames) {
  const std::string rule =
      ": expected a name of letters, digits, '_', '-' and '.' (not first), at most 100 "
      "characters, got ";
  const std::string fidelity_factor =
      "  factors:\n    maps: [tunnel_a]\n    strategies: [sfnn]\n    list:\n      - name: F\n"
      "        default: a\n"
      "        levels:\n          - {name: L, reading: r, set: {c_max: 5}}\n";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"  maps:\n" + map("tunnel_a", ", set: {name: \"../../x\"}") + "  strategies: [sfnn]\n",
       "key 'scenario.name'" + rule + "\"../../x\""},
      {"  maps:\n" + map("tunnel_a", ", set: {name: \"a,b\\\"c\"}") + "  strategies: [sfnn]\n",
       "key 'scenario.name'" + rule + "\"a,b\"c\""},
      {"  maps:\n" + map("tunnel_a", ", label: ../lbl") + "  strategies: [sfnn]\n",
       "key 'experiment.maps[0].label'" + rule + "\"../lbl\""},
      {"  maps:\n" + map("tunnel_a") + "  variants:\n    - {name: ../vv, strategy: sfnn}\n",
       "key 'experiment.variants[0].name'" + rule + "\"../vv\""},
      {"  maps:\n" + map("tunnel_a") + "  strategies: [sfnn]\n" +
           std::string(fidelity_factor).replace(fidelity_factor.find("name: F"), 7, "name: F/G"),
       "key 'experiment.factors.list[0].name'" + rule + "\"F/G\""},
      {"  maps:\n" + map("tunnel_a") + "  strategies: [sfnn]\n" +
           std::string(fidelity_factor)
               .replace(fidelity_factor.find("name: L"), 7, "name: \"L,M\""),
       "key 'experiment.factors.list[0].levels[0].name'" + rule + "\"L,M\""},
  };
  for (const auto& [body, message] : cases) {
    const std::string e = error(body);
    EXPECT_NE(e.find(message), std::string::npos) << e;
    EXPECT_EQ(e.rfind(dir_ + "/c.yaml:", 0), 0u) << e;  // at its line in the run config
  }
}

}  // namespace
}  // namespace sfnn::experiment

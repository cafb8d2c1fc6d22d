// The fidelity study's reports from hand-made records: the difficulty curve's rows, the factor
// table's pairing and evidence, and the calibration's rule.

#include "study/fidelity_report.h"

#include <gtest/gtest.h>

#include "core/error.h"
#include "core/files.h"
#include "study/difficulty_report.h"
#include "support/error_matchers.h"
#include "support/test_support.h"

namespace sfnn::experiment {
namespace {

TrialRecord record(const std::string& map, const std::string& variant, int start, int scans,
                   const std::string& end, int steps = 2) {
  TrialRecord r;
  r.map = map;
  r.paper_map = "a";
  r.variant = variant;
  r.strategy = variant.substr(0, variant.find('@'));
  r.start = start;
  r.c_max = 20;
  r.scans = scans;
  r.end = *value_of(exploration::trial_ends(), end);
  r.scans_table2 = end == "found" ? scans : 20;
  r.found = end == "found" ? "tunnel" : "none";
  r.protocol = "near_feature";
  r.steps = steps;
  r.difficulty = start == 0 ? "1" : ">2";
  return r;
}

// The rest of the line of `md` that begins with `head`, or "no such row".
std::string md_row_of(const std::string& md, const std::string& head) {
  const auto at = md.find("\n" + head);
  if (at == std::string::npos) return "no such row";
  const auto from = at + 1 + head.size();
  return md.substr(from, md.find('\n', from) - from);
}

// A config of tunnel_a at k = 1 and 3, labelled, with sfnn and rand, and a factor on k = 1.
RunConfig config_in(const std::string& dir) {
  const std::string a = test::source_path("configs/scenarios/tunnel_a.yaml");
  test::write_file(
      dir + "/c.yaml",
      "experiment:\n  name: f\n  seed: 1\n  maps:\n    - {scenario: " + a +
          ", paper: a, label: a_k1, set: {starts.near_feature.steps: 1}}\n    - {scenario: " + a +
          ", paper: a, label: a_k3, set: {starts.near_feature.steps: 3}}\n  strategies: [sfnn, "
          "rand]\n  baseline: rand\n  paper_table: " +
          test::source_path("results/paper_table2.csv") +
          "\n  factors:\n    maps: [a_k1]\n    strategies: [sfnn]\n    list:\n      - name: dq\n"
          "        default: 10 degrees\n        levels:\n          - {name: five, reading: 5 "
          "degrees, set: {exploration.delta_q_deg: 5}}\n      - name: count\n        default: "
          "c_max\n        levels:\n          - {name: scans, reading: \"the scans | taken\", "
          "count_no_candidate_as: scans}\n");
  return load_run_config(dir + "/c.yaml");
}

TEST(FidelityReport, DifficultyRowsHaveSuccessAndMeanWithIntervals) {
  const RunConfig c = config_in(test::fresh_temp_dir());
  const std::vector<TrialRecord> records = {
      record("a_k1", "sfnn", 0, 2, "found", 1), record("a_k1", "sfnn", 1, 4, "found", 1),
      record("a_k1", "rand", 0, 3, "found", 1), record("a_k1", "rand", 1, 7, "c_max", 1),
      record("a_k1", "sfnn@dq=five", 0, 9, "found", 1)};
  const std::string csv = difficulty_csv(c, records);
  // sfnn on a_k1: both found (an interval of one point), mean 3 between 2 and 4.
  // The starts: one 1 move from a detecting view, one more than tunnel_a's depth of 2.
  EXPECT_NE(csv.find("\na_k1,tunnel_a,a,near_feature,1,sfnn,2,2,1,1,1,3,2,4,3,2,0,1,0,0,1,0\n"),
            std::string::npos)
      << csv;
  // rand: one of two found; scans 3 and 20 (c_max).
  EXPECT_NE(
      csv.find("\na_k1,tunnel_a,a,near_feature,1,rand,2,1,0.5,0,1,11.5,3,20,11.5,2,0,1,0,0,1,0\n"),
      std::string::npos)
      << csv;
  EXPECT_EQ(csv.find("@"), std::string::npos) << csv;  // a factor's variant is not a curve row
}

TEST(FidelityReport, DifficultyTableHasAColumnPerKAndTheStartsUnderEachScene) {
  const std::string dir = test::fresh_temp_dir();
  const RunConfig c = config_in(dir);
  // In the config's order: a_k3 before a_k1 in the records, sfnn alone at k = 3.
  const std::vector<TrialRecord> records = {
      record("a_k3", "sfnn", 0, 5, "found", 3),        record("a_k3", "sfnn", 1, 20, "c_max", 3),
      record("a_k1", "sfnn", 0, 2, "found", 1),        record("a_k1", "sfnn", 1, 4, "found", 1),
      record("a_k1", "rand", 0, 3, "found", 1),        record("a_k1", "rand", 1, 7, "c_max", 1),
      record("a_k1", "sfnn@dq=five", 0, 9, "found", 1)};
  const std::string md = difficulty_md(c, records);
  EXPECT_NE(md.find("Made by `sfnn-bench run " + dir + "/c.yaml`"), std::string::npos) << md;
  // Columns by k; the paper's letter names the scene; a strategy not run at a k is '-'.
  EXPECT_NE(
      md.find("\n| map, strategy | k = 1 | k = 3 |\n|---|---|---|\n"
              "| a: sfnn | 3.0 [2.0, 4.0], 2/2 | 12.5 [5.0, 20.0], 1/2 |\n"
              "| a: rand | 11.5 [3.0, 20.0], 1/2 | - |\n"
              "| a: starts 1 / 2 / >2 moves from a detecting view | 1 / 0 / 1 | 1 / 0 / 1 |\n"),
      std::string::npos)
      << md;
  EXPECT_EQ(md.find("@"), std::string::npos) << md;  // a factor's variant is not a curve row
}

TEST(FidelityReport, DifficultyCountsStartsThatShowTheFeatureAndRefusesAnUnknownDepth) {
  const RunConfig c = config_in(test::fresh_temp_dir());
  std::vector<TrialRecord> records = {record("a_k1", "sfnn", 0, 2, "found", 1),
                                      record("a_k1", "sfnn", 1, 4, "found", 1),
                                      record("a_k1", "sfnn", 2, 1, "found", 1)};
  records[1].difficulty = "2";
  records[2].difficulty = "0";  // a listed start may show the feature itself
  const std::string md = difficulty_md(c, records);
  EXPECT_NE(md.find("| a: starts 0 / 1 / 2 / >2 moves from a detecting view | 1 / 1 / 1 / 0 |"),
            std::string::npos)
      << md;
  EXPECT_NE(difficulty_csv(c, records).find(",2,1,1,1,0,0,0\n"), std::string::npos);
  records[2].difficulty = "4";
  EXPECT_THROW(difficulty_csv(c, records), DataError);
  EXPECT_NE(test::error_of([&] {
              difficulty_md(c, records);
            }).find("trial a_k1/sfnn/2: difficulty '4' is not 0 to 3 moves"),
            std::string::npos);
  // From an edited record: no number, or a number with more after it.
  for (const std::string bad : {"x2", "2x", "-1"}) {
    records[2].difficulty = bad;
    EXPECT_NE(test::error_of([&] {
                difficulty_csv(c, records);
              }).find("difficulty '" + bad + "' is not 0 to 3 moves"),
              std::string::npos)
        << bad;
  }
}

TEST(FidelityReport, DifficultyNamesEachCountWhereTheMapsOfASceneSearchedToOtherDepths) {
  const std::string dir = test::fresh_temp_dir();
  const std::string a = test::source_path("configs/scenarios/tunnel_a.yaml");
  test::write_file(dir + "/c.yaml",
                   "experiment:\n  name: f\n  seed: 1\n  maps:\n    - {scenario: " + a +
                       ", paper: a, label: a_k1, set: {starts.near_feature."
                       "steps: 1}}\n    - {scenario: " +
                       a +
                       ", paper: a, label: a_k3, set: {starts.near_feature."
                       "steps: 3, starts.difficulty_depth: 1}}\n"
                       "  strategies: [sfnn]\n  baseline: sfnn\n");
  const RunConfig c = load_run_config(dir + "/c.yaml");
  std::vector<TrialRecord> records = {record("a_k1", "sfnn", 0, 2, "found", 1),
                                      record("a_k3", "sfnn", 0, 2, "found", 3),
                                      record("a_k3", "sfnn", 1, 2, "found", 3)};
  records[2].difficulty = ">1";
  // a_k1 searched to 2 moves: "1" is 1 move. a_k3 to 1: one start 1 move away, one beyond.
  EXPECT_EQ(md_row_of(difficulty_md(c, records), "| a: starts moves from a detecting view |"),
            " 1: 1, >2: 0 | 1: 1, >1: 1 |");
}

TEST(FidelityReport, EvidenceCountsEndsRejectionsAndRolls) {
  const std::string steps =
      "scan,q1_deg,q2_deg,q3_deg,q4_deg,q5_deg,q6_deg,q7_deg,backtracked,candidates_unknown,"
      "candidates_obstacle,candidates_swept_motion,manhole_centre_known\n"
      "0,0,0,0,0,0,0,0,,,,,0\n"
      "1,0,0,0,0,0,0,10,0,4,1,0,1\n"     // joint 7 alone
      "2,10,0,0,0,0,0,10,2,2,0,1,0\n"    // joint 1, after backtracking 2 poses, with p_mc known
      "3,10,0,0,0,0,10,20,0,0,0,0,0\n";  // two joints
  TrialEvidence e;
  TrialRecord touched = record("a", "sfnn", 0, 4, "found");
  touched.collisions = 2;
  add_trial_evidence(e, steps, touched);
  add_trial_evidence(e,
                     "scan,q1_deg,backtracked,candidates_unknown,candidates_obstacle,"
                     "candidates_swept_motion,manhole_centre_known\n0,0,,,,,0\n",
                     record("a", "sfnn", 1, 1, "found"));
  EXPECT_EQ(e.trials, 2);
  EXPECT_EQ(e.found, 2);
  EXPECT_EQ(e.found_at_start, 1);
  EXPECT_EQ(e.collisions, 2);
  EXPECT_EQ(e.choices, 3);
  EXPECT_EQ(e.unknown, 6.0);
  EXPECT_EQ(e.obstacle, 1.0);
  EXPECT_EQ(e.swept, 1.0);
  EXPECT_EQ(e.roll_only, 1);
  EXPECT_EQ(e.backtracks, 2);
  EXPECT_EQ(e.manhole_case, 1);
}

TEST(FidelityReport, FactorsArePairedOnTheirStartsAndRanked) {
  const std::string dir = test::fresh_temp_dir();
  const RunConfig c = config_in(dir);
  const std::vector<TrialRecord> records = {
      record("a_k1", "sfnn", 0, 2, "found", 1), record("a_k1", "sfnn", 1, 6, "no_candidate", 1),
      record("a_k1", "sfnn@dq=five", 0, 5, "found", 1),
      record("a_k1", "sfnn@dq=five", 1, 6, "no_candidate", 1)};
  const std::string steps =
      "scan,q1_deg,backtracked,candidates_unknown,candidates_obstacle,candidates_swept_motion,"
      "manhole_centre_known\n0,0,,,,,0\n1,10,0,3,0,0,0\n";
  for (const TrialRecord& r : records) {
    const std::string folder = trial_dir(dir, r.map, r.variant, r.start);
    ensure_directory(folder);
    test::write_file(folder + "/steps.csv", steps);
  }
  const std::string md = factors_md(c, records, dir);
  // dq: start 0 needs 5 instead of 2; start 1 ends with no candidate either way (20, as c_max).
  EXPECT_NE(md.find("| five | 5 degrees | sfnn | a_k1 | 11.0 (1/2) | 12.5 (1/2) | p = 1 (n = 1), "
                    "+1.5 | 1/2 | ends found/c_max/none 1/0/1; "),
            std::string::npos)
      << md;
  // Counting the early end as its 6 scans instead of 20: from the default's own trials.
  // A '|' of a reading is escaped, so that it stays in its cell.
  EXPECT_NE(md.find("| scans | the scans \\| taken | sfnn | a_k1 | 11.0 (1/2) | 4.0 (1/2) | p = 1 "
                    "(n = 1), -7.0 | 1/2 |"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("| 1 | count | -7.0 | scans, sfnn on a_k1 |\n| 2 | dq | +1.5 | five, sfnn on "
                    "a_k1 |"),
            std::string::npos)
      << md;
}

TEST(FidelityReport, CalibrationTakesTheSmallestKWhoseMonotoneFitReachesThePaper) {
  const RunConfig c = config_in(test::fresh_temp_dir());
  // rand on a: k = 1 needs 11 on average (above the paper's 9.8 by noise), k = 3 needs 9:
  // the monotone fit pools them to 10 and 10, so k = 1 is the smallest at or above 9.8.
  std::vector<TrialRecord> records = {
      record("a_k1", "rand", 0, 2, "found", 1), record("a_k1", "rand", 1, 20, "c_max", 1),
      record("a_k3", "rand", 0, 6, "found", 3), record("a_k3", "rand", 1, 12, "found", 3)};
  std::string md = calibration_md(c, records);
  EXPECT_NE(md.find("| a_k1 | 1 | 2 | 11.0 (12.7) |"), std::string::npos) << md;
  EXPECT_NE(md.find("| 1/2 | 10.00 |\n| a_k3 | 3 | 2 | 9.0 (4.2) |"), std::string::npos) << md;
  EXPECT_NE(md.find("**k = 1** on map a."), std::string::npos) << md;
  // Below the paper at every k: a larger k is needed.
  records[1] = record("a_k1", "rand", 1, 3, "found", 1);
  md = calibration_md(c, records);
  EXPECT_NE(md.find("No k here reaches the paper's mean: a larger k is needed."), std::string::npos)
      << md;
}

}  // namespace
}  // namespace sfnn::experiment

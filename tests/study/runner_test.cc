// The batch runner: byte-identical trials.csv for any thread count and shard split, resume, the
// folder rules, and the tables' arithmetic.

#include "study/runner.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "simulation/trial_run.h"
#include "support/error_matchers.h"
#include "support/name_tables.h"
#include "support/test_support.h"

namespace sfnn::experiment {
namespace {

namespace fs = std::filesystem;

// Two starts of map c, two strategies: four short trials.
std::string small_config(const std::string& dir) {
  const std::string path = dir + "/small.yaml";
  test::write_file(path, "experiment:\n  name: small\n  seed: 3\n  maps:\n    - {scenario: " +
                             test::source_path("configs/scenarios/lab_c.yaml") +
                             ", paper: c, starts: 2}\n  strategies: [sfnn, rand]\n  paper_table: " +
                             test::source_path("results/paper_table2.csv") + "\n");
  return path;
}

RunOptions options(const std::string& out, int threads) {
  RunOptions o;
  o.out_dir = out;
  o.threads = threads;
  o.quiet = true;
  return o;
}

TEST(TrialRun, SnapshotChoicesBothWays) {
  test::expect_two_way_names(snapshot_choices(), Snapshots::kAll,
                             [](Snapshots s) { return to_string(s); });
}

TEST(Runner, TrialsAreTheSameBytesForAnyThreadCountAndShardSplit) {
  const std::string dir = test::fresh_temp_dir();
  const RunConfig config = load_run_config(small_config(dir));
  run_experiment(config, options(dir + "/one", 1));
  run_experiment(config, options(dir + "/two", 2));
  RunOptions first = options(dir + "/shard0", 2), second = options(dir + "/shard1", 1);
  first.shards = second.shards = 2;
  second.shard = 1;
  run_experiment(config, first);
  run_experiment(config, second);
  merge_runs({dir + "/shard0", dir + "/shard1"}, dir + "/merged");
  const std::string trials = test::read_file(dir + "/one/trials.csv");
  EXPECT_EQ(std::count(trials.begin(), trials.end(), '\n'), 5);  // header and 4 trials
  // timing.csv: the steps' stages, then a row per start with its draw's and search's times in
  // their own columns, every row as wide as the header.
  const std::vector<std::string> timing = split(test::read_file(dir + "/one/timing.csv"), '\n');
  ASSERT_GT(timing.size(), 3u);
  EXPECT_EQ(timing[0],
            "map,strategy,start,scan,choose_ms,move_ms,scan_ms,perception_ms,detection_ms,"
            "mapping_ms,start_draw_ms,difficulty_ms");
  int start_rows = 0;
  for (std::size_t i = 1; i < timing.size(); ++i) {
    if (timing[i].empty()) continue;
    const std::vector<std::string> c = split(timing[i], ',');
    ASSERT_EQ(c.size(), 12u) << timing[i];
    if (!c[1].empty()) continue;
    ++start_rows;
    EXPECT_EQ(c[9], "") << timing[i];  // no mapping time
    EXPECT_GT(std::stod(c[10]), 0.0);  // the draw took some
  }
  EXPECT_EQ(start_rows, 2);
  // Each trial records its start's protocol, k, the detecting pose it walked from and its
  // difficulty (lab_c's protocol: near_feature, k = 2, searched to 2 moves).
  for (const TrialRecord& r : read_trials_csv(dir + "/one")) {
    EXPECT_EQ(r.protocol, "near_feature");
    EXPECT_EQ(r.steps, 2);
    EXPECT_EQ(r.source_deg.size(), 7u);
    EXPECT_TRUE(r.difficulty == "1" || r.difficulty == "2") << r.difficulty;
  }
  for (const char* run : {"two", "merged"}) {
    for (const char* file : {"trials.csv", "steps.csv", "summary.csv", "table2.md"}) {
      EXPECT_EQ(test::read_file(dir + "/one/" + file),
                test::read_file(dir + "/" + std::string(run) + "/" + file))
          << run << " " << file;
    }
  }
  // Each shard holds half.
  const std::string half = test::read_file(dir + "/shard1/trials.csv");
  EXPECT_EQ(std::count(half.begin(), half.end(), '\n'), 3);
  EXPECT_TRUE(fs::exists(dir + "/one/run.yaml"));
  EXPECT_TRUE(fs::exists(dir + "/one/starts/lab_c.csv"));
}

TEST(Runner, RunYamlRecordsTheLibrariesAndTheInputsAsRead) {
  const std::string dir = test::fresh_temp_dir();
  const std::string config_path = small_config(dir);
  run_experiment(load_run_config(config_path), options(dir + "/run", 1));
  const std::string run = test::read_file(dir + "/run/run.yaml");
  for (const char* library :
       {"embree", "bullet", "pcl", "opencv", "urdfdom", "yaml-cpp", "eigen", "assimp", "osmesa"}) {
    // Each is "name: <major>.<minor>...", never empty or unknown.
    const std::size_t at = run.find(std::string("\n    ") + library + ": ");
    ASSERT_NE(at, std::string::npos) << library;
    const char first_digit = run[at + 5 + std::string(library).size() + 2];
    EXPECT_TRUE(first_digit >= '0' && first_digit <= '9') << library << " in\n" << run;
  }
  // The config and the scenario it names are in run.yaml word for word (indented as a block).
  EXPECT_NE(run.find("config_as_run: |"), std::string::npos);
  EXPECT_NE(run.find("    name: small\n"), std::string::npos) << run;
  EXPECT_NE(run.find(test::source_path("configs/scenarios/lab_c.yaml") + ": |"), std::string::npos);
}

TEST(Runner, AResumedRunRedoesNothingFinishedAndGivesTheSameFiles) {
  const std::string dir = test::fresh_temp_dir();
  const RunConfig config = load_run_config(small_config(dir));
  run_experiment(config, options(dir + "/whole", 2));
  // A run that stopped after some trials: copy the finished run, drop two trials and run.yaml.
  fs::copy(dir + "/whole", dir + "/part", fs::copy_options::recursive);
  fs::remove(dir + "/part/run.yaml");
  fs::remove(dir + "/part/trials.csv");
  fs::remove_all(dir + "/part/trials/lab_c/rand");
  const auto kept = fs::last_write_time(dir + "/part/trials/lab_c/sfnn/start_0/record.csv");
  RunOptions resume = options(dir + "/part", 2);
  resume.resume = true;
  run_experiment(config, resume);
  EXPECT_EQ(fs::last_write_time(dir + "/part/trials/lab_c/sfnn/start_0/record.csv"), kept);
  EXPECT_EQ(test::read_file(dir + "/whole/trials.csv"), test::read_file(dir + "/part/trials.csv"));
  EXPECT_NE(test::read_file(dir + "/part/run.yaml").find("trials_run_now: 2"), std::string::npos);
  // A record copied into another trial's folder would send the tables to that trial's files.
  const std::string record = dir + "/part/trials/lab_c/sfnn/start_0/record.csv";
  fs::copy_file(dir + "/part/trials/lab_c/rand/start_1/record.csv", record,
                fs::copy_options::overwrite_existing);
  EXPECT_EQ(test::error_of([&] { read_trial_records(config, dir + "/part"); }),
            record +
                ":2: the record of map 'lab_c', strategy 'rand', start 1, in the folder of map "
                "'lab_c', strategy 'sfnn', start 0");
}

// A scene-level mistake (a base the scene has not, given in a map's set:) is found before the
// folder is claimed: no half-made run is left to refuse the corrected config.
TEST(Runner, AMistakeInAScenesSetUpLeavesNoFolder) {
  const std::string dir = test::fresh_temp_dir();
  std::string text = test::read_file(small_config(dir));
  text.replace(text.find("starts: 2}"), 10, "starts: 2, set: {base: nowhere}}");
  test::write_file(dir + "/nowhere.yaml", text);
  const RunConfig config = load_run_config(dir + "/nowhere.yaml");
  EXPECT_NE(test::error_of([&] {
              run_experiment(config, options(dir + "/run", 1));
            }).find("has no base 'nowhere'"),
            std::string::npos);
  EXPECT_FALSE(fs::exists(dir + "/run"));
}

TEST(Runner, AFolderHoldsOneRun) {
  const std::string dir = test::fresh_temp_dir();
  const RunConfig config = load_run_config(small_config(dir));
  run_experiment(config, options(dir + "/run", 2));
  EXPECT_EQ(test::error_of([&] { run_experiment(config, options(dir + "/run", 2)); }),
            dir + "/run already holds this run; --resume finishes it, or give another --out");
  test::write_file(dir + "/other.yaml", test::read_file(dir + "/small.yaml") + "# changed\n");
  const RunConfig other = load_run_config(dir + "/other.yaml");
  RunOptions resume = options(dir + "/run", 2);
  resume.resume = true;
  EXPECT_EQ(
      test::error_of([&] { run_experiment(other, resume); }),
      dir + "/run holds a run of another config (its config.yaml differs); give another --out");
  EXPECT_EQ(test::error_of([&] { merge_runs({dir + "/run"}, dir + "/run"); }), "");
}

TrialRecord record(const std::string& variant, int start, int scans_table2,
                   const std::string& end) {
  TrialRecord r;
  r.map = "tunnel_a";
  r.paper_map = "a";
  r.variant = r.strategy = variant;
  r.start = start;
  r.c_max = 20;
  r.scans = end == "found" ? scans_table2 : 5;
  r.scans_table2 = scans_table2;
  r.end = *value_of(exploration::trial_ends(), end);
  r.found = end == "found" ? "tunnel" : "none";
  r.q_start_deg = {1, 2, 3};
  return r;
}

TEST(Runner, TablesFromKnownRecords) {
  RunConfig config;
  config.name = "known";
  for (const char* name : {"sfnn", "rand", "sfnn_dq5"}) {
    Variant v;
    v.name = name;
    v.strategy = v.name == "rand" ? "rand" : "sfnn";
    config.variants.push_back(v);
  }
  config.baseline = "sfnn";
  config.paper_table = test::source_path("results/paper_table2.csv");
  // sfnn needs 2, 4, 6; rand 20 (c_max), 20 (no candidate, recorded as c_max), 7.
  const std::vector<TrialRecord> records = {
      record("sfnn", 0, 2, "found"),         record("rand", 0, 20, "c_max"),
      record("sfnn_dq5", 0, 3, "found"),     record("sfnn", 1, 4, "found"),
      record("rand", 1, 20, "no_candidate"), record("sfnn_dq5", 1, 3, "found"),
      record("sfnn", 2, 6, "found"),         record("rand", 2, 7, "found"),
      record("sfnn_dq5", 2, 3, "found")};
  const std::string summary = summary_csv(config, records);
  // Then one scene, the intervals of the mean and of the success rate (all found: [1, 1]), and
  // no scene share (one scene).
  EXPECT_NE(summary.find("tunnel_a,a,sfnn,3,4,2,4,3,5,2,3,1,0,0,0,0,1,"), std::string::npos)
      << summary;
  EXPECT_NE(summary.find(",1,1,\n"), std::string::npos) << summary;
  EXPECT_NE(summary.find("tunnel_a,a,rand,3,15.6667,7.50555,20,13.5,20,6.5,1,0.333333,1,1,0,0,1,"),
            std::string::npos)
      << summary;
  const std::string md = table2_md(config, records);
  EXPECT_NE(md.find("| sfnn | 4.0 (2.0), found 3/3 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| sfnn (paper) | 7.1 (7.1) |"), std::string::npos) << md;
  EXPECT_NE(md.find("| rand (paper) | 9.8 (7.1) |"), std::string::npos) << md;
  // A variant the paper did not run has no paper row.
  EXPECT_NE(md.find("| sfnn_dq5 | 3.0 (0.0), found 3/3 |\n\nPaired"), std::string::npos) << md;
  EXPECT_EQ(md.find("sfnn_dq5 (paper)"), std::string::npos) << md;
  // Differences sfnn - rand: -18, -16, -1: all negative, the most extreme of 8: p = 2/8.
  EXPECT_NE(md.find("| rand | p = 0.25 (n = 3), -11.7 |"), std::string::npos) << md;
  // One Table II of one scene per map has no pooled table.
  EXPECT_EQ(md.find("Pooled over the scenes"), std::string::npos) << md;
  // A record survives its CSV row; a row written before maps had scenes (no `scene` column) is
  // scene 0.
  TrialRecord on_scene = records[3];
  on_scene.scene = 4;
  const TrialRecord back = TrialRecord::from_csv_row(on_scene.csv_row(), "test");
  EXPECT_EQ(back.csv_row(), on_scene.csv_row());
  EXPECT_EQ(back.scene, 4);
  std::string old_row = records[3].csv_row();
  old_row.erase(old_row.find(",0,"), 2);
  EXPECT_EQ(TrialRecord::from_csv_row(old_row, "old").csv_row(), records[3].csv_row());
  EXPECT_NE(test::error_of([] { TrialRecord::from_csv_row("a,b", "x.csv:2"); }).find("x.csv:2"),
            std::string::npos);
  std::string row = records[1].csv_row();
  row.replace(row.find(",c_max,"), 7, ",gave_up,");
  EXPECT_EQ(test::error_of([&] { TrialRecord::from_csv_row(row, "x.csv:3"); }),
            "x.csv:3: column 'end': expected one of found, c_max, no_candidate, strategy_failed, "
            "got \"gave_up\"");
  // A number is the whole field: "2x" was read as 2 scans.
  std::vector<std::string> fields = split(records[1].csv_row(), ',');
  const std::string scans = fields[8] += "x";
  row.clear();
  for (const std::string& f : fields) row += (row.empty() ? "" : ",") + f;
  EXPECT_EQ(test::error_of([&] { TrialRecord::from_csv_row(row, "x.csv:4"); }),
            "x.csv:4: column 'scans': expected an integer, got \"" + scans + "\"");
}

// A family map's records pooled over its scenes: summary.csv counts the scenes and gives the
// between-scene share ({2, 4} and {10, 12}: MSB 64, MSW 2, n0 2, so 31 / 33), and table2.md adds
// the pooled table with the two-level intervals.
TEST(Runner, AFamilyMapIsPooledOverItsScenes) {
  RunConfig config;
  config.name = "family";
  Variant sfnn;
  sfnn.name = sfnn.strategy = "sfnn";
  config.variants = {sfnn};
  std::vector<TrialRecord> records;
  const int scans[] = {2, 4, 10, 12};
  for (int start = 0; start < 4; ++start) {
    TrialRecord r = record("sfnn", start, scans[start], "found");
    r.map = "fam";
    r.scene = start / 2;
    records.push_back(r);
  }
  const std::string summary = summary_csv(config, records);
  EXPECT_NE(summary.find("fam,a,sfnn,4,7,"), std::string::npos) << summary;
  EXPECT_NE(summary.find(",2,"), std::string::npos) << summary;
  EXPECT_NE(summary.find(",1,1,0.939394\n"), std::string::npos) << summary;
  const std::string md = table2_md(config, records);
  EXPECT_NE(md.find("| strategy | a: fam (2 scenes) |"), std::string::npos) << md;
  EXPECT_NE(md.find("Pooled over the scenes"), std::string::npos) << md;
  EXPECT_NE(md.find("| sfnn | 7.0 ["), std::string::npos) << md;
  EXPECT_NE(md.find("], success 1.00 [1.00, 1.00], scene share 0.94 |"), std::string::npos) << md;
}

// A run over a family: its starts are numbered over the scenes, each scene's own (so scene 1's
// first start and its trial are the same with one start a scene or two), and trials.csv says
// which scene each trial ran on.
TEST(Runner, AFamilyMapRunsEachSceneFromItsOwnStarts) {
  const std::string dir = test::fresh_temp_dir();
  const auto config = [&](int starts) {
    const std::string path = dir + "/family" + std::to_string(starts) + ".yaml";
    test::write_file(
        path, "experiment:\n  name: family\n  seed: 2\n  maps:\n    - {family: " +
                  test::source_path("families/tunnel_a_like.yaml") +
                  ", scenes: 2, starts: " + std::to_string(starts) +
                  ", scenario: " + test::source_path("configs/scenarios/tunnel_a_like.yaml") +
                  ", set: {c_max: 3, starts.difficulty_depth: 0}}\n  strategies: [rand]\n");
    return load_run_config(path);
  };
  run_experiment(config(1), options(dir + "/one", 2));
  run_experiment(config(2), options(dir + "/two", 2));
  const std::vector<TrialRecord> one = read_trials_csv(dir + "/one");
  const std::vector<TrialRecord> two = read_trials_csv(dir + "/two");
  ASSERT_EQ(one.size(), 2u);
  ASSERT_EQ(two.size(), 4u);
  EXPECT_EQ(one[0].map, "tunnel_a_like");
  EXPECT_EQ(one[1].scene, 1);
  EXPECT_EQ(one[1].start, 1);
  EXPECT_EQ(two[2].scene, 1);
  EXPECT_EQ(two[2].start, 2);
  EXPECT_EQ(two[1].scene, 0);
  TrialRecord same = one[1];
  same.start = 2;
  EXPECT_EQ(same.csv_row(), two[2].csv_row());  // scene 1's first start, the same trial
  EXPECT_EQ(test::read_file(trial_dir(dir + "/one", "tunnel_a_like", "rand", 1) + "/steps.csv"),
            test::read_file(trial_dir(dir + "/two", "tunnel_a_like", "rand", 2) + "/steps.csv"));
  EXPECT_NE(one[0].q_start_deg, one[1].q_start_deg);
  EXPECT_NE(test::read_file(dir + "/two/summary.csv").find("tunnel_a_like,,rand,4,"),
            std::string::npos);
}

TEST(Runner, ConfigsAreReadStrictly) {
  const std::string dir = test::fresh_temp_dir();
  const auto error = [&](const std::string& body) {
    test::write_file(dir + "/c.yaml", "experiment:\n  name: x\n" + body);
    return test::error_of([&] { load_run_config(dir + "/c.yaml"); });
  };
  const std::string maps =
      "  maps:\n    - {scenario: " + test::source_path("configs/scenarios/lab_c.yaml") + "}\n";
  EXPECT_EQ(error(maps + "  strategies: [sfnn]\n"), "");
  EXPECT_NE(error(maps + "  strategies: [best]\n").find("key 'experiment.strategies[0]'"),
            std::string::npos);
  EXPECT_NE(error(maps + "  strategies: [sfnn, sfnn]\n").find("listed twice"), std::string::npos);
  EXPECT_NE(error(maps).find("expected 'strategies' or 'variants'"), std::string::npos);
  // A variant's keys are the scenario's, read by its reader where the variant gives them.
  EXPECT_NE(
      error(maps + "  variants: [{name: v, strategy: sfnn, set: {exploration.delta_q_deg: 0}}]\n")
          .find("c.yaml:5:71: key 'scenario.exploration.delta_q_deg': expected a number from "
                "0.1 to 90 in degrees, got 0"),
      std::string::npos)
      << error(maps +
               "  variants: [{name: v, strategy: sfnn, set: {exploration.delta_q_deg: 0}}]\n");
  EXPECT_NE(error(maps + "  variants: [{name: v, strategy: sfnn, set: {starts.count: 3}}]\n")
                .find("a variant runs from its map's starts: give 'starts.count' in the map's set: "
                      "instead"),
            std::string::npos);
  EXPECT_NE(
      error(maps + "  strategies: [sfnn]\n  baseline: nn\n").find("key 'experiment.baseline'"),
      std::string::npos);
  EXPECT_NE(error("  strategies: [sfnn]\n").find("experiment.maps"), std::string::npos);
  // A weighted variant's terms are read as the exploration map's are: no weighted term.
  const std::string message =
      error(maps +
            "  variants: [{name: w, strategy: sfnn, set: {exploration.objectives.weighted.terms: "
            "[{objective: weighted, weight: 1}]}}]\n");
  EXPECT_NE(message.find("key 'scenario.exploration.objectives.weighted.terms[0].objective': "
                         "expected one of "),
            std::string::npos)
      << message;
  EXPECT_EQ(message.find("weighted,"), std::string::npos) << message;
}

}  // namespace
}  // namespace sfnn::experiment

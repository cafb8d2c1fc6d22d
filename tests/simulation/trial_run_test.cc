// Whole trials in the simulator (simulation/trial_run): every strategy ends on every scene, keeps
// to the limits and the visited database, never touches the steel, and gives the same bytes for
// the same seed and any thread count; and the trial's files (simulation/trial_files) from a trial
// built by hand.

#include "simulation/trial_run.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <set>
#include <tuple>

#include "core/format.h"
#include "exploration/strategy.h"
#include "exploration/visited.h"
#include "robot/kinematics.h"
#include "shipped_scenario.h"
#include "simulation/scenario.h"
#include "simulation/start_protocol.h"
#include "simulation/trial_files.h"
#include "support/name_tables.h"
#include "support/test_support.h"

namespace sfnn::experiment {
namespace {

using test_scenarios::shipped;

TEST(Trial, EndNamesBothWays) {
  test::expect_two_way_names(exploration::trial_ends(), exploration::TrialEnd::kStrategyFailed,
                             [](exploration::TrialEnd e) { return exploration::to_string(e); });
}

TEST(Trial, EveryStrategyEndsOnEveryScene) {
  for (const char* scene : {"tunnel_a", "girder_b", "lab_c", "replica_d"}) {
    const LoadedScenario l = shipped(scene, 4);
    const robot::JointVector start = start_pose(l, 0).q;
    for (const auto& info : exploration::strategies()) {
      TrialRunOptions options;
      options.threads = 2;
      const TrialRun run = run_trial(l, info.name, 0, start, 1, options);
      const std::string where = std::string(scene) + " " + info.name;
      ASSERT_GE(run.result.scans, 1) << where;
      EXPECT_LE(run.result.scans, 4) << where;
      EXPECT_EQ(static_cast<int>(run.result.steps.size()), run.result.scans) << where;
      EXPECT_EQ(run.result.end == exploration::TrialEnd::kFound, !run.result.found.empty())
          << where;
      if (run.result.end == exploration::TrialEnd::kMaxScans) {
        EXPECT_EQ(run.result.scans, 4) << where;
      }
      // Every pose taken is within the limits and new (rounded to whole degrees).
      std::set<exploration::VisitedSet::Key> seen;
      for (const exploration::StepRecord& s : run.result.steps) {
        EXPECT_TRUE(l.model.within_limits(s.q)) << where;
        EXPECT_TRUE(seen.insert(exploration::VisitedSet::key_of(s.q)).second) << where;
        if (s.scan > 0) {
          EXPECT_EQ(s.verdicts[static_cast<std::size_t>(exploration::Verdict::kChosen)], 1);
        }
      }
      // The ground truth agrees the robot never touched the steel or itself.
      EXPECT_FALSE(run.start_audit.in_contact()) << where;
      EXPECT_EQ(run.collisions(), 0) << where;
      EXPECT_EQ(static_cast<int>(run.truths.size()), run.result.scans) << where;
    }
  }
}

TEST(Trial, TheSameSeedGivesTheSameBytesForAnyThreadCount) {
  const LoadedScenario l = shipped("replica_d", 5);  // noise and encoder error: every stream used
  const robot::JointVector start = start_pose(l, 1).q;
  for (const char* strategy : {"sfnn", "rand"}) {
    TrialRunOptions one, two;
    one.threads = 1;
    two.threads = 2;
    const TrialRun a = run_trial(l, strategy, 1, start, 3, one);
    const TrialRun b = run_trial(l, strategy, 1, start, 3, two);
    EXPECT_EQ(steps_csv(a), steps_csv(b)) << strategy;
    EXPECT_EQ(candidates_csv(a), candidates_csv(b)) << strategy;
    EXPECT_EQ(trial_yaml(a, l), trial_yaml(b, l)) << strategy;
    EXPECT_GT(a.result.scans, 1) << strategy;
  }
  // Another seed: another noise and encoder stream, so (almost surely) other bytes.
  TrialRunOptions options;
  EXPECT_NE(steps_csv(run_trial(l, "rand", 1, start, 3, options)),
            steps_csv(run_trial(l, "rand", 1, start, 4, options)));
}

// The trials of one start share its start scan: the first renders, perceives and maps it, the
// others take its products (the map with the prior, so they skip making it), and every trial's
// files are the bytes of the trial alone. A trial
// from another start finds other bytes and takes nothing.
TEST(Trial, TrialsOfOneStartShareItsStartScanAndWriteTheSameFiles) {
  const LoadedScenario l = shipped("lab_c", 6);  // noise: scan 0's is keyed by the start alone
  const robot::JointVector start = start_pose(l, 0).q;
  StartShare share;
  TrialRunOptions alone, shared;
  alone.threads = shared.threads = 1;
  shared.start_share = &share;
  for (const char* strategy : {"sfnn", "rand", "nn"}) {
    const TrialRun a = run_trial(l, strategy, 0, start, 3, alone);
    const TrialRun b = run_trial(l, strategy, 0, start, 3, shared);
    EXPECT_EQ(steps_csv(a), steps_csv(b)) << strategy;
    EXPECT_EQ(candidates_csv(a), candidates_csv(b)) << strategy;
    EXPECT_EQ(trial_yaml(a, l), trial_yaml(b, l)) << strategy;
  }
  EXPECT_TRUE(share.robot.kept());
  EXPECT_EQ(share.robot.taken(), 2);
  EXPECT_EQ(share.world.taken(), 2);
  // With the share kept, a trial defers its prior to its start scan; this one's scan is another,
  // so it makes the prior after all, and ends with the very map of the trial alone.
  const robot::JointVector other = start_pose(l, 1).q;
  const TrialRun c = run_trial(l, "sfnn", 1, other, 3, alone);
  const TrialRun d = run_trial(l, "sfnn", 1, other, 3, shared);
  EXPECT_EQ(steps_csv(c), steps_csv(d));
  EXPECT_EQ(c.result.map_counts, d.result.map_counts);
  EXPECT_EQ(share.robot.taken(), 2);
  EXPECT_EQ(share.world.taken(), 2);
}

// A trial of two scans that ended for want of a candidate, built by hand: each file has a
// header and a row per step (candidates.csv also the last choice's), every row as many cells as
// its header, and trial.yaml says how it ended and what the last choice rejected.
TEST(TrialFiles, AHandBuiltTrialsFilesHoldEveryStepAndHowItEnded) {
  const LoadedScenario l = shipped("lab_c", 5);
  TrialRun run;
  run.scenario = "lab_c";
  run.scene = l.scene.name;
  run.strategy = run.variant = "sfnn";
  run.start = 2;
  run.q_start = robot::JointVector::Zero(l.model.dof());
  run.result.scans = 2;
  run.result.end = exploration::TrialEnd::kNoCandidate;
  for (int scan = 0; scan < 2; ++scan) {
    exploration::StepRecord s;
    s.scan = scan;
    s.q = run.q_start;
    s.q[0] = deg_to_rad(10.0 * scan);
    s.planes = 3u + static_cast<std::size_t>(scan);
    s.times.scan = 1.5;
    if (scan == 1) {
      exploration::Candidate c;
      c.q = s.q;
      c.joint = 0;
      c.sign = 1;
      c.verdict = exploration::Verdict::kChosen;
      s.candidates.push_back(c);
      run.moves.push_back({1, false, 0.25, "", {}});
    }
    run.result.steps.push_back(s);
    run.truths.emplace_back();
  }
  exploration::Candidate rejected;
  rejected.q = run.q_start;
  rejected.around = 1;  // the path pose it neighbours
  rejected.joint = 6;
  rejected.sign = -1;
  rejected.verdict = exploration::Verdict::kUnknown;
  run.result.last_candidates = {rejected, rejected};
  run.result.last_verdicts[static_cast<std::size_t>(exploration::Verdict::kUnknown)] = 2;

  const auto lines_of = [](const std::string& csv) { return split(csv, '\n'); };
  const auto cells = [](const std::string& line) { return split(line, ',').size(); };
  for (const auto& [name, csv, rows] :
       {std::tuple{"steps", steps_csv(run), 2}, std::tuple{"candidates", candidates_csv(run), 3},
        std::tuple{"timing", timing_csv(run), 2}}) {
    const auto lines = lines_of(csv);
    ASSERT_EQ(static_cast<int>(lines.size()), rows + 2) << name << "\n" << csv;  // + "" at the end
    for (int i = 1; i <= rows; ++i) EXPECT_EQ(cells(lines[i]), cells(lines[0])) << name << i;
  }
  EXPECT_EQ(lines_of(steps_csv(run))[2].substr(0, 5), "1,10,");  // scan 1 at q1 = 10 degrees
  EXPECT_EQ(lines_of(candidates_csv(run))[3].substr(0, 11), "2,1,1,7,-1,");  // the last choice
  const std::string yaml = trial_yaml(run, l);
  for (const char* key : {"end: no_candidate", "scans: 2", "found: none", "start: 2", "unknown: 2",
                          "moves: 1", "min_distance_m: 0.25"}) {
    EXPECT_NE(yaml.find(key), std::string::npos) << key << "\n" << yaml;
  }
  EXPECT_EQ(yaml.find("failure:"), std::string::npos) << yaml;
  run.result.end = exploration::TrialEnd::kStrategyFailed;
  run.result.failure = "choose() raised";
  EXPECT_NE(trial_yaml(run, l).find("failure: choose() raised"), std::string::npos);

  // write_trial writes the four, trial.yaml last; prepare_trial_folder clears them for the next.
  const std::string dir = test::fresh_temp_dir() + "/trial";
  write_trial(run, l, dir);
  for (const char* file : {"steps.csv", "candidates.csv", "timing.csv", "trial.yaml"}) {
    EXPECT_TRUE(std::filesystem::exists(dir + "/" + file)) << file;
  }
  EXPECT_EQ(test::read_file(dir + "/trial.yaml"), trial_yaml(run, l));
  prepare_trial_folder(dir);
  EXPECT_FALSE(std::filesystem::exists(dir + "/trial.yaml"));
  EXPECT_FALSE(std::filesystem::exists(dir + "/steps.csv"));
}

}  // namespace
}  // namespace sfnn::experiment

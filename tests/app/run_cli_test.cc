// `sfnn-bench run`, `merge` and their kill-and-resume, end to end.

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>

#include "support/test_support.h"

namespace sfnn {
namespace {

namespace fs = std::filesystem;

std::string small_config(const std::string& dir) {
  const std::string path = dir + "/small.yaml";
  test::write_file(path, "experiment:\n  name: small\n  seed: 5\n  maps:\n    - {scenario: " +
                             test::source_path("configs/scenarios/lab_c.yaml") +
                             ", paper: c, starts: 2}\n  strategies: [sfnn, nn]\n");
  return path;
}

TEST(RunCli, AKilledRunResumesToTheSameFiles) {
  const std::string dir = test::fresh_temp_dir();
  const std::string config = small_config(dir);
  ASSERT_EQ(test::run_cli("-q run " + config + " --out " + dir + "/clean").exit_code, 0);
  // SIGKILL part way (after about one trial); then resume.
  const std::string killed = "timeout -s KILL 5 " + std::string(SFNN_CLI_PATH) + " -q run " +
                             config + " --out " + dir + "/killed > /dev/null 2>&1";
  EXPECT_NE(std::system(killed.c_str()), 0);
  EXPECT_FALSE(fs::exists(dir + "/killed/run.yaml"));
  const auto again = test::run_cli("run " + config + " --out " + dir + "/killed");
  EXPECT_EQ(again.exit_code, 2);
  EXPECT_NE(again.output.find("already holds this run; --resume finishes it"), std::string::npos)
      << again.output;
  const auto resumed = test::run_cli("run " + config + " --out " + dir + "/killed --resume");
  ASSERT_EQ(resumed.exit_code, 0) << resumed.output;
  for (const char* file : {"trials.csv", "steps.csv", "summary.csv"}) {
    EXPECT_EQ(test::read_file(dir + "/clean/" + file), test::read_file(dir + "/killed/" + file))
        << file;
  }
  // Plain progress lines when the output is not a terminal.
  EXPECT_NE(resumed.output.find("trial 1/"), std::string::npos) << resumed.output;
}

TEST(RunCli, ShardsRunApartAndMerge) {
  const std::string dir = test::fresh_temp_dir();
  const std::string config = small_config(dir);
  ASSERT_EQ(test::run_cli("-q run " + config + " --out " + dir + "/all --threads 2").exit_code, 0);
  ASSERT_EQ(test::run_cli("-q run " + config + " --out " + dir + "/a --shard 0/2").exit_code, 0);
  ASSERT_EQ(test::run_cli("-q run " + config + " --out " + dir + "/b --shard 1/2").exit_code, 0);
  const auto merged = test::run_cli("merge " + dir + "/a " + dir + "/b --out " + dir + "/m");
  ASSERT_EQ(merged.exit_code, 0) << merged.output;
  EXPECT_EQ(test::read_file(dir + "/all/trials.csv"), test::read_file(dir + "/m/trials.csv"));
  auto r = test::run_cli("run " + config + " --out " + dir + "/x --shard 2/2");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("--shard 2/2: expected 0 <= I < N"), std::string::npos) << r.output;
  r = test::run_cli("run " + config + " --out " + dir + "/x --shard half");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("--shard half: expected I/N, e.g. 0/4"), std::string::npos) << r.output;
}

TEST(RunCli, CheckPrintsEveryThresholdAndFailsWithExitOne) {
  const std::string dir = test::fresh_temp_dir();
  const std::string config = small_config(dir);
  ASSERT_EQ(test::run_cli("-q run " + config + " --out " + dir + "/run").exit_code, 0);
  test::write_file(dir + "/pass.yaml",
                   "thresholds:\n  - {name: no collisions, metric: collisions, max: 0}\n"
                   "  - {name: scans, metric: mean_scans, strategy: sfnn, max: 20}\n");
  auto r = test::run_cli("check " + dir + "/run --thresholds " + dir + "/pass.yaml");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("PASS no collisions: collisions 0 <= 0"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("PASS scans: mean_scans "), std::string::npos) << r.output;
  // No trial needs fewer than one scan: this bound must fail.
  test::write_file(dir + "/fail.yaml",
                   "thresholds:\n  - {name: impossible, metric: mean_scans, max: 0.5}\n");
  r = test::run_cli("check " + dir + "/run --thresholds " + dir + "/fail.yaml");
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("FAIL impossible: mean_scans "), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("1 of 1 thresholds failed"), std::string::npos) << r.output;
  // A map the run does not hold is a data error, not a pass.
  test::write_file(dir + "/typo.yaml",
                   "thresholds:\n  - {name: typo, metric: collisions, map: lab_x, max: 0}\n");
  r = test::run_cli("check " + dir + "/run --thresholds " + dir + "/typo.yaml");
  EXPECT_EQ(r.exit_code, 65) << r.output;
  EXPECT_NE(r.output.find("threshold 'typo': no trial of map 'lab_x'"), std::string::npos)
      << r.output;
}

}  // namespace
}  // namespace sfnn

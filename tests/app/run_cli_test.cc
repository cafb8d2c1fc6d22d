// `sfnn-bench run`, `merge` and their kill-and-resume, end to end.

#include <gtest/gtest.h>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <utility>
#include <vector>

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
  // SIGKILL as soon as the first trial is recorded (one thread: the others not yet); then resume.
  const pid_t child =
      test::spawn_cli({"-q", "run", config, "--out", dir + "/killed", "--threads", "1"});
  ASSERT_GT(child, 0);
  const auto recorded = [&] {
    std::error_code ec;
    if (!fs::exists(dir + "/killed/trials", ec)) return 0;
    int n = 0;
    for (const auto& e : fs::recursive_directory_iterator(dir + "/killed/trials", ec)) {
      n += e.path().filename() == "record.csv";
    }
    return n;
  };
  for (int wait_ms = 0; recorded() == 0 && wait_ms < 120000; wait_ms += 5) usleep(5000);
  kill(child, SIGKILL);
  int status = 0;
  waitpid(child, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status)) << "the run ended before it was killed";
  const int finished_before = recorded();
  EXPECT_LT(finished_before, 4) << "every trial finished before the kill";
  // The finished trials are not run again: their files keep their times.
  std::vector<std::pair<fs::path, fs::file_time_type>> finished;
  for (const auto& e : fs::recursive_directory_iterator(dir + "/killed/trials")) {
    if (e.path().filename() == "record.csv") finished.emplace_back(e.path(), e.last_write_time());
  }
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
  for (const auto& [path, time] : finished) EXPECT_EQ(fs::last_write_time(path), time) << path;
  // Plain progress lines when the output is not a terminal, one per trial run now.
  EXPECT_NE(resumed.output.find("trial 1/" + std::to_string(4 - finished_before)),
            std::string::npos)
      << resumed.output;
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
  // A shard alone (or twice) is not the run: refused before any table, its trials kept.
  for (const std::string& given : {dir + "/a", dir + "/a " + dir + "/a"}) {
    const std::string out = dir + "/part" + std::to_string(given.size());
    const auto part = test::run_cli("merge " + given + " --out " + out);
    EXPECT_EQ(part.exit_code, 2) << part.output;
    EXPECT_NE(part.output.find("trials are in none of the folders given (trials/"),
              std::string::npos)
        << part.output;
    EXPECT_NE(part.output.find("give the folder of every shard"), std::string::npos) << part.output;
    EXPECT_FALSE(fs::exists(out + "/trials.csv"));
    EXPECT_TRUE(fs::exists(out + "/trials"));
  }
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
  // Left out by its metric, the failing bound is named and passes nothing: 0 thresholds hold.
  test::write_file(dir + "/timed.yaml",
                   "thresholds:\n  - {name: impossible, metric: mean_scans, max: 0.5}\n"
                   "  - {name: no collisions, metric: collisions, max: 0}\n");
  r = test::run_cli("check " + dir + "/run --thresholds " + dir +
                    "/timed.yaml --skip-metric mean_scans");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("SKIP impossible (metric mean_scans left out)"), std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("PASS no collisions"), std::string::npos) << r.output;
  r = test::run_cli("check " + dir + "/run --thresholds " + dir +
                    "/timed.yaml --skip-metric speed");
  EXPECT_EQ(r.exit_code, 2) << r.output;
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

// Regression thresholds on a synthetic run folder whose values are known by hand.

#include "study/thresholds.h"

#include <gtest/gtest.h>

#include "core/error.h"
#include "study/runner.h"
#include "support/test_support.h"

namespace sfnn::experiment {
namespace {

TrialRecord trial(const std::string& map, const std::string& strategy, int start, int scans,
                  bool found, int collisions) {
  TrialRecord r;
  r.map = map;
  r.paper_map = map == "tunnel_a" ? "a" : "b";
  r.variant = r.strategy = strategy;
  r.start = start;
  r.seed = 7;
  r.c_max = 20;
  r.scans = scans;
  r.scans_table2 = found ? scans : 20;
  r.found = found ? "tunnel" : "none";
  r.end = found ? exploration::TrialEnd::kFound : exploration::TrialEnd::kMaxScans;
  r.collisions = collisions;
  r.min_distance = 0.03;
  r.q_start_deg = {0, 0, 0, 0, 0, 0, 0};
  return r;
}

// tunnel_a: sfnn finds it in 4 and 6 scans, rand in 10 and never (20); girder_b: sfnn never,
// with one collision. Timing: sfnn on tunnel_a has steps of 10 and 30 ms.
std::string synthetic_run() {
  const std::string dir = test::fresh_temp_dir();
  std::string trials = TrialRecord::csv_header() + "\n";
  for (const TrialRecord& r :
       {trial("tunnel_a", "sfnn", 0, 4, true, 0), trial("tunnel_a", "sfnn", 1, 6, true, 0),
        trial("tunnel_a", "rand", 0, 10, true, 0), trial("tunnel_a", "rand", 1, 20, false, 0),
        trial("girder_b", "sfnn", 0, 20, false, 1)}) {
    trials += r.csv_row() + "\n";
  }
  test::write_file(dir + "/trials.csv", trials);
  test::write_file(dir + "/timing.csv",
                   "map,strategy,start,scan,choose_ms,move_ms,scan_ms,perception_ms,detection_ms,"
                   "mapping_ms\n"
                   "tunnel_a,sfnn,0,0,0,0,2,5,1,2\n"
                   "tunnel_a,sfnn,0,1,5,5,5,5,5,5\n"
                   "girder_b,sfnn,0,0,100,0,0,0,0,0\n");
  return dir;
}

std::string thresholds_file(const std::string& dir, const std::string& body) {
  test::write_file(dir + "/t.yaml", "thresholds:\n" + body);
  return dir + "/t.yaml";
}

TEST(Thresholds, EveryMetricHasItsHandValue) {
  const std::string dir = synthetic_run();
  const auto results = check_thresholds(
      load_thresholds(thresholds_file(dir,
                                      "  - {name: c, metric: collisions, max: 0}\n"
                                      "  - {name: s, metric: success_rate, map: tunnel_a, "
                                      "strategy: sfnn, min: 1}\n"
                                      "  - {name: r, metric: success_rate, maps: [tunnel_a, "
                                      "girder_b], min: 0.5}\n"
                                      "  - {name: m, metric: mean_scans, map: tunnel_a, "
                                      "strategy: sfnn, at_most_strategy: rand, margin: 1}\n"
                                      "  - {name: lead, metric: mean_scans, map: tunnel_a, "
                                      "strategy: sfnn, at_most_strategy: rand, margin: -11}\n"
                                      "  - {name: t, metric: step_ms, map: tunnel_a, max: 25}\n")),
      dir);
  ASSERT_EQ(results.size(), 6u);
  EXPECT_EQ(results[0].value, 1.0);  // girder_b's one collision
  EXPECT_FALSE(results[0].passed);
  EXPECT_EQ(results[1].value, 1.0);
  EXPECT_TRUE(results[1].passed);
  EXPECT_DOUBLE_EQ(results[2].value, 3.0 / 5.0);
  EXPECT_TRUE(results[2].passed);
  EXPECT_DOUBLE_EQ(results[3].value, 5.0);         // (4 + 6) / 2
  EXPECT_DOUBLE_EQ(results[3].bound, 15.0 + 1.0);  // rand: (10 + 20) / 2, plus the margin
  EXPECT_TRUE(results[3].passed);
  // A negative margin demands a lead: 5 is not 11 fewer than 15.
  EXPECT_DOUBLE_EQ(results[4].bound, 15.0 - 11.0);
  EXPECT_FALSE(results[4].passed);
  EXPECT_EQ(results[4].text, "FAIL lead: mean_scans 5 <= rand's - 11 = 4");
  EXPECT_DOUBLE_EQ(results[5].value, 20.0);  // steps of 10 and 30 ms
  EXPECT_TRUE(results[5].passed);
  EXPECT_EQ(results[0].text.rfind("FAIL c: collisions 1 <= 0", 0), 0u) << results[0].text;
}

TEST(Thresholds, ATypedNameOrMissingBoundIsAnError) {
  const std::string dir = synthetic_run();
  try {
    check_thresholds(load_thresholds(thresholds_file(
                         dir, "  - {name: typo, metric: mean_scans, map: tunel_a, max: 3}\n")),
                     dir);
    FAIL() << "a threshold that selects no trial passed";
  } catch (const DataError& e) {
    EXPECT_NE(std::string(e.what()).find("threshold 'typo': no trial of map 'tunel_a'"),
              std::string::npos)
        << e.what();
  }
  try {
    load_thresholds(thresholds_file(dir, "  - {name: none, metric: collisions}\n"));
    FAIL() << "a threshold without a bound loaded";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("give exactly one of min, max and at_most_strategy"),
              std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("t.yaml"), std::string::npos) << e.what();
  }
  try {
    load_thresholds(thresholds_file(dir, "  - {name: m, metric: scans, max: 3}\n"));
    FAIL() << "an unknown metric loaded";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("metric"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("step_ms"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace sfnn::experiment

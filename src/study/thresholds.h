#pragma once

// Regression thresholds on a run folder (`sfnn-bench check RUN_DIR --thresholds FILE`):
// configs/thresholds.yaml states each bound and why; CI checks a reduced Table II against it.
//
//   thresholds:
//     - name: no ground-truth collisions
//       metric: collisions          # summed over the selected trials
//       max: 0
//     - name: SFNN finds the tunnel on tunnel_a
//       metric: success_rate        # found / trials
//       map: tunnel_a
//       strategy: sfnn
//       min: 0.3
//     - name: SFNN needs no more scans than RAND on girder_b
//       metric: mean_scans          # mean of scans_table2
//       map: girder_b
//       strategy: sfnn
//       at_most_strategy: rand      # bound: that strategy's value on the same map, plus `margin`
//       margin: -3                  # negative: at least 3 scans fewer than RAND
//
// Metrics: collisions, false_detections (sums), success_rate, mean_scans, step_ms (the mean
// wall-clock milliseconds of a step, every stage, from timing.csv). `map` (a name, or `maps`, a
// list) and `strategy` select trials (omitted: all).

#include <optional>
#include <string>
#include <vector>

#include "core/config.h"

namespace sfnn::experiment {

struct Threshold {
  std::string name;
  std::string metric;
  std::vector<std::string> maps;  // none: all
  std::string strategy;           // "" for all
  std::optional<double> min;
  std::optional<double> max;
  std::string at_most_strategy;  // compare against this strategy's value
  double margin = 0.0;           // added to the other strategy's value; negative demands a lead
};

std::vector<Threshold> load_thresholds(const std::string& path);
// The metrics a threshold may bound, in the order above.
const std::vector<std::string>& threshold_metrics();

struct ThresholdResult {
  Threshold threshold;
  double value = 0.0;
  double bound = 0.0;
  bool passed = false;
  std::string text;  // "PASS name: value <= bound" and the like
};

// Evaluates every threshold on the run folder; throws DataError when a threshold selects no
// trial (a typo in a map or strategy name must not pass silently).
std::vector<ThresholdResult> check_thresholds(const std::vector<Threshold>& thresholds,
                                              const std::string& run_dir);

}  // namespace sfnn::experiment

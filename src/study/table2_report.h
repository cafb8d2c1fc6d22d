#pragma once

// The run's Table II: summary.csv (per map and variant) and table2.md (ours beside the paper's,
// one table per `tables:` entry of the run config, with the paired Wilcoxon tests).

#include <limits>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "study/records.h"
#include "study/run_config.h"
#include "study/statistics.h"

namespace sfnn::experiment {

// The paper's Table II values (results/paper_table2.csv: strategy,map,mean,sd; empty for N/A).
struct PaperValue {
  double mean = std::numeric_limits<double>::quiet_NaN();
  double sd = std::numeric_limits<double>::quiet_NaN();
};
// Keyed by (strategy, map letter); none for an empty file name. Throws DataError naming the line.
std::map<std::pair<std::string, std::string>, PaperValue> read_paper_table(const std::string& file);

// One map's trials of one variant, grouped by scene: the 95 % intervals of the mean Table II
// scans and of the success rate by a two-level bootstrap (scenes, then starts; over the starts
// for one scene), seeded by the run's seed, the map and the variant; and the share of the scans'
// variance between scenes (NaN for one scene).
struct Pooled {
  int scenes = 0;
  Interval mean, success;
  double scene_share = 0.0;
};
Pooled pooled(const RunConfig& config, const std::vector<const TrialRecord*>& rows,
              const std::string& map, const std::string& variant);

std::string summary_csv(const RunConfig& config, const std::vector<TrialRecord>& records);
std::string table2_md(const RunConfig& config, const std::vector<TrialRecord>& records);

// "p = ... (n = ...), +d.d": the paired Wilcoxon test of x against y, with the mean of x - y;
// "-" for no pairs.
std::string signed_rank_text(const std::vector<double>& x, const std::vector<double>& y);

}  // namespace sfnn::experiment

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

namespace sfnn::experiment {

// The paper's Table II values (results/paper_table2.csv: strategy,map,mean,sd; empty for N/A).
struct PaperValue {
  double mean = std::numeric_limits<double>::quiet_NaN();
  double sd = std::numeric_limits<double>::quiet_NaN();
};
// Keyed by (strategy, map letter); none for an empty file name. Throws DataError naming the line.
std::map<std::pair<std::string, std::string>, PaperValue> read_paper_table(const std::string& file);

std::string summary_csv(const RunConfig& config, const std::vector<TrialRecord>& records);
std::string table2_md(const RunConfig& config, const std::vector<TrialRecord>& records);

// "p = ... (n = ...), +d.d": the paired Wilcoxon test of x against y, with the mean of x - y;
// "-" for no pairs.
std::string signed_rank_text(const std::vector<double>& x, const std::vector<double>& y);

}  // namespace sfnn::experiment

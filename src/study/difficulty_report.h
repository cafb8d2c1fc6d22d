#pragma once

// The fidelity study's reports of how the result depends on the starts:
//   difficulty.csv   per map (a scene at one start protocol) and strategy: success rate and mean
//                    scans with 95 % bootstrap intervals over the starts, and the starts'
//                    measured difficulty
//   difficulty.md    the same curve as one markdown table: a row per scene and strategy, a column
//                    per start protocol (near_feature by k, then uniform), with the starts'
//                    difficulty under each scene
//   calibration.md   the smallest near_feature k whose baseline's mean reaches the paper's

#include <string>
#include <vector>

#include "study/records.h"
#include "study/run_config.h"

namespace sfnn::experiment {

// Both files of the curve from one pass over the records (its bootstrap intervals are the cost).
struct DifficultyReports {
  std::string csv, md;
};
DifficultyReports difficulty_reports(const RunConfig& config,
                                     const std::vector<TrialRecord>& records);
std::string difficulty_csv(const RunConfig& config, const std::vector<TrialRecord>& records);
std::string difficulty_md(const RunConfig& config, const std::vector<TrialRecord>& records);
std::string calibration_md(const RunConfig& config, const std::vector<TrialRecord>& records);

}  // namespace sfnn::experiment

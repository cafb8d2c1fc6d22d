#pragma once

// A run's trials as OMPL benchmark logs, the format ompl_benchmark_statistics reads into the
// SQLite database Planner Arena plots: one experiment (one log) per map, one planner per
// strategy, one run per trial with its scans, time, found, collisions, false detections and end
// as properties.

#include <string>
#include <vector>

#include "study/run_config.h"

namespace sfnn::experiment {

// The log of one map of a run folder.
std::string ompl_benchmark_log(const RunConfig& config, const std::string& run_dir,
                               const std::string& map);
// Writes <stem>_<map>.log for every map of the run, where `out` is <stem>.log; returns the paths.
std::vector<std::string> export_ompl(const std::string& run_dir, const std::string& out);

}  // namespace sfnn::experiment

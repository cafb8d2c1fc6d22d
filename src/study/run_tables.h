#pragma once

// The tables of a run folder, made from its finished trials' folders whenever a run, a resumed
// run or a merge ends: trials.csv, steps.csv, timing.csv, summary.csv, and the reports the config
// asks for (table2.md, difficulty.csv, factors.md, calibration.md).

#include <string>

#include "study/run_config.h"

namespace sfnn::experiment {

void write_tables(const RunConfig& config, const std::string& dir);

}  // namespace sfnn::experiment

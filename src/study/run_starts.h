#pragma once

// The start poses of a run's maps, in its folder: starts/<map>.csv (the poses, their protocol,
// source and measured difficulty) and starts/<map>.timing.csv (each start's draw and difficulty
// search, which vary run to run).

#include <string>
#include <vector>

#include "simulation/start_protocol.h"
#include "study/run_scenarios.h"

namespace sfnn::experiment {

std::string starts_file(const std::string& dir, const std::string& label);
std::string starts_timing_file(const std::string& dir, const std::string& label);

// Start poses of every map: read from starts/<map>.csv when a resumed run wrote them, else made
// by the map's protocol (in parallel, each with its difficulty when the protocol measures it)
// and written there, with their times beside them.
std::vector<std::vector<StartPose>> start_poses(const RunScenarios& scenarios,
                                                const std::string& dir, int threads, bool quiet);

// The rows of starts/<label>.timing.csv as rows of the run's timing.csv (no strategy, no scan,
// the stage columns empty); "" when the file is absent.
std::string start_timing_rows(const std::string& dir, const std::string& label);

}  // namespace sfnn::experiment

#pragma once

// The files of one trial: steps.csv, candidates.csv, timing.csv and trial.yaml (written last: a
// folder with trial.yaml holds a finished trial).

#include <string>

#include "simulation/scenario.h"
#include "simulation/trial_run.h"

namespace sfnn::experiment {

std::string steps_csv(const TrialRun& run);
std::string candidates_csv(const TrialRun& run);
std::string timing_csv(const TrialRun& run);
std::string trial_yaml(const TrialRun& run, const LoadedScenario& loaded);
void write_trial(const TrialRun& run, const LoadedScenario& loaded, const std::string& dir);
// Clears a trial folder of an earlier trial's files (run_trial calls it when out_dir is set).
void prepare_trial_folder(const std::string& dir);

}  // namespace sfnn::experiment

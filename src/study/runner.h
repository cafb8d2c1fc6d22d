#pragma once

// The batch runner (`sfnn-bench run`, `merge`): every variant of a run config from every start
// pose of every map, trials in parallel, each trial's files written atomically into its own
// folder, then the run's tables. The same config and seed give byte-identical trials.csv for any
// thread count and any shard split merged back together; a killed run resumes without redoing or
// losing a finished trial.
//
// A run folder:
//   config.yaml              the config as run (a resumed run and a merge check it is the same)
//   starts/<map>.csv         the start poses of each map (degrees), their protocol, source and
//                            measured difficulty
//   trials/<map>/<variant>/start_<k>/   steps.csv, candidates.csv, timing.csv, trial.yaml,
//                            record.csv (written last: the trial is finished when it exists)
//   trials.csv               one row per trial
//   steps.csv                every step of every trial
//   summary.csv              per map and variant: n, mean, SD, median, IQR, success, censored
//   table2.md                ours beside the paper's, with paired Wilcoxon tests
//   timing.csv               wall-clock milliseconds per step and stage, and per start of its
//                            draw and difficulty search (varies run to run)
//   difficulty.csv, factors.md, calibration.md   the fidelity study's reports, when asked for
//   run.yaml                 host, CPU, libraries, commit, wall time, peak memory (written last)

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "study/records.h"
#include "study/run_config.h"
#include "study/table2_report.h"

namespace sfnn::experiment {

struct RunOptions {
  std::string out_dir;
  int threads = 0;  // trials at once; 0: every core
  int shard = 0;    // this process runs the trials whose index modulo `shards` is `shard`
  int shards = 1;
  bool resume = false;
  std::optional<Snapshots> snapshots;  // overrides the config's
  bool quiet = false;                  // no progress output
};

// Runs this process's share of the run config's trials (skipping finished ones with `resume`),
// then writes the run's tables over every finished trial in the folder. Throws UsageError when
// the folder holds another run (or any run, without `resume`).
void run_experiment(const RunConfig& config, const RunOptions& options);

// Gathers the trial folders of several run folders of one config (the shards of a run) into
// `out_dir` and writes the tables over all of them.
void merge_runs(const std::vector<std::string>& dirs, const std::string& out_dir);

}  // namespace sfnn::experiment

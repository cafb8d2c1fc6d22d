#pragma once

// The batch runner (`sfnn-bench run`, `merge`): every variant of a run config from every start
// pose of every map, trials in parallel, each trial's files written atomically into its own
// folder, then the run's tables. The same config and seed give byte-identical trials.csv for any
// thread count and any shard split merged back together; a killed run resumes without redoing or
// losing a finished trial.
//
// A run folder:
//   config.yaml              the config as run (a resumed run and a merge check it is the same)
//   starts/<map>.csv         the start poses of each map, in degrees
//   trials/<map>/<variant>/start_<k>/   steps.csv, candidates.csv, timing.csv, trial.yaml,
//                            record.csv (written last: the trial is finished when it exists)
//   trials.csv               one row per trial
//   steps.csv                every step of every trial
//   summary.csv              per map and variant: n, mean, SD, median, IQR, success, censored
//   table2.md                ours beside the paper's, with paired Wilcoxon tests
//   timing.csv               wall-clock milliseconds per step and stage (varies run to run)
//   run.yaml                 host, CPU, libraries, commit, wall time, peak memory (written last)

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "experiment/run_config.h"
#include "exploration/trial_end.h"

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

// One row of trials.csv.
struct TrialRecord {
  std::string map;        // the scenario's name
  std::string paper_map;  // a-d, or ""
  std::string variant;
  std::string strategy;
  int start = 0;
  std::uint64_t seed = 0;
  int c_max = 0;
  int scans = 0;
  // The paper's count: the scans when the feature was found, else c_max ("if no desired
  // feature is found within c_max iterations then the test is terminated and c_max is
  // recorded"); a trial that ends early without it is recorded as c_max too.
  int scans_table2 = 0;
  std::string found;  // tunnel, manhole, tunnel+manhole, none
  exploration::TrialEnd end = exploration::TrialEnd::kMaxScans;
  int false_detections = 0;
  int collisions = 0;
  double min_distance = 0.0;  // the audit's nearest approach over the trial's moves, m
  std::vector<double> q_start_deg;

  std::string csv_row() const;
  static std::string csv_header();
  // Parses a row written by csv_row (`where` names it in a message); throws DataError.
  static TrialRecord from_csv_row(const std::string& row, const std::string& where);
};

// Runs this process's share of the run config's trials (skipping finished ones with `resume`),
// then writes the run's tables over every finished trial in the folder. Throws UsageError when
// the folder holds another run (or any run, without `resume`).
void run_experiment(const RunConfig& config, const RunOptions& options);

// Gathers the trial folders of several run folders of one config (the shards of a run) into
// `out_dir` and writes the tables over all of them.
void merge_runs(const std::vector<std::string>& dirs, const std::string& out_dir);

// The tables of a run folder from its finished trials (in the config's order).
std::vector<TrialRecord> read_trial_records(const RunConfig& config, const std::string& dir);
std::string trials_csv(const std::vector<TrialRecord>& records);
std::string summary_csv(const RunConfig& config, const std::vector<TrialRecord>& records);
std::string table2_md(const RunConfig& config, const std::vector<TrialRecord>& records);

}  // namespace sfnn::experiment

#pragma once

// The records of a run: one row per trial (trials.csv), read back from the trial folders of a run
// folder in the run's canonical order (maps as listed, then start, then variant), and the small
// CSV helpers the run's tables share.

#include <cstdint>
#include <string>
#include <vector>

#include "core/format.h"  // split, for the tables
#include "exploration/trial_end.h"
#include "simulation/start_protocol.h"
#include "simulation/trial_run.h"
#include "study/run_config.h"

namespace sfnn::experiment {

// One row of trials.csv.
struct TrialRecord {
  std::string map;        // the map's label in the run (the scenario's name unless relabelled)
  int scene = 0;          // the scene's index in its map: a family's 0 .. scenes - 1, else 0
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
  std::string protocol;            // the start's protocol (uniform, near_feature, listed)
  int steps = 0;                   // near_feature's k
  std::vector<double> source_deg;  // near_feature: the detecting pose it walked from
  std::string difficulty;          // the start's measured difficulty ("", 1, 2, ">2")

  std::string csv_row() const;
  static std::string csv_header();
  // Parses a row written by csv_row (`where` names it in a message); throws DataError.
  static TrialRecord from_csv_row(const std::string& row, const std::string& where);
};

// The folder of one trial in a run folder.
std::string trial_dir(const std::string& root, const std::string& map, const std::string& variant,
                      int start);

// The maps of a run with their scenarios (their `set:` applied), labels and start counts. A
// family map's starts are numbered over its scenes: start s is start s % starts_per_scene of
// scene s / starts_per_scene.
struct RunMap {
  const MapEntry* entry = nullptr;
  Scenario scenario;  // scene 0's
  std::string label;
  int scenes = 1;
  int starts_per_scene = 0;
  int starts = 0;  // of every scene: scenes * starts_per_scene

  int scene_of(int start) const { return start / starts_per_scene; }
  int start_in_scene(int start) const { return start % starts_per_scene; }
};
// Throws DataError when two maps share a label, or a variant or the factors name a map the run
// has not.
std::vector<RunMap> run_maps(const RunConfig& config);

// The record of a finished trial of `variant` on `map` from its start `start_index` (over the
// map's scenes), whose pose is `start`.
TrialRecord record_of(const TrialRun& run, const RunMap& map, const std::string& variant,
                      const LoadedScenario& loaded, int start_index, const StartPose& start);

// The records of the finished trials of a run folder, in the canonical order.
std::vector<TrialRecord> read_trial_records(const RunConfig& config, const std::string& dir);
// The run's trials (every map's starts by every variant run on it) in a folder: how many the run
// has, and the folders of those without a record.csv, in the order read_trial_records reads them.
struct TrialFolders {
  int all = 0;
  std::vector<std::string> missing;
};
TrialFolders trial_folders(const RunConfig& config, const std::string& dir);
// Records of trials.csv as a run wrote it (`dir`/trials.csv).
std::vector<TrialRecord> read_trials_csv(const std::string& dir);
std::string trials_csv(const std::vector<TrialRecord>& records);

// Records of one map and variant, in start order.
std::vector<const TrialRecord*> select(const std::vector<TrialRecord>& records,
                                       const std::string& map, const std::string& variant);
// Table II's count of each record (scans_table2), or, with `no_candidate_as_scans`, the scans
// a trial took when it ended early with no candidate left.
std::vector<double> table2_scans(const std::vector<const TrialRecord*>& rows,
                                 bool no_candidate_as_scans = false);
// 1 for each record that found its feature, else 0.
std::vector<double> successes(const std::vector<const TrialRecord*>& rows);
// The maps of the records, in their order.
std::vector<std::string> map_names(const std::vector<TrialRecord>& records);

// Prefixes every data row of a per-trial CSV with the trial's key (and the header, if asked).
std::string keyed_rows(const std::string& csv, const std::string& key, bool header,
                       const std::string& key_header);

}  // namespace sfnn::experiment

#include "study/run_tables.h"

#include <vector>

#include "core/files.h"
#include "study/difficulty_report.h"
#include "study/fidelity_report.h"
#include "study/records.h"
#include "study/run_starts.h"
#include "study/table2_report.h"

namespace sfnn::experiment {
namespace {

// The rows of one per-trial CSV of every trial, each prefixed with its trial's key, under one
// header (`extra_header` after it, `extra_cell` after each row).
std::string trial_rows(const std::vector<TrialRecord>& records, const std::string& dir,
                       const std::string& file, const std::string& what,
                       const std::string& extra_header = "", const std::string& extra_cell = "") {
  std::string rows;
  bool first = true;
  for (const TrialRecord& r : records) {
    const std::string folder = trial_dir(dir, r.map, r.variant, r.start);
    const std::string key = r.map + ',' + r.variant + ',' + std::to_string(r.start);
    const std::string keyed =
        keyed_rows(read_text_file(folder + "/" + file, what), key, first, "map,strategy,start");
    for (const std::string& line : split(keyed, '\n')) {
      if (!line.empty()) rows += line + (first ? extra_header : extra_cell) + '\n';
      first = false;
    }
  }
  return rows;
}

// The run's timing.csv: every step's stage times, then each start's draw and difficulty search
// (rows with no strategy), from each map's starts/<map>.timing.csv.
std::string timing_table(const std::vector<TrialRecord>& records, const std::string& dir,
                         const std::vector<std::string>& labels) {
  std::string timing =
      trial_rows(records, dir, "timing.csv", "trial timing", ",start_draw_ms,difficulty_ms", ",,");
  if (timing.empty()) {
    timing =
        "map,strategy,start,scan,choose_ms,move_ms,scan_ms,perception_ms,"
        "detection_ms,mapping_ms,start_draw_ms,difficulty_ms\n";
  }
  for (const std::string& label : labels) timing += start_timing_rows(dir, label);
  return timing;
}

}  // namespace

void write_tables(const RunConfig& config, const std::string& dir) {
  const std::vector<TrialRecord> records = read_trial_records(config, dir);
  std::vector<std::string> labels;
  for (const RunMap& m : run_maps(config)) labels.push_back(m.label);
  write_text_file(dir + "/trials.csv", trials_csv(records));
  write_text_file(dir + "/steps.csv", trial_rows(records, dir, "steps.csv", "trial steps"));
  write_text_file(dir + "/timing.csv", timing_table(records, dir, labels));
  write_text_file(dir + "/summary.csv", summary_csv(config, records));
  if (config.reports_on(Report::kTable2)) {
    write_text_file(dir + "/table2.md", table2_md(config, records));
  }
  if (config.reports_on(Report::kDifficulty)) {
    const DifficultyReports difficulty = difficulty_reports(config, records);
    write_text_file(dir + "/difficulty.csv", difficulty.csv);
    write_text_file(dir + "/difficulty.md", difficulty.md);
  }
  if (config.reports_on(Report::kFactors)) {
    write_text_file(dir + "/factors.md", factors_md(config, records, dir));
  }
  if (config.reports_on(Report::kCalibration)) {
    write_text_file(dir + "/calibration.md", calibration_md(config, records));
  }
}

}  // namespace sfnn::experiment

#pragma once

// The fidelity study's report of its factors (difficulty_report.h has the starts'):
//   factors.md       each factor level against its default on the same starts (paired Wilcoxon),
//                    with the per-trial evidence of why it moved the result or did not, and the
//                    factors ranked by how far they move the means

#include <string>
#include <vector>

#include "study/records.h"
#include "study/run_config.h"

namespace sfnn::experiment {

// `dir` is the run folder: the evidence is read from its trials' steps.csv.
std::string factors_md(const RunConfig& config, const std::vector<TrialRecord>& records,
                       const std::string& dir);

// What a set of trials did, from their steps: how they ended, what their choices rejected and
// moved, and what the objective read. The evidence of factors.md.
struct TrialEvidence {
  int trials = 0;
  int found = 0, c_max = 0, no_candidate = 0;
  int found_at_start = 0;  // found by the start scan itself
  int collisions = 0;      // executed moves the ground-truth audit found in contact
  int choices = 0;         // moves chosen (every scan after the first)
  double unknown = 0.0;    // candidates rejected as unknown, over the choices
  double obstacle = 0.0;
  double swept = 0.0;
  int roll_only = 0;     // moves of the last joint alone
  int backtracks = 0;    // path poses passed backwards
  int manhole_case = 0;  // choices made with a manhole candidate known (g_m's case)
};
// Adds one trial's steps.csv (and its end) to `e`.
void add_trial_evidence(TrialEvidence& e, const std::string& steps_csv, const TrialRecord& record);

}  // namespace sfnn::experiment

#pragma once

// The report's table of every trial: its counts, how it ended and the evidence of why (from the
// run's steps.csv: when the feature first came into view, what the choices rejected), each row
// linked to the trial's filmstrip when the run folder holds one.

#include <string>
#include <vector>

#include "study/records.h"

namespace sfnn::report {

// What the page shows and embeds of one trial's pictures: the first of
// filmstrips/<map>_<variant>_start<k>.png, filmstrips/<map>_<variant>_start<k>/filmstrip.png
// and trials/<map>/<variant>/start_<k>/filmstrip.png in `run_dir`; "" when none exists.
std::string trial_filmstrip(const std::string& run_dir, const experiment::TrialRecord& r);
// The page's anchor of that filmstrip.
std::string filmstrip_anchor(const experiment::TrialRecord& r);

// Per trial (in `records`' order), from the run's steps.csv when there is one: the Table II
// count at which the tunnel and the manhole first lay in view (0: never), and each rejecting
// verdict's count over the trial's choices.
struct TrialSteps {
  int tunnel_in_view = 0;
  int manhole_in_view = 0;
  std::vector<std::pair<std::string, int>> rejected;  // verdict, candidates
};
std::vector<TrialSteps> trial_steps(const std::string& run_dir,
                                    const std::vector<experiment::TrialRecord>& records);

// <table id="trials">: one row per record, every column sortable (the page's script).
std::string trial_table_html(const std::string& run_dir,
                             const std::vector<experiment::TrialRecord>& records);

// Text for HTML: & < > " ' as entities.
std::string escape_html(const std::string& text);

}  // namespace sfnn::report

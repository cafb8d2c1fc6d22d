#pragma once

// `sfnn-bench report RUN_DIR`: RUN_DIR/report.html, one self-contained page of a run (every
// image embedded, no script or style from elsewhere, nothing fetched):
//   - the run's Table II beside the paper's, with the Wilcoxon table (table2.md);
//   - the plots (plots/*.png, difficulty.png);
//   - the filmstrips (filmstrips/, or the trials' own);
//   - every trial in a sortable table with how it ended and the evidence, linked to its
//     filmstrip;
//   - the fidelity study's and the evidence reports, when the run has them;
//   - the provenance (run.yaml).
// The run folder needs trials.csv; every other file is shown when it is there.

#include <string>

namespace sfnn::report {

// The page of the run in `run_dir`; throws MissingInputError without trials.csv, DataError
// naming the file and line for a malformed one.
std::string html_report(const std::string& run_dir);
// Writes it to `out` (atomically); "" for RUN_DIR/report.html.
void write_html_report(const std::string& run_dir, const std::string& out = "");

}  // namespace sfnn::report

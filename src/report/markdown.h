#pragma once

// Markdown as HTML, for the run's reports (table2.md, factors.md, calibration.md, evidence.md):
// CommonMark with GitHub's tables, raw HTML in the text left out (the page's own HTML is the
// only markup in it).

#include <string>

namespace sfnn::report {

// `heading_shift` moves every heading down that many levels (a report's "#" under the page's
// own heading), to <h6> at most.
std::string markdown_to_html(const std::string& markdown, int heading_shift = 0);

}  // namespace sfnn::report

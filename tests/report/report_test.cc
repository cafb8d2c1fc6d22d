// The report's parts by hand: base64 against RFC 4648's vectors, Markdown tables and headings,
// the trial table's evidence from a hand-made steps.csv, and the page's errors for a folder that
// is not a run.

#include "report/html_report.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "core/error.h"
#include "report/data_uri.h"
#include "report/markdown.h"
#include "report/trial_table.h"
#include "support/error_matchers.h"
#include "support/test_support.h"

namespace sfnn::report {
namespace {

TEST(Base64, Rfc4648TestVectors) {
  EXPECT_EQ(base64(""), "");
  EXPECT_EQ(base64("f"), "Zg==");
  EXPECT_EQ(base64("fo"), "Zm8=");
  EXPECT_EQ(base64("foo"), "Zm9v");
  EXPECT_EQ(base64("foob"), "Zm9vYg==");
  EXPECT_EQ(base64("fooba"), "Zm9vYmE=");
  EXPECT_EQ(base64("foobar"), "Zm9vYmFy");
  EXPECT_EQ(base64(std::string("\xff\xfe\x00", 3)), "//4A");  // high bytes and a NUL
  EXPECT_EQ(data_uri("foo", "image/png"), "data:image/png;base64,Zm9v");
}

TEST(Markdown, TablesHeadingsAndNoRawHtml) {
  const std::string html =
      markdown_to_html("# Title\n\n| a | b |\n|---|---|\n| 1 | <b>2</b> |\n", 1);
  EXPECT_NE(html.find("<h2>Title</h2>"), std::string::npos) << html;  // one level down
  EXPECT_NE(html.find("<table>"), std::string::npos) << html;
  EXPECT_NE(html.find("<th>a</th>"), std::string::npos) << html;
  EXPECT_NE(html.find("<td>1</td>"), std::string::npos) << html;
  EXPECT_EQ(html.find("<b>2</b>"), std::string::npos) << html;  // raw HTML is left out
  EXPECT_NE(markdown_to_html("###### Six", 3).find("<h6>Six</h6>"), std::string::npos);
  EXPECT_EQ(escape_html("a<b & \"c\" 'd'>"), "a&lt;b &amp; &quot;c&quot; &#39;d&#39;&gt;");
}

experiment::TrialRecord record(const std::string& map, const std::string& variant, int start) {
  experiment::TrialRecord r;
  r.map = map;
  r.variant = r.strategy = variant;
  r.start = start;
  r.c_max = 20;
  r.scans = r.scans_table2 = 3;
  r.found = "manhole";
  r.end = exploration::TrialEnd::kFound;
  r.protocol = "uniform";
  return r;
}

// Two trials' steps: the first has the manhole in view from its second scan (Table II's count
// 2) and rejects 4 + 1 unknown and 2 obstacle candidates; the second never sees anything.
TEST(TrialTable, TheEvidenceOfEachTrialFromTheRunsSteps) {
  const std::string dir = test::fresh_temp_dir();
  test::write_file(dir + "/steps.csv",
                   "map,strategy,start,scan,candidates_chosen,candidates_unknown,"
                   "candidates_obstacle,tunnel_visible,manhole_visible\n"
                   "b,sfnn,0,0,0,0,0,0,0\n"
                   "b,sfnn,0,1,1,4,2,0,1\n"
                   "b,sfnn,0,2,1,1,0,0,1\n"
                   "b,nn,0,0,0,,,0,0\n");
  const std::vector<experiment::TrialRecord> records = {record("b", "sfnn", 0),
                                                        record("b", "nn", 0)};
  const std::vector<TrialSteps> steps = trial_steps(dir, records);
  ASSERT_EQ(steps.size(), 2u);
  EXPECT_EQ(steps[0].manhole_in_view, 2);
  EXPECT_EQ(steps[0].tunnel_in_view, 0);
  ASSERT_EQ(steps[0].rejected.size(), 2u);
  EXPECT_EQ(steps[0].rejected[0], (std::pair<std::string, int>{"unknown", 5}));
  EXPECT_EQ(steps[0].rejected[1], (std::pair<std::string, int>{"obstacle", 2}));
  EXPECT_EQ(steps[1].manhole_in_view, 0);
  const std::string html = trial_table_html(dir, records);
  EXPECT_NE(html.find("<td>unknown 5, obstacle 2</td>"), std::string::npos) << html;
  EXPECT_EQ(html.find("#filmstrip-"), std::string::npos);  // no filmstrip in the folder
  std::filesystem::create_directories(dir + "/filmstrips");
  test::write_file(dir + "/filmstrips/b_nn_start0.png", "png");
  EXPECT_EQ(trial_filmstrip(dir, records[1]), dir + "/filmstrips/b_nn_start0.png");
  EXPECT_NE(trial_table_html(dir, records).find("href=\"#filmstrip-b-nn-0\""), std::string::npos);
  test::write_file(dir + "/steps.csv",
                   "map,strategy,start,scan,tunnel_visible,manhole_visible\nb,sfnn,zero,0,0,0\n");
  EXPECT_EQ(test::error_of([&] { trial_steps(dir, records); }),
            dir + "/steps.csv:2: column 'start': expected an integer, got \"zero\"");
  test::write_file(dir + "/steps.csv",
                   "map,strategy,start,scan,tunnel_visible,manhole_visible\nb,sfnn,0,2x,0,0\n");
  EXPECT_EQ(test::error_of([&] { trial_steps(dir, records); }),
            dir + "/steps.csv:2: column 'scan': expected an integer, got \"2x\"");
  test::write_file(dir + "/steps.csv", "map,strategy,start,scan\n");
  EXPECT_NE(test::error_of([&] {
              trial_steps(dir, records);
            }).find("steps.csv:1: no column 'tunnel_visible'"),
            std::string::npos);
}

TEST(HtmlReport, AFolderThatIsNotARunSaysWhichFileIsMissingOrWrong) {
  const std::string dir = test::fresh_temp_dir();
  EXPECT_THROW(html_report(dir), MissingInputError);
  EXPECT_NE(test::error_of([&] { html_report(dir); }).find(dir + "/trials.csv"), std::string::npos);
  test::write_file(dir + "/trials.csv", experiment::TrialRecord::csv_header() + "\nnot,a,row\n");
  EXPECT_THROW(html_report(dir), DataError);
  EXPECT_NE(test::error_of([&] { html_report(dir); }).find(dir + "/trials.csv:2"),
            std::string::npos);
}

// A run with only trials.csv gives a page that says what is missing, and the trials.
TEST(HtmlReport, ARunWithOnlyItsTrialsGivesAPageThatSaysWhatIsMissing) {
  const std::string dir = test::fresh_temp_dir() + "/only_trials";
  std::filesystem::create_directories(dir);
  test::write_file(dir + "/trials.csv", experiment::TrialRecord::csv_header() + "\n" +
                                            record("b", "sfnn", 0).csv_row() + "\n");
  const std::string html = html_report(dir);
  EXPECT_EQ(html.rfind("<!DOCTYPE html>", 0), 0u);
  EXPECT_NE(html.find("<title>sfnn-bench: only_trials</title>"), std::string::npos);
  EXPECT_NE(html.find("has no table2.md"), std::string::npos);
  EXPECT_NE(html.find("No plots"), std::string::npos);
  EXPECT_NE(html.find("No run.yaml"), std::string::npos);
  EXPECT_NE(html.find("<td>manhole</td>"), std::string::npos);
  EXPECT_EQ(html.find("http"), std::string::npos);  // nothing fetched from elsewhere
  write_html_report(dir);
  EXPECT_EQ(test::read_file(dir + "/report.html"), html);
}

// A report that opens with its own title keeps it as its section's only heading: factors.md's
// "# " one level down, difficulty.md's "## " as it is; the curve comes before the factors.
TEST(HtmlReport, EachReportOfTheRunIsOneSectionUnderItsOwnTitle) {
  const std::string dir = test::fresh_temp_dir() + "/study";
  std::filesystem::create_directories(dir);
  test::write_file(dir + "/trials.csv", experiment::TrialRecord::csv_header() + "\n" +
                                            record("b", "sfnn", 0).csv_row() + "\n");
  test::write_file(dir + "/difficulty.md", "## The difficulty curve\n\n| a | b |\n|---|---|\n");
  test::write_file(dir + "/factors.md", "# Study: factors\n\n## ties\n");
  const std::string html = html_report(dir);
  const auto curve = html.find(
      "<section id=\"difficulty\">\n<div class=\"wide\"><h2>The difficulty "
      "curve</h2>");
  const auto factors =
      html.find("<section id=\"factors\">\n<div class=\"wide\"><h2>Study: factors</h2>");
  EXPECT_NE(curve, std::string::npos) << html;
  EXPECT_NE(factors, std::string::npos) << html;
  EXPECT_LT(curve, factors);
  EXPECT_NE(html.find("<h3>ties</h3>"), std::string::npos);
  EXPECT_EQ(html.find("<h2>Difficulty curve</h2>"), std::string::npos);
}

}  // namespace
}  // namespace sfnn::report

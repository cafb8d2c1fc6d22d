#include "report/html_report.h"

#include <algorithm>
#include <filesystem>
#include <optional>
#include <sstream>
#include <vector>

#include "core/config.h"
#include "core/error.h"
#include "core/files.h"
#include "report/data_uri.h"
#include "report/markdown.h"
#include "report/trial_table.h"
#include "study/records.h"

namespace sfnn::report {
namespace fs = std::filesystem;
using experiment::TrialRecord;

namespace {

// The page's look and its one script: click a column's heading to sort the trials by it (again
// to reverse), numbers as numbers, empty cells last.
constexpr const char* kStyle = R"(
body { font-family: sans-serif; margin: 1.5em auto; max-width: 1400px; padding: 0 1em; color: #222; }
nav a { margin-right: 1em; }
table { border-collapse: collapse; margin: 0.8em 0; font-size: 0.9em; }
th, td { border: 1px solid #ccc; padding: 0.25em 0.5em; text-align: left; vertical-align: top; }
th { background: #f2f2f2; }
table.sortable th { cursor: pointer; }
table.sortable th[aria-sort=ascending]::after { content: " \25B2"; }
table.sortable th[aria-sort=descending]::after { content: " \25BC"; }
figure { display: inline-block; margin: 0.5em 1em 0.5em 0; vertical-align: top; }
figure img { max-width: 100%; border: 1px solid #ddd; }
figure.filmstrip { display: block; }
pre { background: #f7f7f7; padding: 0.6em; overflow-x: auto; font-size: 0.85em; }
.missing, .source { color: #777; font-style: italic; }
.wide { overflow-x: auto; }
)";

constexpr const char* kScript = R"(
document.querySelectorAll("table.sortable").forEach(function (table) {
  var headings = table.tHead.rows[0].cells;
  Array.prototype.forEach.call(headings, function (th, column) {
    th.addEventListener("click", function () {
      var ascending = th.getAttribute("aria-sort") !== "ascending";
      Array.prototype.forEach.call(headings, function (h) { h.removeAttribute("aria-sort"); });
      th.setAttribute("aria-sort", ascending ? "ascending" : "descending");
      var numeric = th.dataset.type === "number";
      var body = table.tBodies[0];
      var rows = Array.prototype.slice.call(body.rows);
      var key = function (row) { return row.cells[column].textContent.trim(); };
      rows.sort(function (a, b) {
        var x = key(a), y = key(b);
        if (x === "" || y === "") return x === y ? 0 : (x === "" ? 1 : -1);
        var order = numeric ? parseFloat(x) - parseFloat(y) : x.localeCompare(y);
        return ascending ? order : -order;
      });
      rows.forEach(function (row) { body.appendChild(row); });
    });
  });
});
)";

std::string read_if_there(const std::string& dir, const std::string& name) {
  const std::string file = path_in(dir, name);
  return fs::is_regular_file(file) ? read_text_file(file, "report input") : std::string();
}

std::string figure(const std::string& png, const std::string& caption, const std::string& id = "",
                   const std::string& cls = "") {
  std::ostringstream html;
  html << "<figure" << (id.empty() ? "" : " id=\"" + id + "\"")
       << (cls.empty() ? "" : " class=\"" + cls + "\"") << "><img alt=\"" << escape_html(caption)
       << "\" src=\"" << data_uri(read_text_file(png, "report picture"), "image/png")
       << "\"><figcaption>" << escape_html(caption) << "</figcaption></figure>\n";
  return html.str();
}

std::string markdown_section(const std::string& dir, const std::string& file, const std::string& id,
                             const std::string& title) {
  const std::string md = read_if_there(dir, file);
  if (md.empty()) return "";
  // A report that opens with its own title keeps it as the section's (a "# " one level down,
  // a section's "## " as it is); else it gets one.
  const bool titled = md.rfind("# ", 0) == 0;
  const bool section = md.rfind("## ", 0) == 0;
  return "<section id=\"" + id + "\">\n" + (titled || section ? "" : "<h2>" + title + "</h2>\n") +
         "<div class=\"wide\">" + markdown_to_html(md, section ? 0 : 1) +
         "</div>\n<p class=\"source\">From " + file + ".</p>\n</section>\n";
}

std::string plots_section(const std::string& dir) {
  std::vector<std::string> pngs;
  const fs::path plots = fs::path(dir) / "plots";
  if (fs::is_directory(plots)) {
    for (const auto& entry : fs::directory_iterator(plots)) {
      if (entry.path().extension() == ".png") pngs.push_back(entry.path().string());
    }
  }
  std::sort(pngs.begin(), pngs.end());
  if (fs::is_regular_file(path_in(dir, "difficulty.png")))
    pngs.push_back(path_in(dir, "difficulty.png"));
  std::string html = "<section id=\"plots\">\n<h2>Plots</h2>\n";
  if (pngs.empty())
    html += "<p class=\"missing\">No plots: scripts/plot_results.py RUN_DIR makes them.</p>\n";
  for (const std::string& png : pngs) html += figure(png, fs::path(png).filename().string());
  return html + "</section>\n";
}

std::string filmstrips_section(const std::string& dir, const std::vector<TrialRecord>& records) {
  std::string html = "<section id=\"filmstrips\">\n<h2>Filmstrips</h2>\n";
  int shown = 0;
  for (const TrialRecord& r : records) {
    const std::string film = trial_filmstrip(dir, r);
    if (film.empty()) continue;
    html += figure(film,
                   r.map + " " + r.variant + " start " + std::to_string(r.start) + ": " +
                       std::to_string(r.scans) + " scans, " + exploration::to_string(r.end) + " (" +
                       r.found + ")",
                   filmstrip_anchor(r), "filmstrip");
    ++shown;
  }
  if (shown == 0) {
    html +=
        "<p class=\"missing\">No filmstrips: a run with <code>snapshots: last</code> or "
        "<code>all</code>, or <code>sfnn-bench explore --snapshots all</code>, makes them.</p>\n";
  }
  return html + "</section>\n";
}

// run.yaml as written, and its `run:` map when it has one.
struct RunYaml {
  std::string text;
  std::optional<ConfigNode> run;
};

RunYaml read_run_yaml(const std::string& dir) {
  RunYaml y{read_if_there(dir, "run.yaml"), std::nullopt};
  if (y.text.empty()) return y;
  const ConfigNode root = ConfigNode::parse_string(y.text, path_in(dir, "run.yaml"));
  const auto run = MapReader(root).find("run");
  if (run && run->kind() == ConfigNode::Kind::kMap) y.run = run;
  return y;
}

// run.yaml's headline keys, its libraries, and the whole file.
std::string provenance_section(const RunYaml& y) {
  std::string html = "<section id=\"provenance\">\n<h2>Provenance (run.yaml)</h2>\n";
  if (y.text.empty())
    return html + "<p class=\"missing\">No run.yaml in the run folder.</p>\n</section>\n";
  const std::optional<ConfigNode>& run = y.run;
  html += "<table id=\"provenance-table\">\n";
  if (run && run->kind() == ConfigNode::Kind::kMap) {
    const MapReader keys(*run);
    for (const char* key : {"name", "config", "seed", "commit", "host", "cpu", "cores", "threads",
                            "shard", "trials_in_shard", "trials_run_now", "trials", "started_utc",
                            "wall_time_s", "peak_memory_mib"}) {
      const auto value = keys.find(key);
      if (!value || value->kind() != ConfigNode::Kind::kScalar) continue;
      html += "<tr><th>" + std::string(key) + "</th><td>" + escape_html(value->to_string()) +
              "</td></tr>\n";
    }
    if (const auto libraries = keys.find("libraries")) {
      for (const ConfigOverride& library : read_leaf_overrides(*libraries)) {
        html += "<tr><th>" + escape_html(library.path) + "</th><td>" +
                escape_html(library.value.to_string()) + "</td></tr>\n";
      }
    }
  }
  html +=
      "</table>\n<details><summary>run.yaml as written, with the config and scenarios as run"
      "</summary>\n<pre>" +
      escape_html(y.text) + "</pre></details>\n";
  return html + "</section>\n";
}

// run.yaml's name, else the folder's.
std::string run_name(const std::string& dir, const RunYaml& y) {
  if (y.run) {
    const auto name = MapReader(*y.run).find("name");
    if (name && name->kind() == ConfigNode::Kind::kScalar) return name->to_string();
  }
  return fs::path(dir).lexically_normal().filename().string();
}

}  // namespace

std::string html_report(const std::string& run_dir) {
  require_readable_file(path_in(run_dir, "trials.csv"), "trials table");
  const std::vector<TrialRecord> records = experiment::read_trials_csv(run_dir);
  const RunYaml run_yaml = read_run_yaml(run_dir);
  const std::string name = run_name(run_dir, run_yaml);
  std::ostringstream html;
  html << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta "
          "charset=\"utf-8\">\n<title>sfnn-bench: "
       << escape_html(name) << "</title>\n<style>" << kStyle << "</style>\n</head>\n<body>\n"
       << "<h1>sfnn-bench run: " << escape_html(name) << "</h1>\n<p>" << records.size()
       << " trials. Made by <code>sfnn-bench report</code> from the run folder's files.</p>\n"
       << "<nav><a href=\"#table2\">Table II</a><a href=\"#plots\">Plots</a>"
          "<a href=\"#filmstrips\">Filmstrips</a><a href=\"#trials-section\">Trials</a>"
          "<a href=\"#provenance\">Provenance</a></nav>\n";
  const std::string table2 = markdown_section(run_dir, "table2.md", "table2", "Table II");
  html << (table2.empty() ? "<section id=\"table2\"><h2>Table II</h2><p class=\"missing\">The run "
                            "has no table2.md (its config's reports leave it out).</p></section>\n"
                          : table2);
  html << plots_section(run_dir) << filmstrips_section(run_dir, records);
  html
      << "<section id=\"trials-section\">\n<h2>Every trial</h2>\n<p>Scans: Table II's count (c_max "
         "when the feature was not found). In view: the scan (Table II's count) at which the "
         "ground truth first had the feature in view. Rejected: the candidates each verdict "
         "turned down over the trial's choices. Click a heading to sort.</p>\n"
      << "<div class=\"wide\">" << trial_table_html(run_dir, records) << "</div>\n</section>\n";
  html << markdown_section(run_dir, "difficulty.md", "difficulty", "Difficulty curve")
       << markdown_section(run_dir, "factors.md", "factors", "Factors")
       << markdown_section(run_dir, "calibration.md", "calibration", "Calibration")
       << markdown_section(run_dir, "evidence.md", "evidence", "Evidence");
  html << provenance_section(run_yaml);
  html << "<script>" << kScript << "</script>\n</body>\n</html>\n";
  return html.str();
}

void write_html_report(const std::string& run_dir, const std::string& out) {
  write_text_file(out.empty() ? path_in(run_dir, "report.html") : out, html_report(run_dir));
}

}  // namespace sfnn::report

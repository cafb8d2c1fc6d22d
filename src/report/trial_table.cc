#include "report/trial_table.h"

#include <cctype>
#include <filesystem>
#include <map>
#include <sstream>
#include <stdexcept>
#include <tuple>

#include "core/csv_row.h"
#include "core/error.h"
#include "core/files.h"
#include "core/format.h"

namespace sfnn::report {
namespace fs = std::filesystem;
using experiment::TrialRecord;

std::string escape_html(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&#39;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string trial_filmstrip(const std::string& run_dir, const TrialRecord& r) {
  const std::string stem = r.map + "_" + r.variant + "_start" + std::to_string(r.start);
  for (const fs::path& candidate :
       {fs::path(run_dir) / "filmstrips" / (stem + ".png"),
        fs::path(run_dir) / "filmstrips" / stem / "filmstrip.png",
        fs::path(experiment::trial_dir(run_dir, r.map, r.variant, r.start)) / "filmstrip.png"}) {
    if (fs::is_regular_file(candidate)) return candidate.string();
  }
  return "";
}

std::string filmstrip_anchor(const TrialRecord& r) {
  std::string id = "filmstrip-" + r.map + "-" + r.variant + "-" + std::to_string(r.start);
  for (char& c : id) {
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '-' && c != '_') c = '_';
  }
  return id;
}

namespace {

// The columns of steps.csv the evidence reads, by name; throws DataError for a header without.
struct StepColumns {
  std::size_t map = 0, strategy = 0, start = 0, scan = 0, tunnel = 0, manhole = 0;
  std::vector<std::pair<std::string, std::size_t>> verdicts;  // rejecting ones
};

StepColumns step_columns(const std::string& header, const std::string& file) {
  const std::vector<std::string> names = split(header, ',');
  std::map<std::string, std::size_t> at;
  for (std::size_t i = 0; i < names.size(); ++i) at[names[i]] = i;
  const auto column = [&](const std::string& name) {
    const auto it = at.find(name);
    if (it == at.end()) throw DataError(file + ":1: no column '" + name + "'");
    return it->second;
  };
  StepColumns c{column("map"),
                column("strategy"),
                column("start"),
                column("scan"),
                column("tunnel_visible"),
                column("manhole_visible"),
                {}};
  for (std::size_t i = 0; i < names.size(); ++i) {
    const std::string prefix = "candidates_";
    if (names[i].rfind(prefix, 0) != 0) continue;
    const std::string verdict = names[i].substr(prefix.size());
    if (verdict != "chosen" && verdict != "safe") c.verdicts.emplace_back(verdict, i);
  }
  return c;
}

}  // namespace

std::vector<TrialSteps> trial_steps(const std::string& run_dir,
                                    const std::vector<TrialRecord>& records) {
  std::vector<TrialSteps> steps(records.size());
  const std::string file = path_in(run_dir, "steps.csv");
  if (!fs::is_regular_file(file)) return steps;
  std::map<std::tuple<std::string, std::string, int>, std::size_t> index;
  for (std::size_t i = 0; i < records.size(); ++i) {
    index[{records[i].map, records[i].variant, records[i].start}] = i;
  }
  const std::vector<std::string> lines = split(read_text_file(file, "the run's steps"), '\n');
  if (lines.empty() || lines[0].empty()) return steps;
  const StepColumns c = step_columns(lines[0], file);
  const std::vector<std::string> columns = split(lines[0], ',');
  for (std::size_t l = 1; l < lines.size(); ++l) {
    std::vector<std::string> fields = split(lines[l], ',');
    if (fields.size() <= c.manhole) continue;  // the last, empty line
    const CsvRow cells(std::move(fields), columns, file + ":" + std::to_string(l + 1));
    const auto it = index.find({cells.text(c.map), cells.text(c.strategy), cells.integer(c.start)});
    if (it == index.end()) continue;
    TrialSteps& s = steps[it->second];
    const int count = cells.integer(c.scan) + 1;  // Table II's: the start scan is scan 1
    if (cells.text(c.tunnel) == "1" && s.tunnel_in_view == 0) s.tunnel_in_view = count;
    if (cells.text(c.manhole) == "1" && s.manhole_in_view == 0) s.manhole_in_view = count;
    if (s.rejected.empty()) {
      for (const auto& [name, at] : c.verdicts) s.rejected.emplace_back(name, 0);
    }
    for (std::size_t v = 0; v < c.verdicts.size(); ++v) {
      const std::size_t at = c.verdicts[v].second;
      s.rejected[v].second += cells.text(at).empty() ? 0 : cells.integer(at);
    }
  }
  return steps;
}

namespace {

std::string in_view(int scan) { return scan > 0 ? std::to_string(scan) : ""; }

std::string rejected_text(const TrialSteps& s) {
  std::string text;
  for (const auto& [verdict, n] : s.rejected) {
    if (n > 0) text += (text.empty() ? "" : ", ") + verdict + " " + std::to_string(n);
  }
  return text;
}

}  // namespace

std::string trial_table_html(const std::string& run_dir, const std::vector<TrialRecord>& records) {
  const std::vector<TrialSteps> steps = trial_steps(run_dir, records);
  std::ostringstream html;
  // data-type: how the page's script compares a column's cells.
  const std::vector<std::pair<const char*, const char*>> columns = {{"map", "text"},
                                                                    {"scene", "number"},
                                                                    {"strategy", "text"},
                                                                    {"start", "number"},
                                                                    {"scans", "number"},
                                                                    {"scans taken", "number"},
                                                                    {"end", "text"},
                                                                    {"found", "text"},
                                                                    {"tunnel in view", "number"},
                                                                    {"manhole in view", "number"},
                                                                    {"rejected", "text"},
                                                                    {"collisions", "number"},
                                                                    {"false detections", "number"},
                                                                    {"min distance m", "number"},
                                                                    {"protocol", "text"},
                                                                    {"k", "number"},
                                                                    {"difficulty", "text"},
                                                                    {"filmstrip", "text"}};
  html << "<table id=\"trials\" class=\"sortable\">\n<thead><tr>";
  for (const auto& [name, type] : columns) {
    html << "<th data-type=\"" << type << "\" title=\"sort by " << name << "\">" << name << "</th>";
  }
  html << "</tr></thead>\n<tbody>\n";
  for (std::size_t i = 0; i < records.size(); ++i) {
    const TrialRecord& r = records[i];
    const std::string film = trial_filmstrip(run_dir, r);
    const std::vector<std::string> cells = {
        r.map,
        std::to_string(r.scene),
        r.variant,
        std::to_string(r.start),
        std::to_string(r.scans_table2),
        std::to_string(r.scans),
        exploration::to_string(r.end),
        r.found,
        in_view(steps[i].tunnel_in_view),
        in_view(steps[i].manhole_in_view),
        rejected_text(steps[i]),
        std::to_string(r.collisions),
        std::to_string(r.false_detections),
        format_significant(r.min_distance, 3),
        r.protocol,
        r.protocol == "near_feature" ? std::to_string(r.steps) : "",
        r.difficulty};
    html << "<tr>";
    for (const std::string& cell : cells) html << "<td>" << escape_html(cell) << "</td>";
    html << "<td>";
    if (!film.empty()) html << "<a href=\"#" << filmstrip_anchor(r) << "\">filmstrip</a>";
    html << "</td></tr>\n";
  }
  html << "</tbody>\n</table>\n";
  return html.str();
}

}  // namespace sfnn::report

#include "study/records.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <set>
#include <sstream>

#include "core/csv_row.h"
#include "core/error.h"
#include "core/files.h"
#include "core/format.h"
#include "robot/kinematics.h"

namespace sfnn::experiment {
namespace fs = std::filesystem;

std::string keyed_rows(const std::string& csv, const std::string& key, bool header,
                       const std::string& key_header) {
  std::ostringstream out;
  const std::vector<std::string> lines = split(csv, '\n');
  for (std::size_t i = 0; i < lines.size(); ++i) {
    if (lines[i].empty()) continue;
    if (i == 0) {
      if (header) out << key_header << ',' << lines[i] << '\n';
      continue;
    }
    out << key << ',' << lines[i] << '\n';
  }
  return out.str();
}

namespace {

std::string join_degrees(const std::vector<double>& q) {
  std::string text;
  for (std::size_t i = 0; i < q.size(); ++i) text += (i ? ";" : "") + format_significant(q[i]);
  return text;
}

constexpr std::size_t kFields = 20;
// trials.csv before a map could hold several scenes: no `scene` column (every scene 0).
constexpr std::size_t kFieldsWithoutScene = 19;

}  // namespace

std::string TrialRecord::csv_header() {
  return "map,scene,paper_map,strategy,registered_strategy,start,seed,c_max,scans,scans_table2,"
         "found,end,"
         "false_detections,collisions,min_distance_m,q_start_deg,protocol,steps,source_q_deg,"
         "difficulty";
}

std::string TrialRecord::csv_row() const {
  std::ostringstream row;
  row << map << ',' << scene << ',' << paper_map << ',' << variant << ',' << strategy << ','
      << start << ',' << seed << ',' << c_max << ',' << scans << ',' << scans_table2 << ',' << found
      << ',' << to_string(end) << ',' << false_detections << ',' << collisions << ','
      << (std::isfinite(min_distance) ? format_significant(min_distance) : "") << ','
      << join_degrees(q_start_deg) << ',' << protocol << ',' << steps << ','
      << join_degrees(source_deg) << ',' << difficulty;
  return row.str();
}

TrialRecord TrialRecord::from_csv_row(const std::string& row, const std::string& where) {
  static const std::vector<std::string> columns = split(csv_header(), ',');
  std::vector<std::string> fields = split(row, ',');
  if (fields.size() == kFieldsWithoutScene) fields.insert(fields.begin() + 1, "0");
  if (fields.size() != kFields) {
    throw DataError(where + ": expected " + std::to_string(kFields) + " fields, got " +
                    std::to_string(fields.size()));
  }
  const CsvRow c(std::move(fields), columns, where);
  TrialRecord r;
  r.map = c.text(0);
  r.scene = c.integer(1);
  r.paper_map = c.text(2);
  r.variant = c.text(3);
  r.strategy = c.text(4);
  r.start = c.integer(5);
  r.seed = c.unsigned_integer(6);
  r.c_max = c.integer(7);
  r.scans = c.integer(8);
  r.scans_table2 = c.integer(9);
  r.found = c.text(10);
  const auto end = value_of(exploration::trial_ends(), c.text(11));
  if (!end) c.fail(11, "one of " + joined_names(exploration::trial_ends()));
  r.end = *end;
  r.false_detections = c.integer(12);
  r.collisions = c.integer(13);
  r.min_distance = c.text(14).empty() ? std::numeric_limits<double>::infinity() : c.number(14);
  r.q_start_deg = c.numbers(15, ';');
  r.protocol = c.text(16);
  r.steps = c.integer(17);
  r.source_deg = c.numbers(18, ';');
  r.difficulty = c.text(19);
  return r;
}

std::string trial_dir(const std::string& root, const std::string& map, const std::string& variant,
                      int start) {
  return (fs::path(root) / "trials" / map / variant / ("start_" + std::to_string(start))).string();
}

std::vector<RunMap> run_maps(const RunConfig& config) {
  std::vector<RunMap> maps;
  for (const MapEntry& entry : config.maps) {
    RunMap m;
    m.entry = &entry;
    m.scenario = scene_scenario(map_scenario(entry), entry, 0);
    m.label = map_label(entry, m.scenario);
    const int all = m.scenario.start_count();
    m.scenes = entry.family_file.empty() ? 1 : entry.scenes;
    if (entry.starts > all) {
      const bool listed = m.scenario.starts.kind == StartProtocolKind::kListed;
      throw DataError(config.source + ": map '" + m.label +
                      "' asks for starts: " + std::to_string(entry.starts) +
                      ", and its scenario makes " + std::to_string(all) +
                      (listed ? " (its listed protocol makes one start a pose given)"
                              : " (its set: may give more: {starts.count: " +
                                    std::to_string(entry.starts) + "})"));
    }
    m.starts_per_scene = entry.starts > 0 ? entry.starts : all;
    m.starts = m.scenes * m.starts_per_scene;
    maps.push_back(std::move(m));
  }
  std::set<std::string> labels;
  for (const RunMap& m : maps) {
    if (!labels.insert(m.label).second) {
      throw DataError(config.source + ": two maps are labelled '" + m.label +
                      "': give each map of one scenario its own label:");
    }
  }
  const auto require = [&](const std::string& label, const std::string& who) {
    if (labels.count(label)) return;
    std::string known;
    for (const std::string& l : labels) known += (known.empty() ? "" : ", ") + l;
    throw DataError(config.source + ": " + who + " names map '" + label +
                    "', which the run has not (its maps: " + known + ")");
  };
  for (const Variant& v : config.variants) {
    if (!v.factor.empty()) continue;
    for (const std::string& label : v.maps) require(label, "variant '" + v.name + "'");
  }
  for (const std::string& label : config.factor_maps) require(label, "factors");
  return maps;
}

namespace {

// visit(map label, variant, start, its folder) for each trial of the run, in the tables' order.
template <typename Visit>
void for_each_trial(const RunConfig& config, const std::string& dir, Visit&& visit) {
  for (const RunMap& m : run_maps(config)) {
    for (int k = 0; k < m.starts; ++k) {
      for (const Variant& v : config.variants) {
        if (v.runs_on(m.label)) visit(m.label, v.name, k, trial_dir(dir, m.label, v.name, k));
      }
    }
  }
}

}  // namespace

std::vector<TrialRecord> read_trial_records(const RunConfig& config, const std::string& dir) {
  std::vector<TrialRecord> records;
  for_each_trial(
      config, dir,
      [&](const std::string& map, const std::string& variant, int start,
          const std::string& folder) {
        const std::string file = folder + "/record.csv";
        if (!fs::exists(file)) return;
        const std::vector<std::string> lines = split(read_text_file(file, "trial record"), '\n');
        if (lines.size() < 2) throw DataError(file + ": expected a header and a row");
        TrialRecord r = TrialRecord::from_csv_row(lines[1], file + ":2");
        // The tables find a trial's other files by its record: one copied into another
        // trial's folder would send them to files that are not its own.
        if (r.map != map || r.variant != variant || r.start != start) {
          throw DataError(file + ":2: the record of map '" + r.map + "', strategy '" + r.variant +
                          "', start " + std::to_string(r.start) + ", in the folder of map '" + map +
                          "', strategy '" + variant + "', start " + std::to_string(start));
        }
        records.push_back(std::move(r));
      });
  return records;
}

TrialFolders trial_folders(const RunConfig& config, const std::string& dir) {
  TrialFolders folders;
  for_each_trial(config, dir,
                 [&](const std::string&, const std::string&, int, const std::string& folder) {
                   ++folders.all;
                   if (!fs::exists(folder + "/record.csv")) folders.missing.push_back(folder);
                 });
  return folders;
}

std::vector<TrialRecord> read_trials_csv(const std::string& dir) {
  std::vector<TrialRecord> rows;
  const std::vector<std::string> lines =
      split(read_text_file(dir + "/trials.csv", "trials table"), '\n');
  for (std::size_t i = 1; i < lines.size(); ++i) {
    if (!lines[i].empty()) {
      rows.push_back(
          TrialRecord::from_csv_row(lines[i], dir + "/trials.csv:" + std::to_string(i + 1)));
    }
  }
  return rows;
}

std::string trials_csv(const std::vector<TrialRecord>& records) {
  std::string csv = TrialRecord::csv_header() + "\n";
  for (const TrialRecord& r : records) csv += r.csv_row() + "\n";
  return csv;
}

std::vector<const TrialRecord*> select(const std::vector<TrialRecord>& records,
                                       const std::string& map, const std::string& variant) {
  std::vector<const TrialRecord*> out;
  for (const TrialRecord& r : records) {
    if (r.map == map && r.variant == variant) out.push_back(&r);
  }
  return out;
}

std::vector<std::string> map_names(const std::vector<TrialRecord>& records) {
  std::vector<std::string> names;
  for (const TrialRecord& r : records) {
    if (std::find(names.begin(), names.end(), r.map) == names.end()) names.push_back(r.map);
  }
  return names;
}

std::vector<double> table2_scans(const std::vector<const TrialRecord*>& rows,
                                 bool no_candidate_as_scans) {
  std::vector<double> scans;
  for (const TrialRecord* r : rows) {
    const bool early = r->end == exploration::TrialEnd::kNoCandidate;
    scans.push_back(no_candidate_as_scans && early ? r->scans : r->scans_table2);
  }
  return scans;
}

std::vector<double> successes(const std::vector<const TrialRecord*>& rows) {
  std::vector<double> found;
  for (const TrialRecord* r : rows) found.push_back(r->end == exploration::TrialEnd::kFound);
  return found;
}

TrialRecord record_of(const TrialRun& run, const RunMap& map, const std::string& variant,
                      const LoadedScenario& loaded, int start_index, const StartPose& start) {
  TrialRecord r;
  r.map = map.label;
  r.scene = map.scene_of(start_index);
  r.paper_map = map.entry->paper_map;
  r.variant = variant;
  r.strategy = run.strategy;
  r.start = start_index;
  r.seed = run.seed;
  r.c_max = loaded.scenario.c_max;
  r.scans = run.result.scans;
  const bool found = run.result.end == exploration::TrialEnd::kFound;
  r.scans_table2 = found ? run.result.scans : r.c_max;
  r.found = run.result.found.empty() ? "none" : run.result.found;
  r.end = run.result.end;
  r.false_detections = run.false_detections();
  r.collisions = run.collisions();
  r.min_distance = std::numeric_limits<double>::infinity();
  for (const MoveAudit& m : run.moves) r.min_distance = std::min(r.min_distance, m.min_distance);
  r.q_start_deg = robot::q_to_degrees(run.q_start);
  r.protocol = to_string(start.protocol);
  r.steps = start.steps;
  if (start.source_deg) r.source_deg = *start.source_deg;
  r.difficulty = start.difficulty_text();
  return r;
}

}  // namespace sfnn::experiment

#include "study/table2_report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>
#include <sstream>

#include "core/error.h"
#include "core/files.h"
#include "core/format.h"
#include "core/random.h"
#include "study/statistics.h"

namespace sfnn::experiment {

std::map<std::pair<std::string, std::string>, PaperValue> read_paper_table(
    const std::string& file) {
  std::map<std::pair<std::string, std::string>, PaperValue> values;
  if (file.empty()) return values;
  const std::vector<std::string> lines = split(read_text_file(file, "paper table"), '\n');
  for (std::size_t i = 1; i < lines.size(); ++i) {
    if (lines[i].empty() || lines[i][0] == '#') continue;
    const std::vector<std::string> c = split(lines[i], ',');
    if (c.size() != 4) {
      throw DataError(file + ":" + std::to_string(i + 1) + ": expected strategy,map,mean,sd");
    }
    PaperValue v;
    try {
      if (!c[2].empty()) v.mean = std::stod(c[2]);
      if (!c[3].empty()) v.sd = std::stod(c[3]);
    } catch (const std::logic_error&) {
      throw DataError(file + ":" + std::to_string(i + 1) +
                      ": mean and sd must be numbers or empty");
    }
    values[{c[0], c[1]}] = v;
  }
  return values;
}

namespace {

std::string mean_sd(double mean, double sd) {
  if (std::isnan(mean)) return "N/A";
  char text[64];
  if (std::isnan(sd)) {
    std::snprintf(text, sizeof text, "%.1f", mean);
  } else {
    std::snprintf(text, sizeof text, "%.1f (%.1f)", mean, sd);
  }
  return text;
}

}  // namespace

Pooled pooled(const RunConfig& config, const std::vector<const TrialRecord*>& rows,
              const std::string& map, const std::string& variant) {
  std::map<int, std::vector<const TrialRecord*>> by_scene;
  for (const TrialRecord* r : rows) by_scene[r->scene].push_back(r);
  std::vector<std::vector<double>> scans, found;
  for (const auto& [scene, mine] : by_scene) {
    scans.push_back(table2_scans(mine));
    found.push_back(successes(mine));
  }
  const std::uint64_t seed = derive_seed(config.seed, {"bootstrap", map, variant});
  Pooled p;
  p.scenes = static_cast<int>(by_scene.size());
  p.success = two_level_bootstrap_mean_interval(found, kIntervalLevel, kBootstrapResamples, seed);
  p.mean =
      two_level_bootstrap_mean_interval(scans, kIntervalLevel, kBootstrapResamples, mix64(seed));
  p.scene_share = between_cluster_share(scans);
  return p;
}

std::string summary_csv(const RunConfig& config, const std::vector<TrialRecord>& records) {
  std::ostringstream csv;
  csv << "map,paper_map,strategy,n,mean,sd,median,q1,q3,iqr,found,success_rate,censored_c_max,"
         "no_candidate,collisions,false_detections,scenes,mean_lo,mean_hi,success_lo,success_hi,"
         "scene_share\n";
  for (const std::string& map : map_names(records)) {
    for (const Variant& v : config.variants) {
      const auto rows = select(records, map, v.name);
      if (rows.empty()) continue;
      std::vector<double> scans;
      int found = 0, censored = 0, stuck = 0, collisions = 0, false_detections = 0;
      for (const TrialRecord* r : rows) {
        scans.push_back(r->scans_table2);
        found += r->end == exploration::TrialEnd::kFound;
        censored += r->end == exploration::TrialEnd::kMaxScans;
        stuck += r->end == exploration::TrialEnd::kNoCandidate;
        collisions += r->collisions;
        false_detections += r->false_detections;
      }
      const Summary s = summarise(scans);
      csv << map << ',' << rows.front()->paper_map << ',' << v.name << ',' << s.count << ','
          << format_significant(s.mean) << ',' << format_significant(s.sd) << ','
          << format_significant(s.median) << ',' << format_significant(s.q1) << ','
          << format_significant(s.q3) << ',' << format_significant(s.q3 - s.q1) << ',' << found
          << ','
          << format_significant(static_cast<double>(found) / static_cast<double>(rows.size()))
          << ',' << censored << ',' << stuck << ',' << collisions << ',' << false_detections;
      const Pooled p = pooled(config, rows, map, v.name);
      csv << ',' << p.scenes << ',' << format_significant(p.mean.lo) << ','
          << format_significant(p.mean.hi) << ',' << format_significant(p.success.lo) << ','
          << format_significant(p.success.hi) << ',' << format_significant(p.scene_share) << '\n';
    }
  }
  return csv.str();
}

std::string signed_rank_text(const std::vector<double>& x, const std::vector<double>& y) {
  if (x.empty()) return "-";
  const SignedRankTest t = wilcoxon_signed_rank(x, y);
  double diff = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) diff += x[i] - y[i];
  char text[96];
  std::snprintf(text, sizeof text, "p = %.3g (n = %d), %+.1f", t.p, t.n,
                diff / static_cast<double>(x.size()));
  return text;
}

namespace {

// "| first | a: map | ... |" and the rule below it.
void table_head(std::ostringstream& md, const std::string& first,
                const std::vector<std::string>& columns) {
  md << "| " << first << " |";
  for (const std::string& c : columns) md << ' ' << c << " |";
  md << "\n|---|";
  for (std::size_t i = 0; i < columns.size(); ++i) md << "---|";
  md << '\n';
}

std::string paper_letter(const std::vector<TrialRecord>& records, const std::string& map) {
  for (const TrialRecord& r : records) {
    if (r.map == map) return r.paper_map;
  }
  return "";
}

// "mean (sd), found k/n" of one strategy on one map.
std::string ours_cell(const std::vector<TrialRecord>& records, const std::string& map,
                      const std::string& variant) {
  const auto rows = select(records, map, variant);
  if (rows.empty()) return "-";
  std::vector<double> scans;
  int found = 0;
  for (const TrialRecord* r : rows) {
    scans.push_back(r->scans_table2);
    found += r->end == exploration::TrialEnd::kFound;
  }
  const Summary s = summarise(scans);
  return mean_sd(s.mean, s.sd) + ", found " + std::to_string(found) + "/" +
         std::to_string(rows.size());
}

// The baseline against `other` on the starts both ran.
std::string wilcoxon_cell(const std::vector<TrialRecord>& records, const std::string& map,
                          const std::string& baseline, const std::string& other) {
  const auto others = select(records, map, other);
  std::vector<double> x, y;
  for (const TrialRecord* b : select(records, map, baseline)) {
    for (const TrialRecord* o : others) {
      if (o->start == b->start) {
        x.push_back(b->scans_table2);
        y.push_back(o->scans_table2);
      }
    }
  }
  return signed_rank_text(x, y);
}

int scene_count(const std::vector<TrialRecord>& records, const std::string& map) {
  std::set<int> scenes;
  for (const TrialRecord& r : records) {
    if (r.map == map) scenes.insert(r.scene);
  }
  return static_cast<int>(scenes.size());
}

// For the maps of several scenes (a family's): each strategy's pooled mean and success with their
// two-level intervals, and the share of the variance between scenes.
void pooled_table(std::ostringstream& md, const RunConfig& config,
                  const std::vector<TrialRecord>& records, const std::vector<std::string>& maps,
                  const std::vector<std::string>& columns) {
  std::vector<std::string> pooled_maps, pooled_columns;
  for (std::size_t i = 0; i < maps.size(); ++i) {
    if (scene_count(records, maps[i]) > 1) {
      pooled_maps.push_back(maps[i]);
      pooled_columns.push_back(columns[i]);
    }
  }
  if (pooled_maps.empty()) return;
  md << "\nPooled over the scenes of each map drawn from a family: the mean scans and the "
        "success rate with their "
     << static_cast<int>(kIntervalLevel * 100)
     << " % intervals by a two-level bootstrap (the scenes drawn with replacement, then each "
        "drawn scene's starts with replacement, "
     << kBootstrapResamples
     << " resamples), and the scene share: the share of the scans' variance that lies between "
        "scenes rather than between the starts of one scene (a random-intercept model, its "
        "variance components by one-way ANOVA):\n\n";
  table_head(md, "strategy", pooled_columns);
  for (const Variant& v : config.variants) {
    const bool any_run =
        std::any_of(pooled_maps.begin(), pooled_maps.end(),
                    [&](const std::string& m) { return !select(records, m, v.name).empty(); });
    if (!any_run) continue;
    md << "| " << v.name << " |";
    for (const std::string& m : pooled_maps) {
      const auto rows = select(records, m, v.name);
      if (rows.empty()) {
        md << " - |";
        continue;
      }
      const Pooled p = pooled(config, rows, m, v.name);
      const double rate = mean_of(successes(rows));
      md << ' ' << format_fixed(mean_of(table2_scans(rows)), 1) << " ["
         << format_fixed(p.mean.lo, 1) << ", " << format_fixed(p.mean.hi, 1) << "], success "
         << format_fixed(rate, 2) << " [" << format_fixed(p.success.lo, 2) << ", "
         << format_fixed(p.success.hi, 2) << "], scene share "
         << (std::isnan(p.scene_share) ? "-" : format_fixed(p.scene_share, 2)) << " |";
    }
    md << '\n';
  }
}

// One Table II over `maps`: ours beside the paper's, then the paired tests.
void one_table(std::ostringstream& md, const RunConfig& config,
               const std::vector<TrialRecord>& records, const std::vector<std::string>& maps) {
  const auto paper = read_paper_table(config.paper_table);
  std::vector<std::string> columns;
  for (const std::string& m : maps) {
    const std::string letter = paper_letter(records, m);
    const int scenes = scene_count(records, m);
    columns.push_back((letter.empty() ? "" : letter + ": ") + m +
                      (scenes > 1 ? " (" + std::to_string(scenes) + " scenes)" : ""));
  }
  table_head(md, "strategy", columns);
  std::vector<const Variant*> shown;
  for (const Variant& v : config.variants) {
    const bool any_run = std::any_of(maps.begin(), maps.end(), [&](const std::string& m) {
      return !select(records, m, v.name).empty();
    });
    if (!any_run) continue;
    shown.push_back(&v);
    md << "| " << v.name << " |";
    for (const std::string& m : maps) md << ' ' << ours_cell(records, m, v.name) << " |";
    md << '\n';
    // The paper's row, for the strategies it ran (N/A on the maps it did not run them on).
    std::vector<std::string> cells;
    bool any = false;
    for (const std::string& m : maps) {
      const auto it = paper.find({v.name, paper_letter(records, m)});
      any = any || it != paper.end();
      cells.push_back(it == paper.end() ? "N/A" : mean_sd(it->second.mean, it->second.sd));
    }
    if (any) {
      md << "| " << v.name << " (paper) |";
      for (const std::string& cell : cells) md << ' ' << cell << " |";
      md << '\n';
    }
  }
  md << "\nPaired two-sided Wilcoxon signed-rank test of " << config.baseline
     << " against each other strategy on the same starts (exact p; n: starts whose counts "
        "differ; mean difference "
     << config.baseline << " - other, negative when " << config.baseline << " needs fewer):\n\n";
  table_head(md, "against", maps);
  for (const Variant* v : shown) {
    if (v->name == config.baseline) continue;
    md << "| " << v->name << " |";
    for (const std::string& m : maps) {
      md << ' ' << wilcoxon_cell(records, m, config.baseline, v->name) << " |";
    }
    md << '\n';
  }
  pooled_table(md, config, records, maps, columns);
}

// The maps of each table, in the order of the config's tables (the maps of no named table
// first, as one table); a config without tables has one.
std::vector<std::pair<const TableSpec*, std::vector<std::string>>> table_maps(
    const RunConfig& config, const std::vector<TrialRecord>& records) {
  std::vector<std::pair<const TableSpec*, std::vector<std::string>>> tables;
  const std::vector<std::string> maps = map_names(records);
  if (config.tables.empty()) return {{nullptr, maps}};
  std::map<std::string, std::string> table_of;  // label -> table name
  for (const RunMap& m : run_maps(config)) table_of[m.label] = m.entry->table;
  std::vector<std::string> unnamed;
  for (const std::string& m : maps) {
    if (table_of[m].empty()) unnamed.push_back(m);
  }
  if (!unnamed.empty()) tables.push_back({nullptr, unnamed});
  for (const TableSpec& t : config.tables) {
    std::vector<std::string> mine;
    for (const std::string& m : maps) {
      if (table_of[m] == t.name) mine.push_back(m);
    }
    if (!mine.empty()) tables.push_back({&t, mine});
  }
  return tables;
}

}  // namespace

std::string table2_md(const RunConfig& config, const std::vector<TrialRecord>& records) {
  std::ostringstream md;
  md << "# " << config.name << ": scans until the key feature is detected\n\n";
  md << "Mean (SD) of the scans per trial, as the paper's Table II counts them: the start scan is "
        "scan 1, and a trial that does not find the tunnel or manhole (in c_max scans, or "
        "ending early with no candidate left) is recorded as c_max. Ours over the starts of "
        "each map (the same starts for every strategy); the paper's in the row below each strategy "
        "it ran, N/A on the maps it did not run it on. Seed "
     << config.seed << ", " << records.size() << " trials. Made by `sfnn-bench run "
     << config.source << "`.\n";
  const auto failed = std::count_if(records.begin(), records.end(), [](const TrialRecord& r) {
    return r.end == exploration::TrialEnd::kStrategyFailed;
  });
  if (failed > 0) {
    md << "\n**" << failed << " trial(s) ended because their strategy failed** (`end` "
       << exploration::to_string(exploration::TrialEnd::kStrategyFailed)
       << " in trials.csv, counted as c_max here; each trial's trial.yaml says why).\n";
  }
  for (const auto& [table, maps] : table_maps(config, records)) {
    if (table) {
      md << "\n## " << table->title << "\n";
      if (!table->note.empty()) md << '\n' << table->note << '\n';
    }
    md << '\n';
    one_table(md, config, records, maps);
  }
  return md.str();
}

}  // namespace sfnn::experiment

#include "study/difficulty_report.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <limits>
#include <map>
#include <sstream>
#include <tuple>

#include "core/error.h"
#include "core/format.h"
#include "core/random.h"
#include "study/statistics.h"
#include "study/table2_report.h"

namespace sfnn::experiment {

namespace {

// One row of the curve: a map (a scene at one start protocol) and a strategy.
struct CurveRow {
  const RunMap* map = nullptr;
  std::string paper_map, protocol, strategy;
  int steps = 0;
  std::size_t n = 0;
  int found = 0;
  double success_rate = 0, mean = 0, median = 0;
  Interval success, mean_interval;
  // The starts by their measured difficulty: moves 0 to 3 (the search's deepest bound), more
  // than the map's search depth, and not measured (depth 0).
  int depth = 0;
  std::array<int, kMaxDifficultyDepth + 1> by_moves{};
  int beyond = 0, unmeasured = 0;
};

std::vector<CurveRow> curve_rows(const RunConfig& config, const std::vector<TrialRecord>& records,
                                 const std::vector<RunMap>& maps) {
  std::vector<CurveRow> curve;
  for (const RunMap& m : maps) {
    for (const Variant& v : config.variants) {
      if (!v.factor.empty()) continue;
      const auto rows = select(records, m.label, v.name);
      if (rows.empty()) continue;
      const std::vector<double> scans = table2_scans(rows);
      const std::vector<double> found = successes(rows);
      const Pooled intervals = pooled(config, rows, m.label, v.name);
      CurveRow c;
      c.map = &m;
      c.paper_map = rows.front()->paper_map;
      c.protocol = rows.front()->protocol;
      c.steps = rows.front()->steps;
      c.strategy = v.name;
      c.n = rows.size();
      c.success_rate = mean_of(found);
      c.found = static_cast<int>(c.success_rate * static_cast<double>(rows.size()) + 0.5);
      c.mean = mean_of(scans);
      c.median = summarise(scans).median;
      c.success = intervals.success;
      c.mean_interval = intervals.mean;
      c.depth = m.scenario.starts.difficulty_depth;
      for (const TrialRecord* r : rows) {
        if (r->difficulty.empty()) {
          ++c.unmeasured;
        } else if (r->difficulty[0] == '>') {
          ++c.beyond;
        } else {
          // Whole moves, digits only: the records may come back from a user's files.
          const std::string& text = r->difficulty;
          const bool digits = text.size() <= 2 &&
                              std::all_of(text.begin(), text.end(),
                                          [](unsigned char ch) { return std::isdigit(ch) != 0; });
          const int moves = digits ? std::stoi(text) : -1;
          if (moves < 0 || moves > kMaxDifficultyDepth) {
            throw DataError("trial " + r->map + "/" + r->variant + "/" + std::to_string(r->start) +
                            ": difficulty '" + r->difficulty + "' is not 0 to " +
                            std::to_string(kMaxDifficultyDepth) + " moves");
          }
          ++c.by_moves[static_cast<std::size_t>(moves)];
        }
      }
      curve.push_back(std::move(c));
    }
  }
  return curve;
}

// A column of the markdown curve: near_feature by its k, then uniform, then listed starts.
std::string column_of(const CurveRow& c) {
  return c.protocol == "near_feature" ? "k = " + std::to_string(c.steps) : c.protocol;
}

int column_rank(const CurveRow& c) {
  if (c.protocol == "near_feature") return c.steps;
  return c.protocol == "uniform" ? 1000000 : 1000001;
}

// The markdown curve's layout. Rows: per scene (in the run's order) each strategy, then the
// starts' difficulty. Columns: the start protocols, in order of k; a second map of one scene at
// one protocol gets a column of its own, named by its label.
struct CurveTable {
  std::vector<std::string> scenes;
  std::vector<std::string> columns;
  std::map<std::string, std::string> prefix;  // scene -> its rows' name: the paper's letter
  // By scene, strategy and column.
  std::map<std::tuple<std::string, std::string, std::string>, const CurveRow*> cell;
  // A scene's first row in each column, for its starts: every strategy's are the same starts.
  std::map<std::pair<std::string, std::string>, const CurveRow*> first;
  std::vector<const CurveRow*> starts(const std::string& scene) const {
    std::vector<const CurveRow*> row;
    for (const std::string& column : columns) {
      const auto it = first.find({scene, column});
      row.push_back(it == first.end() ? nullptr : it->second);
    }
    return row;
  }
};

CurveTable curve_table(const std::vector<CurveRow>& curve) {
  CurveTable t;
  std::vector<std::pair<int, std::string>> ranked;
  std::map<std::pair<std::string, std::string>, std::string> column_of_map;  // scene, label
  for (const CurveRow& c : curve) {
    const std::string& scene = c.map->scenario.name;
    if (std::find(t.scenes.begin(), t.scenes.end(), scene) == t.scenes.end()) {
      t.scenes.push_back(scene);
    }
    t.prefix[scene] = c.paper_map.empty() ? scene : c.paper_map;
    auto [at, fresh] = column_of_map.insert({{scene, c.map->label}, column_of(c)});
    if (fresh) {
      for (const auto& [key, taken] : column_of_map) {
        if (key.first == scene && key.second != c.map->label && taken == at->second) {
          at->second = c.map->label;
        }
      }
      const std::pair<int, std::string> column{
          at->second == c.map->label ? 2000000 : column_rank(c), at->second};
      if (std::find(ranked.begin(), ranked.end(), column) == ranked.end()) {
        ranked.push_back(column);
      }
    }
    t.cell[{scene, c.strategy, at->second}] = &c;
    t.first.insert({{scene, at->second}, &c});
  }
  std::stable_sort(ranked.begin(), ranked.end());
  for (const auto& column : ranked) t.columns.push_back(column.second);
  return t;
}

// A scene's starts by their difficulty: "1 / 2 / >2" when every map of the scene searched to
// one depth, with 0 first if any start showed the feature itself; else each count named.
void write_starts_row(std::ostringstream& md, const std::string& prefix,
                      const std::vector<const CurveRow*>& of_scene) {
  int depth = -1;
  bool same_depth = true, any_zero = false;
  for (const CurveRow* c : of_scene) {
    if (c == nullptr || c->depth == 0) continue;
    same_depth = same_depth && (depth < 0 || c->depth == depth);
    depth = c->depth;
    any_zero = any_zero || c->by_moves[0] > 0;
  }
  const bool plain = same_depth && depth > 0;
  const int first = any_zero ? 0 : 1;
  md << "| " << prefix << "starts ";
  if (plain) {
    for (int d = first; d <= depth; ++d) md << d << " / ";
    md << '>' << depth << ' ';
  }
  md << "moves from a detecting view |";
  for (const CurveRow* c : of_scene) {
    if (c == nullptr) {
      md << " - |";
      continue;
    }
    std::vector<std::string> counts;
    for (int d = plain ? first : 0; d <= c->depth; ++d) {
      const int n = c->by_moves[static_cast<std::size_t>(d)];
      if (plain) {
        counts.push_back(std::to_string(n));
      } else if (n > 0) {
        counts.push_back(std::to_string(d) + ": " + std::to_string(n));
      }
    }
    if (c->depth > 0) {
      counts.push_back(plain ? std::to_string(c->beyond)
                             : ">" + std::to_string(c->depth) + ": " + std::to_string(c->beyond));
    }
    if (c->unmeasured > 0) counts.push_back(std::to_string(c->unmeasured) + " unmeasured");
    md << ' ';
    for (std::size_t i = 0; i < counts.size(); ++i) {
      md << (i == 0 ? "" : plain ? " / " : ", ") << counts[i];
    }
    md << " |";
  }
  md << '\n';
}

std::string csv_of(const std::vector<CurveRow>& curve) {
  std::ostringstream csv;
  csv << "map,scenario,paper_map,protocol,steps,strategy,n,found,success_rate,success_lo,"
         "success_hi,mean_scans,mean_lo,mean_hi,median_scans,difficulty_depth,difficulty_0,"
         "difficulty_1,difficulty_2,difficulty_3,difficulty_beyond,difficulty_unmeasured\n";
  for (const CurveRow& c : curve) {
    csv << c.map->label << ',' << c.map->scenario.name << ',' << c.paper_map << ',' << c.protocol
        << ',' << c.steps << ',' << c.strategy << ',' << c.n << ',' << c.found << ','
        << format_significant(c.success_rate) << ',' << format_significant(c.success.lo) << ','
        << format_significant(c.success.hi) << ',' << format_significant(c.mean) << ','
        << format_significant(c.mean_interval.lo) << ',' << format_significant(c.mean_interval.hi)
        << ',' << format_significant(c.median) << ',' << c.depth;
    for (const int n : c.by_moves) csv << ',' << n;
    csv << ',' << c.beyond << ',' << c.unmeasured << '\n';
  }
  return csv.str();
}

std::string md_of(const RunConfig& config, const std::vector<CurveRow>& curve) {
  const CurveTable t = curve_table(curve);
  std::ostringstream md;
  md << "## The difficulty curve\n\nMade by `sfnn-bench run " << config.source
     << "` (difficulty.csv, the same numbers). Each strategy from the same starts at each start "
        "protocol: mean scans as Table II counts them [95 % percentile-bootstrap interval over the "
        "starts], found / starts; and how far the starts are, the fewest of Algorithm 1's moves "
        "to a pose whose ideal scan shows the feature (by a breadth-first search to the "
        "scenario's difficulty_depth, more than it past that). Seed "
     << config.seed << ".\n\n| map, strategy |";
  for (const std::string& column : t.columns) md << ' ' << column << " |";
  md << "\n|---|";
  for (std::size_t i = 0; i < t.columns.size(); ++i) md << "---|";
  md << '\n';
  for (const std::string& scene : t.scenes) {
    const std::string prefix = t.prefix.at(scene) + ": ";
    for (const Variant& v : config.variants) {
      if (!v.factor.empty()) continue;
      bool any = false;
      std::ostringstream row;
      row << "| " << prefix << v.name << " |";
      for (const std::string& column : t.columns) {
        const auto it = t.cell.find({scene, v.name, column});
        if (it == t.cell.end()) {
          row << " - |";
          continue;
        }
        const CurveRow& c = *it->second;
        any = true;
        row << ' ' << format_fixed(c.mean, 1) << " [" << format_fixed(c.mean_interval.lo, 1) << ", "
            << format_fixed(c.mean_interval.hi, 1) << "], " << c.found << '/' << c.n << " |";
      }
      if (any) md << row.str() << '\n';
    }
    write_starts_row(md, prefix, t.starts(scene));
  }
  return md.str();
}

}  // namespace

DifficultyReports difficulty_reports(const RunConfig& config,
                                     const std::vector<TrialRecord>& records) {
  const std::vector<RunMap> maps = run_maps(config);
  const std::vector<CurveRow> curve = curve_rows(config, records, maps);
  return {csv_of(curve), md_of(config, curve)};
}

std::string difficulty_csv(const RunConfig& config, const std::vector<TrialRecord>& records) {
  return difficulty_reports(config, records).csv;
}

std::string difficulty_md(const RunConfig& config, const std::vector<TrialRecord>& records) {
  return difficulty_reports(config, records).md;
}

namespace {

// One near_feature map of the baseline: its k and the baseline's scans there.
struct CalibrationPoint {
  std::string label;
  int k = 0;
  std::vector<double> scans;
  int found = 0;
};

// The section of one paper map: its points in order of k, their monotone fit, and the smallest
// k whose fit reaches the paper's mean `target`.
void write_calibration_section(std::ostringstream& md, const RunConfig& config,
                               const std::string& letter, std::vector<CalibrationPoint> points,
                               double target) {
  std::stable_sort(points.begin(), points.end(),
                   [](const CalibrationPoint& a, const CalibrationPoint& b) { return a.k < b.k; });
  std::vector<double> means, weights;
  for (const CalibrationPoint& p : points) {
    means.push_back(mean_of(p.scans));
    weights.push_back(static_cast<double>(p.scans.size()));
  }
  const std::vector<double> fit = isotonic_fit(means, weights);
  md << "\n## Map " << letter << " (the paper's " << config.baseline << ": "
     << format_fixed(target, 1) << ")\n\n| map | k | starts | " << config.baseline
     << " mean (SD) | 95 % interval | found | monotone fit |\n|---|---|---|---|---|---|---|\n";
  int chosen = -1;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const CalibrationPoint& p = points[i];
    const Summary s = summarise(p.scans);
    const Interval ci = bootstrap_mean_interval(p.scans, kIntervalLevel, kBootstrapResamples,
                                                derive_seed(config.seed, {"bootstrap", p.label}));
    md << "| " << p.label << " | " << p.k << " | " << p.scans.size() << " | "
       << format_fixed(s.mean, 1) << " (" << format_fixed(s.sd, 1) << ") | "
       << format_fixed(ci.lo, 1) << "-" << format_fixed(ci.hi, 1) << " | " << p.found << "/"
       << p.scans.size() << " | " << format_fixed(fit[i], 2) << " |\n";
    if (chosen < 0 && !std::isnan(target) && fit[i] >= target) chosen = p.k;
  }
  md << '\n';
  if (chosen < 0) {
    md << "No k here reaches the paper's mean: a larger k is needed.\n";
  } else {
    md << "**k = " << chosen << "** on map " << letter << ".\n";
  }
}

}  // namespace

std::string calibration_md(const RunConfig& config, const std::vector<TrialRecord>& records) {
  const auto paper = read_paper_table(config.paper_table);
  // Per paper map, the near_feature maps with the baseline's scans.
  std::map<std::string, std::vector<CalibrationPoint>> curves;
  for (const RunMap& m : run_maps(config)) {
    const auto rows = select(records, m.label, config.baseline);
    if (rows.empty() || rows.front()->protocol != "near_feature") continue;
    CalibrationPoint p{m.label, rows.front()->steps, table2_scans(rows), 0};
    for (const TrialRecord* r : rows) p.found += r->end == exploration::TrialEnd::kFound;
    curves[rows.front()->paper_map].push_back(std::move(p));
  }
  std::ostringstream md;
  md << "# " << config.name << ": the near_feature protocol's k\n\n"
     << "The rule: the smallest k at which " << config.baseline
     << "'s mean scans (Table II's count) on a map reach the paper's there. " << config.baseline
     << " uses no objective, so its count depends on the starts alone: of the paper's numbers it "
        "is the one that measures how far its starts were from a detecting view. A mean over n "
        "starts has a standard error of about SD / sqrt(n) (1.7 scans at 20), so the mean is read "
        "through its monotone fit over k (isotonic regression, weighted by the starts): a longer "
        "walk from a detecting pose leaves the robot no nearer to one, in expectation. Seed "
     << config.seed << ".\n";
  for (auto& [letter, points] : curves) {
    const auto it = paper.find({config.baseline, letter});
    const double target =
        it == paper.end() ? std::numeric_limits<double>::quiet_NaN() : it->second.mean;
    write_calibration_section(md, config, letter, std::move(points), target);
  }
  if (curves.empty()) md << "\nNo near_feature map of " << config.baseline << " in the run.\n";
  return md.str();
}

}  // namespace sfnn::experiment

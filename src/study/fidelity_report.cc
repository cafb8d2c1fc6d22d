#include "study/fidelity_report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>

#include "core/error.h"
#include "core/files.h"
#include "core/format.h"
#include "core/random.h"
#include "study/statistics.h"
#include "study/table2_report.h"

namespace sfnn::experiment {
namespace {

constexpr double kLevel = 0.95;
constexpr int kResamples = 4000;

std::string fixed(double value, int digits) {
  if (std::isnan(value)) return "";
  char text[48];
  std::snprintf(text, sizeof text, "%.*f", digits, value);
  return text;
}

std::vector<double> table2_scans(const std::vector<const TrialRecord*>& rows,
                                 bool no_candidate_as_scans = false) {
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

double mean_of(const std::vector<double>& v) {
  if (v.empty()) return std::numeric_limits<double>::quiet_NaN();
  double sum = 0.0;
  for (const double x : v) sum += x;
  return sum / static_cast<double>(v.size());
}

}  // namespace

std::string difficulty_csv(const RunConfig& config, const std::vector<TrialRecord>& records) {
  std::ostringstream csv;
  csv << "map,scenario,paper_map,protocol,steps,strategy,n,found,success_rate,success_lo,"
         "success_hi,mean_scans,mean_lo,mean_hi,median_scans,difficulty_1,difficulty_2,"
         "difficulty_beyond,difficulty_unmeasured\n";
  for (const RunMap& m : run_maps(config)) {
    for (const Variant& v : config.variants) {
      if (!v.factor.empty()) continue;
      const auto rows = select(records, m.label, v.name);
      if (rows.empty()) continue;
      const std::vector<double> scans = table2_scans(rows);
      const std::vector<double> found = successes(rows);
      const std::uint64_t seed = derive_seed(config.seed, {"bootstrap", m.label, v.name});
      const Interval success = bootstrap_mean_interval(found, kLevel, kResamples, seed);
      const Interval mean = bootstrap_mean_interval(scans, kLevel, kResamples, mix64(seed));
      int d1 = 0, d2 = 0, beyond = 0, unmeasured = 0;
      for (const TrialRecord* r : rows) {
        if (r->difficulty.empty()) {
          ++unmeasured;
        } else if (r->difficulty[0] == '>') {
          ++beyond;
        } else {
          (r->difficulty == "1" ? d1 : d2) += 1;
        }
      }
      const TrialRecord& first = *rows.front();
      csv << m.label << ',' << m.scenario.name << ',' << first.paper_map << ',' << first.protocol
          << ',' << first.steps << ',' << v.name << ',' << rows.size() << ','
          << static_cast<int>(mean_of(found) * static_cast<double>(rows.size()) + 0.5) << ','
          << format_significant(mean_of(found)) << ',' << format_significant(success.lo) << ','
          << format_significant(success.hi) << ',' << format_significant(mean_of(scans)) << ','
          << format_significant(mean.lo) << ',' << format_significant(mean.hi) << ','
          << format_significant(summarise(scans).median) << ',' << d1 << ',' << d2 << ',' << beyond
          << ',' << unmeasured << '\n';
    }
  }
  return csv.str();
}

void add_trial_evidence(TrialEvidence& e, const std::string& steps, const TrialRecord& record) {
  ++e.trials;
  e.found += record.end == exploration::TrialEnd::kFound;
  e.c_max += record.end == exploration::TrialEnd::kMaxScans;
  e.no_candidate += record.end == exploration::TrialEnd::kNoCandidate;
  e.found_at_start += record.end == exploration::TrialEnd::kFound && record.scans == 1;
  e.collisions += record.collisions;
  const std::vector<std::string> lines = split(steps, '\n');
  if (lines.empty()) return;
  const std::vector<std::string> header = split(lines[0], ',');
  const auto column = [&header](const std::string& name) {
    const auto it = std::find(header.begin(), header.end(), name);
    if (it == header.end()) throw DataError("steps.csv: no column '" + name + "'");
    return static_cast<std::size_t>(it - header.begin());
  };
  std::vector<std::size_t> joints;
  for (std::size_t j = 1;; ++j) {
    const auto it = std::find(header.begin(), header.end(), "q" + std::to_string(j) + "_deg");
    if (it == header.end()) break;
    joints.push_back(static_cast<std::size_t>(it - header.begin()));
  }
  const std::size_t unknown = column("candidates_unknown");
  const std::size_t obstacle = column("candidates_obstacle");
  const std::size_t swept = column("candidates_swept_motion");
  const std::size_t backtracked = column("backtracked");
  const std::size_t manhole_known = column("manhole_centre_known");
  std::vector<std::string> before;
  for (std::size_t i = 1; i < lines.size(); ++i) {
    if (lines[i].empty()) continue;
    const std::vector<std::string> c = split(lines[i], ',');
    if (c.size() != header.size()) throw DataError("steps.csv: a row of another width");
    if (!before.empty()) {
      ++e.choices;
      e.unknown += std::stod(c[unknown]);
      e.obstacle += std::stod(c[obstacle]);
      e.swept += std::stod(c[swept]);
      e.backtracks += std::stoi(c[backtracked]);
      e.manhole_case += before[manhole_known] == "1";
      int moved = 0;
      bool last = false;
      for (std::size_t j = 0; j < joints.size(); ++j) {
        if (c[joints[j]] != before[joints[j]]) {
          ++moved;
          last = j + 1 == joints.size();
        }
      }
      e.roll_only += moved == 1 && last;
    }
    before = c;
  }
}

namespace {

TrialEvidence evidence_of(const std::vector<const TrialRecord*>& rows, const std::string& dir) {
  TrialEvidence e;
  for (const TrialRecord* r : rows) {
    const std::string file = trial_dir(dir, r->map, r->variant, r->start) + "/steps.csv";
    add_trial_evidence(e, read_text_file(file, "trial steps"), *r);
  }
  return e;
}

double per_choice(double total, int choices) {
  return choices > 0 ? total / choices : std::numeric_limits<double>::quiet_NaN();
}

// Text for a Markdown table cell: a '|' would end the cell.
std::string cell(const std::string& text) {
  std::string out;
  for (const char c : text) {
    if (c == '|') out += '\\';
    out += c;
  }
  return out;
}

// "a -> b" when they differ, else "a".
std::string change(const std::string& a, const std::string& b) {
  return a == b ? a : a + " → " + b;
}

std::string evidence_text(const TrialEvidence& d, const TrialEvidence& l) {
  const auto ends = [](const TrialEvidence& e) {
    return std::to_string(e.found) + "/" + std::to_string(e.c_max) + "/" +
           std::to_string(e.no_candidate);
  };
  const auto share = [](int n, int of) {
    return of > 0 ? fixed(100.0 * n / of, 0) + " %" : std::string("-");
  };
  std::string text = "ends found/c_max/none " + change(ends(d), ends(l));
  text += "; found at the start scan " +
          change(std::to_string(d.found_at_start), std::to_string(l.found_at_start));
  text += "; ground-truth collisions " +
          change(std::to_string(d.collisions), std::to_string(l.collisions));
  text +=
      "; rejected per choice: unknown " +
      change(fixed(per_choice(d.unknown, d.choices), 1),
             fixed(per_choice(l.unknown, l.choices), 1)) +
      ", obstacle " +
      change(fixed(per_choice(d.obstacle, d.choices), 1),
             fixed(per_choice(l.obstacle, l.choices), 1)) +
      ", swept " +
      change(fixed(per_choice(d.swept, d.choices), 1), fixed(per_choice(l.swept, l.choices), 1));
  text += "; joint-7-only moves " +
          change(share(d.roll_only, d.choices), share(l.roll_only, l.choices));
  text +=
      "; backtracked poses " + change(std::to_string(d.backtracks), std::to_string(l.backtracks));
  text += "; choices in g_m's case " +
          change(std::to_string(d.manhole_case), std::to_string(l.manhole_case));
  return text;
}

struct FactorRow {
  std::string factor, level, strategy, map;
  double delta = 0.0;  // level mean - default mean
  std::string cell;
};

std::string mean_found(const std::vector<double>& scans, const std::vector<const TrialRecord*>& r) {
  int found = 0;
  for (const TrialRecord* t : r) found += t->end == exploration::TrialEnd::kFound;
  return fixed(mean_of(scans), 1) + " (" + std::to_string(found) + "/" + std::to_string(r.size()) +
         ")";
}

}  // namespace

std::string factors_md(const RunConfig& config, const std::vector<TrialRecord>& records,
                       const std::string& dir) {
  std::ostringstream md;
  md << "# " << config.name << ": the paper's open readings, one factor at a time\n\n"
     << "Each level of a factor runs on the same starts as its default (the scenario as it "
        "stands), the rest unchanged. Cells: mean scans as Table II counts them (found / "
        "trials); the paired two-sided Wilcoxon signed-rank test of the level against the "
        "default (exact p; n: starts whose counts differ; mean difference level - default, "
        "negative when the level needs fewer); trials whose count changed. Evidence: how the "
        "trials ended (found / c_max / no candidate left), how many the start scan itself "
        "found, the moves the ground-truth audit found in contact, what each choice rejected, the "
        "share of moves that rolled the camera alone "
        "(joint 7), poses passed when backtracking, and the choices made in g_m's case, "
        "default → level where they differ. Seed "
     << config.seed << ".\n";
  std::vector<FactorRow> ranked;
  for (const Factor& f : config.factors) {
    md << "\n## " << f.name << "\n\nDefault: " << f.default_reading << "\n\n"
       << "| level | reading | strategy | map | default | level | level - default | changed | "
          "evidence |\n|---|---|---|---|---|---|---|---|---|\n";
    for (const Factor::Level& level : f.levels) {
      for (const std::string& s : f.strategies) {
        for (const std::string& map : config.factor_maps) {
          const auto defaults = select(records, map, s);
          const std::string name =
              level.count_no_candidate_as_scans ? s : s + "@" + f.name + "=" + level.name;
          const auto levels = select(records, map, name);
          std::vector<double> x, y;
          std::vector<const TrialRecord*> paired_default, paired_level;
          for (const TrialRecord* l : levels) {
            for (const TrialRecord* d : defaults) {
              if (d->start != l->start) continue;
              paired_default.push_back(d);
              paired_level.push_back(l);
            }
          }
          if (paired_level.empty()) continue;
          x = table2_scans(paired_level, level.count_no_candidate_as_scans);
          y = table2_scans(paired_default);
          int changed = 0;
          for (std::size_t i = 0; i < x.size(); ++i) changed += x[i] != y[i];
          const TrialEvidence de = evidence_of(paired_default, dir);
          const TrialEvidence le =
              level.count_no_candidate_as_scans ? de : evidence_of(paired_level, dir);
          const double delta = mean_of(x) - mean_of(y);
          md << "| " << level.name << " | " << cell(level.reading) << " | " << s << " | " << map
             << " | " << mean_found(y, paired_default) << " | " << mean_found(x, paired_level)
             << " | " << signed_rank_text(x, y) << " | " << changed << "/" << x.size() << " | "
             << evidence_text(de, le) << " |\n";
          ranked.push_back({f.name, level.name, s, map, delta, ""});
        }
      }
    }
  }
  // The ranking: each factor by the largest move of a mean it makes, over its levels, the
  // strategies and the maps.
  struct Rank {
    std::string factor;
    double largest = 0.0;
    std::string where;
  };
  std::vector<Rank> ranks;
  for (const FactorRow& r : ranked) {
    auto it = std::find_if(ranks.begin(), ranks.end(),
                           [&](const Rank& k) { return k.factor == r.factor; });
    if (it == ranks.end()) {
      ranks.push_back({r.factor, 0.0, ""});
      it = ranks.end() - 1;
    }
    if (std::abs(r.delta) > std::abs(it->largest) || it->where.empty()) {
      it->largest = r.delta;
      it->where = r.level + ", " + r.strategy + " on " + r.map;
    }
  }
  std::stable_sort(ranks.begin(), ranks.end(), [](const Rank& a, const Rank& b) {
    return std::abs(a.largest) > std::abs(b.largest);
  });
  md << "\n## Ranking\n\nEach factor by the largest change of a mean it makes (level - default, "
        "in scans), over its levels, strategies and maps.\n\n| rank | factor | largest change | "
        "where |\n|---|---|---|---|\n";
  for (std::size_t i = 0; i < ranks.size(); ++i) {
    char change[32];
    std::snprintf(change, sizeof change, "%+.1f", ranks[i].largest);
    md << "| " << i + 1 << " | " << ranks[i].factor << " | " << change << " | " << ranks[i].where
       << " |\n";
  }
  return md.str();
}

std::string calibration_md(const RunConfig& config, const std::vector<TrialRecord>& records) {
  const auto paper = read_paper_table(config.paper_table);
  // Per paper map, the near_feature maps in order of k, with the baseline's scans.
  struct Point {
    std::string label;
    int k = 0;
    std::vector<double> scans;
    int found = 0;
  };
  std::map<std::string, std::vector<Point>> curves;
  for (const RunMap& m : run_maps(config)) {
    const auto rows = select(records, m.label, config.baseline);
    if (rows.empty() || rows.front()->protocol != "near_feature") continue;
    Point p{m.label, rows.front()->steps, table2_scans(rows), 0};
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
    std::stable_sort(points.begin(), points.end(),
                     [](const Point& a, const Point& b) { return a.k < b.k; });
    std::vector<double> means, weights;
    for (const Point& p : points) {
      means.push_back(mean_of(p.scans));
      weights.push_back(static_cast<double>(p.scans.size()));
    }
    const std::vector<double> fit = isotonic_fit(means, weights);
    const auto it = paper.find({config.baseline, letter});
    const double target =
        it == paper.end() ? std::numeric_limits<double>::quiet_NaN() : it->second.mean;
    md << "\n## Map " << letter << " (the paper's " << config.baseline << ": " << fixed(target, 1)
       << ")\n\n| map | k | starts | " << config.baseline
       << " mean (SD) | 95 % interval | found | monotone fit |\n|---|---|---|---|---|---|---|\n";
    int chosen = -1;
    for (std::size_t i = 0; i < points.size(); ++i) {
      const Point& p = points[i];
      const Summary s = summarise(p.scans);
      const Interval ci = bootstrap_mean_interval(p.scans, kLevel, kResamples,
                                                  derive_seed(config.seed, {"bootstrap", p.label}));
      md << "| " << p.label << " | " << p.k << " | " << p.scans.size() << " | " << fixed(s.mean, 1)
         << " (" << fixed(s.sd, 1) << ") | " << fixed(ci.lo, 1) << "-" << fixed(ci.hi, 1) << " | "
         << p.found << "/" << p.scans.size() << " | " << fixed(fit[i], 2) << " |\n";
      if (chosen < 0 && !std::isnan(target) && fit[i] >= target) chosen = p.k;
    }
    md << '\n';
    if (chosen < 0) {
      md << "No k here reaches the paper's mean: a larger k is needed.\n";
    } else {
      md << "**k = " << chosen << "** on map " << letter << ".\n";
    }
  }
  if (curves.empty()) md << "\nNo near_feature map of " << config.baseline << " in the run.\n";
  return md.str();
}

}  // namespace sfnn::experiment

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
    return of > 0 ? format_fixed(100.0 * n / of, 0) + " %" : std::string("-");
  };
  std::string text = "ends found/c_max/none " + change(ends(d), ends(l));
  text += "; found at the start scan " +
          change(std::to_string(d.found_at_start), std::to_string(l.found_at_start));
  text += "; ground-truth collisions " +
          change(std::to_string(d.collisions), std::to_string(l.collisions));
  text += "; rejected per choice: unknown " +
          change(format_fixed(per_choice(d.unknown, d.choices), 1),
                 format_fixed(per_choice(l.unknown, l.choices), 1)) +
          ", obstacle " +
          change(format_fixed(per_choice(d.obstacle, d.choices), 1),
                 format_fixed(per_choice(l.obstacle, l.choices), 1)) +
          ", swept " +
          change(format_fixed(per_choice(d.swept, d.choices), 1),
                 format_fixed(per_choice(l.swept, l.choices), 1));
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
};

std::string mean_found(const std::vector<double>& scans, const std::vector<const TrialRecord*>& r) {
  int found = 0;
  for (const TrialRecord* t : r) found += t->end == exploration::TrialEnd::kFound;
  return format_fixed(mean_of(scans), 1) + " (" + std::to_string(found) + "/" +
         std::to_string(r.size()) + ")";
}

// One level of a factor for one strategy on one map, against the default on the same starts:
// its table row into `md`, its change of the mean into `ranked`. Nothing when no start pairs.
void write_level_row(std::ostringstream& md, std::vector<FactorRow>& ranked, const Factor& f,
                     const Factor::Level& level, const std::string& strategy,
                     const std::string& map, const std::vector<TrialRecord>& records,
                     const std::string& dir) {
  const auto defaults = select(records, map, strategy);
  const std::string name =
      level.count_no_candidate_as_scans ? strategy : strategy + "@" + f.name + "=" + level.name;
  std::vector<const TrialRecord*> paired_default, paired_level;
  for (const TrialRecord* l : select(records, map, name)) {
    for (const TrialRecord* d : defaults) {
      if (d->start != l->start) continue;
      paired_default.push_back(d);
      paired_level.push_back(l);
    }
  }
  if (paired_level.empty()) return;
  const std::vector<double> x = table2_scans(paired_level, level.count_no_candidate_as_scans);
  const std::vector<double> y = table2_scans(paired_default);
  int changed = 0;
  for (std::size_t i = 0; i < x.size(); ++i) changed += x[i] != y[i];
  const TrialEvidence de = evidence_of(paired_default, dir);
  const TrialEvidence le = level.count_no_candidate_as_scans ? de : evidence_of(paired_level, dir);
  md << "| " << level.name << " | " << cell(level.reading) << " | " << strategy << " | " << map
     << " | " << mean_found(y, paired_default) << " | " << mean_found(x, paired_level) << " | "
     << signed_rank_text(x, y) << " | " << changed << "/" << x.size() << " | "
     << evidence_text(de, le) << " |\n";
  ranked.push_back({f.name, level.name, strategy, map, mean_of(x) - mean_of(y)});
}

// The ranking: each factor by the largest move of a mean it makes, over its levels, the
// strategies and the maps.
std::string ranking_md(const RunConfig& config, const std::vector<FactorRow>& rows) {
  struct Rank {
    std::string factor;
    double largest = 0.0;
    std::string where;
  };
  std::vector<Rank> ranks;
  for (const FactorRow& r : rows) {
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
  std::ostringstream md;
  md << "\n## The factors, ranked\n\nMade by `sfnn-bench run " << config.source
     << "` (factors.md, each factor's rows and their evidence). Each factor by the largest change "
        "of a mean it makes (level - default, in scans), over its levels, strategies and "
        "maps.\n\n| rank | factor | largest change | "
        "where |\n|---|---|---|---|\n";
  for (std::size_t i = 0; i < ranks.size(); ++i) {
    char change[32];
    std::snprintf(change, sizeof change, "%+.1f", ranks[i].largest);
    md << "| " << i + 1 << " | " << ranks[i].factor << " | " << change << " | " << ranks[i].where
       << " |\n";
  }
  return md.str();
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
      for (const std::string& strategy : f.strategies) {
        for (const std::string& map : config.factor_maps) {
          write_level_row(md, ranked, f, level, strategy, map, records, dir);
        }
      }
    }
  }
  md << ranking_md(config, ranked);
  return md.str();
}

}  // namespace sfnn::experiment

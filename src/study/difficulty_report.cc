#include "study/difficulty_report.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <sstream>

#include "core/format.h"
#include "core/random.h"
#include "study/statistics.h"
#include "study/table2_report.h"

namespace sfnn::experiment {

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
      const Pooled intervals = pooled(config, rows, m.label, v.name);
      const Interval& success = intervals.success;
      const Interval& mean = intervals.mean;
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

#include "study/thresholds.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "core/error.h"
#include "core/files.h"
#include "core/format.h"
#include "study/runner.h"

namespace sfnn::experiment {
namespace {

const std::vector<std::string> kMetrics = {"collisions", "false_detections", "success_rate",
                                           "mean_scans", "step_ms"};

bool selected(const std::vector<std::string>& maps, const std::string& map) {
  return maps.empty() || std::find(maps.begin(), maps.end(), map) != maps.end();
}

// Mean milliseconds of a step (all stages) over timing.csv rows of the selection.
double step_ms(const std::string& dir, const std::vector<std::string>& maps,
               const std::string& strategy, int* steps) {
  const std::vector<std::string> lines =
      split(read_text_file(dir + "/timing.csv", "run timing"), '\n');
  double total = 0.0;
  *steps = 0;
  for (std::size_t i = 1; i < lines.size(); ++i) {
    const std::vector<std::string> c = split(lines[i], ',');
    if (c.size() < 5 || c[1].empty()) continue;  // a start's row (its draw), not a step
    if (!selected(maps, c[0]) || (!strategy.empty() && c[1] != strategy)) continue;
    double ms = 0.0;
    for (std::size_t k = 4; k < c.size(); ++k) ms += c[k].empty() ? 0.0 : std::stod(c[k]);
    total += ms;
    ++*steps;
  }
  return *steps ? total / *steps : 0.0;
}

double metric_of(const std::string& metric, const std::vector<TrialRecord>& rows,
                 const std::string& dir, const std::vector<std::string>& maps,
                 const std::string& strategy, const std::string& name) {
  std::vector<const TrialRecord*> chosen;
  for (const TrialRecord& r : rows) {
    if (selected(maps, r.map) && (strategy.empty() || r.variant == strategy)) chosen.push_back(&r);
  }
  if (chosen.empty()) {
    std::string names;
    for (const std::string& m : maps) names += (names.empty() ? "" : ",") + m;
    throw DataError("threshold '" + name + "': no trial of map '" + (names.empty() ? "*" : names) +
                    "' and strategy '" + (strategy.empty() ? "*" : strategy) + "' in " + dir);
  }
  double sum = 0.0;
  for (const TrialRecord* r : chosen) {
    if (metric == "collisions") sum += r->collisions;
    if (metric == "false_detections") sum += r->false_detections;
    if (metric == "success_rate") sum += r->end == exploration::TrialEnd::kFound;
    if (metric == "mean_scans") sum += r->scans_table2;
  }
  if (metric == "success_rate" || metric == "mean_scans")
    return sum / static_cast<double>(chosen.size());
  if (metric == "step_ms") {
    int steps = 0;
    return step_ms(dir, maps, strategy, &steps);
  }
  return sum;
}

}  // namespace

const std::vector<std::string>& threshold_metrics() { return kMetrics; }

std::vector<Threshold> load_thresholds(const std::string& path) {
  require_readable_file(path, "thresholds");
  const ConfigNode section = read_section(ConfigNode::parse_file(path), "thresholds");
  std::vector<Threshold> thresholds;
  for (const ConfigNode& node : section.elements()) {
    const MapReader m(node);
    Threshold t;
    t.name = m.string("name");
    t.metric = m.choice("metric", kMetrics);
    if (m.has("map")) t.maps.push_back(m.string("map"));
    if (const auto list = m.find("maps")) {
      if (!t.maps.empty()) list->fail("give map or maps, not both");
      for (const ConfigNode& name : list->elements()) t.maps.push_back(name.to_string());
    }
    t.strategy = m.string_or("strategy", "");
    if (m.has("min")) t.min = m.number("min", NumberRule::any());
    if (m.has("max")) t.max = m.number("max", NumberRule::any());
    t.at_most_strategy = m.string_or("at_most_strategy", "");
    t.margin = m.number_or("margin", NumberRule::any(), 0.0);
    m.finish();
    const int bounds = t.min.has_value() + t.max.has_value() + !t.at_most_strategy.empty();
    if (bounds != 1) node.fail("give exactly one of min, max and at_most_strategy");
    if (m.has("margin") && t.at_most_strategy.empty()) {
      node.fail("margin goes with at_most_strategy (min and max are the bound themselves)");
    }
    thresholds.push_back(t);
  }
  return thresholds;
}

std::vector<ThresholdResult> check_thresholds(const std::vector<Threshold>& thresholds,
                                              const std::string& run_dir) {
  const std::vector<TrialRecord> rows = read_trials_csv(run_dir);
  std::vector<ThresholdResult> results;
  for (const Threshold& t : thresholds) {
    ThresholdResult r;
    r.threshold = t;
    r.value = metric_of(t.metric, rows, run_dir, t.maps, t.strategy, t.name);
    std::string relation;
    if (t.min) {
      r.bound = *t.min;
      r.passed = r.value >= r.bound;
      relation = ">=";
    } else if (t.max) {
      r.bound = *t.max;
      r.passed = r.value <= r.bound;
      relation = "<=";
    } else {
      r.bound = metric_of(t.metric, rows, run_dir, t.maps, t.at_most_strategy, t.name) + t.margin;
      r.passed = r.value <= r.bound;
      relation = "<= " + t.at_most_strategy + "'s " + (t.margin < 0 ? "- " : "+ ") +
                 format_significant(std::abs(t.margin), 3) + " =";
    }
    r.text = std::string(r.passed ? "PASS" : "FAIL") + " " + t.name + ": " + t.metric + " " +
             format_significant(r.value, 4) + " " + relation + " " + format_significant(r.bound, 4);
    results.push_back(r);
  }
  return results;
}

}  // namespace sfnn::experiment

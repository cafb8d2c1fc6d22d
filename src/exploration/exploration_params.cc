#include "exploration/exploration_params.h"

#include <algorithm>
#include <cmath>

#include "exploration/objective.h"

namespace sfnn::exploration {

NumberRule delta_q_deg_rule() { return NumberRule::between(0.1, 90, "degrees"); }

const NameTable<UnknownCells>& unknown_cells_choices() {
  static const NameTable<UnknownCells> kNames = {
      {"all", UnknownCells::kAll}, {"observed_region", UnknownCells::kObservedRegion}};
  return kNames;
}

const NameTable<Reading>& readings() {
  static const NameTable<Reading> kNames = {{"sentence", Reading::kSentence},
                                            {"printed", Reading::kPrinted}};
  return kNames;
}

const NameTable<TieRule>& tie_rules() {
  static const NameTable<TieRule> kNames = {{"first", TieRule::kFirst},
                                            {"view_change", TieRule::kViewChange}};
  return kNames;
}

namespace {

// What a weighted term may name: every registered objective but 'weighted' itself.
std::vector<std::string> term_objective_names() {
  std::vector<std::string> names = objective_names();
  names.erase(std::find(names.begin(), names.end(), "weighted"));
  return names;
}

bool contains(const std::vector<std::string>& names, const std::string& name) {
  return std::find(names.begin(), names.end(), name) != names.end();
}

}  // namespace

std::string ExplorationParams::check() const {
  ParamsChecker checker;
  checker.number("delta_q_deg", delta_q_deg, delta_q_deg_rule());
  checker.require(contains(objective_names(), objective), "objective", "a registered objective");
  checker.require(objective != "weighted" || !objectives.weighted.empty(), "objectives.weighted",
                  "terms for the objective 'weighted'");
  const std::vector<std::string> term_names = term_objective_names();
  for (const ObjectiveParams::Term& term : objectives.weighted) {
    checker.require(contains(term_names, term.objective), "objectives.weighted",
                    "terms of registered objectives but 'weighted'");
    checker.require(std::isfinite(term.weight), "objectives.weighted", "finite weights");
  }
  checker.section("ties", ties);
  checker.section("safety", safety);
  checker.section("objectives.manhole", objectives.manhole);
  checker.section("gain", gain);
  checker.section("sampled_nbv", sampled_nbv);
  checker.section("external_strategy", external_strategy);
  return checker.problem();
}

std::vector<ObjectiveParams::Term> read_objective_terms(const ConfigNode& list) {
  const std::vector<std::string> names = term_objective_names();
  std::vector<ObjectiveParams::Term> terms;
  for (const ConfigNode& term_node : list.elements()) {
    const MapReader t(term_node);
    ObjectiveParams::Term term;
    term.objective = t.choice("objective", names);
    term.weight = t.number("weight", NumberRule::any());
    t.finish();
    terms.push_back(term);
  }
  return terms;
}

namespace {

void read_objectives(const ConfigNode& node, ObjectiveParams& objectives) {
  const MapReader o(node);
  if (const auto manhole = o.find("manhole")) {
    objectives.manhole = read_params<ObjectiveParams::Manhole>(*manhole);
  }
  if (const auto weighted = o.find("weighted")) {
    const MapReader w(*weighted);
    objectives.weighted = read_objective_terms(w.get("terms", "a list of {objective, weight}"));
    w.finish();
  }
  o.finish();
}

}  // namespace

ExplorationParams read_exploration_params(const ConfigNode& node) {
  const MapReader map(node);
  ExplorationParams p;
  p.delta_q_deg = map.number_or("delta_q_deg", delta_q_deg_rule(), p.delta_q_deg);
  p.merge_planes = map.choice_or("plane_set", {"latest", "merged"},
                                 p.merge_planes ? "merged" : "latest") == "merged";
  p.objective = map.choice_or("objective", objective_names(), p.objective);
  if (const auto ties = map.find("ties")) p.ties = read_params<TieParams>(*ties);
  if (const auto safety = map.find("safety")) p.safety = read_params<SafetyParams>(*safety);
  if (const auto objectives = map.find("objectives")) read_objectives(*objectives, p.objectives);
  if (const auto gain = map.find("gain")) p.gain = read_params<GainParams>(*gain);
  if (const auto nbv = map.find("sampled_nbv")) p.sampled_nbv = read_params<SampledNbvParams>(*nbv);
  if (const auto external = map.find("external_strategy")) {
    p.external_strategy = read_params<ExternalStrategyParams>(*external);
  }
  if (p.objective == "weighted" && p.objectives.weighted.empty()) {
    map.get("objective")
        .fail(
            "objective 'weighted' needs objectives: weighted: terms: "
            "[{objective: NAME, weight: W}, ...]");
  }
  map.finish();
  return p;
}

}  // namespace sfnn::exploration

#include "exploration/exploration_params.h"

#include <algorithm>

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

const NameTable<bool>& plane_sets() {
  static const NameTable<bool> kNames = {{"latest", false}, {"merged", true}};
  return kNames;
}

std::vector<std::string> objective_choices() { return objective_names(); }

std::vector<std::string> term_objective_choices() {
  std::vector<std::string> names = objective_names();
  names.erase(std::find(names.begin(), names.end(), "weighted"));
  return names;
}

std::string ExplorationParams::check() const { return params_problem(*this); }

ExplorationParams read_exploration_params(const ConfigNode& node) {
  return read_params<ExplorationParams>(node);
}

}  // namespace sfnn::exploration

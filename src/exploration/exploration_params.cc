#include "exploration/exploration_params.h"

#include <algorithm>

#include "exploration/objective.h"

namespace sfnn::exploration {
std::string ExplorationParams::check() const {
  if (!(delta_q_deg > 0.0 && delta_q_deg <= 90.0)) return "delta_q_deg must be 0 to 90 degrees";
  if (!(safety.self_margin >= 0.0 && safety.self_margin <= 0.1)) {
    return "safety.self_margin must be 0 to 0.1 m";
  }
  if (!(safety.cell_margin <= 0.5)) return "safety.cell_margin must be at most 0.5 m";
  if (gain.ray_stride < 1 || gain.ray_stride > 64) return "gain.ray_stride must be 1 to 64";
  if (!(gain.min_gain_fraction >= 0.0 && gain.min_gain_fraction <= 1.0)) {
    return "gain.min_gain_fraction must be 0 to 1";
  }
  if (sampled_nbv.samples < 1 || sampled_nbv.samples > 100000) {
    return "sampled_nbv.samples must be 1 to 100000";
  }
  return "";
}

std::vector<ObjectiveParams::Term> read_objective_terms(const ConfigNode& list) {
  std::vector<std::string> names = objective_names();
  names.erase(std::find(names.begin(), names.end(), "weighted"));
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

void read_safety(const ConfigNode& node, SafetyParams& safety) {
  const MapReader s(node);
  safety.cell_margin =
      s.number_or("cell_margin", NumberRule::between(0, 0.5, "metres"), safety.cell_margin);
  safety.self_margin =
      s.number_or("self_margin", NumberRule::between(0, 0.1, "metres"), safety.self_margin);
  safety.self_collision = s.boolean_or("self_collision", safety.self_collision);
  s.finish();
}

void read_objectives(const ConfigNode& node, ObjectiveParams& objectives) {
  const MapReader o(node);
  if (const auto manhole = o.find("manhole")) {
    const MapReader m(*manhole);
    auto& mp = objectives.manhole;
    mp.theta_ignore_deg =
        m.number_or("theta_ignore_deg", NumberRule::between(0, 90, "degrees"), mp.theta_ignore_deg);
    mp.d_max = m.number_or("d_max", NumberRule::positive("metres"), mp.d_max);
    mp.d_star = m.number_or("d_star", NumberRule::positive("metres"), mp.d_star);
    m.finish();
  }
  if (const auto weighted = o.find("weighted")) {
    const MapReader w(*weighted);
    objectives.weighted = read_objective_terms(w.get("terms", "a list of {objective, weight}"));
    w.finish();
  }
  o.finish();
}

void read_gain(const ConfigNode& node, GainParams& gain) {
  const MapReader g(node);
  gain.ray_stride =
      g.int_value_or("ray_stride", NumberRule::between(1, 64, "pixels"), gain.ray_stride);
  gain.min_gain_fraction = g.number_or("min_gain_fraction", NumberRule::between(0, 1, "a fraction"),
                                       gain.min_gain_fraction);
  g.finish();
}

}  // namespace

ExplorationParams read_exploration_params(const ConfigNode& node) {
  const MapReader map(node);
  ExplorationParams p;
  p.delta_q_deg =
      map.number_or("delta_q_deg", NumberRule::between(0.1, 90, "degrees"), p.delta_q_deg);
  p.merge_planes = map.choice_or("plane_set", {"latest", "merged"},
                                 p.merge_planes ? "merged" : "latest") == "merged";
  p.objective = map.choice_or("objective", objective_names(), p.objective);
  if (const auto safety = map.find("safety")) read_safety(*safety, p.safety);
  if (const auto objectives = map.find("objectives")) read_objectives(*objectives, p.objectives);
  if (const auto gain = map.find("gain")) read_gain(*gain, p.gain);
  if (const auto nbv = map.find("sampled_nbv")) {
    const MapReader s(*nbv);
    p.sampled_nbv.samples =
        s.int_value_or("samples", NumberRule::between(1, 100000, "poses"), p.sampled_nbv.samples);
    s.finish();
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

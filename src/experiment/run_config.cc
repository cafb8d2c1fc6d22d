#include "experiment/run_config.h"

#include <set>

#include "core/error.h"
#include "core/files.h"
#include "exploration/objective.h"
#include "exploration/strategy.h"
#include "mapping/occupancy_map.h"

namespace sfnn::experiment {

namespace {

MapEntry read_map_entry(const ConfigNode& node) {
  const MapReader m(node);
  MapEntry e;
  e.scenario_file = m.file("scenario", "scenario");
  e.paper_map = m.string_or("paper", "");
  e.starts = m.int_value_or("starts", NumberRule::non_negative_integer("starts"), 0);
  m.finish();
  return e;
}

// A strategy run with some of the scenario's settings changed.
Variant read_variant(const ConfigNode& node) {
  const MapReader m(node);
  Variant v;
  v.name = m.string("name");
  v.strategy = m.choice("strategy", exploration::strategy_names());
  if (m.has("delta_q_deg")) {
    v.delta_q_deg = m.number("delta_q_deg", exploration::delta_q_deg_rule());
  }
  if (m.has("objective")) v.objective = m.choice("objective", exploration::objective_names());
  if (const auto weighted = m.find("weighted"))
    v.weighted = exploration::read_objective_terms(*weighted);
  if (m.has("map_resolution")) {
    v.map_resolution = m.number("map_resolution", mapping::resolution_rule());
  }
  m.finish();
  return v;
}

// `strategies` (each under its own name) then `variants`; no name twice.
std::vector<Variant> read_variants(const ConfigNode& section, const MapReader& map) {
  std::vector<Variant> variants;
  std::set<std::string> names;
  if (const auto strategies = map.find("strategies")) {
    for (const ConfigNode& node : strategies->elements()) {
      Variant v;
      v.strategy = node.to_choice(exploration::strategy_names());
      v.name = v.strategy;
      if (!names.insert(v.name).second) node.fail("strategy '" + v.name + "' is listed twice");
      variants.push_back(v);
    }
  }
  if (const auto list = map.find("variants")) {
    for (const ConfigNode& node : list->elements()) {
      Variant v = read_variant(node);
      if (!names.insert(v.name).second) node.fail("variant name '" + v.name + "' is used twice");
      variants.push_back(std::move(v));
    }
  }
  if (variants.empty()) section.fail("expected 'strategies' or 'variants' (at least one)");
  return variants;
}

}  // namespace

RunConfig read_run_config(const ConfigNode& root, const std::string& text) {
  const ConfigNode section = read_section(root, "experiment");
  const MapReader map(section);
  RunConfig c;
  c.source = root.file();
  c.text = text;
  c.name = map.string("name");
  c.seed = static_cast<std::uint64_t>(
      map.integer_or("seed", NumberRule::non_negative_integer("a seed"), 1));
  for (const ConfigNode& node : map.get("maps", "a list of {scenario, paper, starts}").elements()) {
    c.maps.push_back(read_map_entry(node));
  }
  if (c.maps.empty()) map.get("maps").fail_expected("at least one map");
  c.variants = read_variants(section, map);
  if (const auto paper = map.find("paper_table")) {
    c.paper_table = paper->to_existing_file("paper table");
  }
  c.baseline = map.string_or("baseline", c.variants.front().name);
  bool known = false;
  for (const Variant& v : c.variants) known = known || v.name == c.baseline;
  if (!known) {
    map.get("baseline").fail_expected("the name of one of the run's strategies or variants");
  }
  c.snapshots = *value_of(
      snapshot_choices(),
      map.choice_or("snapshots", names_of(snapshot_choices()), to_string(Snapshots::kNone)));
  map.finish();
  return c;
}

RunConfig load_run_config(const std::string& path) {
  const std::string text = read_text_file(path, "experiment config");
  return read_run_config(ConfigNode::parse_file(path), text);
}

Scenario variant_scenario(const RunConfig& config, const MapEntry& map, const Scenario& base,
                          const Variant& variant) {
  Scenario s = base;
  if (variant.delta_q_deg) s.exploration.delta_q_deg = *variant.delta_q_deg;
  if (variant.objective) s.exploration.objective = *variant.objective;
  if (variant.weighted) s.exploration.objectives.weighted = *variant.weighted;
  if (variant.map_resolution) s.map.resolution = *variant.map_resolution;
  if (s.exploration.objective == "weighted" && s.exploration.objectives.weighted.empty()) {
    throw DataError(config.source + ": variant '" + variant.name +
                    "' uses objective 'weighted' with no terms (expected weighted: "
                    "[{objective: NAME, weight: W}, ...] in it or in " +
                    map.scenario_file + ")");
  }
  return s;
}

}  // namespace sfnn::experiment

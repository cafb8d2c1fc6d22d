#include "study/run_config.h"

#include <algorithm>
#include <filesystem>
#include <set>

#include "core/error.h"
#include "core/files.h"
#include "core/plain_name.h"
#include "exploration/strategy.h"
#include "study/records.h"
#include "study/table2_report.h"
#include "world/scene_family.h"

namespace sfnn::experiment {

const NameTable<Report>& reports() {
  static const NameTable<Report> kNames = {{"table2", Report::kTable2},
                                           {"difficulty", Report::kDifficulty},
                                           {"factors", Report::kFactors},
                                           {"calibration", Report::kCalibration}};
  return kNames;
}

const char* to_string(Report report) { return name_of(reports(), report).c_str(); }

bool RunConfig::reports_on(Report report) const {
  return std::find(reports.begin(), reports.end(), report) != reports.end();
}

bool Variant::runs_on(const std::string& map_label) const {
  return maps.empty() || std::find(maps.begin(), maps.end(), map_label) != maps.end();
}

namespace {

std::vector<ConfigOverride> read_set(const MapReader& m) {
  const auto set = m.find("set");
  return set ? read_overrides(*set) : std::vector<ConfigOverride>{};
}

MapEntry read_map_entry(const ConfigNode& node) {
  const MapReader m(node);
  MapEntry e;
  e.scenario_file = m.file("scenario", "scenario");
  e.family_file = m.file_or("family", "scene family");
  e.scenes = m.int_value_or("scenes", NumberRule::whole_between(1, 100000, "scenes"), 0);
  if (!e.family_file.empty() && e.scenes == 0) {
    node.fail("a family map gives 'scenes: N', the number of its scenes to draw and run");
  }
  if (e.family_file.empty() && e.scenes > 0) {
    m.get("scenes").fail("'scenes' counts a family's scenes: give the family file in 'family:'");
  }
  if (!e.family_file.empty()) e.family_name = world::load_scene_family(e.family_file).name;
  e.label = plain_name_or(m, "label", "");
  e.paper_map = m.string_or("paper", "");
  e.starts = m.int_value_or("starts", NumberRule::non_negative_integer("starts"), 0);
  e.table = m.string_or("table", "");
  e.overrides = read_set(m);
  m.finish();
  return e;
}

// A variant runs from its map's starts, so that every variant of a map is paired on them.
void refuse_start_keys(const std::vector<ConfigOverride>& overrides) {
  for (const ConfigOverride& o : overrides) {
    if (o.path == "starts" || o.path.rfind("starts.", 0) == 0) {
      o.value.fail("a variant runs from its map's starts: give '" + o.path +
                   "' in the map's set: instead");
    }
  }
}

// A registered strategy's name, or SCHEME:SPEC of a registered scheme (python:FILE.py:FUNCTION,
// its file relative to the run config).
std::string strategy_name(const ConfigNode& node) {
  const std::string name = node.to_string();
  if (name.find(':') != std::string::npos && exploration::is_strategy_name(name)) return name;
  return node.to_choice(exploration::strategy_names());
}

// The name a strategy runs under when `strategies:` lists it: its own, or for SCHEME:PATH:FUNCTION
// the PATH's stem (and .FUNCTION unless it is `choose`), which can name a folder.
std::string short_name(const std::string& strategy) {
  const std::size_t first = strategy.find(':'), last = strategy.rfind(':');
  if (first == std::string::npos) return strategy;
  const bool function_given = last > first;
  const std::string path =
      strategy.substr(first + 1, function_given ? last - first - 1 : std::string::npos);
  const std::string function = function_given ? strategy.substr(last + 1) : "choose";
  const std::string stem = std::filesystem::path(path).stem().string();
  return function == "choose" ? stem : stem + "." + function;
}

// A strategy run with some of the scenario's keys changed.
Variant read_variant(const ConfigNode& node) {
  const MapReader m(node);
  Variant v;
  v.name = plain_name(m, "name");
  v.strategy = strategy_name(m.get("strategy", "a strategy's name"));
  v.overrides = read_set(m);
  refuse_start_keys(v.overrides);
  if (const auto maps = m.find("maps")) {
    for (const ConfigNode& label : maps->elements()) v.maps.push_back(label.to_string());
  }
  m.finish();
  return v;
}

Factor::Level read_level(const ConfigNode& node) {
  const MapReader m(node);
  Factor::Level level;
  level.name = plain_name(m, "name");
  level.reading = m.string("reading");
  level.overrides = read_set(m);
  refuse_start_keys(level.overrides);
  if (const auto count = m.find("count_no_candidate_as")) {
    level.count_no_candidate_as_scans = count->to_choice({"scans"}) == "scans";
  }
  if (level.overrides.empty() == !level.count_no_candidate_as_scans) {
    node.fail("a level gives either set: (scenario keys) or count_no_candidate_as: scans");
  }
  m.finish();
  return level;
}

Factor read_factor(const ConfigNode& node, const std::vector<std::string>& default_strategies) {
  const MapReader m(node);
  Factor f;
  f.name = plain_name(m, "name");
  f.default_reading = m.string("default");
  f.strategies = default_strategies;
  if (const auto strategies = m.find("strategies")) {
    f.strategies.clear();
    for (const ConfigNode& s : strategies->elements()) {
      f.strategies.push_back(strategy_name(s));
    }
  }
  for (const ConfigNode& level : m.get("levels", "a list of {name, reading, set}").elements()) {
    f.levels.push_back(read_level(level));
  }
  if (f.levels.empty()) m.get("levels").fail_expected("at least one level");
  m.finish();
  return f;
}

// `strategies` (each under its own name) then `variants`; no name twice.
std::vector<Variant> read_variants(const ConfigNode& section, const MapReader& map,
                                   std::set<std::string>& names) {
  std::vector<Variant> variants;
  if (const auto strategies = map.find("strategies")) {
    for (const ConfigNode& node : strategies->elements()) {
      Variant v;
      v.strategy = strategy_name(node);
      v.name = short_name(v.strategy);
      if (!is_plain_name(v.name)) {
        node.fail("strategy '" + v.strategy + "' would run under the name '" + v.name +
                  "', which is not " + kPlainNameRule + ": rename its file, or give it a " +
                  "name in 'variants:'");
      }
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

// `factors: {maps: [...], strategies: [...], list: [...]}`: each level of each factor becomes a
// variant per strategy, named STRATEGY@FACTOR=LEVEL, on the factor maps; the default is the
// plain strategy on the same maps and starts.
void read_factors(const ConfigNode& node, RunConfig& c) {
  const MapReader m(node);
  for (const ConfigNode& label : m.get("maps", "the labels of the maps they run on").elements()) {
    c.factor_maps.push_back(label.to_string());
  }
  std::vector<std::string> strategies;
  for (const ConfigNode& s : m.get("strategies", "the strategies each factor runs").elements()) {
    strategies.push_back(strategy_name(s));
  }
  std::set<std::string> factor_names;
  const ConfigNode list = m.get("list", "a list of {name, default, levels}");
  for (const ConfigNode& f_node : list.elements()) {
    Factor f = read_factor(f_node, strategies);
    if (!factor_names.insert(f.name).second) f_node.fail("factor '" + f.name + "' is given twice");
    for (const std::string& s : f.strategies) {
      const bool run = std::any_of(c.variants.begin(), c.variants.end(),
                                   [&](const Variant& v) { return v.name == s && v.maps.empty(); });
      if (!run) {
        f_node.fail("factor '" + f.name + "' needs strategy '" + s +
                    "' in the run's strategies: its default is that strategy's trials");
      }
    }
    c.factors.push_back(std::move(f));
  }
  m.finish();
  for (const Factor& f : c.factors) {
    for (const Factor::Level& level : f.levels) {
      if (level.overrides.empty()) continue;  // a way of counting, not of running
      for (const std::string& s : f.strategies) {
        Variant v;
        v.name = s + "@" + f.name + "=" + level.name;
        v.strategy = s;
        v.overrides = level.overrides;
        v.maps = c.factor_maps;
        v.factor = f.name;
        v.level = level.name;
        c.variants.push_back(std::move(v));
      }
    }
  }
}

// `tables: [{name, title, note}]`; each map's `table` must name one, and each one a map.
void read_tables(const ConfigNode& node, RunConfig& c) {
  for (const ConfigNode& t : node.elements()) {
    const MapReader m(t);
    TableSpec spec{m.string("name"), m.string("title"), m.string_or("note", "")};
    m.finish();
    for (const TableSpec& other : c.tables) {
      if (other.name == spec.name) t.fail("table '" + spec.name + "' is given twice");
    }
    const bool used = std::any_of(c.maps.begin(), c.maps.end(),
                                  [&](const MapEntry& e) { return e.table == spec.name; });
    if (!used) t.fail("table '" + spec.name + "' has no map: give it in a map's table:");
    c.tables.push_back(spec);
  }
}

void read_reports(const ConfigNode& node, RunConfig& c) {
  c.reports.clear();
  for (const ConfigNode& r : node.elements()) {
    c.reports.push_back(*value_of(reports(), r.to_choice(names_of(reports()))));
  }
  if (c.reports.empty()) node.fail_expected("at least one report");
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
  const std::vector<ConfigNode> map_nodes =
      map.get("maps", "a list of {scenario, paper, starts}").elements();
  for (const ConfigNode& node : map_nodes) c.maps.push_back(read_map_entry(node));
  if (c.maps.empty()) map.get("maps").fail_expected("at least one map");
  if (const auto tables = map.find("tables")) read_tables(*tables, c);
  for (std::size_t i = 0; i < c.maps.size(); ++i) {
    const std::string& table = c.maps[i].table;
    const bool known =
        table.empty() || std::any_of(c.tables.begin(), c.tables.end(),
                                     [&](const TableSpec& t) { return t.name == table; });
    if (!known) {
      MapReader(map_nodes[i]).get("table").fail_expected("the name of one of the run's tables:");
    }
  }
  std::set<std::string> names;
  c.variants = read_variants(section, map, names);
  if (const auto factors = map.find("factors")) read_factors(*factors, c);
  if (const auto paper = map.find("paper_table")) {
    c.paper_table = paper->to_existing_file("paper table");
    (void)read_paper_table(c.paper_table);  // read by the reports, after the trials: checked now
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
  if (const auto r = map.find("reports")) read_reports(*r, c);
  if (!c.factors.empty() && !c.reports_on(Report::kFactors)) c.reports.push_back(Report::kFactors);
  map.finish();
  // Every scenario key a map or a variant changes is read now, by the scenario's own reader.
  for (const RunMap& m : run_maps(c)) {
    for (const Variant& v : c.variants) {
      if (v.runs_on(m.label) && !v.overrides.empty()) variant_scenario(*m.entry, v);
    }
  }
  return c;
}

RunConfig load_run_config(const std::string& path) {
  const std::string text = read_text_file(path, "experiment config");
  return read_run_config(ConfigNode::parse_file(path), text);
}

Scenario map_scenario(const MapEntry& map) {
  return load_scenario(map.scenario_file, map.overrides);
}

Scenario variant_scenario(const MapEntry& map, const Variant& variant) {
  std::vector<ConfigOverride> overrides = map.overrides;
  overrides.insert(overrides.end(), variant.overrides.begin(), variant.overrides.end());
  return load_scenario(map.scenario_file, overrides);
}

Scenario scene_scenario(Scenario scenario, const MapEntry& map, int scene) {
  if (map.family_file.empty()) return scenario;
  return on_scene(std::move(scenario), map.family_file + "#" + std::to_string(scene));
}

std::string map_label(const MapEntry& map, const Scenario& scenario) {
  if (!map.label.empty()) return map.label;
  return map.family_file.empty() ? scenario.name : map.family_name;
}

}  // namespace sfnn::experiment

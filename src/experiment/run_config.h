#pragma once

// An experiment as a batch of trials (`sfnn-bench run CONFIG`): which scenario files (maps), which
// strategies or variants of them, the run's seed. configs/table2.yaml is the paper's Table II;
// configs/ablation_*.yaml are variants of SFNN.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/config.h"
#include "experiment/scenario.h"
#include "experiment/trial_run.h"
#include "exploration/exploration_params.h"

namespace sfnn::experiment {

struct MapEntry {
  std::string scenario_file;
  std::string paper_map;  // the paper's map letter (a-d), "" when the paper has none
  int starts = 0;         // the first this many start poses; 0: all of the scenario's
};

// A strategy under a name, with parameters overridden: an ablation is a config edit.
struct Variant {
  std::string name;
  std::string strategy;
  std::optional<double> delta_q_deg;
  std::optional<std::string> objective;
  std::optional<std::vector<exploration::ObjectiveParams::Term>> weighted;
  std::optional<double> map_resolution;

  bool overrides_anything() const { return delta_q_deg || objective || weighted || map_resolution; }
};

struct RunConfig {
  std::string source;  // the config file
  std::string text;    // its text, recorded with the results
  std::string name;
  std::uint64_t seed = 1;
  std::vector<MapEntry> maps;
  std::vector<Variant> variants;
  std::string paper_table;        // the paper's values (results/paper_table2.csv), "" for none
  std::string baseline = "sfnn";  // table2.md tests every other variant against this one
  Snapshots snapshots = Snapshots::kNone;
};

// Throws MissingInputError or DataError naming the file, line and key.
RunConfig load_run_config(const std::string& path);
RunConfig read_run_config(const ConfigNode& root, const std::string& text);

// The map's scenario as the variant runs it (its overrides applied). Throws DataError when the
// two together are not runnable (a weighted objective with no terms in either).
Scenario variant_scenario(const RunConfig& config, const MapEntry& map, const Scenario& base,
                          const Variant& variant);

}  // namespace sfnn::experiment

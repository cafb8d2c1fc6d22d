#pragma once

// An experiment as a batch of trials (`sfnn-bench run CONFIG`): which scenario files (maps), which
// strategies or variants of them, the run's seed, and what it reports. configs/table2.yaml is the
// paper's Table II; configs/ablation_*.yaml are variants of SFNN; configs/fidelity.yaml is the
// difficulty curve and the factors of the paper's open readings.
//
// Any key of a scenario can be changed for one map or one variant by its key path below
// `scenario:` (`set: {exploration.delta_q_deg: 5}`): the scenario's own reader reads and checks
// the value, so a new knob needs no code here.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/config.h"
#include "simulation/scenario.h"
#include "simulation/trial_run.h"

namespace sfnn::experiment {

struct MapEntry {
  std::string scenario_file;
  // A family map (`family:` with `scenes:`): scenes 0 .. scenes - 1 drawn from the family file
  // (FAMILY.yaml#I), each run under the scenario with its scene replaced, `starts` starts on each;
  // "" and 0 for a map of the scenario's own scene.
  std::string family_file;
  std::string family_name;  // the family file's `name`, read with it
  int scenes = 0;
  // The map's name in the run (its folders, starts file and table columns); "" for the
  // scenario's own name. Two entries of one scenario (two start protocols) need labels.
  std::string label;
  std::string paper_map;  // the paper's map letter (a-d), "" when the paper has none
  int starts = 0;         // the first this many start poses (of each scene); 0: all of the
                          // scenario's
  std::string table;      // the name of the Table II it is a column of in table2.md ("": one
                          // table of every map without a name)
  std::vector<ConfigOverride> overrides;  // scenario keys changed for this map (`set:`)
};

// A strategy under a name, with scenario keys changed: an ablation is a config edit.
struct Variant {
  std::string name;
  std::string strategy;
  std::vector<ConfigOverride> overrides;  // `set:`
  std::vector<std::string> maps;          // the map labels it runs on; empty: every map
  std::string factor;                     // the factor and level it is (factors:), else ""
  std::string level;

  bool runs_on(const std::string& map_label) const;
};

// One reading the paper leaves open, as levels beside its default (the scenario as it is).
struct Factor {
  std::string name;
  std::string default_reading;  // what the scenario does, in words
  std::vector<std::string> strategies;
  struct Level {
    std::string name;
    std::string reading;
    std::vector<ConfigOverride> overrides;  // a level that changes the trials, or
    // a level that changes how the default's trials are counted: a trial that ends early with no
    // candidate left counts the scans it took instead of c_max.
    bool count_no_candidate_as_scans = false;
  };
  std::vector<Level> levels;
};

// A Table II of table2.md: its maps are the entries that name it.
struct TableSpec {
  std::string name;
  std::string title;  // its heading
  std::string note;   // how its starts were made and why, printed under the heading
};

enum class Report { kTable2, kDifficulty, kFactors, kCalibration };
const NameTable<Report>& reports();
const char* to_string(Report report);

struct RunConfig {
  std::string source;  // the config file
  std::string text;    // its text, recorded with the results
  std::string name;
  std::uint64_t seed = 1;
  std::vector<MapEntry> maps;
  std::vector<TableSpec> tables;  // in their order in table2.md
  std::vector<Variant> variants;  // strategies, variants, then each factor level's
  std::vector<Factor> factors;
  std::vector<std::string> factor_maps;  // the map labels the factors run on
  std::string paper_table;        // the paper's values (results/paper_table2.csv), "" for none
  std::string baseline = "sfnn";  // table2.md tests every other variant against this one
  Snapshots snapshots = Snapshots::kNone;
  std::vector<Report> reports{Report::kTable2};

  bool reports_on(Report report) const;
};

// Throws MissingInputError or DataError naming the file, line and key.
RunConfig load_run_config(const std::string& path);
RunConfig read_run_config(const ConfigNode& root, const std::string& text);

// The map's scenario (its `set:` applied), and the variant's on it (the map's and the variant's).
// Throws DataError naming the file, line and key of a value the scenario's reader refuses.
Scenario map_scenario(const MapEntry& map);
Scenario variant_scenario(const MapEntry& map, const Variant& variant);

// The scenario of scene `scene` of a family map: `scenario` with its scene replaced by the
// family's scene (and named for it); `scenario` itself for a map of one scene.
Scenario scene_scenario(Scenario scenario, const MapEntry& map, int scene);

// The map's label: its own, or the family's name, or the scenario's name.
std::string map_label(const MapEntry& map, const Scenario& scenario);

}  // namespace sfnn::experiment

#include "study/ompl_export.h"

#include <algorithm>
#include <filesystem>
#include <map>
#include <sstream>

#include "core/error.h"
#include "core/files.h"
#include "core/format.h"
#include "study/runner.h"

namespace sfnn::experiment {
namespace {

namespace fs = std::filesystem;

// Wall-clock seconds of each trial: the sum of its steps' stages in timing.csv.
std::map<std::string, double> trial_seconds(const std::string& run_dir) {
  std::map<std::string, double> seconds;
  std::istringstream in(read_text_file(run_dir + "/timing.csv", "run timing"));
  std::string line;
  std::getline(in, line);  // header: map,strategy,start,scan,<stages>
  while (std::getline(in, line)) {
    std::istringstream row(line);
    std::string map, strategy, start, scan, cell;
    std::getline(row, map, ',');
    std::getline(row, strategy, ',');
    std::getline(row, start, ',');
    std::getline(row, scan, ',');
    double ms = 0.0;
    while (std::getline(row, cell, ',')) ms += cell.empty() ? 0.0 : std::stod(cell);
    seconds[map + "/" + strategy + "/" + start] += ms / 1000.0;
  }
  return seconds;
}

std::string read_value(const std::string& yaml, const std::string& key) {
  const std::size_t at = yaml.find(key + ": ");
  if (at == std::string::npos) return "?";
  const std::size_t start = at + key.size() + 2;
  std::string value = yaml.substr(start, yaml.find('\n', start) - start);
  if (value.size() >= 2 && value.front() == '"') value = value.substr(1, value.size() - 2);
  return value;
}

}  // namespace

std::string ompl_benchmark_log(const RunConfig& config, const std::string& run_dir,
                               const std::string& map) {
  const std::vector<TrialRecord> all = read_trial_records(config, run_dir);
  const std::map<std::string, double> seconds = trial_seconds(run_dir);
  const std::string run = fs::exists(run_dir + "/run.yaml")
                              ? read_text_file(run_dir + "/run.yaml", "run summary")
                              : std::string();
  double total = 0.0;
  for (const auto& [key, s] : seconds) {
    if (key.rfind(map + "/", 0) == 0) total += s;
  }
  std::ostringstream log;
  log << "sfnn-bench version 0.1.0\n";
  log << "Experiment " << map << "\n";
  log << "0 experiment properties\n";
  log << "Running on " << read_value(run, "host") << "\n";
  log << "Starting at " << read_value(run, "started_utc") << "\n";
  log << "<<<|\n"
      << config.text << (config.text.empty() || config.text.back() == '\n' ? "" : "\n") << "|>>>\n";
  log << "<<<|\n" << read_value(run, "cpu") << "\n|>>>\n";
  log << config.seed << " is the random seed\n";
  log << "0 seconds per run\n";  // no time limit: a trial ends by scans, not time
  log << "0 MB per run\n";
  // The planners: the variants that ran on this map.
  std::vector<const Variant*> planners;
  std::size_t runs = 0;
  for (const Variant& v : config.variants) {
    const std::size_t n = select(all, map, v.name).size();
    if (n == 0) continue;
    planners.push_back(&v);
    runs = std::max(runs, n);
  }
  log << runs << " runs per planner\n";
  log << format_double(total) << " seconds spent to collect the data\n";
  log << "1 enum type\n";
  log << "end|found|c_max|no_candidate\n";
  log << planners.size() << " planners\n";
  for (const Variant* planner : planners) {
    const Variant& v = *planner;
    log << v.name << "\n";
    log << "0 common properties\n";
    log << "7 properties for each run\n";
    log << "scans INTEGER\nscans_table2 INTEGER\ntime REAL\nsolved BOOLEAN\ncollisions INTEGER\n"
           "false_detections INTEGER\nend ENUM\n";
    const std::vector<const TrialRecord*> mine = select(all, map, v.name);
    log << mine.size() << " runs\n";
    for (const TrialRecord* r : mine) {
      const auto it = seconds.find(r->map + "/" + r->variant + "/" + std::to_string(r->start));
      const int end = static_cast<int>(r->end);  // the ENUM's values: TrialEnd's, in order
      log << r->scans << "; " << r->scans_table2 << "; "
          << format_double(it == seconds.end() ? 0.0 : it->second) << "; "
          << (r->end == exploration::TrialEnd::kFound ? 1 : 0) << "; " << r->collisions << "; "
          << r->false_detections << "; " << end << "; \n";
    }
    log << ".\n";
  }
  return log.str();
}

std::vector<std::string> export_ompl(const std::string& run_dir, const std::string& out) {
  const std::string source =
      read_text_file(run_dir + "/config_file.txt",
                     "run folder file (is " + run_dir + " a folder of sfnn-bench run?)");
  const RunConfig config = load_run_config(source);
  if (config.text != read_text_file(run_dir + "/config.yaml", "run config")) {
    throw UsageError(source + " has changed since the run in " + run_dir + " was made");
  }
  std::vector<std::string> maps;
  for (const TrialRecord& r : read_trial_records(config, run_dir)) {
    if (std::find(maps.begin(), maps.end(), r.map) == maps.end()) maps.push_back(r.map);
  }
  if (maps.empty()) throw DataError(run_dir + ": no finished trial to export");
  std::string stem = out;
  if (stem.size() > 4 && stem.substr(stem.size() - 4) == ".log") stem.resize(stem.size() - 4);
  const std::string folder = fs::path(stem).parent_path().string();
  if (!folder.empty()) ensure_directory(folder);
  std::vector<std::string> files;
  for (const std::string& map : maps) {
    files.push_back(stem + "_" + map + ".log");
    write_text_file(files.back(), ompl_benchmark_log(config, run_dir, map));
  }
  return files;
}

}  // namespace sfnn::experiment

#include "experiment/runner.h"

#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <mutex>
#include <sstream>
#include <thread>
#include <utility>
#include <vector>

#include "core/config.h"
#include "core/error.h"
#include "core/files.h"
#include "core/format.h"
#include "core/log.h"
#include "core/threads.h"
#include "core/timer.h"
#include "core/yaml_writer.h"
#include "detection/manhole_detector.h"
#include "experiment/scenario.h"
#include "experiment/statistics.h"
#include "experiment/trial_run.h"
#include "perception/normals.h"
#include "render/snapshot.h"
#include "robot/collision/collision_world.h"
#include "robot/kinematics.h"
#include "robot/robot_model.h"
#include "sensor/ray_caster.h"
#include "world/mesh_io.h"

namespace sfnn::experiment {
namespace fs = std::filesystem;
namespace {

std::vector<std::string> split(const std::string& text, char by) {
  std::vector<std::string> parts;
  std::string part;
  std::istringstream in(text);
  while (std::getline(in, part, by)) parts.push_back(part);
  if (!text.empty() && text.back() == by) parts.emplace_back();
  return parts;
}

std::string join_degrees(const std::vector<double>& q) {
  std::string text;
  for (std::size_t i = 0; i < q.size(); ++i) text += (i ? ";" : "") + format_significant(q[i]);
  return text;
}

// One variant applied to one map: the scenario it runs.
struct Arm {
  int map = 0;
  int variant = 0;
  const LoadedScenario* loaded = nullptr;
};

struct TrialTask {
  int index = 0;  // in the run's canonical order: map, start, variant
  int map = 0;
  int start = 0;
  int variant = 0;
};

std::string trial_dir(const std::string& root, const std::string& map, const std::string& variant,
                      int start) {
  return (fs::path(root) / "trials" / map / variant / ("start_" + std::to_string(start))).string();
}

// The scenarios the run needs: each map once, and once more per variant that changes the map.
class Scenarios {
 public:
  explicit Scenarios(const RunConfig& config) : config_(config) {
    for (const MapEntry& entry : config.maps) {
      base_.push_back(
          std::make_unique<LoadedScenario>(load_all(load_scenario(entry.scenario_file))));
    }
    for (std::size_t m = 0; m < config.maps.size(); ++m) {
      for (std::size_t v = 0; v < config.variants.size(); ++v) {
        const Variant& variant = config.variants[v];
        const LoadedScenario& base = *base_[m];
        if (!variant.overrides_anything()) {
          arms_[{m, v}] = &base;
          continue;
        }
        const Scenario s = variant_scenario(config, config.maps[m], base.scenario, variant);
        // A new prior truth when the grid changes; the same scene and robot otherwise.
        LoadedScenario copy = base;
        copy.scenario = s;
        if (variant.map_resolution) copy.prior_truth = load_all(s).prior_truth;
        copy.scenario.base = base.scenario.base;
        owned_.push_back(std::make_unique<LoadedScenario>(std::move(copy)));
        arms_[{m, v}] = owned_.back().get();
      }
    }
  }
  const LoadedScenario& base(std::size_t map) const { return *base_[map]; }
  const LoadedScenario& arm(std::size_t map, std::size_t variant) const {
    return *arms_.at({map, variant});
  }
  int starts(std::size_t map) const {
    const int all = base_[map]->scenario.start_count();
    const int wanted = config_.maps[map].starts;
    return wanted > 0 ? std::min(all, wanted) : all;
  }

 private:
  const RunConfig& config_;
  std::vector<std::unique_ptr<LoadedScenario>> base_;
  std::vector<std::unique_ptr<LoadedScenario>> owned_;
  std::map<std::pair<std::size_t, std::size_t>, const LoadedScenario*> arms_;
};

// Runs tasks 0..n-1 on `threads` threads; the first exception stops the rest and is rethrown.
template <typename Task>
void parallel_for(int n, int threads, Task&& task) {
  std::atomic<int> next{0};
  std::atomic<bool> failed{false};
  std::exception_ptr error;
  std::mutex error_mutex;
  const auto work = [&](int worker) {
    for (;;) {
      const int i = next.fetch_add(1);
      if (i >= n || failed) return;
      try {
        task(i, worker);
      } catch (...) {
        std::lock_guard<std::mutex> lock(error_mutex);
        if (!error) error = std::current_exception();
        failed = true;
      }
    }
  };
  std::vector<std::thread> pool;
  for (int w = 1; w < threads; ++w) pool.emplace_back(work, w);
  work(0);
  for (std::thread& t : pool) t.join();
  if (error) std::rethrow_exception(error);
}

int worker_count(int requested) {
  if (const std::string problem = thread_count_problem(requested); !problem.empty()) {
    throw UsageError("--threads: " + problem);
  }
  return thread_team(requested);
}

// Start poses of every map: read from starts/<map>.csv when a resumed run wrote them, else drawn
// (in parallel) and written there.
std::vector<std::vector<robot::JointVector>> start_poses(const RunConfig& config,
                                                         const Scenarios& scenarios,
                                                         const std::string& dir, int threads) {
  std::vector<std::vector<robot::JointVector>> starts(config.maps.size());
  std::vector<std::pair<int, int>> todo;
  for (std::size_t m = 0; m < config.maps.size(); ++m) {
    const LoadedScenario& l = scenarios.base(m);
    starts[m].resize(static_cast<std::size_t>(scenarios.starts(m)));
    const std::string file = (fs::path(dir) / "starts" / (l.scenario.name + ".csv")).string();
    bool read = false;
    if (fs::exists(file)) {
      const std::vector<std::string> lines = split(read_text_file(file, "start poses"), '\n');
      if (static_cast<int>(lines.size()) >= scenarios.starts(m) + 1) {
        for (int k = 0; k < scenarios.starts(m); ++k) {
          const std::vector<std::string> cells = split(lines[static_cast<std::size_t>(k) + 1], ',');
          std::vector<double> degrees;
          for (std::size_t c = 1; c < cells.size(); ++c) degrees.push_back(std::stod(cells[c]));
          starts[m][static_cast<std::size_t>(k)] = robot::q_from_degrees(degrees);
        }
        read = true;
      }
    }
    if (!read) {
      for (int k = 0; k < scenarios.starts(m); ++k) todo.emplace_back(static_cast<int>(m), k);
    }
  }
  parallel_for(static_cast<int>(todo.size()), threads, [&](int i, int) {
    const auto [m, k] = todo[static_cast<std::size_t>(i)];
    starts[static_cast<std::size_t>(m)][static_cast<std::size_t>(k)] =
        start_pose(scenarios.base(static_cast<std::size_t>(m)), k);
  });
  ensure_directory((fs::path(dir) / "starts").string());
  for (std::size_t m = 0; m < config.maps.size(); ++m) {
    const LoadedScenario& l = scenarios.base(m);
    std::ostringstream csv;
    csv << "start";
    for (int j = 1; j <= l.model.dof(); ++j) csv << ",q" << j << "_deg";
    csv << '\n';
    for (std::size_t k = 0; k < starts[m].size(); ++k) {
      csv << k;
      // Start poses are whole degrees; shortest round-trip text keeps listed ones exact too.
      for (const double d : robot::q_to_degrees(starts[m][k])) csv << ',' << format_double(d);
      csv << '\n';
    }
    write_text_file((fs::path(dir) / "starts" / (l.scenario.name + ".csv")).string(), csv.str());
  }
  return starts;
}

TrialRecord record_of(const TrialRun& run, const MapEntry& entry, const std::string& variant,
                      const LoadedScenario& loaded) {
  TrialRecord r;
  r.map = run.scenario;
  r.paper_map = entry.paper_map;
  r.variant = variant;
  r.strategy = run.strategy;
  r.start = run.start;
  r.seed = run.seed;
  r.c_max = loaded.scenario.c_max;
  r.scans = run.result.scans;
  const bool found = run.result.end == exploration::TrialEnd::kFound;
  r.scans_table2 = found ? run.result.scans : r.c_max;
  r.found = run.result.found.empty() ? "none" : run.result.found;
  r.end = run.result.end;
  r.false_detections = run.false_detections();
  r.collisions = run.collisions();
  r.min_distance = std::numeric_limits<double>::infinity();
  for (const MoveAudit& m : run.moves) r.min_distance = std::min(r.min_distance, m.min_distance);
  r.q_start_deg = robot::q_to_degrees(run.q_start);
  return r;
}

// Prefixes every data row of a per-trial CSV with the trial's key.
std::string keyed_rows(const std::string& csv, const std::string& key, bool header,
                       const std::string& key_header) {
  std::ostringstream out;
  const std::vector<std::string> lines = split(csv, '\n');
  for (std::size_t i = 0; i < lines.size(); ++i) {
    if (lines[i].empty()) continue;
    if (i == 0) {
      if (header) out << key_header << ',' << lines[i] << '\n';
      continue;
    }
    out << key << ',' << lines[i] << '\n';
  }
  return out.str();
}

std::string host_name() {
  char name[256] = {0};
  return gethostname(name, sizeof name - 1) == 0 ? std::string(name) : "?";
}

std::string cpu_model() {
  std::ifstream in("/proc/cpuinfo");
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("model name", 0) == 0) return line.substr(line.find(':') + 2);
  }
  return "?";
}

std::string git_commit(const std::string& config_file) {
  const fs::path dir = fs::absolute(config_file).parent_path();
  const std::string command = "git -C '" + dir.string() + "' rev-parse HEAD 2>/dev/null";
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return "?";
  char text[64] = {0};
  const bool ok = std::fgets(text, sizeof text, pipe) != nullptr;
  pclose(pipe);
  std::string commit = ok ? text : "?";
  while (!commit.empty() && (commit.back() == '\n' || commit.back() == '\r')) commit.pop_back();
  return commit.empty() ? "?" : commit;
}

std::string utc_now() {
  const std::time_t now = std::time(nullptr);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&now));
  return text;
}

// Every library whose code computes a result, with its version (the module that wraps it says it).
std::vector<std::pair<std::string, std::string>> library_versions() {
  return {{"embree", sensor::embree_version()},
          {"bullet", robot::bullet_version()},
          {"pcl", perception::pcl_version()},
          {"opencv", detection::opencv_version()},
          {"urdfdom", robot::urdfdom_version()},
          {"yaml-cpp", yaml_cpp_version()},
          {"eigen", eigen_version()},
          {"assimp", world::assimp_version()},
          {"osmesa", render::osmesa_version()}};
}

double peak_memory_mib() {
  struct rusage usage {};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<double>(usage.ru_maxrss) / 1024.0;  // ru_maxrss is in KiB on Linux
}

// The tables of a folder: trials.csv, steps.csv, timing.csv, summary.csv, table2.md.
void write_tables(const RunConfig& config, const std::string& dir) {
  const std::vector<TrialRecord> records = read_trial_records(config, dir);
  std::string steps, timing;
  bool first = true;
  for (const TrialRecord& r : records) {
    const std::string folder = trial_dir(dir, r.map, r.variant, r.start);
    const std::string key = r.map + ',' + r.variant + ',' + std::to_string(r.start);
    steps += keyed_rows(read_text_file(folder + "/steps.csv", "trial steps"), key, first,
                        "map,strategy,start");
    timing += keyed_rows(read_text_file(folder + "/timing.csv", "trial timing"), key, first,
                         "map,strategy,start");
    first = false;
  }
  write_text_file(dir + "/trials.csv", trials_csv(records));
  write_text_file(dir + "/steps.csv", steps);
  write_text_file(dir + "/timing.csv", timing);
  write_text_file(dir + "/summary.csv", summary_csv(config, records));
  write_text_file(dir + "/table2.md", table2_md(config, records));
}

// A run folder holds one run: its config.yaml names the config it was made with.
void claim_folder(const RunConfig& config, const std::string& dir, bool resume) {
  ensure_directory(dir);
  const std::string file = dir + "/config.yaml";
  if (fs::exists(file)) {
    if (read_text_file(file, "run config") != config.text) {
      throw UsageError(dir +
                       " holds a run of another config (its config.yaml differs); give "
                       "another --out");
    }
    if (!resume) {
      throw UsageError(dir +
                       " already holds this run; --resume finishes it, or give another --out");
    }
    return;
  }
  if (fs::exists(dir + "/trials")) {
    throw UsageError(dir + " holds trials of an unknown run (no config.yaml); give another --out");
  }
  write_text_file(dir + "/config_file.txt",
                  fs::absolute(config.source).lexically_normal().string());
  write_text_file(file, config.text);  // last: the folder is claimed when it exists
}

class Progress {
 public:
  Progress(int total, bool quiet) : total_(total), quiet_(quiet), terminal_(isatty(2) != 0) {}
  void started() { ++running_; }
  void finished(const TrialRecord& r) {
    std::lock_guard<std::mutex> lock(mutex_);
    --running_;
    ++done_;
    if (quiet_) return;
    const double elapsed = clock_.seconds();
    const double left = done_ > 0 ? elapsed / done_ * (total_ - done_) : 0.0;
    char line[256];
    if (terminal_) {
      const int width = 30;
      const int filled = total_ > 0 ? width * done_ / total_ : width;
      std::string bar(static_cast<std::size_t>(filled), '#');
      bar.resize(width, '.');
      std::snprintf(line, sizeof line, "\r[%s] %d/%d trials, %d running, %.0f s left   ",
                    bar.c_str(), done_, total_, running_.load(), left);
      std::fputs(line, stderr);
      if (done_ == total_) std::fputs("\n", stderr);
    } else {
      std::snprintf(line, sizeof line, "trial %d/%d: %s %s start %d: %d scans, %s (%s)", done_,
                    total_, r.map.c_str(), r.variant.c_str(), r.start, r.scans, to_string(r.end),
                    r.found.c_str());
      log_info(line);
    }
  }

 private:
  int total_;
  bool quiet_;
  bool terminal_;
  std::atomic<int> running_{0};
  int done_ = 0;
  std::mutex mutex_;
  Stopwatch clock_;
};

}  // namespace

std::string TrialRecord::csv_header() {
  return "map,paper_map,strategy,registered_strategy,start,seed,c_max,scans,scans_table2,found,end,"
         "false_detections,collisions,min_distance_m,q_start_deg";
}

std::string TrialRecord::csv_row() const {
  std::ostringstream row;
  row << map << ',' << paper_map << ',' << variant << ',' << strategy << ',' << start << ',' << seed
      << ',' << c_max << ',' << scans << ',' << scans_table2 << ',' << found << ','
      << to_string(end) << ',' << false_detections << ',' << collisions << ','
      << (std::isfinite(min_distance) ? format_significant(min_distance) : "") << ','
      << join_degrees(q_start_deg);
  return row.str();
}

TrialRecord TrialRecord::from_csv_row(const std::string& row, const std::string& where) {
  const std::vector<std::string> c = split(row, ',');
  if (c.size() != 15)
    throw DataError(where + ": expected 15 fields, got " + std::to_string(c.size()));
  try {
    TrialRecord r;
    r.map = c[0];
    r.paper_map = c[1];
    r.variant = c[2];
    r.strategy = c[3];
    r.start = std::stoi(c[4]);
    r.seed = std::stoull(c[5]);
    r.c_max = std::stoi(c[6]);
    r.scans = std::stoi(c[7]);
    r.scans_table2 = std::stoi(c[8]);
    r.found = c[9];
    const auto end = value_of(exploration::trial_ends(), c[10]);
    if (!end) {
      throw DataError(where + ": field 'end': expected one of " +
                      joined_names(exploration::trial_ends()) + ", got '" + c[10] + "'");
    }
    r.end = *end;
    r.false_detections = std::stoi(c[11]);
    r.collisions = std::stoi(c[12]);
    r.min_distance = c[13].empty() ? std::numeric_limits<double>::infinity() : std::stod(c[13]);
    for (const std::string& d : split(c[14], ';')) {
      if (!d.empty()) r.q_start_deg.push_back(std::stod(d));
    }
    return r;
  } catch (const std::logic_error&) {
    throw DataError(where + ": a field that is not a number where one is expected");
  }
}

std::vector<TrialRecord> read_trial_records(const RunConfig& config, const std::string& dir) {
  // The canonical order: maps as listed, then start, then variant; a record per finished trial.
  std::vector<TrialRecord> records;
  for (const MapEntry& entry : config.maps) {
    const Scenario s = load_scenario(entry.scenario_file);
    const int all = s.start_count();
    const int starts = entry.starts > 0 ? std::min(all, entry.starts) : all;
    for (int k = 0; k < starts; ++k) {
      for (const Variant& v : config.variants) {
        const std::string file = trial_dir(dir, s.name, v.name, k) + "/record.csv";
        if (!fs::exists(file)) continue;
        const std::vector<std::string> lines = split(read_text_file(file, "trial record"), '\n');
        if (lines.size() < 2) throw DataError(file + ": expected a header and a row");
        records.push_back(TrialRecord::from_csv_row(lines[1], file + ":2"));
      }
    }
  }
  return records;
}

std::string trials_csv(const std::vector<TrialRecord>& records) {
  std::string csv = TrialRecord::csv_header() + "\n";
  for (const TrialRecord& r : records) csv += r.csv_row() + "\n";
  return csv;
}

namespace {

// The paper's Table II values: strategy,map,mean,sd (empty for N/A).
struct PaperValue {
  double mean = std::numeric_limits<double>::quiet_NaN();
  double sd = std::numeric_limits<double>::quiet_NaN();
};

std::map<std::pair<std::string, std::string>, PaperValue> read_paper_table(
    const std::string& file) {
  std::map<std::pair<std::string, std::string>, PaperValue> values;
  if (file.empty()) return values;
  const std::vector<std::string> lines = split(read_text_file(file, "paper table"), '\n');
  for (std::size_t i = 1; i < lines.size(); ++i) {
    if (lines[i].empty() || lines[i][0] == '#') continue;
    const std::vector<std::string> c = split(lines[i], ',');
    if (c.size() != 4) {
      throw DataError(file + ":" + std::to_string(i + 1) + ": expected strategy,map,mean,sd");
    }
    PaperValue v;
    try {
      if (!c[2].empty()) v.mean = std::stod(c[2]);
      if (!c[3].empty()) v.sd = std::stod(c[3]);
    } catch (const std::logic_error&) {
      throw DataError(file + ":" + std::to_string(i + 1) +
                      ": mean and sd must be numbers or empty");
    }
    values[{c[0], c[1]}] = v;
  }
  return values;
}

// Records of one map and variant, in start order.
std::vector<const TrialRecord*> select(const std::vector<TrialRecord>& records,
                                       const std::string& map, const std::string& variant) {
  std::vector<const TrialRecord*> out;
  for (const TrialRecord& r : records) {
    if (r.map == map && r.variant == variant) out.push_back(&r);
  }
  return out;
}

std::vector<std::string> map_names(const std::vector<TrialRecord>& records) {
  std::vector<std::string> names;
  for (const TrialRecord& r : records) {
    if (std::find(names.begin(), names.end(), r.map) == names.end()) names.push_back(r.map);
  }
  return names;
}

std::string mean_sd(double mean, double sd) {
  if (std::isnan(mean)) return "N/A";
  char text[64];
  if (std::isnan(sd)) {
    std::snprintf(text, sizeof text, "%.1f", mean);
  } else {
    std::snprintf(text, sizeof text, "%.1f (%.1f)", mean, sd);
  }
  return text;
}

}  // namespace

std::string summary_csv(const RunConfig& config, const std::vector<TrialRecord>& records) {
  std::ostringstream csv;
  csv << "map,paper_map,strategy,n,mean,sd,median,q1,q3,iqr,found,success_rate,censored_c_max,"
         "no_candidate,collisions,false_detections\n";
  for (const std::string& map : map_names(records)) {
    for (const Variant& v : config.variants) {
      const auto rows = select(records, map, v.name);
      if (rows.empty()) continue;
      std::vector<double> scans;
      int found = 0, censored = 0, stuck = 0, collisions = 0, false_detections = 0;
      for (const TrialRecord* r : rows) {
        scans.push_back(r->scans_table2);
        found += r->end == exploration::TrialEnd::kFound;
        censored += r->end == exploration::TrialEnd::kMaxScans;
        stuck += r->end == exploration::TrialEnd::kNoCandidate;
        collisions += r->collisions;
        false_detections += r->false_detections;
      }
      const Summary s = summarise(scans);
      csv << map << ',' << rows.front()->paper_map << ',' << v.name << ',' << s.count << ','
          << format_significant(s.mean) << ',' << format_significant(s.sd) << ','
          << format_significant(s.median) << ',' << format_significant(s.q1) << ','
          << format_significant(s.q3) << ',' << format_significant(s.q3 - s.q1) << ',' << found
          << ','
          << format_significant(static_cast<double>(found) / static_cast<double>(rows.size()))
          << ',' << censored << ',' << stuck << ',' << collisions << ',' << false_detections
          << '\n';
    }
  }
  return csv.str();
}

namespace {

// "| first | a: map | ... |" and the rule below it.
void table_head(std::ostringstream& md, const std::string& first,
                const std::vector<std::string>& columns) {
  md << "| " << first << " |";
  for (const std::string& c : columns) md << ' ' << c << " |";
  md << "\n|---|";
  for (std::size_t i = 0; i < columns.size(); ++i) md << "---|";
  md << '\n';
}

std::string paper_letter(const std::vector<TrialRecord>& records, const std::string& map,
                         const std::string& variant) {
  const auto rows = select(records, map, variant);
  return rows.empty() ? "" : rows.front()->paper_map;
}

// "mean (sd), found k/n" of one strategy on one map.
std::string ours_cell(const std::vector<TrialRecord>& records, const std::string& map,
                      const std::string& variant) {
  const auto rows = select(records, map, variant);
  std::vector<double> scans;
  int found = 0;
  for (const TrialRecord* r : rows) {
    scans.push_back(r->scans_table2);
    found += r->end == exploration::TrialEnd::kFound;
  }
  const Summary s = summarise(scans);
  return (rows.empty() ? std::string("-") : mean_sd(s.mean, s.sd)) + ", found " +
         std::to_string(found) + "/" + std::to_string(rows.size());
}

// " p = ... (n = ...), +d.d |": the baseline against `other` on the starts both ran.
std::string wilcoxon_cell(const std::vector<TrialRecord>& records, const std::string& map,
                          const std::string& baseline, const std::string& other) {
  const auto others = select(records, map, other);
  std::vector<double> x, y;
  for (const TrialRecord* b : select(records, map, baseline)) {
    for (const TrialRecord* o : others) {
      if (o->start == b->start) {
        x.push_back(b->scans_table2);
        y.push_back(o->scans_table2);
      }
    }
  }
  if (x.empty()) return " - |";
  const SignedRankTest t = wilcoxon_signed_rank(x, y);
  double diff = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) diff += x[i] - y[i];
  char text[96];
  std::snprintf(text, sizeof text, " p = %.3g (n = %d), %+.1f |", t.p, t.n,
                diff / static_cast<double>(x.size()));
  return text;
}

}  // namespace

std::string table2_md(const RunConfig& config, const std::vector<TrialRecord>& records) {
  const auto paper = read_paper_table(config.paper_table);
  const std::vector<std::string> maps = map_names(records);
  std::ostringstream md;
  md << "# " << config.name << ": scans until the key feature is detected\n\n";
  md << "Mean (SD) of the scans per trial, as the paper's Table II counts them: the start scan is "
        "scan 1, and a trial that does not find the tunnel or manhole (in c_max scans, or "
        "ending early with no candidate left) is recorded as c_max. Ours over the starts of "
        "each map (the same starts for every strategy); the paper's in the row below each strategy "
        "it ran, N/A on the maps it did not run it on. Seed "
     << config.seed << ", " << records.size() << " trials.\n\n";
  std::vector<std::string> columns;
  for (const std::string& m : maps) {
    const std::string letter = paper_letter(records, m, records.front().variant);
    columns.push_back((letter.empty() ? "" : letter + ": ") + m);
  }
  table_head(md, "strategy", columns);
  for (const Variant& v : config.variants) {
    md << "| " << v.name << " |";
    for (const std::string& m : maps) md << ' ' << ours_cell(records, m, v.name) << " |";
    md << '\n';
    // The paper's row, for the strategies it ran (N/A on the maps it did not run them on).
    std::vector<std::string> cells;
    bool any = false;
    for (const std::string& m : maps) {
      const auto it = paper.find({v.name, paper_letter(records, m, v.name)});
      any = any || it != paper.end();
      cells.push_back(it == paper.end() ? "N/A" : mean_sd(it->second.mean, it->second.sd));
    }
    if (any) {
      md << "| " << v.name << " (paper) |";
      for (const std::string& cell : cells) md << ' ' << cell << " |";
      md << '\n';
    }
  }
  md << "\nPaired two-sided Wilcoxon signed-rank test of " << config.baseline
     << " against each other strategy on the same starts (exact p; n: starts whose counts "
        "differ; mean difference "
     << config.baseline << " - other, negative when " << config.baseline << " needs fewer):\n\n";
  table_head(md, "against", maps);
  for (const Variant& v : config.variants) {
    if (v.name == config.baseline) continue;
    md << "| " << v.name << " |";
    for (const std::string& m : maps) md << wilcoxon_cell(records, m, config.baseline, v.name);
    md << '\n';
  }
  return md.str();
}

namespace {

// This shard's trials in the canonical order (maps, starts, variants), less those a resumed run
// finished; `in_shard` counts them all.
std::vector<TrialTask> shard_tasks(const RunConfig& config, const RunOptions& options,
                                   const Scenarios& scenarios, int* in_shard) {
  std::vector<TrialTask> tasks;
  int index = 0;
  *in_shard = 0;
  for (std::size_t m = 0; m < config.maps.size(); ++m) {
    for (int k = 0; k < scenarios.starts(m); ++k) {
      for (std::size_t v = 0; v < config.variants.size(); ++v, ++index) {
        if (index % options.shards != options.shard) continue;
        ++*in_shard;
        const std::string folder =
            trial_dir(options.out_dir, scenarios.base(m).scenario.name, config.variants[v].name, k);
        if (options.resume && fs::exists(folder + "/record.csv")) continue;
        tasks.push_back({index, static_cast<int>(m), k, static_cast<int>(v)});
      }
    }
  }
  return tasks;
}

// The run's manifest, written last: a folder with run.yaml holds a finished run.
std::string run_yaml(const RunConfig& config, const RunOptions& options, int in_shard, int run_now,
                     int threads, const std::string& started, double wall_s) {
  YamlWriter out;
  out.comment("How this run was made; written last: a folder with run.yaml holds a finished run");
  out.begin_map().key("run").begin_map();
  out.key("name").value(config.name).key("config").value(config.source);
  out.key("seed").value(std::to_string(config.seed));
  out.key("shard").value(std::to_string(options.shard) + "/" + std::to_string(options.shards));
  out.key("trials_in_shard").value(in_shard);
  out.key("trials_run_now").value(run_now);
  out.key("threads").value(threads);
  out.key("commit").value(git_commit(config.source));
  out.key("host").value(host_name()).key("cpu").value(cpu_model());
  out.key("cores").value(static_cast<int>(std::thread::hardware_concurrency()));
  out.key("libraries").begin_map();
  for (const auto& [name, version] : library_versions()) out.key(name).value(version);
  out.end_map();
  // The inputs as read, so the run can be read without the tree at its commit.
  out.key("config_as_run").literal(config.text);
  out.key("scenarios_as_run").begin_map();
  for (const MapEntry& map : config.maps) {
    out.key(map.scenario_file).literal(read_text_file(map.scenario_file, "scenario"));
  }
  out.end_map();
  out.key("started_utc").value(started);
  out.key("wall_time_s").value(wall_s);
  out.key("peak_memory_mib").value(peak_memory_mib());
  out.end_map().end_map();
  return out.str();
}

}  // namespace

void run_experiment(const RunConfig& config, const RunOptions& options) {
  if (options.shards < 1 || options.shard < 0 || options.shard >= options.shards) {
    throw UsageError("--shard I/N needs 0 <= I < N");
  }
  const Stopwatch wall;
  const std::string started = utc_now();
  const std::string dir = options.out_dir;
  claim_folder(config, dir, options.resume);
  const int threads = worker_count(options.threads);
  const Scenarios scenarios(config);
  const auto starts = start_poses(config, scenarios, dir, threads);
  int in_shard = 0;
  const std::vector<TrialTask> tasks = shard_tasks(config, options, scenarios, &in_shard);

  Progress progress(static_cast<int>(tasks.size()), options.quiet);
  // One workspace per thread and arm, built on first use.
  std::vector<std::map<const LoadedScenario*, std::unique_ptr<TrialWorkspace>>> workspaces(
      static_cast<std::size_t>(threads));
  const Snapshots snapshots = options.snapshots.value_or(config.snapshots);
  parallel_for(static_cast<int>(tasks.size()), threads, [&](int i, int worker) {
    const TrialTask& task = tasks[static_cast<std::size_t>(i)];
    const Variant& variant = config.variants[static_cast<std::size_t>(task.variant)];
    const LoadedScenario& loaded =
        scenarios.arm(static_cast<std::size_t>(task.map), static_cast<std::size_t>(task.variant));
    auto& workspace = workspaces[static_cast<std::size_t>(worker)][&loaded];
    if (!workspace) workspace = std::make_unique<TrialWorkspace>(loaded, 1);
    progress.started();
    const std::string folder = trial_dir(dir, loaded.scenario.name, variant.name, task.start);
    TrialRunOptions trial_options;
    trial_options.threads = 1;
    trial_options.out_dir = folder;
    trial_options.variant = variant.name;
    trial_options.snapshots = snapshots;
    const TrialRun run =
        run_trial(loaded, *workspace, variant.strategy, task.start,
                  starts[static_cast<std::size_t>(task.map)][static_cast<std::size_t>(task.start)],
                  config.seed, trial_options);
    write_trial(run, loaded, folder);
    const TrialRecord record =
        record_of(run, config.maps[static_cast<std::size_t>(task.map)], variant.name, loaded);
    write_text_file(folder + "/record.csv",
                    TrialRecord::csv_header() + "\n" + record.csv_row() + "\n");
    progress.finished(record);
  });

  write_tables(config, dir);
  write_text_file(dir + "/run.yaml",
                  run_yaml(config, options, in_shard, static_cast<int>(tasks.size()), threads,
                           started, wall.seconds()));
}

void merge_runs(const std::vector<std::string>& dirs, const std::string& out_dir) {
  if (dirs.empty()) throw UsageError("merge needs at least one run folder");
  const std::string text = read_text_file(dirs.front() + "/config.yaml", "run config");
  for (const std::string& d : dirs) {
    if (read_text_file(d + "/config.yaml", "run config") != text) {
      throw UsageError(d + " is a run of another config than " + dirs.front());
    }
  }
  // The config itself, from where the run read it (its maps are named relative to it).
  const std::string source = read_text_file(dirs.front() + "/config_file.txt", "run config path");
  const RunConfig config = load_run_config(source);
  if (config.text != text) {
    throw UsageError(source + " has changed since the run in " + dirs.front() + " was made");
  }
  ensure_directory(out_dir);
  if (!fs::exists(out_dir + "/config.yaml")) {
    write_text_file(out_dir + "/config_file.txt", source);
    write_text_file(out_dir + "/config.yaml", text);
  }
  for (const std::string& d : dirs) {
    if (fs::equivalent(d, out_dir)) continue;
    for (const char* sub : {"trials", "starts"}) {
      const fs::path from = fs::path(d) / sub;
      if (!fs::exists(from)) continue;
      fs::copy(from, fs::path(out_dir) / sub,
               fs::copy_options::recursive | fs::copy_options::overwrite_existing);
    }
  }
  write_tables(config, out_dir);
  YamlWriter out;
  out.begin_map().key("run").begin_map();
  out.key("name").value(config.name).key("merged_from").begin_list();
  for (const std::string& d : dirs) out.value(d);
  out.end_list();
  out.key("trials").value(static_cast<int>(read_trial_records(config, out_dir).size()));
  out.end_map().end_map();
  write_text_file(out_dir + "/run.yaml", out.str());
}

}  // namespace sfnn::experiment

#include "study/runner.h"

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>
#include <mutex>
#include <set>
#include <sstream>
#include <thread>
#include <utility>
#include <vector>

#include "core/error.h"
#include "core/files.h"
#include "core/format.h"
#include "core/log.h"
#include "core/threads.h"
#include "core/timer.h"
#include "core/yaml_writer.h"
#include "exploration/strategy.h"
#include "robot/kinematics.h"
#include "simulation/scenario.h"
#include "simulation/trial_run.h"
#include "study/fidelity_report.h"
#include "study/provenance.h"

namespace sfnn::experiment {
namespace fs = std::filesystem;
namespace {

struct TrialTask {
  int index = 0;  // in the run's canonical order: map, start, variant
  int map = 0;
  int start = 0;
  int variant = 0;
};

// The scenarios the run needs: each map once (maps of one scene share it), and once more per
// variant that changes a key, on each map it runs on (an arm).
class Scenarios {
 public:
  explicit Scenarios(const RunConfig& config) : maps_(run_maps(config)) {
    for (std::size_t m = 0; m < maps_.size(); ++m) {
      const LoadedScenario* like = nullptr;
      for (std::size_t earlier = 0; earlier < m; ++earlier) {
        if (maps_[earlier].scenario.scene_file == maps_[m].scenario.scene_file) {
          like = base_[earlier].get();
        }
      }
      base_.push_back(std::make_unique<LoadedScenario>(like ? load_like(maps_[m].scenario, *like)
                                                            : load_all(maps_[m].scenario)));
    }
    for (std::size_t m = 0; m < maps_.size(); ++m) {
      for (std::size_t v = 0; v < config.variants.size(); ++v) {
        const Variant& variant = config.variants[v];
        if (!variant.runs_on(maps_[m].label)) continue;
        if (variant.overrides.empty()) {
          arms_[{m, v}] = base_[m].get();
          continue;
        }
        owned_.push_back(std::make_unique<LoadedScenario>(
            load_like(variant_scenario(*maps_[m].entry, variant), *base_[m])));
        arms_[{m, v}] = owned_.back().get();
      }
    }
  }
  std::size_t size() const { return maps_.size(); }
  const RunMap& map(std::size_t m) const { return maps_[m]; }
  const LoadedScenario& base(std::size_t m) const { return *base_[m]; }
  // Null when the variant does not run on the map.
  const LoadedScenario* arm(std::size_t m, std::size_t v) const {
    const auto it = arms_.find({m, v});
    return it == arms_.end() ? nullptr : it->second;
  }
  int starts(std::size_t m) const { return maps_[m].starts; }

 private:
  std::vector<RunMap> maps_;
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

// On a terminal a bar of what is done, running and the time left; elsewhere a line per item.
class Progress {
 public:
  Progress(int total, bool quiet, std::string what = "trials")
      : total_(total), quiet_(quiet), terminal_(isatty(2) != 0), what_(std::move(what)) {}
  void started() { ++running_; }
  void finished(const TrialRecord& r) {
    finished("trial", r.map + " " + r.variant + " start " + std::to_string(r.start) + ": " +
                          std::to_string(r.scans) + " scans, " + to_string(r.end) + " (" + r.found +
                          ")");
  }
  // `item` is done ("start", "girder_b start 3: difficulty 1").
  void finished(const std::string& item, const std::string& text) {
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
      std::snprintf(line, sizeof line, "\r[%s] %d/%d %s, %d running, %.0f s left   ", bar.c_str(),
                    done_, total_, what_.c_str(), running_.load(), left);
      std::fputs(line, stderr);
      if (done_ == total_) std::fputs("\n", stderr);
    } else {
      std::snprintf(line, sizeof line, "%s %d/%d: %s", item.c_str(), done_, total_, text.c_str());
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
  std::string what_;
};

std::string starts_file(const std::string& dir, const std::string& label) {
  return (fs::path(dir) / "starts" / (label + ".csv")).string();
}
std::string starts_timing_file(const std::string& dir, const std::string& label) {
  return (fs::path(dir) / "starts" / (label + ".timing.csv")).string();
}

// Start poses of every map: read from starts/<map>.csv when a resumed run wrote them, else made
// by the map's protocol (in parallel, each with its difficulty when the protocol measures it)
// and written there, with their times beside them.
std::vector<std::vector<StartPose>> start_poses(const Scenarios& scenarios, const std::string& dir,
                                                int threads, bool quiet) {
  std::vector<std::vector<StartPose>> starts(scenarios.size());
  std::vector<std::pair<std::size_t, int>> todo;
  for (std::size_t m = 0; m < scenarios.size(); ++m) {
    const std::string file = starts_file(dir, scenarios.map(m).label);
    if (fs::exists(file)) {
      std::vector<StartPose> read =
          read_starts_csv(read_text_file(file, "start poses"), file, scenarios.base(m).model.dof());
      if (static_cast<int>(read.size()) >= scenarios.starts(m)) {
        read.resize(static_cast<std::size_t>(scenarios.starts(m)));
        starts[m] = std::move(read);
        continue;
      }
    }
    starts[m].resize(static_cast<std::size_t>(scenarios.starts(m)));
    for (int k = 0; k < scenarios.starts(m); ++k) todo.emplace_back(m, k);
  }
  StartCache cache;  // near_feature's detecting poses for every k, each thread's checks
  Progress progress(static_cast<int>(todo.size()), quiet || todo.empty(), "starts");
  parallel_for(static_cast<int>(todo.size()), threads, [&](int i, int) {
    const auto [m, k] = todo[static_cast<std::size_t>(i)];
    progress.started();
    StartPose start = start_pose(scenarios.base(m), k, &cache);
    measure_difficulty(scenarios.base(m), start, &cache);
    const std::string difficulty = start.difficulty_text();
    starts[m][static_cast<std::size_t>(k)] = std::move(start);
    progress.finished("start", scenarios.map(m).label + " start " + std::to_string(k) +
                                   (difficulty.empty() ? "" : ": difficulty " + difficulty));
  });
  ensure_directory((fs::path(dir) / "starts").string());
  std::set<std::size_t> made;
  for (const auto& [m, k] : todo) made.insert(m);
  for (const std::size_t m : made) {
    const std::string& label = scenarios.map(m).label;
    write_text_file(starts_file(dir, label), starts_csv(starts[m], scenarios.base(m).model.dof()));
    std::string timing = "start,draw_ms,difficulty_ms\n";
    for (std::size_t k = 0; k < starts[m].size(); ++k) {
      timing += std::to_string(k) + ',' + format_significant(starts[m][k].draw_ms) + ',' +
                format_significant(starts[m][k].difficulty_ms) + '\n';
    }
    write_text_file(starts_timing_file(dir, label), timing);
  }
  return starts;
}

TrialRecord record_of(const TrialRun& run, const RunMap& map, const std::string& variant,
                      const LoadedScenario& loaded, const StartPose& start) {
  TrialRecord r;
  r.map = map.label;
  r.paper_map = map.entry->paper_map;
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
  r.protocol = to_string(start.protocol);
  r.steps = start.steps;
  if (start.source_deg) r.source_deg = *start.source_deg;
  r.difficulty = start.difficulty_text();
  return r;
}

// The run's timing.csv: every step's stage times, then each start's draw and difficulty search
// (rows with no strategy), from each map's starts/<map>.timing.csv.
std::string timing_table(const std::vector<TrialRecord>& records, const std::string& dir,
                         const std::vector<std::string>& labels) {
  std::string timing;
  bool first = true;
  for (const TrialRecord& r : records) {
    const std::string folder = trial_dir(dir, r.map, r.variant, r.start);
    const std::string key = r.map + ',' + r.variant + ',' + std::to_string(r.start);
    const std::string rows = keyed_rows(read_text_file(folder + "/timing.csv", "trial timing"), key,
                                        first, "map,strategy,start");
    for (const std::string& line : split(rows, '\n')) {
      if (!line.empty()) timing += line + (first ? ",start_draw_ms,difficulty_ms\n" : ",,\n");
      first = false;
    }
  }
  if (first)
    timing =
        "map,strategy,start,scan,choose_ms,move_ms,scan_ms,perception_ms,"
        "detection_ms,mapping_ms,start_draw_ms,difficulty_ms\n";
  for (const std::string& label : labels) {
    const std::string file = starts_timing_file(dir, label);
    if (!fs::exists(file)) continue;
    const std::vector<std::string> lines = split(read_text_file(file, "start timing"), '\n');
    for (std::size_t i = 1; i < lines.size(); ++i) {
      const std::vector<std::string> c = split(lines[i], ',');
      // map, no strategy, start, no scan, six empty stages, then the start's two columns
      if (c.size() == 3) timing += label + ",," + c[0] + ",,,,,,,," + c[1] + ',' + c[2] + '\n';
    }
  }
  return timing;
}

// The tables of a folder: trials.csv, steps.csv, timing.csv, summary.csv and the reports the
// config asks for.
void write_tables(const RunConfig& config, const std::string& dir) {
  const std::vector<TrialRecord> records = read_trial_records(config, dir);
  std::string steps;
  bool first = true;
  for (const TrialRecord& r : records) {
    const std::string folder = trial_dir(dir, r.map, r.variant, r.start);
    const std::string key = r.map + ',' + r.variant + ',' + std::to_string(r.start);
    steps += keyed_rows(read_text_file(folder + "/steps.csv", "trial steps"), key, first,
                        "map,strategy,start");
    first = false;
  }
  std::vector<std::string> labels;
  for (const RunMap& m : run_maps(config)) labels.push_back(m.label);
  write_text_file(dir + "/trials.csv", trials_csv(records));
  write_text_file(dir + "/steps.csv", steps);
  write_text_file(dir + "/timing.csv", timing_table(records, dir, labels));
  write_text_file(dir + "/summary.csv", summary_csv(config, records));
  if (config.reports_on(Report::kTable2)) {
    write_text_file(dir + "/table2.md", table2_md(config, records));
  }
  if (config.reports_on(Report::kDifficulty)) {
    write_text_file(dir + "/difficulty.csv", difficulty_csv(config, records));
  }
  if (config.reports_on(Report::kFactors)) {
    write_text_file(dir + "/factors.md", factors_md(config, records, dir));
  }
  if (config.reports_on(Report::kCalibration)) {
    write_text_file(dir + "/calibration.md", calibration_md(config, records));
  }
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

// This shard's trials in the canonical order (maps, starts, the variants that run on the map),
// less those a resumed run finished; `in_shard` counts them all.
std::vector<TrialTask> shard_tasks(const RunConfig& config, const RunOptions& options,
                                   const Scenarios& scenarios, int* in_shard) {
  std::vector<TrialTask> tasks;
  int index = 0;
  *in_shard = 0;
  for (std::size_t m = 0; m < scenarios.size(); ++m) {
    for (int k = 0; k < scenarios.starts(m); ++k) {
      for (std::size_t v = 0; v < config.variants.size(); ++v) {
        if (!scenarios.arm(m, v)) continue;
        if (index++ % options.shards != options.shard) continue;
        ++*in_shard;
        const std::string folder =
            trial_dir(options.out_dir, scenarios.map(m).label, config.variants[v].name, k);
        if (options.resume && fs::exists(folder + "/record.csv")) continue;
        tasks.push_back({index - 1, static_cast<int>(m), k, static_cast<int>(v)});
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
  std::set<std::string> written;
  for (const MapEntry& map : config.maps) {
    if (!written.insert(map.scenario_file).second) continue;
    out.key(map.scenario_file).literal(read_text_file(map.scenario_file, "scenario"));
  }
  out.end_map();
  out.key("started_utc").value(started);
  out.key("wall_time_s").value(wall_s);
  out.key("peak_memory_mib").value(peak_memory_mib());
  out.end_map().end_map();
  return out.str();
}

// What one thread keeps across trials: a workspace per scene, robot and perception.
std::string workspace_key(const LoadedScenario& loaded) {
  const Scenario& s = loaded.scenario;
  return s.scene_file + '\n' + s.urdf + '\n' + s.robot_config + '\n' + s.perception_file;
}

}  // namespace

void run_experiment(const RunConfig& config, const RunOptions& options) {
  if (options.shards < 1 || options.shard < 0 || options.shard >= options.shards) {
    throw UsageError("--shard " + std::to_string(options.shard) + "/" +
                     std::to_string(options.shards) + ": expected 0 <= I < N");
  }
  // Strategies from outside the build are loaded now, so that a broken one fails before any work.
  const std::string config_dir = fs::path(config.source).parent_path().string();
  for (const Variant& v : config.variants) exploration::make_strategy(v.strategy, {}, config_dir);
  const Stopwatch wall;
  const std::string started = utc_now();
  const std::string dir = options.out_dir;
  claim_folder(config, dir, options.resume);
  const int threads = worker_count(options.threads);
  const Scenarios scenarios(config);
  const auto starts = start_poses(scenarios, dir, threads, options.quiet);
  int in_shard = 0;
  const std::vector<TrialTask> tasks = shard_tasks(config, options, scenarios, &in_shard);

  Progress progress(static_cast<int>(tasks.size()), options.quiet);
  // One workspace per thread and scene, built on first use.
  std::vector<std::map<std::string, std::unique_ptr<TrialWorkspace>>> workspaces(
      static_cast<std::size_t>(threads));
  // And one spent map per thread, which the thread's next trial clears and starts from.
  std::vector<std::unique_ptr<mapping::OccupancyMap>> spare_maps(static_cast<std::size_t>(threads));
  const Snapshots snapshots = options.snapshots.value_or(config.snapshots);
  // The trials of one start on one arm take the same start scan: it is rendered, perceived and
  // mapped once for them (StartShare), and freed when the last of them is done.
  struct SharedStartScan {
    std::unique_ptr<StartShare> share = std::make_unique<StartShare>();
    int trials_left = 0;
  };
  std::map<std::pair<const LoadedScenario*, int>, SharedStartScan> start_scans;
  const auto start_key = [&](const TrialTask& t) {
    return std::make_pair(
        scenarios.arm(static_cast<std::size_t>(t.map), static_cast<std::size_t>(t.variant)),
        t.start);
  };
  for (const TrialTask& t : tasks) ++start_scans[start_key(t)].trials_left;
  std::mutex start_scans_mutex;
  parallel_for(static_cast<int>(tasks.size()), threads, [&](int i, int worker) {
    const TrialTask& task = tasks[static_cast<std::size_t>(i)];
    const std::size_t m = static_cast<std::size_t>(task.map);
    const Variant& variant = config.variants[static_cast<std::size_t>(task.variant)];
    const LoadedScenario& loaded = *scenarios.arm(m, static_cast<std::size_t>(task.variant));
    auto& workspace = workspaces[static_cast<std::size_t>(worker)][workspace_key(loaded)];
    if (!workspace) workspace = std::make_unique<TrialWorkspace>(loaded, 1);
    progress.started();
    const std::string folder = trial_dir(dir, scenarios.map(m).label, variant.name, task.start);
    TrialRunOptions trial_options;
    trial_options.threads = 1;
    trial_options.out_dir = folder;
    trial_options.variant = variant.name;
    trial_options.strategy_dir = config_dir;
    trial_options.snapshots = snapshots;
    trial_options.spare_map = &spare_maps[static_cast<std::size_t>(worker)];
    SharedStartScan& start_scan = start_scans.at(start_key(task));
    trial_options.start_share = start_scan.share.get();
    const StartPose& start = starts[m][static_cast<std::size_t>(task.start)];
    const TrialRun run = run_trial(loaded, *workspace, variant.strategy, task.start, start.q,
                                   config.seed, trial_options);
    {
      const std::lock_guard<std::mutex> lock(start_scans_mutex);
      if (--start_scan.trials_left == 0) start_scan.share.reset();
    }
    write_trial(run, loaded, folder);
    if (!run.result.failure.empty()) {
      log_warning(scenarios.map(m).label + " " + variant.name + " start " +
                  std::to_string(task.start) + ": the strategy failed: " + run.result.failure);
    }
    const TrialRecord record = record_of(run, scenarios.map(m), variant.name, loaded, start);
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

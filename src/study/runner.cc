#include "study/runner.h"

#include <filesystem>
#include <map>
#include <memory>
#include <mutex>
#include <utility>
#include <vector>

#include "core/error.h"
#include "core/files.h"
#include "core/log.h"
#include "core/timer.h"
#include "exploration/strategy.h"
#include "simulation/scenario.h"
#include "simulation/trial_files.h"
#include "simulation/trial_run.h"
#include "study/provenance.h"
#include "study/run_scenarios.h"
#include "study/run_starts.h"
#include "study/run_tables.h"
#include "study/schedule.h"

namespace sfnn::experiment {
namespace fs = std::filesystem;
namespace {

struct TrialTask {
  int index = 0;  // in the run's canonical order: map, start, variant
  int map = 0;
  int start = 0;  // over the map's scenes
  int variant = 0;
};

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
                                   const RunScenarios& scenarios, int* in_shard) {
  std::vector<TrialTask> tasks;
  int index = 0;
  *in_shard = 0;
  for (std::size_t m = 0; m < scenarios.size(); ++m) {
    for (int k = 0; k < scenarios.starts(m); ++k) {
      for (std::size_t v = 0; v < config.variants.size(); ++v) {
        if (!scenarios.arm(m, scenarios.map(m).scene_of(k), v)) continue;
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

// What one thread keeps across trials: a workspace per scene, robot and perception.
std::string workspace_key(const LoadedScenario& loaded) {
  const Scenario& s = loaded.scenario;
  return s.scene_file + '\n' + s.urdf + '\n' + s.robot_config + '\n' + s.perception_file;
}

// Runs a run's trials on a team of threads; each trial's files are written by the thread that
// ran it, record.csv last.
class TrialScheduler {
 public:
  TrialScheduler(const RunConfig& config, const RunScenarios& scenarios,
                 const std::vector<std::vector<StartPose>>& starts,
                 const std::vector<TrialTask>& tasks, const RunOptions& options, int threads)
      : config_(config),
        scenarios_(scenarios),
        starts_(starts),
        dir_(options.out_dir),
        config_dir_(fs::path(config.source).parent_path().string()),
        snapshots_(options.snapshots.value_or(config.snapshots)),
        workspaces_(static_cast<std::size_t>(threads)),
        spare_maps_(static_cast<std::size_t>(threads)) {
    for (const TrialTask& t : tasks) ++start_scans_[start_key(t)].trials_left;
  }

  // Runs `task` on thread `worker` and writes its files; returns its record.
  TrialRecord run(const TrialTask& task, int worker) {
    const std::size_t m = static_cast<std::size_t>(task.map);
    const Variant& variant = config_.variants[static_cast<std::size_t>(task.variant)];
    const RunMap& map = scenarios_.map(m);
    const LoadedScenario& loaded = *arm_of(task);
    auto& workspaces = workspaces_[static_cast<std::size_t>(worker)];
    // A family map's scenes each need their own: a thread keeps its last few (a run's tasks come
    // map by map and scene by scene), so that memory does not grow with the scenes.
    const std::string key = workspace_key(loaded);
    if (!workspaces.count(key) && workspaces.size() >= kWorkspacesKept) workspaces.clear();
    auto& workspace = workspaces[key];
    if (!workspace) workspace = std::make_unique<TrialWorkspace>(loaded, 1);
    const std::string folder = trial_dir(dir_, scenarios_.map(m).label, variant.name, task.start);
    TrialRunOptions options;
    options.threads = 1;
    options.out_dir = folder;
    options.variant = variant.name;
    options.strategy_dir = config_dir_;
    options.snapshots = snapshots_;
    options.spare_map = &spare_maps_[static_cast<std::size_t>(worker)];
    SharedStartScan& start_scan = start_scans_.at(start_key(task));
    options.start_share = start_scan.share.get();
    const StartPose& start = starts_[m][static_cast<std::size_t>(task.start)];
    // Its draws keyed by the start's index in its scene, as the start's own were.
    const TrialRun run = run_trial(loaded, *workspace, variant.strategy,
                                   map.start_in_scene(task.start), start.q, config_.seed, options);
    {
      const std::lock_guard<std::mutex> lock(start_scans_mutex_);
      if (--start_scan.trials_left == 0) start_scan.share.reset();
    }
    write_trial(run, loaded, folder);
    if (!run.result.failure.empty()) {
      log_warning(scenarios_.map(m).label + " " + variant.name + " start " +
                  std::to_string(task.start) + ": the strategy failed: " + run.result.failure);
    }
    TrialRecord record = record_of(run, map, variant.name, loaded, task.start, start);
    write_text_file(folder + "/record.csv",
                    TrialRecord::csv_header() + "\n" + record.csv_row() + "\n");
    return record;
  }

 private:
  // The trials of one start on one arm take the same start scan: it is rendered, perceived and
  // mapped once for them (StartShare), and freed when the last of them is done.
  struct SharedStartScan {
    std::unique_ptr<StartShare> share = std::make_unique<StartShare>();
    int trials_left = 0;
  };
  const LoadedScenario* arm_of(const TrialTask& t) const {
    const auto m = static_cast<std::size_t>(t.map);
    return scenarios_.arm(m, scenarios_.map(m).scene_of(t.start),
                          static_cast<std::size_t>(t.variant));
  }
  std::pair<const LoadedScenario*, int> start_key(const TrialTask& t) const {
    return {arm_of(t), t.start};
  }
  static constexpr std::size_t kWorkspacesKept = 4;

  const RunConfig& config_;
  const RunScenarios& scenarios_;
  const std::vector<std::vector<StartPose>>& starts_;
  const std::string dir_;
  const std::string config_dir_;  // strategies' files are relative to the config
  const Snapshots snapshots_;
  // One workspace per thread and scene, built on first use.
  std::vector<std::map<std::string, std::unique_ptr<TrialWorkspace>>> workspaces_;
  // And one spent map per thread, which the thread's next trial clears and starts from.
  std::vector<std::unique_ptr<mapping::OccupancyMap>> spare_maps_;
  std::map<std::pair<const LoadedScenario*, int>, SharedStartScan> start_scans_;
  std::mutex start_scans_mutex_;
};

std::string trial_line(const TrialRecord& r) {
  return r.map + " " + r.variant + " start " + std::to_string(r.start) + ": " +
         std::to_string(r.scans) + " scans, " + to_string(r.end) + " (" + r.found + ")";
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
  RunCounts counts;
  counts.started_utc = utc_now();
  // The scenes, robots and bases are loaded before the folder is claimed, so that a mistake in
  // them leaves no half-made run behind.
  const RunScenarios scenarios(config);
  claim_folder(config, options.out_dir, options.resume);
  counts.threads = worker_count(options.threads);
  const auto starts = start_poses(scenarios, options.out_dir, counts.threads, options.quiet);
  const std::vector<TrialTask> tasks =
      shard_tasks(config, options, scenarios, &counts.trials_in_shard);

  Progress progress(static_cast<int>(tasks.size()), options.quiet);
  TrialScheduler scheduler(config, scenarios, starts, tasks, options, counts.threads);
  parallel_for(static_cast<int>(tasks.size()), counts.threads, [&](int i, int worker) {
    progress.started();
    progress.finished("trial",
                      trial_line(scheduler.run(tasks[static_cast<std::size_t>(i)], worker)));
  });

  write_tables(config, options.out_dir);
  counts.shard = options.shard;
  counts.shards = options.shards;
  counts.trials_run_now = static_cast<int>(tasks.size());
  counts.wall_s = wall.seconds();
  write_text_file(options.out_dir + "/run.yaml", run_yaml(config, counts));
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
  // Tables of a part of the run would read as the run's own: every shard must be given.
  const TrialFolders folders = trial_folders(config, out_dir);
  if (const std::vector<std::string>& missing = folders.missing; !missing.empty()) {
    throw UsageError(
        "merge: " + std::to_string(missing.size()) + " of the run's " +
        std::to_string(folders.all) + " trials are in none of the folders given (" +
        fs::relative(missing.front(), out_dir).string() + (missing.size() > 1 ? " and more" : "") +
        "): give the folder of every shard (the trials copied so far are in " + out_dir + ")");
  }
  write_tables(config, out_dir);
  write_text_file(out_dir + "/run.yaml", merged_run_yaml(config, dirs, folders.all));
}

}  // namespace sfnn::experiment

// `sfnn-bench explore`: one exploration trial of a scenario, from one start pose, with one
// strategy; steps.csv, candidates.csv, timing.csv and trial.yaml.

#include <memory>
#include <sstream>

#include "app/commands.h"
#include "app/options.h"
#include "app/robot_options.h"
#include "core/error.h"
#include "core/files.h"
#include "core/log.h"
#include "exploration/strategy.h"
#include "simulation/scenario.h"
#include "simulation/trial_files.h"
#include "simulation/trial_run.h"
#include "world/scene_family.h"

namespace sfnn::app {
namespace {

struct ExploreArgs {
  std::string scenario_file;
  std::string scene;
  std::string strategy;
  int start = -1;
  std::string q_deg;
  std::string out_dir;
  std::uint64_t seed = 0;
  bool keep_scans = false;
  bool save_map = false;
  std::string snapshots = "none";
  int threads = 0;
};

void run_explore(const ExploreArgs& args, const CLI::App& command) {
  if ((args.start >= 0) == !args.q_deg.empty()) {
    throw UsageError("give one of --start K and --q DEG,...");
  }
  exploration::make_strategy(args.strategy, {});  // an unknown name fails before any loading
  experiment::Scenario scenario = experiment::load_scenario(args.scenario_file);
  if (!args.scene.empty()) {
    const auto drawn = world::family_scene(args.scene);
    require_readable_file(drawn ? drawn->family_file : args.scene,
                          drawn ? "--scene: scene family" : "--scene: scene file");
    scenario = experiment::on_scene(std::move(scenario), args.scene);
  }
  const experiment::LoadedScenario loaded = experiment::load_all(scenario);
  const robot::JointVector q = args.start >= 0 ? experiment::start_pose(loaded, args.start).q
                                               : parse_q_degrees("--q", args.q_deg, loaded.model);
  const std::uint64_t seed = command.count("--seed") > 0 ? args.seed : scenario.seed;
  experiment::TrialRunOptions options;
  options.keep_scans = args.keep_scans;
  options.save_map = args.save_map;
  options.snapshots = *value_of(experiment::snapshot_choices(), args.snapshots);
  options.out_dir = args.out_dir;
  options.threads = args.threads;
  const experiment::TrialRun run =
      experiment::run_trial(loaded, args.strategy, args.start, q, seed, options);
  experiment::write_trial(run, loaded, args.out_dir);

  std::ostringstream line;
  line << scenario.name << " " << args.strategy << " from "
       << (args.start >= 0 ? "start " + std::to_string(args.start) : "--q " + args.q_deg) << ": "
       << run.result.scans << " scan(s), " << exploration::to_string(run.result.end);
  if (!run.result.found.empty()) line << " (" << run.result.found << ")";
  if (!run.result.failure.empty()) line << " (" << run.result.failure << ")";
  line << ", " << run.collisions() << " ground-truth collision(s) -> " << args.out_dir;
  log_info(line.str());
}

}  // namespace

void add_explore_command(CLI::App& app) {
  auto args = std::make_shared<ExploreArgs>();
  CLI::App* command = app.add_subcommand(
      "explore", "Run one exploration trial of a scenario: a strategy from one start pose");
  command->add_option("--scenario", args->scenario_file, "Scenario YAML (configs/scenarios/)")
      ->required();
  std::string names;
  for (const auto& s : exploration::strategies()) {
    names += std::string(names.empty() ? "" : "; ") + s.name + ": " + s.summary;
  }
  command->add_option("--scene", args->scene,
                      "Another scene for the scenario: a scene file, or FAMILY.yaml#I (scene I "
                      "of a family, as a run over the family runs it)");
  command->add_option("--strategy", args->strategy, "Strategy: " + names)->required();
  command->add_option("--start", args->start, "Index of the scenario's start pose")
      ->check(index_validator());
  command->add_option("--q", args->q_deg, "Start pose in degrees instead: DEG,DEG,...");
  command->add_option("--out", args->out_dir, "Output folder")->required();
  add_seed_option(*command, args->seed, "Run seed (default: the scenario's)");
  command->add_flag("--keep-scans", args->keep_scans,
                    "Write each scan's depth PNG, preview and planes picture");
  command->add_flag("--save-map", args->save_map,
                    "Write the final occupancy map as map.ply (occupied cells, unknown frontier)");
  command
      ->add_option("--snapshots", args->snapshots,
                   "Third-person snapshots of none, the last or all scans, and a filmstrip")
      ->check(CLI::IsMember(names_of(experiment::snapshot_choices())));
  add_threads_option(*command, args->threads,
                     "Threads for rendering, perception and mapping (default: all cores)");
  command->callback([args, command] { run_explore(*args, *command); });
}

}  // namespace sfnn::app

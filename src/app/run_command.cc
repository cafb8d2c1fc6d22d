// `sfnn-bench run` and `merge`: the batch runner of an experiment config (Table II and the
// ablations), and the merge of its shards.

#include <memory>

#include "app/commands.h"
#include "app/options.h"
#include "core/error.h"
#include "core/log.h"
#include "study/runner.h"

namespace sfnn::app {
namespace {

struct RunArgs {
  std::string config;
  std::string out_dir;
  int threads = 0;
  std::string shard;  // "I/N"
  bool resume = false;
  std::string snapshots;
};

void parse_shard(const std::string& text, experiment::RunOptions& options) {
  const std::size_t slash = text.find('/');
  try {
    std::size_t used = 0;
    if (slash == std::string::npos) throw std::invalid_argument(text);
    options.shard = std::stoi(text.substr(0, slash), &used);
    if (used != slash) throw std::invalid_argument(text);
    options.shards = std::stoi(text.substr(slash + 1), &used);
    if (used != text.size() - slash - 1) throw std::invalid_argument(text);
  } catch (const std::logic_error&) {
    throw UsageError("--shard " + text + ": expected I/N, e.g. 0/4");
  }
  // The range is the runner's to check (experiment::run_experiment).
}

void run(const RunArgs& args) {
  const experiment::RunConfig config = experiment::load_run_config(args.config);
  experiment::RunOptions options;
  options.out_dir = args.out_dir;
  options.threads = args.threads;
  options.resume = args.resume;
  if (!args.shard.empty()) parse_shard(args.shard, options);
  if (!args.snapshots.empty()) {
    options.snapshots = *value_of(experiment::snapshot_choices(), args.snapshots);
  }
  options.quiet = log_level() < LogLevel::kInfo;
  experiment::run_experiment(config, options);
  log_info(config.name + " -> " + args.out_dir + " (trials.csv, summary.csv, table2.md)");
}

}  // namespace

void add_run_command(CLI::App& app) {
  auto args = std::make_shared<RunArgs>();
  CLI::App* command = app.add_subcommand(
      "run",
      "Run an experiment config (configs/table2.yaml): every strategy from every start of "
      "every map; trials.csv, summary.csv, table2.md");
  command->add_option("config", args->config, "Experiment YAML")->required();
  command->add_option("--out", args->out_dir, "Run folder")->required();
  add_threads_option(*command, args->threads, "Trials at once (default: every core)");
  command->add_option("--shard", args->shard,
                      "Run only shard I of N (trials whose index modulo N is I), e.g. 0/4; "
                      "`merge` joins the shards");
  command->add_flag("--resume", args->resume,
                    "Finish a run in this folder, keeping every trial it finished");
  command->add_option("--snapshots", args->snapshots, "Snapshots of steps: none, last or all")
      ->check(CLI::IsMember(names_of(experiment::snapshot_choices())));
  command->callback([args] { run(*args); });

  auto dirs = std::make_shared<std::vector<std::string>>();
  auto out = std::make_shared<std::string>();
  CLI::App* merge = app.add_subcommand(
      "merge", "Merge the run folders of one config's shards into one, with its tables");
  merge->add_option("dirs", *dirs, "Run folders")->required();
  merge->add_option("--out", *out, "Merged run folder")->required();
  merge->callback([dirs, out] {
    experiment::merge_runs(*dirs, *out);
    log_info("merged " + std::to_string(dirs->size()) + " run folder(s) -> " + *out);
  });
}

}  // namespace sfnn::app

#include "simulation/simulated_episode.h"

#include <stdexcept>
#include <utility>

namespace sfnn::experiment {

SimulatedEpisode::SimulatedEpisode(const LoadedScenario& loaded, TrialWorkspace& workspace,
                                   std::string strategy, std::uint64_t run_seed,
                                   TrialRunOptions options)
    : loaded_(loaded),
      workspace_(workspace),
      strategy_name_(std::move(strategy)),
      run_seed_(run_seed),
      options_(std::move(options)) {
  // An unknown name fails here, listing the known ones; a Python strategy is loaded here.
  exploration::make_strategy(strategy_name_, {}, options_.strategy_dir);
}

SimulatedEpisode::~SimulatedEpisode() = default;

void SimulatedEpisode::reset(int start, const robot::JointVector& q) {
  const std::string label = options_.variant.empty() ? strategy_name_ : options_.variant;
  // The episode refers to the world: it goes first.
  episode_.reset();
  world_ = std::make_unique<SimulatedWorld>(loaded_, workspace_.caster, workspace_.audit, q, label,
                                            start, run_seed_, options_.threads);
  if (options_.start_share) world_->share_start(&options_.start_share->world);
  if (on_world) on_world(*world_);
  exploration::TrialSetup setup =
      trial_setup(loaded_, strategy_name_, start, q, run_seed_, options_.threads, label);
  if (workspace_.threads == options_.threads) setup.reuse_perception = &workspace_.perception;
  setup.spare_map = options_.spare_map;
  if (options_.start_share) setup.shared_start = &options_.start_share->robot;
  strategy_ = exploration::make_strategy(setup.strategy, setup.exploration, options_.strategy_dir);
  episode_ = std::make_unique<exploration::Episode>(setup, *world_);
  start_ = start;
  q_start_ = q;
  episode_->reset();
}

void SimulatedEpisode::check_started(const char* what) const {
  if (!episode_)
    throw std::logic_error(std::string("SimulatedEpisode::") + what + ": reset() first");
}

exploration::Episode& SimulatedEpisode::episode() {
  check_started("episode");
  return *episode_;
}

const SimulatedWorld& SimulatedEpisode::world() const {
  check_started("world");
  return *world_;
}

void SimulatedEpisode::step_strategy() {
  check_started("step_strategy");
  exploration::take_strategy_step(*episode_, *strategy_);
}

TrialRun SimulatedEpisode::run() const {
  check_started("run");
  TrialRun run;
  run.result = episode_->result();
  run.scenario = loaded_.scenario.name;
  run.scene = loaded_.scene.name;
  run.strategy = strategy_name_;
  run.variant = options_.variant.empty() ? strategy_name_ : options_.variant;
  run.start = start_;
  run.q_start = q_start_;
  run.seed = run_seed_;
  run.moves = world_->moves();
  run.truths = world_->truths();
  run.start_audit = world_->start_audit();
  return run;
}

}  // namespace sfnn::experiment

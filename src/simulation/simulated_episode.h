#pragma once

// A trial of a scenario that a caller steps (the Python module's Episode, and run_trial's loop):
// exploration::Episode in the simulator's world, rebuilt at every reset as run_trial builds a
// trial, so that a start stepped by its strategy gives run_trial's records to the byte.

#include <cstdint>
#include <functional>
#include <memory>
#include <string>

#include "exploration/episode.h"
#include "exploration/strategy.h"
#include "simulation/simulated_world.h"
#include "simulation/trial_run.h"

namespace sfnn::experiment {

class SimulatedEpisode {
 public:
  // `loaded` and `workspace` (built for `loaded`) must outlive the episode. `strategy` names the
  // registered strategy step_strategy() asks, options.variant the name the trial runs under.
  SimulatedEpisode(const LoadedScenario& loaded, TrialWorkspace& workspace, std::string strategy,
                   std::uint64_t run_seed, TrialRunOptions options);
  ~SimulatedEpisode();
  SimulatedEpisode(const SimulatedEpisode&) = delete;
  SimulatedEpisode& operator=(const SimulatedEpisode&) = delete;

  // Starts the trial of start index `start` at `q` (start -1: a pose given directly; the random
  // streams are keyed by the index) and takes the start scan.
  void reset(int start, const robot::JointVector& q);

  // The episode and world of the last reset (std::logic_error before the first).
  exploration::Episode& episode();
  const SimulatedWorld& world() const;
  // One step of the named strategy: its choice, the move and the scan.
  void step_strategy();
  // The trial so far, as run_trial returns it.
  TrialRun run() const;

  // Called with each new world before its start scan (to hook the pictures to it).
  std::function<void(SimulatedWorld&)> on_world;

 private:
  void check_started(const char* what) const;

  const LoadedScenario& loaded_;
  TrialWorkspace& workspace_;
  std::string strategy_name_;
  std::uint64_t run_seed_;
  TrialRunOptions options_;
  int start_ = -1;
  robot::JointVector q_start_;
  std::unique_ptr<SimulatedWorld> world_;
  std::unique_ptr<exploration::Episode> episode_;
  std::unique_ptr<exploration::Strategy> strategy_;
};

}  // namespace sfnn::experiment

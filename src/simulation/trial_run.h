#pragma once

// One trial of a scenario run end to end (`sfnn-bench explore`): the robot's side
// (exploration's episode, stepped by its strategy) in the simulator's world, with the pictures
// it takes as it goes. Its files are trial_files.h's.

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "core/name_table.h"
#include "exploration/trial.h"
#include "mapping/occupancy_map.h"
#include "perception/perception.h"
#include "robot/collision/collision_world.h"
#include "sensor/ray_caster.h"
#include "simulation/scenario.h"
#include "simulation/simulated_world.h"

namespace sfnn::experiment {

// Which steps of a trial get a snapshot (a third-person picture) and the trial a filmstrip.
enum class Snapshots { kNone, kLast, kAll };
const NameTable<Snapshots>& snapshot_choices();
const char* to_string(Snapshots snapshots);

struct TrialRunOptions {
  // The name the trial runs under (a variant of the strategy), which keys its random streams
  // and its records; "" for the strategy's own name.
  std::string variant;
  // The folder the files of a strategy from outside the build (python:FILE.py:FUNCTION) are
  // relative to; "" for the working directory.
  std::string strategy_dir;
  bool keep_scans = false;  // each scan's depth, preview and planes pictures
  bool save_map = false;    // the final map as PLY (occupied cells and the unknown frontier)
  Snapshots snapshots = Snapshots::kNone;
  std::string out_dir;  // where the pictures and the map go
  int threads = 0;
  // Where this thread's spent map waits for its next trial (exploration::TrialSetup::spare_map).
  std::unique_ptr<mapping::OccupancyMap>* spare_map = nullptr;
  // The start scan shared with the other trials of this start on this scenario, which the
  // caller vouches for (the same scenario, start and run seed); none: the trial's own.
  StartShare* start_share = nullptr;
};

struct TrialRun {
  std::string scenario;
  std::string scene;
  std::string strategy;
  std::string variant;  // the name it ran under
  int start = -1;       // index, -1 for a pose given directly
  robot::JointVector q_start;
  std::uint64_t seed = 1;
  exploration::TrialResult result;
  std::vector<MoveAudit> moves;
  std::vector<ScanTruth> truths;
  robot::CollisionReport start_audit;

  int collisions() const;        // executed moves in contact with the steel or the robot itself
  int false_detections() const;  // scans with a detection the truth calls wrong
};

// What one thread keeps across the trials of one scenario: the scene's ray caster (it could be
// shared), the audit's Bullet world and the perception (they must not be).
struct TrialWorkspace {
  TrialWorkspace(const LoadedScenario& loaded, int threads);
  sensor::RayCaster caster;
  robot::CollisionWorld audit;
  perception::Perception perception;
  int threads;
};

// Runs the trial of `strategy` from start `start` (or from `q_start` when start < 0).
TrialRun run_trial(const LoadedScenario& loaded, const std::string& strategy, int start,
                   const robot::JointVector& q_start, std::uint64_t run_seed,
                   const TrialRunOptions& options);
// The same in a workspace built for `loaded` with options.threads.
TrialRun run_trial(const LoadedScenario& loaded, TrialWorkspace& workspace,
                   const std::string& strategy, int start, const robot::JointVector& q_start,
                   std::uint64_t run_seed, const TrialRunOptions& options);

}  // namespace sfnn::experiment

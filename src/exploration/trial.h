#pragma once

// One exploration trial (the paper's Section III): from a start pose the robot scans, perceives,
// detects and maps; while the key feature is not found and scans remain, its strategy picks the
// next pose, the robot moves there and scans again. The world it moves and scans in is behind
// RobotWorld: the simulator implements it (rendering, the ground-truth audit, scoring), and the
// trial never sees more of it than a depth image.

#include <array>
#include <cstdint>
#include <functional>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "detection/detection_params.h"
#include "detection/detector.h"
#include "exploration/exploration_params.h"
#include "exploration/shared_start.h"
#include "exploration/step.h"
#include "exploration/strategy.h"
#include "exploration/trial_end.h"
#include "mapping/occupancy_map.h"
#include "perception/perception.h"
#include "perception/perception_params.h"
#include "perception/plane.h"
#include "robot/robot_model.h"
#include "sensor/scan.h"

namespace sfnn::exploration {

// The robot's outside world.
class RobotWorld {
 public:
  virtual ~RobotWorld() = default;
  // Puts the robot at `q` for a new episode, as a simulator's reset does: no motion, nothing
  // learned, the world's records of moves and scans started over.
  virtual void place(const robot::JointVector& q) = 0;
  // Moves the robot along the straight joint-space line from `from` to `to`. The robot learns
  // nothing from it.
  virtual void move(const robot::JointVector& from, const robot::JointVector& to) = 0;
  // A depth image from the camera with the joints commanded to `q`; `scan` counts from 0 (the
  // start). The image's X_WC is ignored: the robot places its camera by its own kinematics.
  virtual sensor::DepthImage scan(const robot::JointVector& q, int scan) = 0;
  // Each scan's planes and detections, as the robot made them (the simulator may score them).
  virtual void observed(int /*scan*/, const perception::PlaneFrame& /*frame*/,
                        const detection::FrameDetection& /*found*/) {}
};

// Which detections end a trial.
struct StopOn {
  bool tunnel = true;
  bool manhole = true;
};

struct TrialSetup {
  const robot::RobotModel* model = nullptr;
  Pose X_WB = Pose::Identity();
  std::string base;  // the base location's name (the visited database is per base)
  robot::JointVector start;
  std::string strategy = "sfnn";
  ExplorationParams exploration;
  perception::PerceptionParams perception;
  detection::DetectionParams detection;
  sensor::Intrinsics intrinsics;  // of the robot's depth camera (for NN's gain)
  mapping::MapParams map;
  Eigen::AlignedBox3d map_bounds;  // the environment's extent, as drawings would give it
  // Prior free space: the cells inside the start pose's ellipsoids grown by start_margin (the
  // robot is there); with swept_from, those inside its ellipsoids grown the same at poses along
  // the straight joint-space motion from that pose to the start (how it got there), no point of
  // the robot moving more than half the margin between them; and each box (e.g. where its body
  // swept on the way to its base).
  double start_margin = 0.0;
  std::optional<robot::JointVector> swept_from;
  std::vector<Eigen::AlignedBox3d> free_boxes;
  // The simulator keeps that prior true: a cell of the prior region is marked free only when this
  // says the cell holds no steel and lies in the tunnel's free space (none: every cell).
  std::function<bool(const mapping::OccupancyMap&, const mapping::CellIndex&)> prior_is_free;
  int c_max = 20;
  StopOn stop_on;
  std::uint64_t strategy_seed = 1;  // RAND's and the sampler's draws
  int threads = 0;                  // for perception and map integration
  // A Perception built with `perception` and `threads` to reuse (its PCL estimators take some
  // 60 ms to build); none: the trial builds its own. Its output depends on the image only.
  perception::Perception* reuse_perception = nullptr;
  // Where a spent map waits for the next trial (one per thread): the trial starts from it, reset,
  // when its grid is the one the trial needs (a fresh map of a large grid costs its page faults),
  // and leaves its own there at its end. None: each trial allocates its own.
  std::unique_ptr<mapping::OccupancyMap>* spare_map = nullptr;
  // The start scan's products kept for the other trials of this start and setup (see
  // SharedStart); none: every episode perceives and maps its start scan itself.
  SharedStart* shared_start = nullptr;
};

// Wall-clock time of a step's stages, milliseconds.
struct StepTimes {
  double choose = 0.0;  // candidates, checks, objectives, gains
  double move = 0.0;    // the world's move (the simulator's audit)
  double scan = 0.0;    // the world's scan (rendering and noise)
  double perception = 0.0;
  double detection = 0.0;
  double mapping = 0.0;
};

struct StepRecord {
  int scan = 0;  // 0 for the start scan
  robot::JointVector q;
  Pose X_WC = Pose::Identity();                             // as the robot computes it from q
  double score = std::numeric_limits<double>::quiet_NaN();  // that chose q (NaN at the start)
  int backtracked = 0;                // path poses passed on the way back before this move
  std::vector<Candidate> candidates;  // of the choice that led here
  std::array<int, kVerdicts> verdicts{};
  std::size_t planes = 0;
  detection::FrameDetection found;
  std::optional<Vec3> manhole_centre;  // p_mc known after this scan
  StepTimes times;
};

struct TrialResult {
  int scans = 0;
  TrialEnd end = TrialEnd::kNoCandidate;
  std::string found;  // "tunnel", "manhole", "tunnel+manhole" or ""
  std::vector<StepRecord> steps;
  // When the trial ended for want of a candidate: the candidates of that last choice.
  std::vector<Candidate> last_candidates;
  std::array<int, kVerdicts> last_verdicts{};
  std::array<std::size_t, 3> map_counts{};  // unknown, free, occupied cells at the end
  std::string failure;  // why the strategy could not choose (end strategy_failed), else ""
};

// The robot's map before its first scan: the setup's bounds and cells, with the prior free space;
// blank_map without it (every cell unknown), add_prior then makes it initial_map's.
std::unique_ptr<mapping::OccupancyMap> initial_map(const TrialSetup& setup);
std::unique_ptr<mapping::OccupancyMap> blank_map(const TrialSetup& setup);
void add_prior(mapping::OccupancyMap& map, const TrialSetup& setup);

// Runs the trial; `map_out`, when given, receives the final map.
TrialResult run_trial(const TrialSetup& setup, RobotWorld& world,
                      std::unique_ptr<mapping::OccupancyMap>* map_out = nullptr);

}  // namespace sfnn::exploration

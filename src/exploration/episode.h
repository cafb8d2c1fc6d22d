#pragma once

// A trial a caller drives, one scan at a time: the robot's side of exploration (what it knows and
// the checks it may run) with the choice left outside. reset() puts the robot at a start and takes
// the start scan; the caller looks at what the robot knows (the scan, its planes, the map, the
// detections, the path), asks for the candidates or a fresh Step to search itself, and steps to a
// candidate or a joint target, whose motion is checked before the robot moves. run_trial is a loop
// over it that asks the setup's strategy; a learned policy or a Python script asks itself.
//
// The world behind RobotWorld stays the only way to ground truth: an Episode sees depth images.

#include <limits>
#include <memory>
#include <optional>
#include <vector>

#include "core/random.h"
#include "exploration/information_gain.h"
#include "exploration/objective.h"
#include "exploration/safety.h"
#include "exploration/step.h"
#include "exploration/strategy.h"
#include "exploration/trial.h"
#include "exploration/visited.h"
#include "mapping/occupancy_map.h"
#include "perception/perception.h"
#include "perception/plane_set.h"

namespace sfnn::exploration {

class Episode {
 public:
  // Checks the setup (std::invalid_argument naming what is wrong) and builds the robot's tools;
  // nothing is scanned before reset().
  Episode(const TrialSetup& setup, RobotWorld& world);
  ~Episode();
  Episode(const Episode&) = delete;
  Episode& operator=(const Episode&) = delete;

  // Starts over at `start` (the setup's start when none): the world places the robot there
  // (RobotWorld::place), the map holds only the prior (around this start), the visited database
  // and the path only the start, the strategy's generator is seeded anew; then the start scan.
  // The same start gives the same episode again. Throws std::invalid_argument for a pose outside
  // the limits.
  void reset(const std::optional<robot::JointVector>& start = std::nullopt);

  // Whether the episode has ended (a feature found, c_max scans, or no candidate), and how.
  bool done() const { return end_.has_value(); }
  std::optional<TrialEnd> end() const { return end_; }
  int scans() const { return static_cast<int>(result_.steps.size()); }

  // What the robot knows after its last scan.
  const StepRecord& observation() const { return result_.steps.back(); }
  const sensor::DepthImage& image() const { return image_; }
  const perception::PlaneFrame& frame() const { return frame_; }
  const std::vector<perception::Plane>& planes() const { return plane_set_.planes(); }
  const mapping::OccupancyMap& map() const { return *map_; }
  const std::vector<robot::JointVector>& path() const { return path_; }
  const robot::JointVector& q() const { return path_.back(); }

  // A fresh Step on what the robot knows, for a strategy's own search. It refers to the episode
  // and is spent by the next step().
  Step begin_step();
  // Algorithm 1's neighbours of the current pose with their verdicts, and for the safe ones the
  // objective and the information gain; with `check_motion`, the safe ones' motions are checked
  // too (kSweptMotion when it fails), so that every kSafe one can be stepped to. Looking changes
  // nothing.
  std::vector<Candidate> candidates(bool check_motion = false);
  // Moves to candidates()[i] (the same neighbours in the same order), its motion checked first,
  // and scans there; `score` is recorded as what chose it. Throws std::invalid_argument naming
  // the verdict when the candidate is not safe to move to.
  void step_to_neighbour(int i, double score = std::numeric_limits<double>::quiet_NaN());

  // Moves to `decision`'s candidate of `step` (back along the path first when it says so) and
  // scans there; `choose_ms` is what the choice cost, for the record. The candidate must be safe
  // with its motion checked, as a Strategy's decision is (std::invalid_argument otherwise).
  void step(Step& step, const Decision& decision, double choose_ms = 0.0);
  // Moves to a joint target through the same checks as a candidate (limits, visited, eq. 13 at
  // the pose and along the motion) and scans there when it passes. Returns kChosen then, else
  // the verdict that refused it, and the robot does not move.
  Verdict step_to(const robot::JointVector& q);
  // Ends the episode for want of a candidate: `step`'s candidates are its last.
  void end_without_candidate(const Step& step);
  // Ends it because the strategy could not choose (StrategyFailure), with its reason.
  void end_with_failure(const Step& step, const std::string& reason);

  // The record so far (the final one once done()); take_map() hands the map over, after which
  // the episode needs a reset().
  const TrialResult& result() const { return result_; }
  std::unique_ptr<mapping::OccupancyMap> take_map();

 private:
  void observe(const robot::JointVector& q, StepRecord record);
  void end_early(const Step& step, TrialEnd end);
  void check_not_done(const char* what) const;

  TrialSetup setup_;
  const robot::RobotModel& model_;
  RobotWorld& world_;
  std::unique_ptr<mapping::OccupancyMap> map_;
  bool prior_pending_ = false;  // the map lacks the prior until the start scan is mapped
  std::unique_ptr<perception::Perception> own_perception_;
  perception::Perception& perception_;
  perception::PlaneSet plane_set_;
  std::unique_ptr<SafetyCheck> safety_;
  const std::unique_ptr<Objective> objective_;
  const InformationGain gain_;
  Rng rng_;
  VisitedSet visited_;
  std::vector<robot::JointVector> path_;
  std::optional<Vec3> manhole_centre_;
  std::optional<Vec3> tunnel_axis_;
  sensor::DepthImage image_;
  perception::PlaneFrame frame_;
  TrialResult result_;
  std::optional<TrialEnd> end_;
};

// One step of `strategy` in `episode`: its choice, timed, then the move and scan, or the end for
// want of a candidate. run_trial is a loop over it.
void take_strategy_step(Episode& episode, Strategy& strategy);

}  // namespace sfnn::exploration

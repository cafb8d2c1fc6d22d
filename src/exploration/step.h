#pragma once

// One step of exploration as a strategy sees it: what the robot knows (its model and base, the
// poses it has scanned from, its plane set, its map, its visited database) and the checks it may
// run on candidate poses (Algorithm 1's neighbours, eq. 13, the swept motion, the objective, the
// information gain). Every candidate looked at is kept with its verdict for the step's record.

#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "core/random.h"
#include "detection/detector.h"
#include "exploration/information_gain.h"
#include "exploration/objective.h"
#include "exploration/safety.h"
#include "exploration/visited.h"
#include "mapping/occupancy_map.h"
#include "robot/robot_model.h"
#include "sensor/scan.h"

namespace sfnn::exploration {

struct Candidate {
  robot::JointVector q;
  int joint = -1;   // the joint Algorithm 1 moved, -1 for a pose from elsewhere (sampled)
  int sign = 0;     // +1 or -1: the direction of that joint's move
  int around = -1;  // index into the path of the pose it neighbours or is reached from
  Verdict verdict = Verdict::kSafe;
  double objective = std::numeric_limits<double>::quiet_NaN();  // g(q, Pi), when computed
  double gain = std::numeric_limits<double>::quiet_NaN();       // NN's gain, when computed
  bool motion_checked = false;
};

// What a score refined in pieces knows so far: an upper bound of the score or, once exact, the
// score.
struct ScoreSoFar {
  double value;
  bool exact;
};

// What the robot knows at a step, and the tools that check against it. The trial owns all of it.
struct Knowledge {
  const robot::RobotModel& model;
  Pose X_WB;
  std::string base;                              // the visited database is kept per base location
  const std::vector<robot::JointVector>& path;   // poses scanned from, oldest first; back() is now
  const std::vector<perception::Plane>& planes;  // the plane set Pi the objectives read
  std::optional<Vec3> manhole_centre;            // p_mc of an earlier candidate
  const mapping::OccupancyMap& map;
  const VisitedSet& visited;
  const ExplorationParams& params;
  SafetyCheck& safety;
  const Objective& objective;
  const InformationGain& gain;
  Rng& rng;
  // The last scan as the robot has it, and its detections (none in a hand-made step), and how
  // many scans the trial has taken.
  const sensor::DepthImage* image = nullptr;
  const detection::FrameDetection* found = nullptr;
  int scans = 0;
};

class Step {
 public:
  explicit Step(const Knowledge& knowledge);

  const Knowledge& knowledge() const { return k_; }
  const robot::JointVector& q() const { return k_.path.back(); }
  int here() const { return static_cast<int>(k_.path.size()) - 1; }  // index of q in the path
  Rng& rng() { return k_.rng; }

  // Algorithm 1 around path()[around]: each joint +-delta_q in joint order (+ before -), each
  // checked at its end pose for the joint limits, the visited database, self-collision and
  // eq. 13. Returns the indices of the new candidates.
  std::vector<int> neighbours(int around);
  // The neighbours around the current pose, and for the safe ones the objective and the gain;
  // with `check_motion` their motions too, so that every one still kSafe can be moved to.
  std::vector<int> examine_neighbours(bool check_motion);
  // A pose from elsewhere (a sampled one) through the same checks.
  int consider(const robot::JointVector& q, int around);
  // The same for a sampler that keeps only safe poses: the candidate's index when it is safe,
  // else -1 and nothing recorded (so no reason is looked for).
  int consider_if_safe(const robot::JointVector& q, int around);
  // The motion from path()[around] to candidate i, checked once; a failure marks it kSweptMotion.
  bool motion_safe(int i);
  // The motion between two path poses (a backtrack).
  bool path_motion_safe(int from, int to);
  double objective(int i);   // cached
  double gain(int i);        // cached
  double gain_bound(int i);  // at least gain(i), for a fraction of its cost; cached
  // Candidate i's gain counted one more piece of its rays at a time: a bound that falls to the
  // gain, from gain_bound(i) down, and is the gain (then cached as gain(i)) once every ray is
  // counted (InformationGain::count_piece).
  ScoreSoFar refine_gain(int i);
  // How far candidate i moves and turns the camera from the pose it neighbours: the camera
  // centre's travel (m) plus the turn of its viewing direction (rad) times 1 m.
  double view_change(int i) const;
  // NN's gain below which a candidate is not worth a move (GainParams::min_gain_fraction).
  double min_useful_gain() const;

  const std::vector<Candidate>& candidates() const { return candidates_; }
  Candidate& candidate(int i) { return candidates_[static_cast<std::size_t>(i)]; }
  // Candidates with verdict kSafe among `indices`.
  std::vector<int> safe(const std::vector<int>& indices) const;

 private:
  Verdict end_pose_verdict(const robot::JointVector& q);

  struct GainCount {
    Pose X_WC;
    double bound = std::numeric_limits<double>::quiet_NaN();  // gain_bound()
    InformationGain::Partial partial;
  };
  GainCount& gain_count(int i);

  Knowledge k_;
  std::vector<Candidate> candidates_;
  std::vector<std::optional<GainCount>> gain_counts_;  // by candidate, once its gain is asked
};

}  // namespace sfnn::exploration

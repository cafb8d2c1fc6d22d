#pragma once

// The simulator's side of a trial: the world a trial's robot moves and scans in. It renders each
// scan from the pose the joints really reached (commanded plus the scenario's encoder error),
// adds the sensor's noise, audits every executed motion against the ground-truth mesh (the audit
// counts collisions and never steers) and scores every scan's detections against the truth.

#include <cstdint>
#include <functional>
#include <mutex>
#include <string>
#include <vector>

#include "exploration/trial.h"
#include "robot/collision/collision_world.h"
#include "sensor/ray_caster.h"
#include "simulation/scenario.h"
#include "simulation/view_pipeline.h"

namespace sfnn::experiment {

// One executed motion as the audit saw it.
struct MoveAudit {
  int to_scan = 0;  // the scan taken after it
  bool collision = false;
  double min_distance = 0.0;  // over the motion, m (< 0: the deepest penetration)
  std::string contact;        // the first contact, described; "" when free
  std::vector<int> links;     // links in contact at the first contact
};

// One scan's detections as the truth judges them.
struct ScanTruth {
  ViewScore score;
  bool tunnel_correct = false;
  bool manhole_correct = false;
  bool false_detection = false;  // a detection (found) that is not correct
};

// The start scan's renders, shared by the trials of one start on one map (one per strategy: the
// noise of scan 0 is keyed by the start, not the strategy): the first trial renders and keeps
// them, the others, from the very same camera pose, copy them. Beside it the robot's side keeps
// its own products of that scan (exploration::SharedStart); together they are a run's StartShare.
class SharedStartRender {
 public:
  bool take(const Pose& X_WC, sensor::Scan& ideal, sensor::Scan& measured) const;
  void keep(const Pose& X_WC, const sensor::Scan& ideal, const sensor::Scan& measured);
  int taken() const;  // how many trials took the kept renders

 private:
  mutable std::mutex mutex_;
  bool kept_ = false;
  mutable int taken_ = 0;
  Pose X_WC_ = Pose::Identity();
  sensor::Scan ideal_, measured_;
};

struct StartShare {
  SharedStartRender world;
  exploration::SharedStart robot;
};

class SimulatedWorld final : public exploration::RobotWorld {
 public:
  // `loaded`, `caster` and `audit` (a CollisionWorld of the scene, reused across trials of one
  // thread) must outlive this world. The noise and encoder streams are keyed by the trial.
  SimulatedWorld(const LoadedScenario& loaded, const sensor::RayCaster& caster,
                 robot::CollisionWorld& audit, const robot::JointVector& start,
                 const std::string& strategy, int start_index, std::uint64_t run_seed, int threads);

  void place(const robot::JointVector& q) override;
  void move(const robot::JointVector& from, const robot::JointVector& to) override;
  sensor::DepthImage scan(const robot::JointVector& q, int scan) override;
  void observed(int scan, const perception::PlaneFrame& frame,
                const detection::FrameDetection& found) override;

  // Called after each scan with the scan's index, its ideal and measured renders, the robot's
  // planes and detections (for pictures); none by default.
  std::function<void(int, const sensor::Scan&, const sensor::Scan&, const perception::PlaneFrame&,
                     const detection::FrameDetection&)>
      on_scan;

  const std::vector<MoveAudit>& moves() const { return moves_; }
  const std::vector<ScanTruth>& truths() const { return truths_; }
  // The audit of the start pose.
  const robot::CollisionReport& start_audit() const { return start_audit_; }
  // The last scan's ideal render (for pictures).
  const sensor::Scan& last_ideal() const { return ideal_; }
  const sensor::Scan& last_measured() const { return measured_; }
  const robot::JointVector& executed() const { return executed_; }
  // Where the start scan's renders are shared with the other trials of this start (none: every
  // trial renders its own).
  void share_start(SharedStartRender* shared) { shared_start_ = shared; }

 private:
  robot::JointVector executed_pose(const robot::JointVector& commanded, int scan);

  const LoadedScenario& loaded_;
  const sensor::RayCaster& caster_;
  robot::CollisionWorld& audit_;
  detection::WallMinimum minimum_;
  std::string strategy_;
  int start_index_;
  std::uint64_t run_seed_;
  int threads_;
  robot::JointVector executed_;  // where the joints are
  int moves_made_ = 0;
  sensor::Scan ideal_;
  sensor::Scan measured_;
  SharedStartRender* shared_start_ = nullptr;
  robot::CollisionReport start_audit_;
  std::vector<MoveAudit> moves_;
  std::vector<ScanTruth> truths_;
};

}  // namespace sfnn::experiment

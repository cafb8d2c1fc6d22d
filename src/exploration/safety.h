#pragma once

// Whether the robot may take a pose or a motion, by what it knows: eq. 13 (the algebraic distance
// of every occupied and unknown map cell to every moving link's ellipsoid must exceed 1) and its
// own links against each other. Each ellipsoid is tested only against the non-free cells of its
// own bounding box. Unknown cells are obstacles, as in the paper (SafetyParams::unknown_cells
// can limit them to the region the scans observed).

#include <string>
#include <vector>

#include "core/name_table.h"
#include "exploration/exploration_params.h"
#include "mapping/occupancy_map.h"
#include "robot/ellipsoids.h"
#include "robot/robot_model.h"
#include "sensor/camera.h"

namespace sfnn::exploration {

// Why a candidate pose is or is not taken.
enum class Verdict {
  kChosen,         // taken
  kSafe,           // safe at its end pose, not taken (its motion checked only if it was tried)
  kJointLimit,     // outside the joint limits
  kVisited,        // its rounded pose is in the visited database
  kSelfCollision,  // two of the robot's links overlap
  kObstacle,       // an occupied cell inside an ellipsoid (eq. 13)
  kUnknown,        // an unknown cell inside an ellipsoid (eq. 13), no occupied one
  kSweptMotion,    // safe at its end, not along the motion there
};
constexpr int kVerdicts = 8;
const NameTable<Verdict>& verdicts();
const char* to_string(Verdict verdict);
// The verdict as a sentence: what was found where (for people and the Python module).
const char* reason(Verdict verdict);

class SafetyCheck {
 public:
  SafetyCheck(const robot::RobotModel& model, const Pose& X_WB, const SafetyParams& params,
              double cell_size);

  // kSafe, or kSelfCollision, kObstacle, kUnknown.
  Verdict pose(const mapping::OccupancyMap& map, const robot::JointVector& q);
  // pose(map, q) == kSafe, without telling an occupied cell from an unknown one: it stops at the
  // first cell that blocks, where pose() must look on for an occupied cell behind an unknown one.
  bool pose_safe(const mapping::OccupancyMap& map, const robot::JointVector& q);
  // kSafe when every intermediate pose of the straight joint-space motion is safe (the ends are
  // not checked), sampled so that no point of the robot moves more than half a cell between
  // checks; else kSweptMotion. The paper assumes two safe end poses make a safe motion; this
  // checks it.
  Verdict motion(const mapping::OccupancyMap& map, const robot::JointVector& from,
                 const robot::JointVector& to);
  // A scan was taken from X_WC with camera `k`: its view joins the observed region, outside which
  // unknown cells are not obstacles under UnknownCells::kObservedRegion.
  void add_view(const Pose& X_WC, const sensor::Intrinsics& k);
  // Steps the motion is cut into; it is checked at the poses between them.
  int motion_samples(const robot::JointVector& from, const robot::JointVector& to) const;

  double cell_margin() const { return margin_; }

 private:
  struct View {
    Pose X_CW;
    sensor::Intrinsics k;
  };
  // Whether an unknown cell at p counts as an obstacle.
  bool unknown_blocks(const Vec3& p) const;
  // Eq. 13 for every moving link at q: kSafe, kObstacle or kUnknown; with `first_block`, the
  // first blocking cell decides and an unknown one gives kUnknown.
  Verdict cells(const mapping::OccupancyMap& map, bool first_block);
  // A link's ellipsoid at the pose in X_WL_, grown by the cell margin.
  struct Body {
    Vec3 centre;
    Mat3 R;
    Vec3 grown;  // semi-axes
    Mat3 A;      // eq. 13 in the link's frame: inside when |A (p - centre)| < 1
  };
  Body body(std::size_t link) const;
  // What one map cell (centre p, state) says of the body: kObstacle or kUnknown when it blocks,
  // kSafe when it lies outside, is free or is an unknown cell that does not count.
  Verdict cell_verdict(const Body& body, const Vec3& p, mapping::CellState state) const;

  const robot::RobotModel& model_;
  Pose X_WB_;
  bool self_collision_;
  UnknownCells unknown_cells_;
  std::vector<View> views_;
  double margin_;
  double step_;             // largest move of any robot point between checks of a motion, m
  std::vector<bool> skip_;  // links eq. 13 leaves out: the attached base, stationary links
  Eigen::VectorXd reach_;
  robot::SelfCollisionCheck self_;
  std::vector<Pose> X_WL_;  // scratch
};

}  // namespace sfnn::exploration

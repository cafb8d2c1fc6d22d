#include "exploration/safety.h"

#include <cmath>
#include <deque>
#include <utility>

#include "robot/kinematics.h"

namespace sfnn::exploration {

const NameTable<Verdict>& verdicts() {
  static const NameTable<Verdict> kNames = {{"chosen", Verdict::kChosen},
                                            {"safe", Verdict::kSafe},
                                            {"joint_limit", Verdict::kJointLimit},
                                            {"visited", Verdict::kVisited},
                                            {"self_collision", Verdict::kSelfCollision},
                                            {"obstacle", Verdict::kObstacle},
                                            {"unknown", Verdict::kUnknown},
                                            {"swept_motion", Verdict::kSweptMotion}};
  return kNames;
}

const char* to_string(Verdict verdict) { return name_of(verdicts(), verdict).c_str(); }

const char* reason(Verdict verdict) {
  switch (verdict) {
    case Verdict::kChosen: return "taken";
    case Verdict::kSafe: return "safe at its end pose";
    case Verdict::kJointLimit: return "outside the joint limits";
    case Verdict::kVisited: return "its pose, rounded to whole degrees, was visited";
    case Verdict::kSelfCollision: return "two of the robot's links overlap";
    case Verdict::kObstacle: return "an occupied cell inside a link's ellipsoid (eq. 13)";
    case Verdict::kUnknown: return "an unknown cell inside a link's ellipsoid (eq. 13)";
    case Verdict::kSweptMotion: return "safe at its end, not along the motion there";
  }
  return "";
}

SafetyCheck::SafetyCheck(const robot::RobotModel& model, const Pose& X_WB,
                         const SafetyParams& params, double cell_size)
    : model_(model),
      X_WB_(X_WB),
      self_collision_(params.self_collision),
      unknown_cells_(params.unknown_cells),
      margin_(params.cell_margin >= 0.0 ? params.cell_margin : 0.5 * std::sqrt(3.0) * cell_size),
      step_(0.5 * cell_size),
      skip_(robot::stationary_ellipsoids(model)),
      reach_(robot::reach_per_joint(model)),
      self_(model, params.self_margin) {
  skip_[0] = true;  // the base footpad is attached: its ellipsoid reaches into its surface
}

Verdict SafetyCheck::pose(const mapping::OccupancyMap& map, const robot::JointVector& q) {
  robot::link_poses(model_, X_WB_, q, X_WL_);
  if (self_collision_ && self_.first_overlap(X_WL_)) return Verdict::kSelfCollision;
  return cells(map, /*first_block=*/false);
}

bool SafetyCheck::pose_safe(const mapping::OccupancyMap& map, const robot::JointVector& q) {
  robot::link_poses(model_, X_WB_, q, X_WL_);
  // Only whether anything blocks is asked, so the checks go cheapest rejection first: the map
  // from the camera's link inwards (the links that swing furthest leave the space seen first),
  // then the links against each other (a pair whose bounding spheres meet costs 400 points).
  if (cells(map, /*first_block=*/true) != Verdict::kSafe) return false;
  return !(self_collision_ && self_.first_overlap(X_WL_));
}

SafetyCheck::Body SafetyCheck::body(std::size_t link) const {
  const robot::Ellipsoid& e = model_.ellipsoids()[link];
  Body b;
  b.centre = X_WL_[link] * e.centre;
  b.R = X_WL_[link].linear();
  b.grown = e.semi_axes + Vec3::Constant(margin_);
  b.A = b.grown.cwiseInverse().asDiagonal() * b.R.transpose();
  return b;
}

Verdict SafetyCheck::cell_verdict(const Body& body, const Vec3& p, mapping::CellState state) const {
  if ((body.A * (p - body.centre)).squaredNorm() >= 1.0) return Verdict::kSafe;
  if (state == mapping::CellState::kOccupied) return Verdict::kObstacle;
  if (state == mapping::CellState::kUnknown && unknown_blocks(p)) return Verdict::kUnknown;
  return Verdict::kSafe;
}

Verdict SafetyCheck::cells(const mapping::OccupancyMap& map, bool first_block) {
  bool unknown = false;
  const auto& ellipsoids = model_.ellipsoids();
  if (first_block) {
    // A link that has swung out of the space seen has an unknown cell at its centre, and its box
    // is walked from a corner, outside the ellipsoid: each centre is asked first, and any one
    // that blocks answers for the pose. (Which verdict it gives, obstacle or unknown, may then
    // differ from the walk's: first_block's caller asks only whether anything blocks.)
    for (std::size_t n = 0; n < ellipsoids.size(); ++n) {
      const std::size_t l = ellipsoids.size() - 1 - n;
      if (skip_[l]) continue;
      const Body b = body(l);
      const mapping::CellIndex c = map.cell_of(b.centre);
      // state(): a cell outside the grid is unknown, as the walk has it.
      const Verdict v = cell_verdict(b, map.centre_of(c), map.state(c));
      if (v != Verdict::kSafe) return v;
    }
  }
  // With first_block the loop stops at the first link that blocks, so whether it says obstacle
  // or unknown depends on the order of the links; pose_safe, its only user, asks only whether
  // any link blocks. The whole verdict is the same in any order and keeps the links' own.
  for (std::size_t n = 0; n < ellipsoids.size(); ++n) {
    const std::size_t l = first_block ? ellipsoids.size() - 1 - n : n;
    if (skip_[l]) continue;
    const Body b = body(l);
    const Vec3 half = (b.R * b.grown.asDiagonal()).rowwise().norm();
    bool occupied = false;
    map.for_each_non_free(Eigen::AlignedBox3d(b.centre - half, b.centre + half),
                          [&](const Vec3& p, mapping::CellState state) {
                            // One unknown cell that counts is enough; an occupied one is looked
                            // for on.
                            if (state == mapping::CellState::kUnknown && unknown) return true;
                            switch (cell_verdict(b, p, state)) {
                              case Verdict::kObstacle: occupied = true; return false;
                              case Verdict::kUnknown: unknown = true; return !first_block;
                              default: return true;
                            }
                          });
    if (occupied) return Verdict::kObstacle;
    if (unknown && first_block) return Verdict::kUnknown;
  }
  return unknown ? Verdict::kUnknown : Verdict::kSafe;
}

void SafetyCheck::add_view(const Pose& X_WC, const sensor::Intrinsics& k) {
  views_.push_back({X_WC.inverse(), k});
}

bool SafetyCheck::unknown_blocks(const Vec3& p) const {
  if (unknown_cells_ == UnknownCells::kAll) return true;
  for (const View& v : views_) {
    const Vec3 c = v.X_CW * p;
    if (!(c.z() > 0.0) || c.z() > v.k.max_range) continue;
    const double u = v.k.fx * c.x() / c.z() + v.k.cx;
    const double w = v.k.fy * c.y() / c.z() + v.k.cy;
    if (u >= 0.0 && u <= v.k.width && w >= 0.0 && w <= v.k.height) return true;
  }
  return false;
}

int SafetyCheck::motion_samples(const robot::JointVector& from,
                                const robot::JointVector& to) const {
  const double travel = reach_.dot((to - from).cwiseAbs());
  return std::max(1, static_cast<int>(std::ceil(travel / step_)));
}

Verdict SafetyCheck::motion(const mapping::OccupancyMap& map, const robot::JointVector& from,
                            const robot::JointVector& to) {
  // Every pose k / n (0 < k < n) must be safe, so the order they are checked in changes nothing
  // but how soon a blocked motion is found: halves first, as OMPL's DiscreteMotionValidator does,
  // since a motion blocked in its middle is the common case (its ends are safe).
  const int n = motion_samples(from, to);
  std::deque<std::pair<int, int>> halves{{0, n}};
  while (!halves.empty()) {
    const auto [lo, hi] = halves.front();
    halves.pop_front();
    if (hi - lo < 2) continue;
    const int k = lo + (hi - lo) / 2;
    const double v = static_cast<double>(k) / n;
    if (!pose_safe(map, from + v * (to - from))) return Verdict::kSweptMotion;
    halves.emplace_back(lo, k);
    halves.emplace_back(k, hi);
  }
  return Verdict::kSafe;
}

}  // namespace sfnn::exploration

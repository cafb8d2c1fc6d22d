#pragma once

// The safety check of the paper's eq. 13: the algebraic distance of map points (obstacles and
// unknown voxels) to the bounding ellipsoids of the robot's links,
//   dist(q) = min over p, min over i of d^T diag(a_i^-2, b_i^-2, c_i^-2) d,  d = X_WLi(q)^-1 p -
//   c_i,
// below 1 inside an ellipsoid, 1 on its surface; a pose is safe when dist(q) > 1.
// Points are float and stored one row per coordinate so that the per-point arithmetic runs in
// SIMD lanes over consecutive points.

#include <algorithm>
#include <cstdint>
#include <limits>
#include <optional>
#include <utility>
#include <vector>

#include "core/types.h"
#include "robot/robot_model.h"

namespace sfnn::robot {

// 3 x N world points, row-major: row 0 holds every x, row 1 every y, row 2 every z.
using PointMatrix = Eigen::Matrix<float, 3, Eigen::Dynamic, Eigen::RowMajor>;

// One bounding ellipsoid placed in the world in the form eq. 13 is evaluated in:
// e = A (p - centre), algebraic distance |e|^2.
struct PlacedEllipsoid {
  int link = 0;                                           // index into RobotModel::links()
  Eigen::Matrix3f A = Eigen::Matrix3f::Identity();        // diag(1/a, 1/b, 1/c) R_WL^T
  Eigen::Vector3f centre = Eigen::Vector3f::Zero();       // world
  Eigen::Vector3f half_extent = Eigen::Vector3f::Zero();  // of the world-aligned box around it

  double algebraic_distance(const Vec3& p_W) const;
};

// Which links take part. Eq. 13 runs over the moving links (one per joint); the base footpad is
// attached to the surface, so its ellipsoid always reaches into it.
enum class EllipsoidSet { kMovingLinks, kAllLinks };

// Ellipsoids placed by the link poses of robot/kinematics.h (X_WL in model.links() order).
std::vector<PlacedEllipsoid> place_ellipsoids(const RobotModel& model,
                                              const std::vector<Pose>& X_WL,
                                              EllipsoidSet set = EllipsoidSet::kMovingLinks);
void place_ellipsoids(const RobotModel& model, const std::vector<Pose>& X_WL, EllipsoidSet set,
                      std::vector<PlacedEllipsoid>& out);

// Eq. 13 for one ellipsoid and one point, in double precision.
double algebraic_distance(const Ellipsoid& ellipsoid, const Pose& X_WL, const Vec3& p_W);

// For every point, the smallest algebraic distance to any of the ellipsoids (eq. 13's inner min).
Eigen::VectorXf algebraic_distances(const std::vector<PlacedEllipsoid>& ellipsoids,
                                    const PointMatrix& points);

// Eq. 13's dist(q), and the point and link that attain it.
struct Clearance {
  double distance = std::numeric_limits<double>::infinity();
  int point = -1;  // column of the input points, -1 when there is none
  int link = -1;   // index into RobotModel::links()
  bool safe() const { return distance > 1.0; }
};

// Every point against every ellipsoid.
Clearance min_algebraic_distance(const std::vector<PlacedEllipsoid>& ellipsoids,
                                 const PointMatrix& points);

// Map points sorted into a uniform grid of cubic cells, so that an ellipsoid only visits the
// points in the cells its box overlaps. Build it once per map update; query it for every
// candidate pose.
class PointGrid {
 public:
  // The cell grows (cubically) when the points spread over more than 4 cells per point. Points
  // must be finite.
  explicit PointGrid(const PointMatrix& points, float cell_size = 0.1f);

  std::size_t size() const { return index_.size(); }
  float cell_size() const { return cell_; }
  const PointMatrix& sorted_points() const { return points_; }
  // input_index()[k] is the input column of sorted_points() column k.
  const std::vector<int>& input_index() const { return index_; }

  // Calls visit(first, count) for each run of sorted points in the cells that overlap the box
  // [lo, hi]; a run is one column of cells along z.
  template <typename Visit>
  void for_each_run(const Eigen::Vector3f& lo, const Eigen::Vector3f& hi, Visit&& visit) const;

 private:
  Eigen::Vector3f origin_ = Eigen::Vector3f::Zero();
  float cell_ = 0.1f;
  Eigen::Vector3i dims_ = Eigen::Vector3i::Zero();
  std::vector<int> cell_start_;  // size cells + 1, into the sorted points
  PointMatrix points_;
  std::vector<int> index_;
};

// The same as min_algebraic_distance over the points, but only points whose algebraic distance is
// below `cap` are looked at: the result is exact when dist(q) < cap, and otherwise has no point
// and an infinite distance.
Clearance min_algebraic_distance(const std::vector<PlacedEllipsoid>& ellipsoids,
                                 const PointGrid& grid, double cap = 4.0);

// Links whose ellipsoid no joint motion moves: the link is turned by one joint only, about an
// axis through the ellipsoid's centre along which it is round (the base turret's yaw). Its
// clearance is the same in every pose, so a safety check against a map need not test it.
std::vector<bool> stationary_ellipsoids(const RobotModel& model);

// The robot's own links against each other, by their ellipsoids: what the robot knows without
// any map. Every non-adjacent pair (links a and b >= a + 2) is tested by points spread evenly on
// each one's surface against the other grown by `margin` along its axes, so a shallow overlap
// between two samples is caught too.
class SelfCollisionCheck {
 public:
  explicit SelfCollisionCheck(const RobotModel& model, double margin = 0.01, int samples = 200);

  // The first overlapping pair (a < b) for link poses X_WL, or nothing.
  std::optional<std::pair<int, int>> first_overlap(const std::vector<Pose>& X_WL) const;

 private:
  std::vector<Ellipsoid> ellipsoids_;
  std::vector<Vec3> grown_;                 // semi-axes plus the margin
  std::vector<std::vector<Vec3>> surface_;  // per link, points on its ellipsoid, link frame
  std::vector<std::pair<int, int>> pairs_;
};

// ---------------------------------------------------------------------------------------------

template <typename Visit>
void PointGrid::for_each_run(const Eigen::Vector3f& lo, const Eigen::Vector3f& hi,
                             Visit&& visit) const {
  if (index_.empty()) return;
  Eigen::Vector3i first;
  Eigen::Vector3i last;
  for (int k = 0; k < 3; ++k) {
    const float a = (lo[k] - origin_[k]) / cell_;
    const float b = (hi[k] - origin_[k]) / cell_;
    const auto top = static_cast<float>(dims_[k] - 1);
    if (!(b >= 0.0f) || !(a < static_cast<float>(dims_[k]))) return;  // also refuses NaN
    first[k] = a > 0.0f ? static_cast<int>(a) : 0;
    last[k] = b < top ? static_cast<int>(b) : dims_[k] - 1;
  }
  for (int ix = first.x(); ix <= last.x(); ++ix) {
    for (int iy = first.y(); iy <= last.y(); ++iy) {
      const std::size_t column = (static_cast<std::size_t>(ix) * dims_.y() + iy) * dims_.z();
      const int begin = cell_start_[column + first.z()];
      const int end = cell_start_[column + last.z() + 1];
      if (end > begin) visit(begin, end - begin);
    }
  }
}

}  // namespace sfnn::robot

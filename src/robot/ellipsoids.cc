#include "robot/ellipsoids.h"

#include <cmath>

namespace sfnn::robot {
namespace {

// The smallest algebraic distance to `ellipsoid` over points [first, first + count), as one fused
// SIMD loop; the point attaining it in `*arg` when it is below `below`.
float block_min(const PlacedEllipsoid& ellipsoid, const PointMatrix& points, Eigen::Index first,
                Eigen::Index count, float below, Eigen::Index* arg) {
  const Eigen::Matrix3f& A = ellipsoid.A;
  const auto x = points.row(0).segment(first, count).array() - ellipsoid.centre.x();
  const auto y = points.row(1).segment(first, count).array() - ellipsoid.centre.y();
  const auto z = points.row(2).segment(first, count).array() - ellipsoid.centre.z();
  const auto e0 = A(0, 0) * x + A(0, 1) * y + A(0, 2) * z;
  const auto e1 = A(1, 0) * x + A(1, 1) * y + A(1, 2) * z;
  const auto e2 = A(2, 0) * x + A(2, 1) * y + A(2, 2) * z;
  const auto distance = e0.square() + e1.square() + e2.square();
  const float minimum = distance.minCoeff();
  // Finding the index is a scalar loop: only run it when the block improves the answer.
  if (minimum < below) {
    Eigen::Index i = 0;
    distance.minCoeff(&i);
    *arg = first + i;
  }
  return minimum;
}

void update(Clearance& best, const PlacedEllipsoid& ellipsoid, const PointMatrix& points,
            Eigen::Index first, Eigen::Index count, const std::vector<int>* input_index) {
  Eigen::Index arg = -1;
  const float below = static_cast<float>(std::min(best.distance, 3.0e38));
  const float minimum = block_min(ellipsoid, points, first, count, below, &arg);
  if (minimum < below) {
    best.distance = minimum;
    best.point =
        input_index ? (*input_index)[static_cast<std::size_t>(arg)] : static_cast<int>(arg);
    best.link = ellipsoid.link;
  }
}

}  // namespace

double PlacedEllipsoid::algebraic_distance(const Vec3& p_W) const {
  return (A.cast<double>() * (p_W - centre.cast<double>())).squaredNorm();
}

void place_ellipsoids(const RobotModel& model, const std::vector<Pose>& X_WL, EllipsoidSet set,
                      std::vector<PlacedEllipsoid>& out) {
  out.clear();
  for (const Ellipsoid& ellipsoid : model.ellipsoids()) {
    if (set == EllipsoidSet::kMovingLinks && ellipsoid.link == 0) continue;
    const Pose& X = X_WL[static_cast<std::size_t>(ellipsoid.link)];
    const Mat3 R = X.linear();
    PlacedEllipsoid placed;
    placed.link = ellipsoid.link;
    placed.A = (ellipsoid.semi_axes.cwiseInverse().asDiagonal() * R.transpose()).cast<float>();
    placed.centre = (X * ellipsoid.centre).cast<float>();
    // Extent of the ellipsoid along world axis j: |row j of R diag(a, b, c)|.
    placed.half_extent = (R * ellipsoid.semi_axes.asDiagonal()).rowwise().norm().cast<float>();
    out.push_back(placed);
  }
}

std::vector<PlacedEllipsoid> place_ellipsoids(const RobotModel& model,
                                              const std::vector<Pose>& X_WL, EllipsoidSet set) {
  std::vector<PlacedEllipsoid> out;
  place_ellipsoids(model, X_WL, set, out);
  return out;
}

double algebraic_distance(const Ellipsoid& ellipsoid, const Pose& X_WL, const Vec3& p_W) {
  const Vec3 d = X_WL.inverse() * p_W - ellipsoid.centre;
  return d.cwiseQuotient(ellipsoid.semi_axes).squaredNorm();
}

Eigen::VectorXf algebraic_distances(const std::vector<PlacedEllipsoid>& ellipsoids,
                                    const PointMatrix& points) {
  Eigen::VectorXf result =
      Eigen::VectorXf::Constant(points.cols(), std::numeric_limits<float>::infinity());
  for (const PlacedEllipsoid& ellipsoid : ellipsoids) {
    const Eigen::Matrix3f& A = ellipsoid.A;
    const auto x = points.row(0).array() - ellipsoid.centre.x();
    const auto y = points.row(1).array() - ellipsoid.centre.y();
    const auto z = points.row(2).array() - ellipsoid.centre.z();
    const auto e0 = A(0, 0) * x + A(0, 1) * y + A(0, 2) * z;
    const auto e1 = A(1, 0) * x + A(1, 1) * y + A(1, 2) * z;
    const auto e2 = A(2, 0) * x + A(2, 1) * y + A(2, 2) * z;
    result.array() = result.array().min((e0.square() + e1.square() + e2.square()).transpose());
  }
  return result;
}

Clearance min_algebraic_distance(const std::vector<PlacedEllipsoid>& ellipsoids,
                                 const PointMatrix& points) {
  Clearance best;
  if (points.cols() == 0) return best;
  for (const PlacedEllipsoid& ellipsoid : ellipsoids) {
    update(best, ellipsoid, points, 0, points.cols(), nullptr);
  }
  return best;
}

PointGrid::PointGrid(const PointMatrix& points, float cell_size) : cell_(cell_size) {
  const Eigen::Index n = points.cols();
  if (n == 0) return;
  origin_ = points.rowwise().minCoeff();
  const Eigen::Vector3f span = points.rowwise().maxCoeff() - origin_;
  // Few cells per point keep the cell table small when the points spread far.
  const double max_cells = 4.0 * static_cast<double>(n) + 64.0;
  for (;;) {
    for (int k = 0; k < 3; ++k) dims_[k] = static_cast<int>(span[k] / cell_) + 1;
    const double cells = static_cast<double>(dims_.x()) * dims_.y() * dims_.z();
    if (cells <= max_cells) break;
    cell_ *= static_cast<float>(std::cbrt(cells / max_cells)) * 1.01f;
  }
  const std::size_t cells = static_cast<std::size_t>(dims_.x()) * dims_.y() * dims_.z();

  // Counting sort of the points by cell.
  std::vector<int> cell_of(static_cast<std::size_t>(n));
  cell_start_.assign(cells + 1, 0);
  for (Eigen::Index i = 0; i < n; ++i) {
    int c[3];
    for (int k = 0; k < 3; ++k) {
      c[k] = std::min(dims_[k] - 1, static_cast<int>((points(k, i) - origin_[k]) / cell_));
    }
    const int id = (c[0] * dims_.y() + c[1]) * dims_.z() + c[2];
    cell_of[static_cast<std::size_t>(i)] = id;
    ++cell_start_[static_cast<std::size_t>(id) + 1];
  }
  for (std::size_t c = 0; c < cells; ++c) cell_start_[c + 1] += cell_start_[c];
  std::vector<int> next(cell_start_.begin(), cell_start_.end() - 1);
  points_.resize(3, n);
  index_.resize(static_cast<std::size_t>(n));
  for (Eigen::Index i = 0; i < n; ++i) {
    const int slot = next[static_cast<std::size_t>(cell_of[static_cast<std::size_t>(i)])]++;
    points_.col(slot) = points.col(i);
    index_[static_cast<std::size_t>(slot)] = static_cast<int>(i);
  }
}

Clearance min_algebraic_distance(const std::vector<PlacedEllipsoid>& ellipsoids,
                                 const PointGrid& grid, double cap) {
  Clearance best;
  best.distance = cap;
  const float scale = static_cast<float>(std::sqrt(cap));
  for (const PlacedEllipsoid& ellipsoid : ellipsoids) {
    const Eigen::Vector3f half = ellipsoid.half_extent * scale;
    grid.for_each_run(ellipsoid.centre - half, ellipsoid.centre + half, [&](int first, int count) {
      update(best, ellipsoid, grid.sorted_points(), first, count, &grid.input_index());
    });
  }
  if (best.point < 0) best.distance = std::numeric_limits<double>::infinity();
  return best;
}

std::vector<bool> stationary_ellipsoids(const RobotModel& model) {
  std::vector<bool> stationary(model.links().size(), false);
  if (model.dof() < 1) return stationary;
  // Link 1 is turned by joint 0 only. Its frame is the joint frame rotated about the axis, so the
  // axis has the same coordinates in the link frame.
  const Ellipsoid& e = model.ellipsoids()[1];
  const Vec3 axis = model.joints()[0].axis.normalized();
  const bool centred = (e.centre - e.centre.dot(axis) * axis).norm() < 1e-9;
  for (int k = 0; k < 3; ++k) {
    if (std::abs(std::abs(axis[k]) - 1.0) > 1e-9) continue;  // the axis along link axis k
    const double a = e.semi_axes[(k + 1) % 3], b = e.semi_axes[(k + 2) % 3];
    stationary[1] = centred && std::abs(a - b) < 1e-12;
  }
  return stationary;
}

SelfCollisionCheck::SelfCollisionCheck(const RobotModel& model, double margin, int samples)
    : ellipsoids_(model.ellipsoids()) {
  // Points of the unit sphere on a Fibonacci spiral: even spacing, no randomness.
  std::vector<Vec3> unit;
  const double golden = kPi * (3.0 - std::sqrt(5.0));
  for (int i = 0; i < samples; ++i) {
    const double z = 1.0 - 2.0 * (i + 0.5) / samples;
    const double r = std::sqrt(1.0 - z * z);
    unit.emplace_back(r * std::cos(golden * i), r * std::sin(golden * i), z);
  }
  for (const Ellipsoid& e : ellipsoids_) {
    grown_.push_back(e.semi_axes + Vec3::Constant(margin));
    std::vector<Vec3> points;
    for (const Vec3& u : unit) points.push_back(e.centre + e.semi_axes.cwiseProduct(u));
    surface_.push_back(std::move(points));
  }
  const int links = static_cast<int>(ellipsoids_.size());
  for (int a = 0; a < links; ++a) {
    for (int b = a + 2; b < links; ++b) pairs_.emplace_back(a, b);
  }
}

std::optional<std::pair<int, int>> SelfCollisionCheck::first_overlap(
    const std::vector<Pose>& X_WL) const {
  // Does a surface point of `from` lie inside `into` grown?
  const auto pierces = [&](int from, int into) {
    const Pose X =
        X_WL[static_cast<std::size_t>(into)].inverse() * X_WL[static_cast<std::size_t>(from)];
    const Ellipsoid& e = ellipsoids_[static_cast<std::size_t>(into)];
    const Vec3 inverse = grown_[static_cast<std::size_t>(into)].cwiseInverse();
    // Cheap rejection: the two bounding spheres apart.
    const Vec3 offset = X * ellipsoids_[static_cast<std::size_t>(from)].centre - e.centre;
    if (offset.norm() > grown_[static_cast<std::size_t>(into)].maxCoeff() +
                            ellipsoids_[static_cast<std::size_t>(from)].semi_axes.maxCoeff()) {
      return false;
    }
    for (const Vec3& p : surface_[static_cast<std::size_t>(from)]) {
      if ((X * p - e.centre).cwiseProduct(inverse).squaredNorm() < 1.0) return true;
    }
    return false;
  };
  for (const auto& [a, b] : pairs_) {
    if (pierces(a, b) || pierces(b, a)) return std::make_pair(a, b);
  }
  return std::nullopt;
}

}  // namespace sfnn::robot

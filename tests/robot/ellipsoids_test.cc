#include "robot/ellipsoids.h"

#include <gtest/gtest.h>

#include "core/random.h"
#include "robot/kinematics.h"
#include "robot_test_util.h"

namespace sfnn::robot {
namespace {

PointMatrix points_of(const std::vector<Vec3>& points) {
  PointMatrix m(3, static_cast<Eigen::Index>(points.size()));
  for (std::size_t i = 0; i < points.size(); ++i)
    m.col(static_cast<Eigen::Index>(i)) = points[i].cast<float>();
  return m;
}

// A pose with every rotation axis involved, so no term of eq. 13 is trivially zero.
Pose skewed_pose() {
  Pose X = Pose::Identity();
  X.linear() = (Eigen::AngleAxisd(0.7, Vec3::UnitZ()) * Eigen::AngleAxisd(-0.4, Vec3::UnitY()) *
                Eigen::AngleAxisd(0.2, Vec3::UnitX()))
                   .toRotationMatrix();
  X.translation() = Vec3(1.2, -0.3, 0.8);
  return X;
}

TEST(Eq13, OnInsideAndOutsideOneEllipsoid) {
  const Ellipsoid e{2, Vec3(0, 0, 0.15), Vec3(0.07, 0.07, 0.19)};  // shank_a's
  const Pose X_WL = skewed_pose();
  const auto at = [&](const Vec3& p_L) { return algebraic_distance(e, X_WL, X_WL * p_L); };
  EXPECT_NEAR(at(e.centre), 0.0, 1e-24);
  // On the surface at each end of each axis: exactly 1.
  for (int axis = 0; axis < 3; ++axis) {
    for (double sign : {-1.0, 1.0}) {
      EXPECT_NEAR(at(e.centre + sign * e.semi_axes[axis] * Vec3::Unit(axis)), 1.0, 1e-12);
    }
  }
  // Halfway along every axis at once: 3 * 0.5^2.
  EXPECT_NEAR(at(e.centre + 0.5 * e.semi_axes), 0.75, 1e-12);
  // On the surface off the axes: (0.6, 0, 0.8) scaled by the semi-axes.
  EXPECT_NEAR(at(e.centre + Vec3(0.6 * 0.07, 0.0, 0.8 * 0.19)), 1.0, 1e-12);
  // Outside: twice the semi-axis along x gives 4, and inside the ellipsoid's bounding box corner
  // is still outside (3 > 1).
  EXPECT_NEAR(at(e.centre + Vec3(0.14, 0, 0)), 4.0, 1e-12);
  EXPECT_NEAR(at(e.centre + e.semi_axes), 3.0, 1e-12);
}

TEST(Eq13, PlacedEllipsoidsMatchTheDefinition) {
  const RobotModel model = test::climber();
  const auto X_WL = link_poses(model, skewed_pose(), model.default_q());
  const auto placed = place_ellipsoids(model, X_WL);
  // Eq. 13 runs over the moving links: the base footpad (link 0) is attached.
  ASSERT_EQ(placed.size(), 7u);
  EXPECT_EQ(placed.front().link, 1);
  EXPECT_EQ(place_ellipsoids(model, X_WL, EllipsoidSet::kAllLinks).size(), 8u);
  Rng rng(11);
  for (const PlacedEllipsoid& p : placed) {
    const Ellipsoid& e = model.ellipsoids()[static_cast<std::size_t>(p.link)];
    for (int k = 0; k < 20; ++k) {
      const Vec3 point =
          p.centre.cast<double>() +
          Vec3(rng.uniform(-0.3, 0.3), rng.uniform(-0.3, 0.3), rng.uniform(-0.3, 0.3));
      const double exact = algebraic_distance(e, X_WL[static_cast<std::size_t>(p.link)], point);
      EXPECT_NEAR(p.algebraic_distance(point), exact, 1e-5 * (1.0 + exact));
    }
  }
}

TEST(Eq13, BoundingBoxOfAPlacedEllipsoid) {
  const RobotModel model = test::climber();
  // Stretched: every link upright, so each box is the semi-axes themselves.
  auto X_WL = link_poses(model, Pose::Identity(), JointVector::Zero(7));
  auto placed = place_ellipsoids(model, X_WL, EllipsoidSet::kAllLinks);
  EXPECT_TRUE(placed[2].half_extent.isApprox(Eigen::Vector3f(0.07f, 0.07f, 0.19f)));
  // Laid down by the base pitch: x and z swap.
  X_WL = link_poses(model, Pose::Identity(), q_from_degrees({0, 90, 0, 0, 0, 0, 0}));
  placed = place_ellipsoids(model, X_WL, EllipsoidSet::kAllLinks);
  EXPECT_TRUE(placed[2].half_extent.isApprox(Eigen::Vector3f(0.19f, 0.07f, 0.07f), 1e-6f));
  // At 45 deg: sqrt((a^2 + c^2) / 2) along x and z.
  X_WL = link_poses(model, Pose::Identity(), q_from_degrees({0, 45, 0, 0, 0, 0, 0}));
  placed = place_ellipsoids(model, X_WL, EllipsoidSet::kAllLinks);
  const float diagonal = static_cast<float>(std::sqrt((0.07 * 0.07 + 0.19 * 0.19) / 2));
  EXPECT_NEAR(placed[2].half_extent.x(), diagonal, 1e-6f);
  EXPECT_NEAR(placed[2].half_extent.z(), diagonal, 1e-6f);
}

TEST(Eq13, BatchIsTheMinimumOverEllipsoids) {
  const RobotModel model = test::climber();
  const auto X_WL = link_poses(model, skewed_pose(), model.default_q());
  const auto placed = place_ellipsoids(model, X_WL);
  Rng rng(5);
  std::vector<Vec3> points;
  for (int i = 0; i < 1003; ++i) {  // not a multiple of the SIMD width
    points.emplace_back(rng.uniform(0.0, 2.5), rng.uniform(-1.3, 0.7), rng.uniform(0.0, 2.0));
  }
  const Eigen::VectorXf batch = algebraic_distances(placed, points_of(points));
  ASSERT_EQ(batch.size(), 1003);
  int inside = 0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    double expected = std::numeric_limits<double>::infinity();
    for (const PlacedEllipsoid& p : placed) {
      expected = std::min(expected,
                          algebraic_distance(model.ellipsoids()[static_cast<std::size_t>(p.link)],
                                             X_WL[static_cast<std::size_t>(p.link)], points[i]));
    }
    EXPECT_NEAR(batch[static_cast<Eigen::Index>(i)], expected, 1e-4 * (1.0 + expected));
    inside += expected < 1.0;
  }
  EXPECT_GT(inside, 0);  // the sample does reach into the robot
  const Clearance c = min_algebraic_distance(placed, points_of(points));
  Eigen::Index arg = 0;
  EXPECT_FLOAT_EQ(static_cast<float>(c.distance), batch.minCoeff(&arg));
  EXPECT_EQ(c.point, static_cast<int>(arg));
  EXPECT_FALSE(c.safe());
}

TEST(Eq13, GridGivesTheBruteForceAnswer) {
  const RobotModel model = test::climber();
  Rng rng(21);
  // A tunnel's worth of points: 1.8 x 1.5 x 12 m.
  std::vector<Vec3> points;
  for (int i = 0; i < 20000; ++i) {
    points.emplace_back(rng.uniform(0.0, 12.0), rng.uniform(-0.9, 0.9), rng.uniform(0.0, 1.5));
  }
  const PointMatrix matrix = points_of(points);
  const PointGrid grid(matrix, 0.1f);
  EXPECT_EQ(grid.size(), points.size());
  const Pose X_WB = Pose(Eigen::Translation3d(1.0, 0.0, 0.0));
  for (const auto& degrees : std::vector<std::vector<double>>{
           {0, 0, 0, 45, 50, 0, 0}, {30, 20, -40, 60, 30, 10, -90}, {0, 0, 0, 0, 0, 0, 0}}) {
    const auto placed = place_ellipsoids(model, link_poses(model, X_WB, q_from_degrees(degrees)));
    const Clearance brute = min_algebraic_distance(placed, matrix);
    const Clearance fast = min_algebraic_distance(placed, grid, 4.0);
    ASSERT_LT(brute.distance, 4.0);
    EXPECT_EQ(fast.distance, brute.distance);
    EXPECT_EQ(fast.point, brute.point);
    EXPECT_EQ(fast.link, brute.link);
    // With a cap below the answer, there is no answer.
    const Clearance capped = min_algebraic_distance(placed, grid, 0.5 * brute.distance);
    EXPECT_EQ(capped.point, -1);
    EXPECT_TRUE(std::isinf(capped.distance));
  }
}

TEST(Eq13, GridAtItsEdges) {
  const RobotModel model = test::climber();
  // Points on the cube [0, 1]^3: its corners (the last cells) and a 5 cm lattice.
  std::vector<Vec3> points;
  for (double x = 0.0; x <= 1.0 + 1e-9; x += 0.05) {
    for (double y = 0.0; y <= 1.0 + 1e-9; y += 0.05) {
      for (double z = 0.0; z <= 1.0 + 1e-9; z += 0.05) points.emplace_back(x, y, z);
    }
  }
  const PointMatrix matrix = points_of(points);
  const PointGrid grid(matrix, 0.3f);  // 0.3 m cells: the last one is partly outside the points
  // Stand the robot on each face and corner of the cube, and far off it.
  for (const Vec3& base : {Vec3(1.0, 1.0, 1.0), Vec3(0.0, 0.0, -0.2), Vec3(1.1, 0.5, 0.5),
                           Vec3(-0.5, 0.5, 1.2), Vec3(5.0, 5.0, 5.0)}) {
    const auto placed = place_ellipsoids(
        model, link_poses(model, Pose(Eigen::Translation3d(base)), model.default_q()));
    const Clearance brute = min_algebraic_distance(placed, matrix);
    const Clearance fast = min_algebraic_distance(placed, grid, 4.0);
    if (brute.distance < 4.0) {
      EXPECT_EQ(fast.distance, brute.distance) << base.transpose();
      EXPECT_EQ(fast.point, brute.point) << base.transpose();
    } else {
      EXPECT_EQ(fast.point, -1) << base.transpose();
    }
  }
}

TEST(Eq13, DefaultPoseIsSafeAboveTheFloor) {
  const RobotModel model = test::climber();
  // The floor of girder_b under and around the robot, 1 cm grid.
  std::vector<Vec3> floor;
  for (double x = 0.0; x <= 2.5; x += 0.01) {
    for (double y = -0.9; y <= 0.9; y += 0.01) floor.emplace_back(x, y, 0.0);
  }
  const Pose X_WB(Eigen::Translation3d(1.0, 0.0, 0.0));
  const auto placed = place_ellipsoids(model, link_poses(model, X_WB, model.default_q()));
  const Clearance c = min_algebraic_distance(placed, PointGrid(points_of(floor)));
  EXPECT_TRUE(c.safe());
  // The base turret is nearest: its ellipsoid's bottom is 0.025 m above the floor, so right under
  // its centre (0.10 m up, c = 0.075) the distance is (0.10 / 0.075)^2.
  EXPECT_EQ(c.link, 1);
  EXPECT_NEAR(c.distance, (0.10 / 0.075) * (0.10 / 0.075), 1e-5);
  // The base footpad would be inside: that is why eq. 13 leaves it out.
  const auto all =
      place_ellipsoids(model, link_poses(model, X_WB, model.default_q()), EllipsoidSet::kAllLinks);
  EXPECT_FALSE(min_algebraic_distance(all, points_of(floor)).safe());
}

TEST(Eq13, EmptyPointSet) {
  const RobotModel model = test::climber();
  const auto placed =
      place_ellipsoids(model, link_poses(model, Pose::Identity(), model.default_q()));
  const PointMatrix none(3, 0);
  EXPECT_TRUE(std::isinf(min_algebraic_distance(placed, none).distance));
  EXPECT_TRUE(std::isinf(min_algebraic_distance(placed, PointGrid(none)).distance));
  EXPECT_TRUE(min_algebraic_distance(placed, PointGrid(none)).safe());
}

TEST(Ellipsoids, OnlyTheBaseTurretIsStationary) {
  const RobotModel model = test::climber();
  const std::vector<bool> stationary = stationary_ellipsoids(model);
  ASSERT_EQ(stationary.size(), 8u);
  for (std::size_t l = 0; l < stationary.size(); ++l) EXPECT_EQ(stationary[l], l == 1) << l;
  // The turret's ellipsoid really does not move with its yaw ...
  const auto a = place_ellipsoids(model, link_poses(model, Pose::Identity(), JointVector::Zero(7)));
  JointVector q = JointVector::Zero(7);
  q[0] = 1.3;
  const auto b = place_ellipsoids(model, link_poses(model, Pose::Identity(), q));
  EXPECT_TRUE(a[0].centre.isApprox(b[0].centre));
  EXPECT_TRUE((a[0].A.transpose() * a[0].A).isApprox(b[0].A.transpose() * b[0].A, 1e-6f));
  // ... unless it sits off the axis or is not round about it.
  RobotConfig config = test::climber_config();
  config.ellipsoids[1].centre = Vec3(0.01, 0, 0.05);
  config.ellipsoids[1].semi_axes = Vec3(0.09, 0.09, 0.075);  // still enclosing the turret
  EXPECT_FALSE(stationary_ellipsoids(RobotModel::load(test::kClimberUrdf, config))[1]);
  config = test::climber_config();
  config.ellipsoids[1].semi_axes = Vec3(0.07, 0.08, 0.075);
  EXPECT_FALSE(stationary_ellipsoids(RobotModel::load(test::kClimberUrdf, config))[1]);
}

}  // namespace
}  // namespace sfnn::robot

#include "robot/collision/collision_world.h"

#include <gtest/gtest.h>

#include "../robot_test_util.h"
#include "core/random.h"
#include "robot/ellipsoids.h"
#include "robot/kinematics.h"
#include "support/name_tables.h"
#include "world/mesh.h"
#include "world/scene.h"

namespace sfnn::robot {
namespace {

constexpr int kHand = 7;

// A horizontal square plate at height z, 4 m on a side.
world::TriangleMesh plate_at(double z) {
  world::TriangleMesh mesh;
  world::MeshBuilder build(mesh);
  build.add_quad(Vec3(-2, -2, z), Vec3(2, -2, z), Vec3(2, 2, z), Vec3(-2, 2, z), 1);
  return mesh;
}

const Proximity* find_pair(const CollisionReport& report, int a, int b) {
  for (const Proximity& p : report.near) {
    if (p.link_a == a && p.link_b == b) return &p;
  }
  return nullptr;
}

TEST(CollisionWorld, MeasureNamesBothWays) {
  sfnn::test::expect_two_way_names(measures(), Measure::kWall,
                                   [](Measure m) { return to_string(m); });
}

TEST(CollisionWorld, PairsLeaveOutAdjacentLinksAndTheAttachedBase) {
  const RobotModel model = test::climber();
  const CollisionWorld world(model, plate_at(0.0));
  // 7 moving links against the scene, then the 21 non-adjacent pairs of the 8 links.
  ASSERT_EQ(world.pairs().size(), 7u + 21u);
  EXPECT_EQ(world.pairs().front(), std::make_pair(1, Proximity::kScene));
  for (const auto& [a, b] : world.pairs()) {
    if (b == Proximity::kScene) {
      EXPECT_NE(a, 0);
    } else {
      EXPECT_GE(b - a, 2);
    }
  }
  EXPECT_EQ(CollisionWorld(model).pairs().size(), 21u);
}

TEST(CollisionWorld, HandThroughARoofPenetratesByTheAnalyticDepth) {
  const RobotModel model = test::climber();
  // Stretched, the hand ellipsoid's top is at 1.29 + 0.025 + 0.055 = 1.37 m.
  CollisionWorld world(model, plate_at(1.35));
  const CollisionReport report = world.check(Pose::Identity(), JointVector::Zero(7));
  ASSERT_EQ(report.contacts.size(), 1u);
  const Proximity& contact = report.contacts.front();
  EXPECT_EQ(contact.link_a, kHand);
  EXPECT_EQ(contact.link_b, Proximity::kScene);
  EXPECT_NEAR(contact.distance, -0.02, 1e-4);
  EXPECT_NEAR(report.min_distance, -0.02, 1e-4);
  EXPECT_NEAR(contact.point_a.z(), 1.37, 1e-4);  // deepest point of the hand
  EXPECT_NEAR(contact.point_b.z(), 1.35, 1e-4);  // on the roof
  EXPECT_EQ(contact.part, 1);
  EXPECT_GE(contact.triangle, 0);
  // The hand turret's top (1.19 + 0.05 + 0.075) is 0.035 m below the roof: near, no contact.
  const Proximity* turret = find_pair(report, 6, Proximity::kScene);
  ASSERT_NE(turret, nullptr);
  EXPECT_NEAR(turret->distance, 0.035, 1e-4);
}

TEST(CollisionWorld, DescribesAPair) {
  const RobotModel model = test::climber();
  Proximity p;
  p.link_a = kHand;
  p.distance = -0.0123;
  p.triangle = 41;
  EXPECT_EQ(describe(p, model, "roof"),
            "hand_footpad - scene part 'roof' (triangle 41): -0.0123 m");
  EXPECT_EQ(describe(p, model), "hand_footpad - scene (triangle 41): -0.0123 m");
  p.link_a = 2;
  p.link_b = 4;
  p.distance = 0.15;
  EXPECT_EQ(describe(p, model), "shank_a - thigh_b: 0.1500 m");
}

TEST(CollisionWorld, TiltedEllipsoidAgainstAPlaneMatchesItsSupportFunction) {
  const RobotModel model = test::climber();
  const Ellipsoid& hand =
      model.ellipsoids()[kHand];  // centre (0.015, 0, 0.025), (0.16, 0.14, 0.055)
  for (double tilt_deg : {15.0, 30.0, 45.0, 60.0}) {
    const double t = deg_to_rad(tilt_deg);
    // Leaning by t at the base pitch joint (0.15 m up): the hand frame is 1.14 m further along.
    const Vec3 centre_local = Vec3(0, 0, 1.14) + hand.centre;
    const double centre_z = 0.15 - std::sin(t) * centre_local.x() + std::cos(t) * centre_local.z();
    const double a = hand.semi_axes.x();
    const double c = hand.semi_axes.z();
    const double top =
        centre_z + std::sqrt(a * a * std::sin(t) * std::sin(t) + c * c * std::cos(t) * std::cos(t));
    const double roof = top - 0.015;
    CollisionWorld world(model, plate_at(roof));
    const JointVector q = q_from_degrees({0, tilt_deg, 0, 0, 0, 0, 0});
    const CollisionReport report = world.check(Pose::Identity(), q);
    const Proximity* p = find_pair(report, kHand, Proximity::kScene);
    ASSERT_NE(p, nullptr) << tilt_deg;
    EXPECT_NEAR(p->distance, -0.015, 1e-4) << tilt_deg;
  }
}

TEST(CollisionWorld, CoaxialLinksAreSeparatedByTheirPoleGap) {
  const RobotModel model = test::climber();
  CollisionOptions options;
  options.distance_range = 0.2;
  CollisionWorld world(model, options);
  const CollisionReport report = world.check(Pose::Identity(), JointVector::Zero(7));
  EXPECT_FALSE(report.in_contact());
  // Stretched, every ellipsoid is on the z axis; bottoms and tops from robots/climber.yaml:
  // base footpad top 0.075, shank_a bottom 0.15 + 0.15 - 0.19 = 0.11.
  const Proximity* feet = find_pair(report, 0, 2);
  ASSERT_NE(feet, nullptr);
  EXPECT_NEAR(feet->distance, 0.035, 1e-4);
  // shank_a top 0.49 to thigh_b bottom 0.64; thigh_a top 0.70 to shank_b bottom 0.85.
  ASSERT_NE(find_pair(report, 2, 4), nullptr);
  EXPECT_NEAR(find_pair(report, 2, 4)->distance, 0.15, 1e-4);
  ASSERT_NE(find_pair(report, 3, 5), nullptr);
  EXPECT_NEAR(find_pair(report, 3, 5)->distance, 0.15, 1e-4);
  // Beyond the range: base turret top 0.175 to thigh_a bottom 0.42.
  EXPECT_EQ(find_pair(report, 1, 3), nullptr);
}

TEST(CollisionWorld, OverlappingLinksPenetrateByTheAnalyticDepth) {
  RobotConfig config = test::climber_config();
  // A longer, fatter shank_a ellipsoid reaching down to 0.15 + 0.12 - 0.22 = 0.05 m, into the
  // base footpad's (top 0.075 m): 0.025 m along their common axis.
  config.ellipsoids[2].centre = Vec3(0, 0, 0.12);
  config.ellipsoids[2].semi_axes = Vec3(0.12, 0.12, 0.22);
  const RobotModel model = RobotModel::load(test::kClimberUrdf, config);
  CollisionWorld world(model);
  const CollisionReport report = world.check(Pose::Identity(), JointVector::Zero(7));
  ASSERT_FALSE(report.contacts.empty());
  EXPECT_EQ(report.contacts.front().link_a, 0);
  EXPECT_EQ(report.contacts.front().link_b, 2);
  EXPECT_NEAR(report.contacts.front().distance, -0.025, 1e-4);
}

TEST(CollisionWorld, SelfContactAgreesWithEq13) {
  const RobotModel model = test::climber();
  CollisionWorld world(model);
  Rng rng(3);
  int contacts = 0;
  for (int trial = 0; trial < 40; ++trial) {
    JointVector q(7);
    for (int i = 0; i < 7; ++i) {
      q[i] = rng.uniform(model.joints()[static_cast<std::size_t>(i)].lower,
                         model.joints()[static_cast<std::size_t>(i)].upper);
    }
    const CollisionReport report = world.check(Pose::Identity(), q);
    const auto X_WL = link_poses(model, Pose::Identity(), q);
    const auto placed = place_ellipsoids(model, X_WL, EllipsoidSet::kAllLinks);
    for (const Proximity& p : report.near) {
      if (p.distance > -0.005 && p.distance < 0.005) continue;  // too close to call by sampling
      // Sample b's surface: some point of it is inside a exactly when they overlap.
      const Ellipsoid& eb = model.ellipsoids()[static_cast<std::size_t>(p.link_b)];
      const Pose& X_b = X_WL[static_cast<std::size_t>(p.link_b)];
      double deepest = std::numeric_limits<double>::infinity();
      for (int k = 0; k < 4000; ++k) {
        Vec3 u(rng.normal(), rng.normal(), rng.normal());
        u.normalize();
        deepest = std::min(deepest, placed[static_cast<std::size_t>(p.link_a)].algebraic_distance(
                                        X_b * (eb.centre + eb.semi_axes.cwiseProduct(u))));
      }
      EXPECT_EQ(p.distance < 0.0, deepest < 1.0)
          << "pair " << p.link_a << "-" << p.link_b << " distance " << p.distance;
      contacts += p.distance < 0.0;
    }
  }
  EXPECT_GT(contacts, 0);  // the sample does fold the robot onto itself
}

// The map-free self-collision check of the robot's side agrees with Bullet's ground truth: every
// overlap Bullet measures is found, and no pair farther apart than the check's margin is.
TEST(CollisionWorld, SelfCollisionCheckAgreesWithBullet) {
  const RobotModel model = test::climber();
  CollisionWorld world(model);
  const double margin = 0.01;
  const SelfCollisionCheck check(model, margin);
  Rng rng(5);
  int overlaps = 0, clear = 0;
  for (int trial = 0; trial < 300; ++trial) {
    JointVector q(7);
    for (int i = 0; i < 7; ++i) {
      q[i] = rng.uniform(model.joints()[static_cast<std::size_t>(i)].lower,
                         model.joints()[static_cast<std::size_t>(i)].upper);
    }
    const CollisionReport report = world.check(Pose::Identity(), q);
    const auto found = check.first_overlap(link_poses(model, Pose::Identity(), q));
    const double nearest = report.min_distance;
    if (nearest < 0.0) {
      EXPECT_TRUE(found.has_value()) << "Bullet: " << nearest;
      ++overlaps;
    } else if (nearest > margin + 0.005) {
      EXPECT_FALSE(found.has_value())
          << "Bullet: " << nearest << " between " << found->first << " and " << found->second;
      ++clear;
    }
  }
  EXPECT_GT(overlaps, 20);
  EXPECT_GT(clear, 20);
}

// The hand sweeps across a 5 mm plate standing in its way, by turning the base yaw from -40 to
// +40 deg: both end poses are clear of it, the middle of the motion is not.
TEST(CollisionWorld, SweptMotionThroughAThinPlateIsCaught) {
  const RobotModel model = test::climber();
  world::TriangleMesh mesh = plate_at(0.0);
  world::MeshBuilder build(mesh);
  test::add_box(build, Vec3(0.45, -0.0025, 0.4), Vec3(1.5, 0.0025, 1.2), 2);
  CollisionWorld world(model, mesh);
  const JointVector start = q_from_degrees({-40, 0, 0, 45, 50, 0, 0});
  const JointVector dq = q_from_degrees({80, 0, 0, 0, 0, 0, 0});
  EXPECT_FALSE(world.check(Pose::Identity(), start).in_contact());
  EXPECT_FALSE(world.check(Pose::Identity(), start + dq).in_contact());
  const SweepReport sweep = world.check_motion(Pose::Identity(), start, dq);
  ASSERT_FALSE(sweep.collision_free());
  EXPECT_GT(*sweep.first_contact_v, 0.0);
  EXPECT_LT(*sweep.first_contact_v, 0.5);  // before the robot faces the plate at v = 0.5
  const Proximity& contact = sweep.at_first_contact.contacts.front();
  EXPECT_EQ(contact.link_b, Proximity::kScene);
  EXPECT_EQ(contact.part, 2);
  // Shallow: caught within a step of first touching.
  EXPECT_GT(contact.distance, -2.0 * world.options().sweep_step);
  EXPECT_LT(sweep.min_distance, 0.0);
  EXPECT_GT(sweep.samples, 2);
}

TEST(CollisionWorld, SweptMotionInTheOpenIsFree) {
  const RobotModel model = test::climber();
  CollisionWorld world(model, plate_at(0.0));
  const JointVector start = q_from_degrees({-40, 0, 0, 45, 50, 0, 0});
  const JointVector dq = q_from_degrees({80, 10, -20, 0, 10, 0, 30});
  const SweepReport sweep = world.check_motion(Pose::Identity(), start, dq);
  EXPECT_TRUE(sweep.collision_free());
  EXPECT_GT(sweep.samples, 2);
  // The minimum along the motion is no larger than at either end.
  const double at_start = world.check(Pose::Identity(), start).min_distance;
  const double at_end = world.check(Pose::Identity(), start + dq).min_distance;
  EXPECT_LE(sweep.min_distance, std::min(at_start, at_end) + 1e-9);
  ASSERT_TRUE(sweep.closest.has_value());
  // A motion of zero length is one sample.
  EXPECT_EQ(world.check_motion(Pose::Identity(), start, JointVector::Zero(7)).samples, 1);
}

TEST(CollisionWorld, ReachBoundsHowFarTheRobotMoves) {
  const RobotModel model = test::climber();
  const CollisionWorld world(model);
  const Eigen::VectorXd& reach = world.reach_per_joint();
  Rng rng(8);
  for (int trial = 0; trial < 50; ++trial) {
    JointVector q(7);
    JointVector dq(7);
    for (int i = 0; i < 7; ++i) {
      q[i] = rng.uniform(-1.5, 1.5);
      dq[i] = rng.uniform(-0.01, 0.01);
    }
    const auto before = link_poses(model, Pose::Identity(), q);
    const auto after = link_poses(model, Pose::Identity(), q + dq);
    double moved = 0.0;
    for (const Ellipsoid& e : model.ellipsoids()) {
      for (int k = 0; k < 50; ++k) {
        Vec3 u(rng.normal(), rng.normal(), rng.normal());
        const Vec3 p = e.centre + e.semi_axes.cwiseProduct(u.normalized());
        const auto l = static_cast<std::size_t>(e.link);
        moved = std::max(moved, (after[l] * p - before[l] * p).norm());
      }
    }
    EXPECT_LE(moved, reach.dot(dq.cwiseAbs()) * (1.0 + 1e-6));
  }
}

TEST(CollisionWorld, DefaultPoseInGirderBIsFree) {
  const RobotModel model = test::climber();
  const world::Scene scene = world::load_scene("scenes/girder_b.yaml");
  CollisionWorld world(model, scene.mesh);
  const CollisionReport report =
      world.check(Pose(Eigen::Translation3d(scene.bases.front().point)), model.default_q());
  EXPECT_FALSE(report.in_contact());
  // The base turret's ellipsoid is 0.025 m above the floor (less plate tilt and offset).
  ASSERT_NE(report.closest(), nullptr);
  EXPECT_EQ(report.closest()->link_a, 1);
  EXPECT_NEAR(report.min_distance, 0.025, 0.005);
}

TEST(CollisionWorld, OptionsAreChecked) {
  CollisionOptions options;
  options.contact_distance = 0.2;
  EXPECT_EQ(options.check(), "contact_distance must be >= 0 and below distance_range");
  EXPECT_THROW(CollisionWorld(test::climber(), options), std::invalid_argument);
}

}  // namespace
}  // namespace sfnn::robot

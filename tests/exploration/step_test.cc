// Algorithm 1's candidates, the visited database and every rejection reason, on maps built by
// hand around the climber standing at the world origin.

#include <gtest/gtest.h>

#include <map>

#include "core/random.h"
#include "exploration/step.h"
#include "hand_built.h"
#include "robot/ellipsoids.h"
#include "robot/kinematics.h"
#include "support/name_tables.h"
#include "support/test_support.h"

namespace sfnn::exploration {
namespace {

using hand_built::climber;
using hand_built::coarse;
using hand_built::deg;

const Eigen::AlignedBox3d kStepBounds(Vec3(-2, -2, -0.5), Vec3(2, 2, 2));

// Everything known free.
std::unique_ptr<mapping::OccupancyMap> free_map() {
  auto map = std::make_unique<mapping::OccupancyMap>(kStepBounds, coarse());
  map->mark_free(kStepBounds, [](const Vec3&) { return true; });
  return map;
}

// The pieces a Step refers to, kept alive together.
struct Harness {
  robot::RobotModel model = climber();
  std::unique_ptr<mapping::OccupancyMap> map = free_map();
  ExplorationParams params;
  std::vector<robot::JointVector> path;
  std::vector<perception::Plane> planes;
  VisitedSet visited;
  SafetyCheck safety{model, Pose::Identity(), params.safety, 0.05};
  TunnelObjective objective;
  InformationGain gain{sensor::Intrinsics::structure_sensor(), 16};
  Rng rng{1};

  explicit Harness(const robot::JointVector& q) : path{q} { visited.add("base", q); }
  Step step() {
    return Step(Knowledge{model, Pose::Identity(), "base", path, planes, std::nullopt, *map,
                          visited, params, safety, objective, gain, rng});
  }
};

TEST(Safety, VerdictNamesBothWays) {
  test::expect_two_way_names(verdicts(), Verdict::kSweptMotion,
                             [](Verdict v) { return to_string(v); });
}

TEST(Step, FourteenNeighboursInJointOrderPlusBeforeMinus) {
  Harness h(deg({0, 0, 0, 45, 50, 0, 0}));
  Step step = h.step();
  const std::vector<int> n = step.neighbours(0);
  ASSERT_EQ(n.size(), 14u);
  for (int j = 0; j < 7; ++j) {
    for (const int k : {0, 1}) {
      const Candidate& c = step.candidate(n[static_cast<std::size_t>(2 * j + k)]);
      EXPECT_EQ(c.joint, j);
      EXPECT_EQ(c.sign, k == 0 ? 1 : -1);
      const robot::JointVector expected =
          h.path[0] + robot::JointVector::Unit(7, j) * deg_to_rad(k == 0 ? 10.0 : -10.0);
      EXPECT_TRUE(c.q.isApprox(expected, 1e-12));
      EXPECT_EQ(c.verdict, Verdict::kSafe) << j << " " << to_string(c.verdict);
    }
  }
}

TEST(Step, CandidatesPastTheJointLimitsAreRejected) {
  // j2 at its +100 degree limit less 5: +10 passes the limit, -10 does not.
  Harness h(deg({0, 95, 0, 0, 0, 0, 0}));
  Step step = h.step();
  const std::vector<int> n = step.neighbours(0);
  EXPECT_EQ(step.candidate(n[2]).verdict, Verdict::kJointLimit);
  EXPECT_NE(step.candidate(n[3]).verdict, Verdict::kJointLimit);
  // Exactly at the limit is within it.
  Harness at(deg({0, 90, 0, 0, 0, 0, 0}));
  Step at_step = at.step();
  EXPECT_NE(at_step.candidate(at_step.neighbours(0)[2]).verdict, Verdict::kJointLimit);
}

TEST(Visited, PosesAreRoundedToWholeDegreesPerBase) {
  VisitedSet v;
  v.add("floor", deg({10.4, 0, 0, 0, 0, 0, 0}));
  EXPECT_TRUE(v.contains("floor", deg({9.6, 0, 0, 0, 0, 0, 0})));    // both round to 10
  EXPECT_FALSE(v.contains("floor", deg({10.6, 0, 0, 0, 0, 0, 0})));  // 11
  EXPECT_FALSE(v.contains("wall", deg({10.4, 0, 0, 0, 0, 0, 0})));   // another base
  EXPECT_EQ(VisitedSet::key_of(deg({-0.4, -0.6, 0, 0, 0, 0, 179.5})),
            (VisitedSet::Key{0, -1, 0, 0, 0, 0, 180}));
  EXPECT_EQ(v.size("floor"), 1u);
}

TEST(Step, AVisitedNeighbourIsRejected) {
  Harness h(deg({0, 0, 0, 45, 50, 0, 0}));
  h.visited.add("base", deg({0, 0, 0, 45, 50, 10.3, 0}));  // j6 +10, rounded
  Step step = h.step();
  const std::vector<int> n = step.neighbours(0);
  EXPECT_EQ(step.candidate(n[10]).verdict, Verdict::kVisited);
  EXPECT_EQ(step.candidate(n[11]).verdict, Verdict::kSafe);
}

// Where the hand ellipsoid is at a candidate pose, an occupied cell makes it an obstacle, an
// unknown cell unknown, and the same cell just outside it nothing.
TEST(Step, Eq13RejectsOccupiedAndUnknownCellsInsideAnEllipsoid) {
  const robot::JointVector q = deg({0, 0, 0, 45, 50, 0, 0});
  const robot::JointVector target = q + robot::JointVector::Unit(7, 0) * deg_to_rad(10.0);
  const robot::RobotModel model = climber();
  const Pose X_WH = robot::link_poses(model, Pose::Identity(), target)[7];
  const Vec3 hand = X_WH * model.ellipsoids()[7].centre;
  // The cells whose centres lie within 0.05 m of the hand ellipsoid's centre.
  const auto near_hand = [&hand](const Vec3& p) { return (p - hand).norm() < 0.05; };
  const Eigen::AlignedBox3d around(hand - Vec3::Constant(0.06), hand + Vec3::Constant(0.06));
  for (const mapping::CellState state :
       {mapping::CellState::kOccupied, mapping::CellState::kUnknown}) {
    Harness h(q);
    if (state == mapping::CellState::kOccupied) {
      h.map->mark_occupied(around, near_hand);
    } else {
      h.map = std::make_unique<mapping::OccupancyMap>(kStepBounds, coarse());
      h.map->mark_free(kStepBounds, [&](const Vec3& p) { return !near_hand(p); });
    }
    Step step = h.step();
    const std::vector<int> n = step.neighbours(0);
    EXPECT_EQ(step.candidate(n[0]).verdict,
              state == mapping::CellState::kOccupied ? Verdict::kObstacle : Verdict::kUnknown);
  }
  // An occupied cell 0.3 m above the hand's ellipsoid (semi-axes at most 0.16 + the margin).
  Harness clear(q);
  clear.map->mark_occupied(Eigen::AlignedBox3d(hand + Vec3(0, 0, 0.29), hand + Vec3(0, 0, 0.31)),
                           [](const Vec3&) { return true; });
  Step step = clear.step();
  EXPECT_EQ(step.candidate(step.neighbours(0)[0]).verdict, Verdict::kSafe);
}

// With unknown_cells: observed_region, an unknown cell counts only inside some scan's view: the
// hand's unknown cells block once a camera has looked at them, not before.
TEST(Step, UnknownCellsOutsideEveryViewDoNotBlockUnderTheObservedRegionReading) {
  const robot::JointVector q = deg({0, 0, 0, 45, 50, 0, 0});
  const robot::JointVector target = q + robot::JointVector::Unit(7, 0) * deg_to_rad(10.0);
  const robot::RobotModel model = climber();
  const Vec3 hand =
      robot::link_poses(model, Pose::Identity(), target)[7] * model.ellipsoids()[7].centre;
  const auto near_hand = [&hand](const Vec3& p) { return (p - hand).norm() < 0.05; };
  const auto verdict = [&](UnknownCells reading, const std::optional<Pose>& view) {
    Harness h(q);
    h.params.safety.unknown_cells = reading;
    SafetyCheck safety(h.model, Pose::Identity(), h.params.safety, 0.05);
    if (view) safety.add_view(*view, sensor::Intrinsics::structure_sensor());
    h.map = std::make_unique<mapping::OccupancyMap>(kStepBounds, coarse());
    h.map->mark_free(kStepBounds, [&](const Vec3& p) { return !near_hand(p); });
    Step step(Knowledge{h.model, Pose::Identity(), "base", h.path, h.planes, std::nullopt, *h.map,
                        h.visited, h.params, safety, h.objective, h.gain, h.rng});
    return step.candidate(step.neighbours(0)[0]).verdict;
  };
  // A camera 1 m from the hand looking at it, and one looking away.
  const auto camera_at = [&](const Vec3& eye, const Vec3& towards) {
    const Vec3 z = (towards - eye).normalized();
    const Vec3 x = z.cross(Vec3::UnitZ()).normalized();
    Pose X_WC = Pose::Identity();
    X_WC.linear() << x, z.cross(x), z;
    X_WC.translation() = eye;
    return X_WC;
  };
  const Vec3 eye = hand + Vec3(-1, 0, 0);
  EXPECT_EQ(verdict(UnknownCells::kAll, std::nullopt), Verdict::kUnknown);
  EXPECT_EQ(verdict(UnknownCells::kObservedRegion, std::nullopt), Verdict::kSafe);
  EXPECT_EQ(verdict(UnknownCells::kObservedRegion, camera_at(eye, hand)), Verdict::kUnknown);
  EXPECT_EQ(verdict(UnknownCells::kObservedRegion, camera_at(eye, eye - Vec3(1, 0, 0))),
            Verdict::kSafe);
}

TEST(Step, AnOccupiedCellOutweighsAnUnknownOne) {
  const robot::JointVector q = deg({0, 0, 0, 45, 50, 0, 0});
  const robot::RobotModel model = climber();
  const auto X_WL = robot::link_poses(model, Pose::Identity(),
                                      q + robot::JointVector::Unit(7, 0) * deg_to_rad(10.0));
  const Vec3 hand = X_WL[7] * model.ellipsoids()[7].centre;
  const Vec3 shank = X_WL[2] * model.ellipsoids()[2].centre;
  Harness h(q);
  h.map = std::make_unique<mapping::OccupancyMap>(kStepBounds, coarse());
  h.map->mark_free(kStepBounds, [&](const Vec3& p) { return (p - shank).norm() > 0.05; });
  h.map->mark_occupied(
      Eigen::AlignedBox3d(hand - Vec3::Constant(0.06), hand + Vec3::Constant(0.06)),
      [&](const Vec3& p) { return (p - hand).norm() < 0.05; });
  Step step = h.step();
  EXPECT_EQ(step.candidate(step.neighbours(0)[0]).verdict, Verdict::kObstacle);
}

TEST(Step, TheRobotsOwnLinksRejectAFoldedPose) {
  // Folded: knees and middle fully bent bring the hand down onto the base.
  const robot::RobotModel model = climber();
  const robot::SelfCollisionCheck self(model, 0.01);
  Rng rng(2);
  robot::JointVector folded;
  for (int draw = 0; draw < 1000 && folded.size() == 0; ++draw) {
    robot::JointVector q(7);
    for (int j = 0; j < 7; ++j)
      q[j] = rng.uniform(model.lower_limits()[j], model.upper_limits()[j]);
    // Its -10 degree neighbour on j1 collides as well: yaw does not unfold the robot.
    if (self.first_overlap(robot::link_poses(model, Pose::Identity(), q))) folded = q;
  }
  ASSERT_EQ(folded.size(), 7);
  Harness h(folded - robot::JointVector::Unit(7, 0) * deg_to_rad(10.0));
  Step step = h.step();
  const Candidate& c = step.candidate(step.neighbours(0)[0]);  // j1 +10: back to `folded`
  EXPECT_EQ(c.verdict, Verdict::kSelfCollision);
}

// The sampler's and the swept check's pose_safe (the map's links tip first, then the links against
// each other, stopping at the first block) says safe exactly where the whole verdict does, on a
// map of free space, walls and unknown space, over draws of every verdict.
TEST(Safety, PoseSafeIsTheWholeVerdictSafe) {
  const robot::RobotModel model = climber();
  mapping::OccupancyMap map(kStepBounds, coarse());
  // Known free within 1.1 m of the base but for a post, a slab of steel at x = 0.6 m, unknown
  // beyond.
  map.mark_free(kStepBounds, [](const Vec3& p) { return p.norm() < 1.1; });
  map.mark_occupied(Eigen::AlignedBox3d(Vec3(0.6, -0.4, 0.0), Vec3(0.65, 0.4, 0.8)),
                    [](const Vec3&) { return true; });
  map.mark_occupied(Eigen::AlignedBox3d(Vec3(-0.45, 0.3, 0.2), Vec3(-0.35, 0.4, 0.6)),
                    [](const Vec3&) { return true; });
  // Both readings of eq. 13's unknown cells; under the observed region's, one view from above the
  // base looking along -y, so that some unknown cells block and others do not.
  for (const UnknownCells reading : {UnknownCells::kAll, UnknownCells::kObservedRegion}) {
    SafetyParams params;
    params.unknown_cells = reading;
    SafetyCheck safety(model, Pose::Identity(), params, map.resolution());
    Pose X_WC = Pose::Identity();
    X_WC.linear() << -1, 0, 0, 0, 0, -1, 0, -1, 0;  // optical axis along -y, image down -z
    X_WC.translation() = Vec3(0, 0, 0.6);
    safety.add_view(X_WC, sensor::Intrinsics::structure_sensor());
    Rng rng(4);
    std::map<Verdict, int> verdicts;
    for (int draw = 0; draw < 3000; ++draw) {
      robot::JointVector q(7);
      for (int j = 0; j < 7; ++j) {
        q[j] = rng.uniform(model.lower_limits()[j], model.upper_limits()[j]);
      }
      const Verdict whole = safety.pose(map, q);
      ++verdicts[whole];
      ASSERT_EQ(safety.pose_safe(map, q), whole == Verdict::kSafe)
          << "draw " << draw << ": " << to_string(whole);
    }
    for (const Verdict v :
         {Verdict::kSafe, Verdict::kSelfCollision, Verdict::kObstacle, Verdict::kUnknown}) {
      EXPECT_GT(verdicts[v], 30) << to_string(v) << " " << static_cast<int>(reading);
    }
  }
}

// The hand sweeps past a post by a 60 degree turn of j1 (a candidate of delta_q = 60): the post
// stands where the hand passes at 30 degrees, clear of both end poses.
TEST(Step, TheSweptCheckCatchesAnObstacleBothEndPosesMiss) {
  const robot::JointVector q = deg({-30, 0, 0, 45, 50, 0, 0});
  const robot::RobotModel model = climber();
  const Vec3 hand_mid =
      robot::link_poses(model, Pose::Identity(), deg({0, 0, 0, 45, 50, 0, 0}))[7] *
      model.ellipsoids()[7].centre;
  Harness h(q);
  h.params.delta_q_deg = 60;
  h.map->mark_occupied(
      Eigen::AlignedBox3d(hand_mid - Vec3(0.02, 0.02, 0.02), hand_mid + Vec3(0.02, 0.02, 0.02)),
      [](const Vec3&) { return true; });
  Step step = h.step();
  const std::vector<int> n = step.neighbours(0);
  const int turn = n[0];  // j1 +60: from -30 to +30
  ASSERT_EQ(step.candidate(turn).verdict, Verdict::kSafe);
  EXPECT_FALSE(step.motion_safe(turn));
  EXPECT_EQ(step.candidate(turn).verdict, Verdict::kSweptMotion);
  EXPECT_TRUE(step.candidate(turn).motion_checked);
  // The motion the other way is clear.
  EXPECT_TRUE(step.motion_safe(n[1]));
  // The motion is checked at poses no more than half a cell apart at any robot point.
  const double travel = robot::reach_per_joint(model)[0] * deg_to_rad(60.0);
  EXPECT_EQ(h.safety.motion_samples(q, step.candidate(turn).q),
            static_cast<int>(std::ceil(travel / 0.025)));
}

TEST(Step, NnGainCountsUnknownCellsToTheFirstOccupiedOne) {
  // A one-ray camera (1 x 1 pixels) along +x from the middle of a row of 0.1 m cells: cells 0-4
  // free, 5-11 unknown, 12 occupied, then unknown again.
  mapping::MapParams params;
  params.resolution = 0.1;
  params.margin = 0.0;
  mapping::OccupancyMap map(Eigen::AlignedBox3d(Vec3(0, 0, 0), Vec3(2, 0.1, 0.1)), params);
  map.mark_free(Eigen::AlignedBox3d(Vec3(0, 0, 0), Vec3(0.49, 0.1, 0.1)),
                [](const Vec3&) { return true; });
  map.mark_occupied(Eigen::AlignedBox3d(Vec3(1.21, 0, 0), Vec3(1.29, 0.1, 0.1)),
                    [](const Vec3&) { return true; });
  const sensor::Intrinsics one = sensor::Intrinsics::from_horizontal_fov(1, 1, 0.01, 0.4, 3.0);
  const InformationGain gain(one, 1);
  ASSERT_EQ(gain.rays(), 1u);
  const Pose X_WC = look_at(Vec3(0.05, 0.05, 0.05), Vec3(1, 0.05, 0.05));
  EXPECT_EQ(gain.gain(map, X_WC), 7.0);
  // Looking back along -x: cell 0 is free, then the grid ends.
  EXPECT_EQ(gain.gain(map, look_at(Vec3(0.45, 0.05, 0.05), Vec3(-1, 0.05, 0.05))), 0.0);
  // A scan into wholly unknown space crosses max_range / cell cells per ray.
  EXPECT_DOUBLE_EQ(gain.full_gain(0.1), 30.0);
}

// A gain counted a piece of rays at a time starts at the bound, never rises, never falls below
// the gain, and is the gain, the same as counted whole, once its last piece is counted.
TEST(Step, AGainCountedInPiecesFallsFromItsBoundToTheGain) {
  Harness h(deg({0, 0, 0, 45, 50, 0, 0}));
  // Known free near the robot; farther out, cells unknown, free or occupied at random.
  h.map = std::make_unique<mapping::OccupancyMap>(kStepBounds, coarse());
  Rng cells(5);
  const mapping::CellIndex dims = h.map->dims();
  for (int x = 0; x < dims.x(); ++x) {
    for (int y = 0; y < dims.y(); ++y) {
      for (int z = 0; z < dims.z(); ++z) {
        const Vec3 c = h.map->centre_of(mapping::CellIndex(x, y, z));
        const double u = cells.uniform(0, 1);
        const auto all = [](const Vec3&) { return true; };
        if (c.norm() < 1.0 || u < 0.4) h.map->mark_free(Eigen::AlignedBox3d(c, c), all);
        if (c.norm() >= 1.0 && u > 0.93) h.map->mark_occupied(Eigen::AlignedBox3d(c, c), all);
      }
    }
  }
  const std::size_t pieces =
      (h.gain.rays() + InformationGain::kPieceRays - 1) / InformationGain::kPieceRays;
  ASSERT_GT(pieces, 3u);
  int fell_short = 0;
  for (const double yaw : {0.0, 60.0, 150.0, -100.0}) {
    Step step = h.step();
    const int i = step.consider(deg({yaw, 0, 0, 45, 50, 0, 0}), 0);
    const Pose X_WC = robot::camera_pose(h.model, Pose::Identity(), step.candidate(i).q);
    const double whole = h.gain.gain(*h.map, X_WC);
    const double bound = step.gain_bound(i);
    EXPECT_EQ(bound, h.gain.upper_bound(*h.map, X_WC));
    double last = bound;
    std::size_t calls = 0;
    ScoreSoFar s{0.0, false};
    while (!s.exact) {
      s = step.refine_gain(i);
      ++calls;
      ASSERT_LE(s.value, last) << yaw;
      ASSERT_GE(s.value, whole) << yaw;
      last = s.value;
      ASSERT_LE(calls, pieces);
    }
    EXPECT_EQ(calls, pieces) << yaw;
    EXPECT_EQ(s.value, whole) << yaw;
    EXPECT_EQ(step.candidate(i).gain, whole) << yaw;
    EXPECT_EQ(step.gain(i), whole) << yaw;
    fell_short += whole < 0.8 * bound;
    // Begun in pieces and finished whole: the same gain.
    Step again = h.step();
    const int j = again.consider(step.candidate(i).q, 0);
    again.refine_gain(j);
    EXPECT_TRUE(std::isnan(again.candidate(j).gain));
    EXPECT_EQ(again.gain(j), whole) << yaw;
  }
  EXPECT_GE(fell_short, 2);  // the occupied cells stop rays, so the bound is not the gain
}

}  // namespace
}  // namespace sfnn::exploration

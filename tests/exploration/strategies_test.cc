// The strategies on hand-built maps: SFNN and NN take the best safe neighbour, RAND draws, NNB
// backtracks out of a dead end; and every registered strategy keeps the interface's contract.

#include <gtest/gtest.h>

#include <array>
#include <functional>
#include <map>
#include <set>

#include "core/error.h"
#include "exploration/strategy.h"
#include "hand_built.h"
#include "planes_fixture.h"
#include "robot/kinematics.h"
#include "support/test_support.h"

namespace sfnn::exploration {
namespace {

using hand_built::climber;
using hand_built::coarse;
using hand_built::deg;

const Eigen::AlignedBox3d kStrategyBounds(Vec3(-2, -2, -0.5), Vec3(3, 2, 2));

robot::JointVector yawed(double degrees) { return deg({degrees, 0, 0, 45, 50, 0, 0}); }

// A narrow camera for the gain (8 x 6 rays over 5 degrees), so that only a view pointing at a
// region sees it.
sensor::Intrinsics narrow() {
  return sensor::Intrinsics::from_horizontal_fov(8, 6, deg_to_rad(5), 0.4, 3.5);
}

// A ball of unknown cells `distance` ahead of the camera at pose q.
std::function<bool(const Vec3&)> unknown_ball_ahead_of(const robot::JointVector& q, double distance,
                                                       double radius) {
  const robot::RobotModel model = climber();
  const Pose X_WC = robot::camera_pose(model, Pose::Identity(), q);
  const Vec3 centre = X_WC.translation() + distance * X_WC.linear().col(2);
  return [centre, radius](const Vec3& p) { return (p - centre).norm() < radius; };
}

struct World {
  robot::RobotModel model = climber();
  mapping::OccupancyMap map{kStrategyBounds, coarse()};
  ExplorationParams params;
  std::vector<robot::JointVector> path;
  std::vector<perception::Plane> planes;
  VisitedSet visited;
  SafetyCheck safety{model, Pose::Identity(), params.safety, 0.05};
  TunnelObjective objective;
  InformationGain gain{narrow(), 1};
  Rng rng;

  // Everything free but where `unknown` says.
  explicit World(const std::function<bool(const Vec3&)>& unknown = {}, std::uint64_t seed = 1)
      : rng(seed) {
    map.mark_free(kStrategyBounds, [&](const Vec3& p) { return !(unknown && unknown(p)); });
  }
  void walk(const std::vector<robot::JointVector>& poses) {
    path = poses;
    for (const auto& q : poses) visited.add("base", q);
  }
  Step step() {
    return Step(Knowledge{model, Pose::Identity(), "base", path, planes, std::nullopt, map, visited,
                          params, safety, objective, gain, rng});
  }
};

using fixture::plane;

TEST(Strategies, SfnnTakesTheSafeNeighbourWithTheHighestObjective) {
  World w;
  w.walk({yawed(0)});
  // A floor and a side wall: g_t is highest for the neighbour that looks along them most.
  w.planes = {plane(Vec3(2, 0, 0), Vec3::UnitZ(), 2.0),
              plane(Vec3(2, 0.9, 0.7), -Vec3::UnitY(), 2.0)};
  Step step = w.step();
  const auto d = make_strategy("sfnn", w.params)->choose(step);
  ASSERT_TRUE(d.has_value());
  double best = 0.0;
  int best_index = -1;
  for (std::size_t i = 0; i < step.candidates().size(); ++i) {
    const Candidate& c = step.candidates()[i];
    if (c.verdict != Verdict::kSafe) continue;
    const double s = w.objective.score(
        robot::camera_ray(robot::camera_pose(w.model, Pose::Identity(), c.q)), {w.planes, {}});
    if (s > best) {
      best = s;
      best_index = static_cast<int>(i);
    }
  }
  EXPECT_EQ(d->candidate, best_index);
  EXPECT_DOUBLE_EQ(d->score, best);
  // Algorithm 1 takes nothing when no candidate scores above 0: no planes, no choice.
  World blind;
  blind.walk({yawed(0)});
  Step blind_step = blind.step();
  EXPECT_FALSE(make_strategy("sfnn", blind.params)->choose(blind_step).has_value());
}

// Under ties: view_change, candidates within the tolerance of the best tie, and the one that
// moves and turns the camera most wins; with a tolerance of 0 only exact ties do.
TEST(Strategies, ATieGoesToTheBiggestChangeOfViewUnderTheViewChangeReading) {
  World w;
  w.walk({yawed(0)});
  w.planes = {plane(Vec3(2, 0, 0), Vec3::UnitZ(), 2.0),
              plane(Vec3(2, 0.9, 0.7), -Vec3::UnitY(), 2.0)};
  Step first = w.step();
  const auto strict = make_strategy("sfnn", w.params)->choose(first);
  ASSERT_TRUE(strict.has_value());
  w.params.ties.rule = TieRule::kViewChange;
  w.params.ties.tolerance = 1.0;  // every positive score ties with the best
  Step wide = w.step();
  const auto d = make_strategy("sfnn", w.params)->choose(wide);
  ASSERT_TRUE(d.has_value());
  double most = -1.0;
  int most_index = -1;
  for (std::size_t i = 0; i < wide.candidates().size(); ++i) {
    const Candidate& c = wide.candidates()[i];
    if (c.verdict != Verdict::kSafe && c.verdict != Verdict::kChosen) continue;
    if (!(wide.objective(static_cast<int>(i)) > 0.0)) continue;
    if (wide.view_change(static_cast<int>(i)) > most) {
      most = wide.view_change(static_cast<int>(i));
      most_index = static_cast<int>(i);
    }
  }
  EXPECT_EQ(d->candidate, most_index);
  EXPECT_GT(wide.view_change(d->candidate), wide.view_change(strict->candidate));
  w.params.ties.tolerance = 0.0;
  Step exact = w.step();
  EXPECT_EQ(make_strategy("sfnn", w.params)->choose(exact)->candidate, strict->candidate);
}

TEST(Strategies, NnTakesTheNeighbourThatSeesTheMostUnknownCells) {
  // The unknown ball lies ahead of the j1 -10 neighbour only.
  World w(unknown_ball_ahead_of(yawed(-10), 1.5, 0.2));
  w.walk({yawed(0)});
  Step step = w.step();
  const auto d = make_strategy("nn", w.params)->choose(step);
  ASSERT_TRUE(d.has_value());
  EXPECT_EQ(step.candidate(d->candidate).joint, 0);
  EXPECT_EQ(step.candidate(d->candidate).sign, -1);
  EXPECT_GT(d->score, 0.0);
}

TEST(Strategies, RandDrawsUniformlyAmongTheSafeNeighbours) {
  std::map<int, int> counts;
  World w;
  w.walk({yawed(0)});
  for (std::uint64_t seed = 1; seed <= 1400; ++seed) {
    w.rng = Rng(seed);
    Step step = w.step();
    const auto d = make_strategy("rand", w.params)->choose(step);
    ASSERT_TRUE(d.has_value());
    ++counts[d->candidate];
  }
  // 14 safe neighbours, 100 draws each expected: all within a generous 5 sigma.
  EXPECT_EQ(counts.size(), 14u);
  for (const auto& [candidate, n] : counts) {
    EXPECT_NEAR(n, 100, 50) << candidate;
  }
}

// The robot walked j1 0 -> +10 -> +20 degrees. Nothing unknown is in view from any neighbour
// of +20 or +10; from 0, its unvisited -10 neighbour looks at an unknown ball. NNB backtracks
// to the start and goes there; NN has nothing to go to.
TEST(Strategies, NnbBacktracksOutOfADeadEnd) {
  World w(unknown_ball_ahead_of(yawed(-10), 1.5, 0.2));
  w.walk({yawed(0), yawed(10), yawed(20)});
  Step step = w.step();
  const auto d = make_strategy("nnb", w.params)->choose(step);
  ASSERT_TRUE(d.has_value());
  EXPECT_EQ(d->backtrack_to, 0);
  const Candidate& c = step.candidate(d->candidate);
  EXPECT_EQ(c.around, 0);
  EXPECT_TRUE(c.q.isApprox(yawed(-10), 1e-12));
  EXPECT_GE(d->score, step.min_useful_gain());
  World again(unknown_ball_ahead_of(yawed(-10), 1.5, 0.2));
  again.walk({yawed(0), yawed(10), yawed(20)});
  Step nn_step = again.step();
  EXPECT_FALSE(make_strategy("nn", again.params)->choose(nn_step).has_value());
}

// The sampled NBV's choice: a candidate is scored only while its bound could still make it the
// best, and a score refined in pieces only while what it knows so far could. Over many steps,
// with tied scores, bounds equal to their scores and blocked motions, the decision is the one
// that scores every candidate, from fewer scores, and fewer whole ones when refined.
TEST(Strategies, ABoundedChoiceIsTheChoiceFromEveryScoreFromFewerOfThem) {
  int scored_all = 0, scored_bounded = 0, chose_past_a_blocked_motion = 0;
  int refined_whole = 0, refined_pieces = 0;
  for (std::uint64_t seed = 1; seed <= 40; ++seed) {
    // Known free but for posts of steel around the pose scanned from, clear of it.
    World w({}, seed);
    Rng draws(seed);
    for (int post = 0; post < 12; ++post) {
      const Vec3 at(draws.uniform(-1, 1), draws.uniform(-1, 1), draws.uniform(0, 1.2));
      const Eigen::AlignedBox3d box(at - Vec3(0.05, 0.05, 0.3), at + Vec3(0.05, 0.05, 0.3));
      const auto all = [](const Vec3&) { return true; };
      w.map.mark_occupied(box, all);
      if (w.safety.pose(w.map, yawed(0)) != Verdict::kSafe) w.map.mark_free(box, all);
    }
    w.walk({yawed(0)});
    std::vector<robot::JointVector> poses;
    for (int k = 0; k < 30; ++k) {
      // Within 60 degrees a joint of the pose scanned from.
      robot::JointVector q = yawed(0);
      for (int j = 0; j < 7; ++j) q[j] += deg_to_rad(draws.uniform(-60, 60));
      poses.push_back(q);
    }
    std::vector<double> scores, extra;
    for (int k = 0; k < 30; ++k) {
      scores.push_back(static_cast<double>(draws.uniform_index(5)));  // many ties, some 0
      extra.push_back(std::array<double, 4>{0, 0, 1, 3}[draws.uniform_index(4)]);
    }
    enum Mode { kEvery, kBounded, kRefined };
    std::vector<std::optional<Decision>> decisions;
    std::vector<int> counts;
    for (const Mode mode : {kEvery, kBounded, kRefined}) {
      Step step = w.step();
      std::vector<int> drawn;
      for (const auto& q : poses) drawn.push_back(step.consider(q, 0));
      int count = 0;
      const auto score = [&](int i) {
        ++count;
        return scores[static_cast<std::size_t>(i)];
      };
      const auto bound = [&](int i) {
        return scores[static_cast<std::size_t>(i)] + extra[static_cast<std::size_t>(i)];
      };
      // In 4 pieces, the bound falling evenly to the score.
      constexpr int kPieces = 4;
      std::vector<int> done(poses.size(), 0);
      const auto refine = [&](int i) {
        const std::size_t k = static_cast<std::size_t>(i);
        EXPECT_LT(done[k], kPieces) << "refined past its score";
        const int left = kPieces - ++done[k];
        ++refined_pieces;
        if (left == 0) ++count;
        return ScoreSoFar{scores[k] + extra[k] * left / kPieces, left == 0};
      };
      int first_best = -1;  // the highest score, before any motion is checked
      for (const int i : step.safe(drawn)) {
        if (first_best < 0 ||
            scores[static_cast<std::size_t>(i)] > scores[static_cast<std::size_t>(first_best)]) {
          first_best = i;
        }
      }
      decisions.push_back(mode == kEvery     ? best_reachable(step, drawn, score, 0.0)
                          : mode == kBounded ? best_reachable(step, drawn, score, bound, 0.0)
                                             : best_reachable(step, drawn, refine, bound, 0.0));
      counts.push_back(count);
      if (mode == kEvery && decisions.back()) {
        chose_past_a_blocked_motion += decisions.back()->candidate != first_best;
      }
    }
    for (const int mode : {kBounded, kRefined}) {
      ASSERT_EQ(decisions[0].has_value(), decisions[mode].has_value()) << seed;
      if (decisions[0]) {
        EXPECT_EQ(decisions[mode]->candidate, decisions[0]->candidate) << seed << ' ' << mode;
        EXPECT_EQ(decisions[mode]->score, decisions[0]->score) << seed << ' ' << mode;
      }
    }
    scored_all += counts[kEvery];
    scored_bounded += counts[kBounded];
    refined_whole += counts[kRefined];
  }
  EXPECT_GT(chose_past_a_blocked_motion, 3);
  EXPECT_LT(scored_bounded, scored_all / 2);
  EXPECT_LT(refined_whole, scored_bounded);
  EXPECT_LT(refined_pieces, 4 * scored_bounded);
  // No bound above the floor: nothing to choose, and nothing scored.
  World w;
  w.walk({yawed(0)});
  Step step = w.step();
  const std::vector<int> drawn{step.consider(yawed(20), 0), step.consider(yawed(-20), 0)};
  int count = 0;
  EXPECT_FALSE(best_reachable(
                   step, drawn, [&](int) { return ++count; }, [](int) { return 0.0; }, 0.0)
                   .has_value());
  EXPECT_EQ(count, 0);
}

// Every registered strategy: it builds by its name, and what it returns is a candidate that is
// within the limits, unvisited, safe at its end and along its motion, and chosen the same way
// for the same seed.
TEST(Strategies, EveryRegisteredStrategyKeepsTheContract) {
  ASSERT_GE(strategies().size(), 5u);
  for (const StrategyInfo& info : strategies()) {
    std::vector<int> picks;
    for (int run = 0; run < 2; ++run) {
      // Unknown: a ball ahead of the -10 neighbour, and everything 2.5 m out along +x, which
      // many of sampled_nbv's poses look at.
      const auto ball = unknown_ball_ahead_of(yawed(-10), 1.5, 0.2);
      World w([&ball](const Vec3& p) { return ball(p) || p.x() > 2.5; }, 7);
      w.walk({yawed(10), yawed(0)});
      w.planes = {plane(Vec3(2, 0, 0), Vec3::UnitZ(), 2.0)};
      const auto strategy = info.make(w.params);
      EXPECT_EQ(strategy->name(), info.name);
      Step step = w.step();
      const auto d = strategy->choose(step);
      ASSERT_TRUE(d.has_value()) << info.name;
      const Candidate& c = step.candidate(d->candidate);
      EXPECT_EQ(c.verdict, Verdict::kSafe) << info.name;
      EXPECT_TRUE(c.motion_checked) << info.name;
      EXPECT_TRUE(w.model.within_limits(c.q)) << info.name;
      EXPECT_FALSE(w.visited.contains("base", c.q)) << info.name;
      EXPECT_EQ(w.safety.pose(w.map, c.q), Verdict::kSafe) << info.name;
      const robot::JointVector& from = w.path[static_cast<std::size_t>(c.around)];
      EXPECT_EQ(w.safety.motion(w.map, from, c.q), Verdict::kSafe) << info.name;
      picks.push_back(d->candidate);
    }
    EXPECT_EQ(picks[0], picks[1]) << info.name;
  }
  EXPECT_THROW(make_strategy("greedy", {}), Error);
}

}  // namespace
}  // namespace sfnn::exploration

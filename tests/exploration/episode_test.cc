// The episode a caller steps (exploration/episode.h), in the simulator's world: it refuses a
// target the robot may not go to with the check that refused it, moves to one it may, starts over
// on reset, and driven by a strategy gives run_trial's record.

#include "exploration/episode.h"

#include <gtest/gtest.h>

#include <cmath>
#include <exception>
#include <string>

#include "robot/collision/collision_world.h"
#include "sensor/ray_caster.h"
#include "simulation/scenario.h"
#include "simulation/simulated_world.h"
#include "simulation/start_protocol.h"
#include "support/test_support.h"

namespace sfnn::exploration {
namespace {

// What `f` throws (a programming error of the caller's: std::logic_error and kin), "" if nothing.
template <typename F>
std::string what_of(F&& f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

struct Simulation {
  experiment::LoadedScenario loaded;
  sensor::RayCaster caster;
  robot::CollisionWorld audit;
  robot::JointVector start;
  TrialSetup setup;
  experiment::SimulatedWorld world;

  explicit Simulation(const std::string& name, const std::string& strategy = "sfnn", int c_max = 20)
      : loaded(load(name, c_max)),
        caster(loaded.scene.mesh),
        audit(loaded.model, loaded.scene.mesh, loaded.scene.truth),
        start(experiment::start_pose(loaded, 0).q),
        setup(experiment::trial_setup(loaded, strategy, 0, start, 1, 1)),
        world(loaded, caster, audit, start, strategy, 0, 1, 1) {}

  static experiment::LoadedScenario load(const std::string& name, int c_max) {
    experiment::Scenario s =
        experiment::load_scenario(test::source_path("configs/scenarios/" + name + ".yaml"));
    s.c_max = c_max;
    return experiment::load_all(s);
  }
};

TEST(Episode, ATargetIsRefusedWithTheCheckThatRefusedItAndTheRobotStays) {
  Simulation sim("girder_b");
  Episode episode(sim.setup, sim.world);
  episode.reset();
  ASSERT_FALSE(episode.done());
  const robot::JointVector here = episode.q();
  const std::size_t scans = 1;
  // Beyond a joint's limit, where the robot already is, and a turn of the whole arm into space
  // no scan has seen.
  robot::JointVector beyond = here;
  beyond[1] = sim.loaded.model.upper_limits()[1] + 0.1;
  EXPECT_EQ(episode.step_to(beyond), Verdict::kJointLimit);
  EXPECT_EQ(episode.step_to(here), Verdict::kVisited);
  robot::JointVector turned = here;
  turned[0] += deg_to_rad(170.0);
  if (!sim.loaded.model.within_limits(turned)) turned[0] -= deg_to_rad(340.0);
  const Verdict verdict = episode.step_to(turned);
  EXPECT_TRUE(verdict == Verdict::kUnknown || verdict == Verdict::kObstacle ||
              verdict == Verdict::kSweptMotion || verdict == Verdict::kSelfCollision)
      << to_string(verdict);
  EXPECT_EQ(episode.scans(), static_cast<int>(scans));
  EXPECT_TRUE(episode.q().isApprox(here));
  EXPECT_EQ(episode.path().size(), 1u);
  EXPECT_EQ(sim.world.moves().size(), 0u);  // the world was never asked to move
}

TEST(Episode, ASafeCandidateIsTakenAndScannedFrom) {
  Simulation sim("girder_b");
  Episode episode(sim.setup, sim.world);
  episode.reset();
  const std::vector<Candidate> candidates = episode.candidates();
  ASSERT_EQ(candidates.size(), 14u);  // Algorithm 1: 7 joints, +- delta_q
  int safe = -1;
  for (std::size_t i = 0; i < candidates.size(); ++i) {
    const Candidate& c = candidates[i];
    if (c.verdict != Verdict::kSafe) {
      EXPECT_TRUE(std::isnan(c.objective)) << i;  // scored only when safe
      continue;
    }
    EXPECT_TRUE(std::isfinite(c.objective)) << i;
    EXPECT_GE(c.gain, 0.0) << i;
    if (safe < 0) safe = static_cast<int>(i);
  }
  ASSERT_GE(safe, 0);
  // Looking changed nothing: the same list again, still one scan.
  const std::vector<Candidate> again = episode.candidates();
  ASSERT_EQ(again.size(), candidates.size());
  for (std::size_t i = 0; i < again.size(); ++i) {
    EXPECT_EQ(again[i].verdict, candidates[i].verdict);
    EXPECT_TRUE(again[i].q.isApprox(candidates[i].q));
  }
  EXPECT_EQ(episode.scans(), 1);
  const robot::JointVector target = candidates[static_cast<std::size_t>(safe)].q;
  const Verdict taken = episode.step_to(target);
  if (taken == Verdict::kSweptMotion) GTEST_SKIP() << "the first safe neighbour's motion is not";
  ASSERT_EQ(taken, Verdict::kChosen);
  EXPECT_EQ(episode.scans(), 2);
  EXPECT_TRUE(episode.q().isApprox(target));
  EXPECT_TRUE(episode.observation().q.isApprox(target));
  EXPECT_EQ(episode.observation().scan, 1);
  EXPECT_EQ(episode.path().size(), 2u);
  EXPECT_EQ(sim.world.moves().size(), 1u);
  EXPECT_EQ(episode.image().depth.size(), sim.loaded.intrinsics.pixel_count());
  EXPECT_EQ(episode.observation().planes, episode.frame().planes.size());
  // The pose is in the visited database now (unless its scan ended the episode).
  if (episode.done()) {
    EXPECT_NE(what_of([&] { episode.step_to(target); }).find("the episode has ended"),
              std::string::npos);
  } else {
    EXPECT_EQ(episode.step_to(target), Verdict::kVisited);
  }
}

TEST(Episode, AResetStartsOverFromTheSameKnowledge) {
  Simulation sim("tunnel_a", "rand");
  Episode episode(sim.setup, sim.world);
  episode.reset();
  const StepRecord first = episode.observation();
  const std::vector<float> first_depth = episode.image().depth;
  const std::array<std::size_t, 3> counts = episode.map().counts();
  const std::size_t planes = episode.planes().size();
  for (int k = 0; k < 3 && !episode.done(); ++k) {
    Step step = episode.begin_step();
    const auto strategy = make_strategy("rand", sim.setup.exploration);
    const std::optional<Decision> decision = strategy->choose(step);
    if (!decision) break;
    episode.step(step, *decision);
  }
  ASSERT_GT(sim.world.moves().size(), 0u);
  episode.reset();
  EXPECT_EQ(sim.world.moves().size(), 0u);  // the world put the robot back, no motion
  EXPECT_EQ(episode.image().depth, first_depth);
  EXPECT_EQ(episode.scans(), 1);
  EXPECT_EQ(episode.path().size(), 1u);
  EXPECT_FALSE(episode.done());
  EXPECT_TRUE(episode.q().isApprox(first.q));
  EXPECT_EQ(episode.map().counts(), counts);
  EXPECT_EQ(episode.planes().size(), planes);
  EXPECT_EQ(episode.observation().found.tunnel.found(), first.found.tunnel.found());
  EXPECT_EQ(episode.result().steps.size(), 1u);
  // Another start: the robot is there, the prior around it.
  robot::JointVector other = first.q;
  other[0] += deg_to_rad(10.0);
  episode.reset(other);
  EXPECT_TRUE(episode.q().isApprox(other));
  EXPECT_TRUE(episode.observation().q.isApprox(other));
  robot::JointVector outside = first.q;
  outside[2] = sim.loaded.model.lower_limits()[2] - 0.2;
  EXPECT_NE(what_of([&] { episode.reset(outside); }).find("Episode::reset: start pose:"),
            std::string::npos);
}

// Driven by its strategy, an episode gives run_trial's record, scan for scan; once ended it
// refuses another step, and a decision a strategy could not make is refused with its reason.
TEST(Episode, DrivenByTheStrategyItGivesTheTrialsRecordAndEndsForGood) {
  for (const char* name : {"sfnn", "nn"}) {
    Simulation a("girder_b", name, 6), b("girder_b", name, 6);
    const TrialResult trial = run_trial(a.setup, a.world);
    Episode episode(b.setup, b.world);
    const auto strategy = make_strategy(name, b.setup.exploration);
    episode.reset();
    while (!episode.done()) {
      Step step = episode.begin_step();
      const std::optional<Decision> decision = strategy->choose(step);
      if (!decision) {
        episode.end_without_candidate(step);
        break;
      }
      // A safe candidate whose motion was never checked is not a decision.
      for (int i = 0; i < static_cast<int>(step.candidates().size()); ++i) {
        if (i != decision->candidate && step.candidate(i).verdict == Verdict::kSafe &&
            !step.candidate(i).motion_checked) {
          EXPECT_NE(
              what_of([&] { episode.step(step, Decision{i}); }).find("its motion not checked"),
              std::string::npos);
          break;
        }
      }
      episode.step(step, *decision);
    }
    const TrialResult& driven = episode.result();
    ASSERT_EQ(driven.steps.size(), trial.steps.size()) << name;
    for (std::size_t s = 0; s < trial.steps.size(); ++s) {
      EXPECT_TRUE(driven.steps[s].q.isApprox(trial.steps[s].q)) << name << " scan " << s;
      EXPECT_EQ(driven.steps[s].verdicts, trial.steps[s].verdicts) << name << " scan " << s;
    }
    EXPECT_EQ(driven.end, trial.end) << name;
    EXPECT_EQ(driven.found, trial.found) << name;
    EXPECT_EQ(driven.map_counts, trial.map_counts) << name;
    EXPECT_NE(what_of([&] { episode.begin_step(); }).find("the episode has ended"),
              std::string::npos);
  }
}

}  // namespace
}  // namespace sfnn::exploration

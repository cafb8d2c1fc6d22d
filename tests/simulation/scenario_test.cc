// A scenario (simulation/scenario, start_draws): its file read strictly, its start poses drawn
// free with the camera inside, its prior free space true and no larger than stated, and the
// trial setup it builds, with the strategy's seed keyed once by the trial's label.

#include "simulation/scenario.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "robot/attachment.h"
#include "robot/collision/collision_world.h"
#include "robot/ellipsoids.h"
#include "robot/kinematics.h"
#include "shipped_scenario.h"
#include "simulation/start_protocol.h"
#include "support/error_matchers.h"
#include "support/test_support.h"
#include "world/free_space.h"

namespace sfnn::experiment {
namespace {

using test_scenarios::shipped;

TEST(Trial, StartPosesAreFreeWithTheCameraInsideAndNothingFound) {
  const LoadedScenario l = shipped("girder_b", 20);
  robot::CollisionWorld audit(l.model, l.scene.mesh, l.scene.truth);
  for (int k = 0; k < 3; ++k) {
    const robot::JointVector q = start_pose(l, k).q;
    EXPECT_TRUE(q.isApprox(start_pose(l, k).q));  // rebuilt alone, the same
    EXPECT_GE(audit.check(l.X_WB, q).min_distance, l.scenario.starts.clearance);
    for (Eigen::Index j = 0; j < q.size(); ++j) {
      EXPECT_NEAR(rad_to_deg(q[j]), std::round(rad_to_deg(q[j])), 1e-9);  // whole degrees
    }
  }
  EXPECT_EQ(test::error_of([&] { start_pose(l, 20); }),
            "start 20: scenario 'girder_b' has starts 0 to 19");
}

// A base on a riveted lap joint (girder_b widened to 2.4 x 2.0 m and shortened to 9 m, so its
// plates are 3 m long and a joint lies under the floor_before_manhole base at x = 3 m): the base
// turret, which no joint moves, sits nearer the rivet heads than the sampler's clearance in every
// pose. The clearance is asked of the links a pose moves, so starts are still drawn; a sampler that
// can keep none says why.
TEST(Trial, StartsOnARivetRowAreDrawnAndAnImpossibleSamplerSaysWhy) {
  const std::string dir = test::fresh_temp_dir();
  std::string scene = test::read_file(test::source_path("scenes/girder_b.yaml"));
  const auto replace = [&scene](const std::string& from, const std::string& to) {
    const std::size_t at = scene.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    scene.replace(at, from.size(), to);
  };
  replace("width: 1.8", "width: 2.4");
  replace("height: 1.5", "height: 2.0");
  replace("length: 12.0", "length: 9.0");
  replace("- x: 4.5", "- x: 5.0");
  test::write_file(dir + "/girder_short_plates.yaml", scene);
  const std::string scenario =
      "scenario:\n  name: short_plates\n  scene: girder_short_plates.yaml\n"
      "  robot: " +
      test::source_path("robots/climber.urdf") +
      "\n  base: floor_before_manhole\n  c_max: 20\n"
      "  starts: {protocol: uniform, count: 2, clearance: CLEARANCE, max_draws: 100}\n";
  const auto with_clearance = [&](const std::string& clearance) {
    std::string text = scenario;
    text.replace(text.find("CLEARANCE"), 9, clearance);
    test::write_file(dir + "/s.yaml", text);
    return load_all(load_scenario(dir + "/s.yaml"));
  };
  const LoadedScenario l = with_clearance("0.02");
  robot::CollisionWorld audit(l.model, l.scene.mesh, l.scene.truth);
  const robot::CollisionReport at_default = audit.check(l.X_WB, l.model.default_q());
  ASSERT_NE(at_default.closest(), nullptr);
  EXPECT_EQ(l.model.links()[static_cast<std::size_t>(at_default.closest()->link_a)].name,
            "base_turret");
  EXPECT_LT(at_default.min_distance, 0.02);  // the case this test is about
  EXPECT_GT(at_default.min_distance, 0.0);
  for (int k = 0; k < 2; ++k) {
    const robot::CollisionReport r = audit.check(l.X_WB, start_pose(l, k).q);
    EXPECT_FALSE(r.in_contact()) << k;
    for (const robot::Proximity& p : r.near) {
      if (l.model.links()[static_cast<std::size_t>(p.link_a)].name == "base_turret" &&
          p.link_b == robot::Proximity::kScene) {
        continue;
      }
      EXPECT_GE(p.distance, 0.02) << k;  // every moving link keeps the clearance
    }
  }
  const LoadedScenario impossible = with_clearance("0.5");
  const std::string error = test::error_of([&] { start_pose(impossible, 0); });
  EXPECT_NE(error.find("s.yaml: starts: found no uniform start pose 0 in 100 draws ("),
            std::string::npos)
      << error;
  EXPECT_NE(error.find(" nearer the steel than clearance 0.5 m or not free along the move, "),
            std::string::npos)
      << error;
}

// What the robot is told is free before its first scan (its body grown by the margin, its sweep
// from the default pose, the walk-in box) is free: no prior free cell holds steel or lies beyond
// a wall, though the stated region reaches into the floor.
TEST(Trial, ThePriorFreeSpaceIsTrue) {
  const LoadedScenario l = shipped("girder_b", 20);
  const robot::JointVector q = start_pose(l, 0).q;
  const exploration::TrialSetup setup = trial_setup(l, "sfnn", 0, q, 1, 1);
  const std::unique_ptr<mapping::OccupancyMap> map = exploration::initial_map(setup);
  const world::MeshCells steel(l.scene.mesh, map->origin(), map->resolution(), map->dims());
  const world::TunnelWalls walls(l.scene.truth);
  std::size_t free = 0, wrong = 0;
  for (int z = 0; z < map->dims().z(); ++z) {
    for (int y = 0; y < map->dims().y(); ++y) {
      for (int x = 0; x < map->dims().x(); ++x) {
        const mapping::CellIndex c(x, y, z);
        if (map->state(c) != mapping::CellState::kFree) continue;
        ++free;
        wrong += steel.touched(c) || walls.at(map->centre_of(c)).depth <= 0.0;
      }
    }
  }
  EXPECT_GT(free, 100000u);
  EXPECT_EQ(wrong, 0u);
  // Without the simulator's check, the stated region would reach into the steel.
  exploration::TrialSetup unchecked = setup;
  unchecked.prior_is_free = nullptr;
  const std::unique_ptr<mapping::OccupancyMap> naive = exploration::initial_map(unchecked);
  EXPECT_GT(naive->counts()[1], free);
}

// The robot's side gets no more than the stated prior: every cell the prior marks free touches a
// stated box, or has its centre inside a moving link's ellipsoid grown by start_margin at the
// start or at a pose of the straight motion from the default pose (girder_b states all three).
// The motion is checked at 8 times the poses the prior spaces it by (those among them), and the
// same check with a margin 0.05 m short finds cells outside, so it would see a leak.
TEST(Trial, ThePriorFreesNoCellBeyondItsStatedRegions) {
  const LoadedScenario l = shipped("girder_b", 20);
  const robot::JointVector q = start_pose(l, 0).q;
  const exploration::TrialSetup setup = trial_setup(l, "sfnn", 0, q, 1, 1);
  ASSERT_TRUE(setup.swept_from.has_value());
  ASSERT_FALSE(setup.free_boxes.empty());
  const std::unique_ptr<mapping::OccupancyMap> map = exploration::initial_map(setup);
  const robot::RobotModel& model = l.model;
  const robot::JointVector& from = *setup.swept_from;
  const double travel = robot::reach_per_joint(model).dot((q - from).cwiseAbs());
  const double spacing = std::max(0.5 * map->resolution(), 0.5 * setup.start_margin);
  const int poses = 8 * std::max(1, static_cast<int>(std::ceil(travel / spacing)));
  struct Grown {
    Vec3 centre;
    Mat3 A;  // maps a point to the unit ball's frame
  };
  const auto grown_at = [&](const robot::JointVector& pose, double grow) {
    std::vector<Grown> out;
    const std::vector<Pose> X_WL = robot::link_poses(model, setup.X_WB, pose);
    for (const robot::Ellipsoid& e : model.ellipsoids()) {
      if (e.link == 0) continue;  // the base footpad stands in its surface: not in the prior
      const Pose& X = X_WL[static_cast<std::size_t>(e.link)];
      const Vec3 axes = e.semi_axes + Vec3::Constant(grow);
      out.push_back({X * e.centre, axes.cwiseInverse().asDiagonal() * X.linear().transpose()});
    }
    return out;
  };
  const auto bodies = [&](double margin) {
    std::vector<Grown> all = grown_at(q, margin);
    for (int k = 0; k <= poses; ++k) {
      const std::vector<Grown> at =
          grown_at(from + (static_cast<double>(k) / poses) * (q - from), margin);
      all.insert(all.end(), at.begin(), at.end());
    }
    return all;
  };
  const auto outside = [&](const std::vector<Grown>& body) {
    std::size_t n = 0;
    for (int z = 0; z < map->dims().z(); ++z) {
      for (int y = 0; y < map->dims().y(); ++y) {
        for (int x = 0; x < map->dims().x(); ++x) {
          const mapping::CellIndex c(x, y, z);
          if (map->state(c) != mapping::CellState::kFree) continue;
          const Vec3 p = map->centre_of(c);
          // A box frees every cell it touches (to rounding: a face can fall on a cell's face).
          const Vec3 half = Vec3::Constant(0.5 * map->resolution() + 1e-9);
          const Eigen::AlignedBox3d cell(p - half, p + half);
          const bool boxed =
              std::any_of(setup.free_boxes.begin(), setup.free_boxes.end(),
                          [&](const Eigen::AlignedBox3d& b) { return b.intersects(cell); });
          const bool inside = boxed || std::any_of(body.begin(), body.end(), [&](const Grown& g) {
                                return (g.A * (p - g.centre)).squaredNorm() < 1.0;
                              });
          n += !inside;
        }
      }
    }
    return n;
  };
  ASSERT_GT(map->counts()[1], 100000u);
  EXPECT_EQ(outside(bodies(setup.start_margin)), 0u);
  EXPECT_GT(outside(bodies(setup.start_margin - 0.05)), 0u);
}

// The walked corridor, a larger stated prior: the tunnel's cross-section from its open start to
// the base is free (but for steel and what lies beyond the walls, which the simulator keeps
// unknown); past the base it is not.
TEST(Trial, TheWalkedCorridorPriorFreesTheTunnelUpToTheBase) {
  const LoadedScenario plain = shipped("girder_b", 20);
  Scenario s = plain.scenario;
  s.prior_free.walked_corridor = true;
  const LoadedScenario corridor = load_like(s, plain);
  const robot::JointVector q = start_pose(plain, 0).q;
  const auto map_of = [&](const LoadedScenario& l) {
    return exploration::initial_map(trial_setup(l, "sfnn", 0, q, 1, 1));
  };
  const auto without = map_of(plain);
  const auto with = map_of(corridor);
  // Beside the walk-in box (0.5 m wide, 1 m high) at x = 1.5 m, and above it; the base is at 3 m.
  for (const Vec3& p : {Vec3(1.5, 0.6, 0.5), Vec3(1.5, 0.0, 1.3), Vec3(0.2, -0.7, 0.2)}) {
    EXPECT_EQ(without->state_at(p), mapping::CellState::kUnknown) << p.transpose();
    EXPECT_EQ(with->state_at(p), mapping::CellState::kFree) << p.transpose();
  }
  EXPECT_EQ(with->state_at(Vec3(3.6, 0.6, 0.5)), mapping::CellState::kUnknown);  // past the base
  const world::MeshCells steel(plain.scene.mesh, with->origin(), with->resolution(), with->dims());
  const world::TunnelWalls walls(plain.scene.truth);
  std::size_t wrong = 0;
  for (int z = 0; z < with->dims().z(); ++z) {
    for (int y = 0; y < with->dims().y(); ++y) {
      for (int x = 0; x < with->dims().x(); ++x) {
        const mapping::CellIndex c(x, y, z);
        if (with->state(c) != mapping::CellState::kFree) continue;
        wrong += steel.touched(c) || walls.at(with->centre_of(c)).depth <= 0.0;
      }
    }
  }
  EXPECT_EQ(wrong, 0u);
  EXPECT_GT(with->counts()[1], 2 * without->counts()[1]);
}

// The walked path placed by the truth's tunnel and base is, on girder_b, the box its scenario
// states by hand (the walk in: x 0 to 3.3 m, 0.5 m wide, 0.06-1.0 m above the floor), so a
// family's scenario can state the same prior for scenes whose base moves.
TEST(Trial, TheWalkedPathIsTheWalkInBoxPlacedByTheTunnelAndTheBase) {
  const LoadedScenario plain = shipped("girder_b", 20);
  ASSERT_EQ(plain.scenario.prior_free.boxes.size(), 1u);
  const PriorFree::Box stated = plain.scenario.prior_free.boxes[0];
  Scenario s = plain.scenario;
  s.prior_free.boxes.clear();
  s.prior_free.walked_path = {0.5, 0.06, 1.0, 0.3};
  const LoadedScenario path = load_like(s, plain);
  const robot::JointVector q = start_pose(plain, 0).q;
  const exploration::TrialSetup t = trial_setup(path, "sfnn", 0, q, 1, 1);
  ASSERT_EQ(t.free_boxes.size(), 1u);
  EXPECT_TRUE(t.free_boxes[0].min().isApprox(stated.min, 1e-12)) << t.free_boxes[0].min();
  EXPECT_TRUE(t.free_boxes[0].max().isApprox(stated.max, 1e-12)) << t.free_boxes[0].max();
  PriorFree upside_down;
  upside_down.walked_path = {0.5, 1.0, 0.5, 0.3};
  EXPECT_EQ(params_problem(upside_down),
            "walked_path.top: expected a height above 'bottom', got otherwise");
}

// A scenario's scene may be scene I of a family (FAMILY.yaml#I), its file found beside the
// scenario as any file it names.
TEST(Scenario, ItsSceneMayBeAFamilysDrawnScene) {
  const std::string dir = test::fresh_temp_dir();
  const std::string robot = test::source_path("robots/climber.urdf");
  test::write_file(dir + "/f.yaml",
                   test::read_file(test::source_path("families/girder_b_like.yaml")));
  const auto write = [&](const std::string& scene) {
    test::write_file(dir + "/s.yaml", "scenario:\n  name: x\n  scene: " + scene +
                                          "\n  robot: " + robot +
                                          "\n  starts: {protocol: listed, poses: [[0, 0, 0, 45, "
                                          "50, 0, 0]]}\n");
    return dir + "/s.yaml";
  };
  const Scenario s = load_scenario(write("f.yaml#4"));
  EXPECT_EQ(s.scene_file, dir + "/f.yaml#4");
  const LoadedScenario l = load_all(s);
  EXPECT_EQ(l.scene.name, "girder_b_like_004");
  EXPECT_EQ(l.scenario.base, "floor_before_manhole");
  EXPECT_NE(test::error_of([&] {
              load_scenario(write("g.yaml#4"));
            }).find("key 'scenario.scene': scene family '" + dir + "/g.yaml' does not exist"),
            std::string::npos);
}

TEST(Scenario, FilesAreReadStrictly) {
  const std::string dir = test::fresh_temp_dir();
  const std::string scene = test::source_path("scenes/lab_c.yaml");
  const std::string robot = test::source_path("robots/climber.urdf");
  const auto error = [&](const std::string& body) {
    test::write_file(dir + "/s.yaml", "scenario:\n  name: x\n  scene: " + scene +
                                          "\n  robot: " + robot + "\n" + body);
    return test::error_of([&] { load_scenario(dir + "/s.yaml"); });
  };
  EXPECT_EQ(error("  starts: {protocol: listed, poses: [[0, 0, 0, 45, 50, 0, 0]]}\n"), "");
  EXPECT_NE(error("").find("missing required key 'scenario.starts' (expected a map with the start "
                           "protocol)"),
            std::string::npos);
  EXPECT_NE(error("  starts: {protocol: listed, poses: [[0]]}\n  stop_on: [door]\n")
                .find("key 'scenario.stop_on[0]'"),
            std::string::npos);
  EXPECT_NE(
      error("  starts: {protocol: listed, poses: [[0]]}\n  exploration:\n    objective: fast\n")
          .find("key 'scenario.exploration.objective': expected one of tunnel, manhole, "
                "tunnel_then_manhole, weighted"),
      std::string::npos);
  EXPECT_NE(error("  starts: {protocol: listed, poses: [[0]]}\n  sensor:\n    noise: loud\n")
                .find("key 'scenario.sensor.noise'"),
            std::string::npos);
  EXPECT_NE(error("  starts: {protocol: listed, poses: [[0]]}\n  map:\n    resolution: 0\n")
                .find("key 'scenario.map.resolution'"),
            std::string::npos);
  EXPECT_NE(error("  starts: {protocol: listed, poses: [[0]]}\n  prior_free:\n    boxes: [{min: "
                  "[0, 0, 0], max: [1, 0, 1]}]\n")
                .find("a corner above 'min' on every axis"),
            std::string::npos);
  EXPECT_NE(error("  starts: {protocol: listed, poses: [[0]]}\n  speed: 3\n").find("speed"),
            std::string::npos);
  // A listed start pose must fit the robot.
  test::write_file(dir + "/s.yaml", "scenario:\n  name: x\n  scene: " + scene +
                                        "\n  robot: " + robot +
                                        "\n  starts: {protocol: listed, poses: [[0, 0, 0]]}\n");
  EXPECT_NE(
      test::error_of([&] { load_all(load_scenario(dir + "/s.yaml")); }).find("starts.poses[0]"),
      std::string::npos);
}

// The strategy's seed is keyed by the trial's label (a variant's name, or the strategy's), the
// start and the run's seed: two variants of one strategy draw apart, one label draws alike.
TEST(Scenario, TheStrategySeedIsKeyedByTheLabelTheStartAndTheRunSeed) {
  const LoadedScenario l = shipped("lab_c", 5);
  const robot::JointVector q = start_pose(l, 0).q;
  const auto seed = [&](const std::string& strategy, int start, std::uint64_t run_seed,
                        const std::string& label) {
    return trial_setup(l, strategy, start, q, run_seed, 1, label).strategy_seed;
  };
  EXPECT_EQ(seed("rand", 0, 1, ""), seed("rand", 0, 1, "rand"));
  EXPECT_EQ(seed("rand", 0, 1, "mine"), seed("sfnn", 0, 1, "mine"));  // the label, not the name
  const std::set<std::uint64_t> seeds = {seed("rand", 0, 1, ""), seed("rand", 0, 1, "rand_b"),
                                         seed("rand", 1, 1, ""), seed("rand", 0, 2, "")};
  EXPECT_EQ(seeds.size(), 4u);
  const exploration::TrialSetup t = trial_setup(l, "nn", 0, q, 1, 2, "");
  EXPECT_EQ(t.strategy, "nn");
  EXPECT_EQ(t.threads, 2);
  EXPECT_EQ(t.c_max, 5);
  EXPECT_TRUE(t.start.isApprox(q));
  EXPECT_EQ(t.base, l.scenario.base);
}

// load_like shares what two scenarios name alike (the scene, the robot, the prior's truth on the
// same grid) and loads what differs; the base named resolves to the scene's site.
TEST(Scenario, LoadLikeSharesTheSceneAndLoadsWhatDiffers) {
  const LoadedScenario a = shipped("girder_b", 5);
  Scenario same = a.scenario;
  same.c_max = 7;
  const LoadedScenario b = load_like(same, a);
  EXPECT_EQ(b.shared_scene, a.shared_scene);
  EXPECT_EQ(b.prior_truth, a.prior_truth);
  EXPECT_EQ(b.scenario.c_max, 7);
  Scenario finer = a.scenario;
  finer.map.resolution = a.scenario.map.resolution / 2;
  const LoadedScenario c = load_like(finer, a);
  EXPECT_EQ(c.shared_scene, a.shared_scene);
  EXPECT_NE(c.prior_truth, a.prior_truth);  // another grid, another truth of its cells
  EXPECT_FALSE(a.scenario.base.empty());
  EXPECT_TRUE(a.X_WB.isApprox(robot::attach_base(a.scene.base(a.scenario.base))));
  Scenario elsewhere = a.scenario;
  elsewhere.base = "no_such_base";
  EXPECT_NE(test::error_of([&] { load_like(elsewhere, a); }).find("no_such_base"),
            std::string::npos);
}

// The prior's keys are one field list: what it writes reads back the same, and a box is checked
// by its rule wherever it is given.
TEST(Scenario, ThePriorIsOneFieldList) {
  PriorFree p;
  p.start_margin = 0.05;
  p.walked_corridor = true;
  p.boxes = {{Vec3(0, -0.5, 0), Vec3(1, 0.5, 1.5)}};
  const ConfigNode root = ConfigNode::parse_string(params_yaml("prior_free", p), "prior.yaml");
  const PriorFree back = read_params<PriorFree>(MapReader(root).get("prior_free"));
  EXPECT_TRUE(same_params(back, p));
  EXPECT_FALSE(same_params(back, PriorFree{}));
  p.boxes[0].max.x() = -1;
  EXPECT_EQ(params_problem(p),
            "boxes[0].max: expected a corner above 'min' on every axis, got otherwise");
  EXPECT_EQ(test::error_of([] {
              read_params<PriorFree>(ConfigNode::parse_string(
                  "boxes: [{min: [0, 0, 0], max: [1, 1, 1]}, {max: [1, 1, 1], min: [0, 2, 0]}]\n",
                  "prior.yaml"));
            }),
            "prior.yaml:1:49: key 'boxes[1].max': expected a corner above 'min' on every axis, got "
            "[1, 1, 1]");
}

}  // namespace
}  // namespace sfnn::experiment

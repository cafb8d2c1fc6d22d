// Start protocols: near_feature's starts are k of Algorithm 1's moves from a pose whose ideal scan
// shows the feature, free, with nothing in view themselves, and their measured difficulty is at
// most k; the protocol keys are strict; an impossible protocol says why instead of hanging;
// starts survive their CSV.

#include "simulation/start_protocol.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/files.h"
#include "robot/collision/collision_world.h"
#include "robot/kinematics.h"
#include "simulation/internal_setup_checks.h"
#include "simulation/scenario.h"
#include "simulation/view_pipeline.h"
#include "support/error_matchers.h"
#include "support/name_tables.h"
#include "support/test_support.h"

namespace sfnn::experiment {
namespace {

// A shipped scenario with some of its keys given, as a run config's `set:` gives them.
LoadedScenario with_set(const std::string& name, const std::string& set) {
  const ConfigNode node = ConfigNode::parse_string("set: {" + set + "}\n", "set.yaml");
  return load_all(load_scenario(test::source_path("configs/scenarios/" + name + ".yaml"),
                                read_overrides(MapReader(node).get("set"))));
}

LoadedScenario near_feature(const std::string& name, int steps, int depth) {
  return with_set(name, "starts.near_feature.steps: " + std::to_string(steps) +
                            ", starts.difficulty_depth: " + std::to_string(depth));
}

struct Shown {
  bool found = false;
  bool correct = false;
};
Shown shown(const LoadedScenario& l, const std::vector<double>& q_deg) {
  static const sensor::NoNoise ideal;
  ViewPipeline view(l.scene, l.intrinsics, ideal, l.perception, l.detection, 1);
  const ViewResult& r =
      view.run(robot::camera_pose(l.model, l.X_WB, robot::q_from_degrees(q_deg)), 0);
  return {r.found.tunnel.found() || r.found.manhole.found(),
          r.score.tunnel_correct(r.found) || r.score.manhole_correct(r.found)};
}

TEST(StartProtocol, NamesBothWays) {
  test::expect_two_way_names(start_protocols(), StartProtocolKind::kListed,
                             [](StartProtocolKind k) { return to_string(k); });
}

// The protocol's promise, checked against the simulator's own truth for starts of maps a and b.
TEST(StartProtocol, NearFeatureStartsAreKMovesFromADetectingViewThatTheyDoNotShow) {
  for (const char* name : {"tunnel_a", "girder_b"}) {
    for (const int k : {1, 2}) {
      const LoadedScenario l = near_feature(name, k, 2);
      robot::CollisionWorld audit(l.model, l.scene.mesh, l.scene.truth);
      for (int index = 0; index < 2; ++index) {
        const std::string where =
            std::string(name) + " k " + std::to_string(k) + " start " + std::to_string(index);
        StartPose s = start_pose(l, index);
        ASSERT_TRUE(s.source_deg.has_value()) << where;
        EXPECT_EQ(s.protocol, StartProtocolKind::kNearFeature);
        EXPECT_EQ(s.steps, k);
        EXPECT_TRUE(shown(l, *s.source_deg).correct) << where;  // the source shows it ...
        EXPECT_FALSE(shown(l, s.q_deg).found) << where;         // ... the start does not
        // k moves of delta_q = 10 degrees: at most k joint steps away, with k's parity.
        double steps = 0.0;
        for (std::size_t j = 0; j < s.q_deg.size(); ++j) {
          const double d = (s.q_deg[j] - (*s.source_deg)[j]) / 10.0;
          EXPECT_NEAR(d, std::round(d), 1e-9) << where;
          steps += std::abs(d);
        }
        EXPECT_LE(steps, k) << where;
        EXPECT_EQ(static_cast<int>(std::lround(steps)) % 2, k % 2) << where;
        EXPECT_GE(audit.check(l.X_WB, s.q).min_distance, l.scenario.starts.clearance) << where;
        // The walk back is a path of Algorithm 1's moves, so the search finds one at most k long.
        measure_difficulty(l, s);
        EXPECT_GE(s.difficulty, 1) << where;
        EXPECT_LE(s.difficulty, k) << where;
        EXPECT_EQ(s.difficulty_text(), std::to_string(s.difficulty)) << where;
        // Rebuilt alone, or from detecting poses shared with other k, the same start.
        StartCache shared;
        EXPECT_EQ(start_pose(near_feature(name, k == 1 ? 2 : 1, 0), index, &shared).source_deg,
                  s.source_deg)
            << where;
        EXPECT_EQ(start_pose(l, index, &shared).q_deg, s.q_deg) << where;
      }
    }
  }
}

// girder_b narrowed to 1.45 x 1.3 m, its diaphragm moved to 4.1 m with a 0.45 m hole, other
// plates and another seed: a girder the bounds were not written against.
LoadedScenario narrow_girder() {
  const std::string dir = test::fresh_temp_dir();
  std::string scene = read_text_file(test::source_path("scenes/girder_b.yaml"), "scene");
  for (const auto& [from, to] :
       std::vector<std::pair<std::string, std::string>>{{"name: girder_b", "name: girder_narrow"},
                                                        {"width: 1.8", "width: 1.45"},
                                                        {"height: 1.5", "height: 1.3"},
                                                        {"- x: 4.5", "- x: 4.1"},
                                                        {"hole_width: 0.5", "hole_width: 0.45"},
                                                        {"seed: 7", "seed: 11"}}) {
    const std::size_t at = scene.find(from);
    EXPECT_NE(at, std::string::npos) << from;  // girder_b's file still says so
    if (at != std::string::npos) scene.replace(at, from.size(), to);
  }
  write_text_file(dir + "/scene.yaml", scene);
  std::string scenario =
      read_text_file(test::source_path("configs/scenarios/girder_b.yaml"), "scenario");
  for (const auto& [from, to] : std::vector<std::pair<std::string, std::string>>{
           {"../../scenes/girder_b.yaml", "scene.yaml"},
           {"../../robots/climber.urdf", test::source_path("robots/climber.urdf")},
           {"name: girder_b", "name: girder_narrow"},
           {"seed: 1\n", "seed: 5\n"}}) {
    const std::size_t at = scenario.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    if (at != std::string::npos) scenario.replace(at, from.size(), to);
  }
  write_text_file(dir + "/scenario.yaml", scenario);
  const ConfigNode node = ConfigNode::parse_string(
      "set: {starts.near_feature.steps: 1, starts.difficulty_depth: 0}\n", "set.yaml");
  return load_all(
      load_scenario(dir + "/scenario.yaml", read_overrides(MapReader(node).get("set"))));
}

// The searches skip the render of a view the frustum's bounds rule out (detection/scoring.h):
// never one whose render the truth scores correct. Checked on each shipped map and on a narrower
// girder at a detecting pose (near_feature's first source), its 14 neighbours and random free
// poses.
TEST(StartProtocol, TheViewBoundsNeverRuleOutADetectingView) {
  std::vector<LoadedScenario> maps;
  for (const char* name : {"tunnel_a", "girder_b", "lab_c", "replica_d"}) {
    maps.push_back(near_feature(name, 1, 0));
  }
  maps.push_back(narrow_girder());
  for (const LoadedScenario& l : maps) {
    const std::string& name = l.scenario.name;
    internal::SetupChecks checks(l);
    std::vector<std::vector<double>> poses;
    const std::vector<double> source = *start_pose(l, 0).source_deg;
    poses.push_back(source);
    for (int m = 0; m < 14; ++m) {
      std::vector<double> q = source;
      q[static_cast<std::size_t>(m / 2)] += (m % 2 == 0 ? 10 : -10);
      if (l.model.within_limits(robot::q_from_degrees(q))) poses.push_back(q);
    }
    Rng rng(7);
    for (int draws = 0; draws < 2000 && poses.size() < 40; ++draws) {
      if (const auto q = checks.draw(rng)) poses.push_back(*q);
    }
    int correct = 0, ruled_out = 0;
    for (const std::vector<double>& q : poses) {
      const int before = checks.bounded_views();
      const bool bounded = checks.shows_correctly(q);
      const bool rendered = checks.view(q).correct;
      EXPECT_EQ(bounded, rendered) << name << " at " << ::testing::PrintToString(q);
      correct += rendered;
      ruled_out += checks.bounded_views() - before;
    }
    EXPECT_GE(correct, 2) << name;  // the sources at least: the comparison is not empty
    EXPECT_GE(ruled_out, 10) << name << " of " << poses.size();  // and the bounds rule out some
  }
}

TEST(StartProtocol, AUniformStartIsUsuallyFarFromAnyDetectingView) {
  const LoadedScenario l =
      with_set("tunnel_a", "starts.protocol: uniform, starts.difficulty_depth: 1");
  StartPose s = start_pose(l, 0);  // tunnel_a's uniform start 0: looking at the roof
  EXPECT_FALSE(s.source_deg.has_value());
  measure_difficulty(l, s);
  EXPECT_EQ(s.difficulty, 2);  // beyond the bound of 1
  EXPECT_EQ(s.difficulty_text(), ">1");
  EXPECT_GT(s.difficulty_views, 0);
  EXPECT_LE(s.difficulty_views, 14);
}

TEST(StartProtocol, StartsSurviveTheirCsv) {
  StartPose a;
  a.q_deg = {1, -2, 3.25, 4, 5, 6, -7};
  a.q = robot::q_from_degrees(a.q_deg);
  a.protocol = StartProtocolKind::kNearFeature;
  a.steps = 2;
  a.source_deg = std::vector<double>{1, -2, 13.25, 4, 5, 6, 3};
  a.difficulty_depth = 2;
  a.difficulty = 3;  // beyond
  a.draws = 17;
  a.walks = 2;
  a.difficulty_views = 112;
  StartPose b = a;
  b.protocol = StartProtocolKind::kUniform;
  b.steps = 0;
  b.source_deg.reset();
  b.difficulty = StartPose::kNotMeasured;
  b.difficulty_depth = 0;
  const std::string csv = starts_csv({a, b}, 7);
  EXPECT_NE(csv.find("\n0,near_feature,2,1,-2,3.25,4,5,6,-7,1;-2;13.25;4;5;6;3,2,>2,17,2,112\n"),
            std::string::npos)
      << csv;
  const std::vector<StartPose> back = read_starts_csv(csv, "s.csv", 7);
  ASSERT_EQ(back.size(), 2u);
  EXPECT_EQ(starts_csv(back, 7), csv);
  EXPECT_TRUE(back[0].q.isApprox(a.q));
  EXPECT_EQ(back[1].difficulty, StartPose::kNotMeasured);
  EXPECT_EQ(test::error_of([] { read_starts_csv("h\n0,uniform,0,1\n", "s.csv", 7); }),
            "s.csv:2: expected 16 fields, got 4");
  const std::string header = csv.substr(0, csv.find('\n') + 1);  // errors name its columns
  EXPECT_EQ(test::error_of([&] {
              read_starts_csv(header + "0,sideways,0,1,2,3,4,5,6,7,,0,,1,0,0\n", "s.csv", 7);
            }),
            "s.csv:2: column 'protocol': expected one of uniform, near_feature, listed, got "
            "\"sideways\"");
  EXPECT_TRUE(read_starts_csv("", "s.csv", 7).empty());  // an emptied file: drawn again
  // A number is the whole field: an edited "2x" is refused, not read as 2.
  std::string edited = csv;
  edited.replace(edited.find(",2,>2,17,"), 9, ",2,>2,17x,");
  EXPECT_EQ(test::error_of([&] { read_starts_csv(edited, "s.csv", 7); }),
            "s.csv:2: column 'draws': expected an integer, got \"17x\"");
  edited = csv;
  edited.replace(edited.find(",2,>2,17,"), 9, ",2,>3,17,");  // not the search's bound
  EXPECT_EQ(test::error_of([&] { read_starts_csv(edited, "s.csv", 7); }),
            "s.csv:2: column 'difficulty': expected an integer, got \">3\"");
}

TEST(StartProtocol, KeysAreReadStrictly) {
  const auto error = [](const std::string& starts) {
    return test::error_of([&] {
      read_start_protocol(
          MapReader(ConfigNode::parse_string("starts: " + starts + "\n", "s.yaml")).get("starts"));
    });
  };
  EXPECT_EQ(error("{protocol: uniform, count: 3}"), "");
  EXPECT_EQ(error("{protocol: near_feature, count: 3, near_feature: {steps: 4}}"), "");
  EXPECT_EQ(error("{protocol: listed, poses: [[0, 0, 0, 0, 0, 0, 0]]}"), "");
  EXPECT_EQ(error("{protocol: sideways, count: 3}"),
            "s.yaml:1:20: key 'starts.protocol': expected one of uniform, near_feature, listed, "
            "got \"sideways\"");
  EXPECT_EQ(error("{protocol: near_feature, count: 3}"),
            "s.yaml:1:9: missing required key 'starts.near_feature' (expected a map with steps: "
            "k (the moves from a detecting pose))");
  EXPECT_EQ(error("{protocol: near_feature, count: 3, near_feature: {steps: 0}}"),
            "s.yaml:1:66: key 'starts.near_feature.steps': expected a whole number of moves from "
            "1 to 100, got 0");
  EXPECT_EQ(
      error("{protocol: uniform, count: 3, near_feature: {step: 2}}"),
      "s.yaml:1:54: unknown key 'starts.near_feature.step' (expected one of: max_draws, max_walks, "
      "steps)");
  EXPECT_EQ(error("{protocol: listed, count: 1, poses: [[0]]}"),
            "s.yaml:1:35: key 'starts.count': a listed protocol counts its poses: give no count");
  EXPECT_EQ(error("{protocol: uniform, count: 2, poses: [[0]]}"),
            "s.yaml:1:46: key 'starts.poses': poses are given with protocol 'listed' only (this "
            "one is 'uniform')");
  EXPECT_EQ(error("{protocol: uniform, count: 2, difficulty_depth: 4}"),
            "s.yaml:1:57: key 'starts.difficulty_depth': expected a whole number of moves (0: not "
            "measured) from 0 to 3, got 4");
  EXPECT_NE(error("{protocol: uniform}").find("missing required key 'starts.count'"),
            std::string::npos);
}

// A protocol that can make no start says so, naming the scenario, its base and the feature,
// within its bound of draws.
TEST(StartProtocol, AnImpossibleProtocolIsAClearErrorNotAHang) {
  const LoadedScenario l =
      with_set("girder_b", "starts.clearance: 0.5, starts.near_feature.max_draws: 40");
  const std::string message = test::error_of([&] { start_pose(l, 0); });
  EXPECT_NE(message.find("girder_b.yaml: starts: protocol near_feature (steps 2) made no start 0 "
                         "of scenario 'girder_b' at base 'floor_before_manhole' in 40 draws: "),
            std::string::npos)
      << message;
  EXPECT_NE(message.find(" free poses did not show the tunnel or a manhole on their ideal scan"),
            std::string::npos)
      << message;
}

}  // namespace
}  // namespace sfnn::experiment

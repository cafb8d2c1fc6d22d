#pragma once

// A scenario: one map of the experiment with everything a trial on it needs: the scene, the robot
// and the base it is attached at, c_max, which features end a trial, the sensor, perception,
// detection, the map, the prior free space, the exploration parameters and the start poses.
// configs/scenarios/<scene>.yaml are the shipped ones; every key is documented there.

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/config.h"
#include "core/params.h"
#include "detection/detection_params.h"
#include "exploration/exploration_params.h"
#include "exploration/trial.h"
#include "mapping/occupancy_map.h"
#include "perception/perception_params.h"
#include "robot/robot_model.h"
#include "sensor/camera.h"
#include "sensor/noise.h"
#include "simulation/start_protocol.h"
#include "world/scene.h"

namespace sfnn::experiment {

// The free space the robot is told of before its first scan (`prior_free:`): what a robot that
// has just attached would know. The simulator keeps it true (trial_setup).
struct PriorFree {
  double start_margin = 0.0;        // the start body grown by this, m
  bool swept_from_default = false;  // the body's sweep from its default pose
  // The tunnel's whole cross-section from its open start to the base, along its axis (the robot
  // walked in along it, looking ahead); from the truth's tunnel.
  bool walked_corridor = false;
  struct Box {
    Vec3 min = Vec3::Zero();
    Vec3 max = Vec3::Zero();
  };
  std::vector<Box> boxes;  // world frame
  // The path the robot walked in by, placed by the truth's tunnel and the base: along the floor's
  // centre line from the open start to `past_base` beyond the base, `width` across and from
  // `bottom` to `top` above the floor. The same box as `boxes` gives for one scene, for scenes
  // whose base moves (a family's); width 0: none.
  struct WalkedPath {
    double width = 0.0;
    double bottom = 0.0;
    double top = 0.0;
    double past_base = 0.0;
  };
  WalkedPath walked_path;
};

template <typename Fields>
void fields(PriorFree::WalkedPath& w, Fields& f) {
  f.number("width", w.width, NumberRule::between(0, 20, "metres"));
  f.number("bottom", w.bottom, NumberRule::between(0, 20, "metres"));
  f.number("top", w.top, NumberRule::between(0, 20, "metres"));
  f.number("past_base", w.past_base, NumberRule::between(0, 20, "metres"));
  f.require(w.width == 0.0 || w.top > w.bottom, "top", "a height above 'bottom'");
}

template <typename Fields>
void fields(PriorFree::Box& b, Fields& f) {
  f.vec3("min", b.min, NumberRule::any("metres"));
  f.vec3("max", b.max, NumberRule::any("metres"));
  f.require((b.max.array() > b.min.array()).all(), "max", "a corner above 'min' on every axis");
}

template <typename Fields>
void fields(PriorFree& p, Fields& f) {
  f.number("start_margin", p.start_margin, NumberRule::between(0, 1, "metres"));
  f.boolean("swept_from_default_pose", p.swept_from_default);
  f.boolean("walked_corridor", p.walked_corridor);
  f.list("boxes", p.boxes, "a list of {min: [x, y, z], max: [x, y, z]}");
  f.section("walked_path", p.walked_path);
}

struct Scenario {
  std::string source;  // the scenario file
  std::string name;
  std::string scene_file;
  std::string urdf;
  std::string robot_config;  // "" for the one beside the URDF
  std::string base;          // the scene's base site
  int c_max = 20;
  exploration::StopOn stop_on;
  std::string camera_file;  // "" for the Structure Sensor
  std::shared_ptr<const sensor::NoiseModel> noise;
  double encoder_error_deg = 0.0;  // SD of each joint's error on every executed move
  std::string perception_file;     // "" for the built-in defaults
  std::string detection_file;
  mapping::MapParams map;
  PriorFree prior_free;
  exploration::ExplorationParams exploration;
  StartProtocol starts;
  std::uint64_t seed = 1;

  int start_count() const { return starts.start_count(); }
};

// Throws MissingInputError or DataError naming the file, line and key. `overrides` (a run
// config's `set:`) give keys below `scenario:` in place of the file's.
Scenario load_scenario(const std::string& path, const std::vector<ConfigOverride>& overrides = {});

// The scenario on another scene: a scene file, or FAMILY.yaml#I, when it is named for the drawn
// scene (<family>_<I>) as a family map's runs name it, so that its trials are theirs.
Scenario on_scene(Scenario scenario, const std::string& scene_reference);
Scenario read_scenario(const ConfigNode& root);

// What keeps a scenario's prior free space true (the cells of the map's grid that hold steel, and
// the tunnel's walls), built once on first use and shared by every trial, from any thread.
struct PriorTruth;

// Everything a scenario names, loaded. Copies share the scene and the prior's truth.
struct LoadedScenario {
  Scenario scenario;
  std::shared_ptr<const world::Scene> shared_scene;
  const world::Scene& scene;  // *shared_scene
  robot::RobotModel model;
  sensor::Intrinsics intrinsics;
  perception::PerceptionParams perception;
  detection::DetectionParams detection;
  Pose X_WB = Pose::Identity();
  std::shared_ptr<PriorTruth> prior_truth;
};
LoadedScenario load_all(const Scenario& scenario);
// The same for a scenario that differs from `like`'s in some keys (a run's variant): what both
// name alike (the scene, the robot, the sensor, the configs, the map's grid) is shared or copied
// from `like`, the rest loaded.
LoadedScenario load_like(const Scenario& scenario, const LoadedScenario& like);

// A trial's setup from the scenario for `strategy` from start `start_index` at `q_start`, its
// strategy's draws keyed by `label`, the name it runs under ("" for the strategy's own). The
// setup refers to `loaded`, which must outlive it.
exploration::TrialSetup trial_setup(const LoadedScenario& loaded, const std::string& strategy,
                                    int start_index, const robot::JointVector& q_start,
                                    std::uint64_t run_seed, int threads,
                                    const std::string& label = "");

}  // namespace sfnn::experiment

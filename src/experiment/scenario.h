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
#include "detection/detection_params.h"
#include "exploration/exploration_params.h"
#include "exploration/trial.h"
#include "mapping/occupancy_map.h"
#include "perception/perception_params.h"
#include "robot/robot_model.h"
#include "sensor/camera.h"
#include "sensor/noise.h"
#include "world/scene.h"

namespace sfnn::experiment {

// How start poses are drawn when the scenario does not list them: uniformly within the joint
// limits, kept when the ground-truth audit finds the robot free with at least `clearance`, the
// camera lies inside the tunnel at least `camera_inside` from its walls, and the detector finds
// no key feature (one the scenario stops on) from the pose on the ideal render.
struct StartSampler {
  int count = 20;
  double clearance = 0.02;     // m
  double camera_inside = 0.1;  // m
  int max_draws = 20000;       // per pose, before giving up
};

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
  double start_margin = 0.0;        // prior free: the start body grown by this, m
  bool swept_from_default = false;  // prior free: the body's sweep from its default pose
  std::vector<Eigen::AlignedBox3d> free_boxes;  // prior free: boxes, world frame
  exploration::ExplorationParams exploration;
  std::vector<std::vector<double>> start_poses_deg;  // listed, or
  std::optional<StartSampler> sampler;               // drawn
  std::uint64_t seed = 1;

  int start_count() const {
    return sampler ? sampler->count : static_cast<int>(start_poses_deg.size());
  }
};

// Throws MissingInputError or DataError naming the file, line and key.
Scenario load_scenario(const std::string& path);
Scenario read_scenario(const ConfigNode& root);

// What keeps a scenario's prior free space true (the cells of the map's grid that hold steel, and
// the tunnel's walls), built once on first use and shared by every trial, from any thread.
struct PriorTruth;

// Everything a scenario names, loaded. Copies share the prior's truth.
struct LoadedScenario {
  Scenario scenario;
  world::Scene scene;
  robot::RobotModel model;
  sensor::Intrinsics intrinsics;
  perception::PerceptionParams perception;
  detection::DetectionParams detection;
  Pose X_WB = Pose::Identity();
  std::shared_ptr<PriorTruth> prior_truth;
};
LoadedScenario load_all(const Scenario& scenario);

// Start pose `index` (radians): the listed one, or the index-th draw of the sampler (each index
// from its own random stream, so any one can be rebuilt alone). Throws UsageError for an index
// out of range, DataError when the sampler gives up.
robot::JointVector start_pose(const LoadedScenario& loaded, int index);

// The seed of a trial's strategy draws (RAND's choices, the sampler's poses); `label` is the
// strategy's or variant's name.
std::uint64_t strategy_seed(const LoadedScenario& loaded, const std::string& label, int start_index,
                            std::uint64_t run_seed);

// A trial's setup from the scenario for `strategy` from start `start_index` at `q_start`. The
// setup refers to `loaded`, which must outlive it.
exploration::TrialSetup trial_setup(const LoadedScenario& loaded, const std::string& strategy,
                                    int start_index, const robot::JointVector& q_start,
                                    std::uint64_t run_seed, int threads);

}  // namespace sfnn::experiment

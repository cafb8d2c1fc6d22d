#include <algorithm>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "app/commands.h"
#include "core/config.h"
#include "core/error.h"
#include "core/log.h"
#include "core/yaml_writer.h"
#include "detection/detection_params.h"
#include "perception/perception_params.h"
#include "robot/robot_model.h"
#include "sensor/camera.h"
#include "sensor/noise.h"
#include "simulation/scenario.h"
#include "study/records.h"
#include "study/run_config.h"
#include "study/thresholds.h"
#include "world/ground_truth.h"
#include "world/scene.h"
#include "world/scene_family.h"

namespace sfnn::app {
namespace {

// A kind of config file, known by its one top-level key.
struct ConfigKind {
  const char* top_key;
  std::function<std::string(const std::string& path)> check;  // returns a one-line summary
};

std::string summarise_scene(const std::string& path) {
  const world::Scene scene = world::load_scene(path);
  return "scene '" + scene.name + "': " + std::to_string(scene.mesh.triangle_count()) +
         " triangles, " + std::to_string(scene.truth.planes.size()) + " planes, " +
         std::to_string(scene.truth.manholes.size()) + " manholes";
}

// A family file is read, and its scene 0 drawn and read as any scene file is.
std::string summarise_family(const std::string& path) {
  const world::SceneFamily family = world::load_scene_family(path);
  const world::DrawnScene first = world::draw_scene(family, 0);
  return "scene family '" + family.name + "': scene 0 '" + first.scene.name + "' drawn (" +
         std::to_string(first.redrawn.size()) + " redraws), " +
         std::to_string(first.scene.mesh.triangle_count()) + " triangles, " +
         std::to_string(first.scene.truth.manholes.size()) + " manholes";
}

std::string summarise_camera(const std::string& path) {
  const auto k = sensor::load_intrinsics(path);
  return "camera " + std::to_string(k.width) + "x" + std::to_string(k.height);
}

std::string summarise_noise(const std::string& path) {
  return "noise model " + sensor::load_noise_model(path)->name();
}

std::string summarise_robot(const std::string& path) {
  const auto config = robot::load_robot_config(path);
  const auto model = robot::RobotModel::load(config.urdf, config);
  return "robot '" + model.name() + "' (" + config.urdf + "): " + std::to_string(model.dof()) +
         " joints, " + std::to_string(model.ellipsoids().size()) + " link ellipsoids";
}

std::string summarise_perception(const std::string& path) {
  const auto p = perception::load_perception_params(path);
  return std::string("perception: area by ") + perception::to_string(p.area.method) +
         ", planes of at least " + std::to_string(p.planes.min_inliers) + " pixels";
}

std::string summarise_detection(const std::string& path) {
  const auto p = detection::load_detection_params(path);
  return "detection: tunnel width " + format_double(p.tunnel.width.min) + "-" +
         format_double(p.tunnel.width.max) + " m, height " + format_double(p.tunnel.height.min) +
         "-" + format_double(p.tunnel.height.max) + " m";
}

std::string summarise_scenario(const std::string& path) {
  const experiment::Scenario s = experiment::load_scenario(path);
  const experiment::LoadedScenario loaded = experiment::load_all(s);
  // The protocol can make a start: its first is made (an error names why it cannot).
  const experiment::StartPose first = experiment::start_pose(loaded, 0);
  return "scenario '" + s.name + "': scene '" + loaded.scene.name + "', base '" +
         loaded.scenario.base + "', " + std::to_string(s.start_count()) + " starts (" +
         experiment::to_string(s.starts.kind) + ", the first in " + std::to_string(first.draws) +
         " draws), c_max " + std::to_string(s.c_max) + ", noise " + s.noise->name() +
         ", SFNN objective " + s.exploration.objective;
}

std::string summarise_experiment(const std::string& path) {
  const experiment::RunConfig c = experiment::load_run_config(path);
  int trials = 0;
  for (const experiment::RunMap& map : experiment::run_maps(c)) {
    for (const experiment::Variant& v : c.variants) trials += v.runs_on(map.label) ? map.starts : 0;
    // A family map's scenario is first loaded on a drawn scene here (its base, its grid).
    if (!map.entry->family_file.empty()) experiment::load_all(map.scenario);
  }
  return "experiment '" + c.name + "': " + std::to_string(c.maps.size()) + " maps, " +
         std::to_string(c.variants.size()) + " strategies or variants, " + std::to_string(trials) +
         " trials";
}

std::string summarise_thresholds(const std::string& path) {
  return "thresholds: " + std::to_string(experiment::load_thresholds(path).size()) + " bounds";
}

std::string summarise_ground_truth(const std::string& path) {
  const auto truth = world::read_ground_truth(ConfigNode::parse_file(path));
  return "ground truth: " + std::to_string(truth.parts.size()) + " parts";
}

const std::vector<ConfigKind>& config_kinds() {
  static const std::vector<ConfigKind> kKinds = {
      {"scene", summarise_scene},
      {"family", summarise_family},
      {"camera", summarise_camera},
      {"noise", summarise_noise},
      {"robot", summarise_robot},
      {"perception", summarise_perception},
      {"detection", summarise_detection},
      {"scenario", summarise_scenario},
      {"experiment", summarise_experiment},
      {"thresholds", summarise_thresholds},
      {"ground_truth", summarise_ground_truth},
  };
  return kKinds;
}

std::string validate_file(const std::string& path) {
  const ConfigNode root = ConfigNode::parse_file(path);
  std::string known;
  for (const auto& kind : config_kinds())
    known += std::string(known.empty() ? "" : ", ") + kind.top_key;
  if (root.kind() == ConfigNode::Kind::kMap) {
    const MapReader top(root);
    for (const auto& kind : config_kinds()) {
      if (top.has(kind.top_key)) return kind.check(path);
    }
  }
  root.fail_expected("a config file with one of the top-level keys " + known);
}

}  // namespace

void add_validate_command(CLI::App& app) {
  auto files = std::make_shared<std::vector<std::string>>();
  CLI::App* command = app.add_subcommand(
      "validate",
      "Check config files (scene, camera, noise, robot, perception, detection, scenario, "
      "experiment, thresholds, ground truth) strictly");
  command->add_option("files", *files, "YAML files")->required();
  command->callback([files] {
    for (const auto& file : *files) log_info(file + ": ok, " + validate_file(file));
  });
}

}  // namespace sfnn::app

// Fuzz target: the strict YAML reader with every kind of config file the CLI reads. The input is
// one YAML file; its top-level key picks the loader, exactly as `sfnn-bench validate` does, and
// the loader reads it from disk as the CLI would. Where a kind has a writer, what was read is
// written, read back and written again: the two texts must be equal.

#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "core/config.h"
#include "core/log.h"
#include "detection/detection_params.h"
#include "fuzz/fuzz_support.h"
#include "perception/perception_params.h"
#include "robot/robot_model.h"
#include "sensor/camera.h"
#include "sensor/noise.h"
#include "simulation/scenario.h"
#include "study/run_config.h"
#include "study/thresholds.h"
#include "world/ground_truth.h"
#include "world/scene.h"

namespace sfnn::fuzz {
namespace {

const char* const kName = "fuzz.yaml";

// Written, read back, written again: equal, or the writer and reader disagree.
template <typename Read, typename Write>
void require_round_trip(const std::string& kind, const std::string& path, Read read, Write write) {
  const std::string first = write(read(path));
  std::string again;
  try {
    again = write(read(write_scratch_file("round-trip.yaml", first)));
  } catch (const Error& e) {
    finding(kind + " written cannot be read back: " + e.what() + "\n" + first);
  }
  require(first == again,
          kind + " written, read back and written again differs:\n" + first + "\n---\n" + again);
}

void check_scene(const std::string& path) {
  const world::Scene scene = world::load_scene(path);
  for (const std::uint16_t part : scene.mesh.triangle_part) {
    require(part <= scene.truth.parts.size(), "every triangle's part is a ground-truth part");
  }
  require(scene.reach_problem(scene.default_view.eye).empty(), "the default eye is in reach");
  for (const world::BaseSite& base : scene.bases) {
    require(scene.reach_problem(base.point).empty(), "every base point is in reach");
  }
}

struct Kind {
  const char* top_key;
  std::function<void(const std::string& path)> check;
};

const std::vector<Kind>& kinds() {
  static const std::vector<Kind> kKinds = {
      {"scene", check_scene},
      {"camera",
       [](const std::string& path) {
         require_round_trip(
             "camera", path, sensor::load_intrinsics,
             [](const sensor::Intrinsics& k) { return sensor::camera_yaml(k, Pose::Identity()); });
       }},
      {"noise", [](const std::string& path) { sensor::load_noise_model(path); }},
      {"robot", [](const std::string& path) { robot::load_robot_config(path); }},
      {"perception",
       [](const std::string& path) {
         require_round_trip("perception", path, perception::load_perception_params,
                            perception::perception_params_yaml);
       }},
      {"detection",
       [](const std::string& path) {
         require_round_trip("detection", path, detection::load_detection_params,
                            detection::detection_params_yaml);
       }},
      {"scenario", [](const std::string& path) { experiment::load_scenario(path); }},
      {"experiment", [](const std::string& path) { experiment::load_run_config(path); }},
      {"thresholds", [](const std::string& path) { experiment::load_thresholds(path); }},
      {"ground_truth",
       [](const std::string& path) {
         require_round_trip(
             "ground truth", path,
             [](const std::string& p) {
               return world::read_ground_truth(ConfigNode::parse_file(p));
             },
             world::ground_truth_to_yaml);
       }},
  };
  return kKinds;
}

void check_config(const std::string& text) {
  const std::string path = write_scratch_file(kName, text);
  const ConfigNode root = ConfigNode::parse_file(path);
  if (root.kind() != ConfigNode::Kind::kMap) return;
  const MapReader top(root);
  for (const Kind& kind : kinds()) {
    if (top.has(kind.top_key)) return kind.check(path);
  }
}

}  // namespace
}  // namespace sfnn::fuzz

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return sfnn::fuzz::fuzz_one(data, size, sfnn::fuzz::check_config,
                              {sfnn::fuzz::kName, sfnn::fuzz::scratch_folder()});
}

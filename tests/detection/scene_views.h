#pragma once

// One rendered, perceived and detected view of a scene, for the detection tests.

#include <string>

#include "detection/detector.h"
#include "perception/perception.h"
#include "sensor/noise.h"
#include "sensor/ray_caster.h"
#include "support/test_support.h"
#include "world/scene.h"

namespace sfnn::test {

struct DetectedView {
  world::Scene scene;
  sensor::Scan scan;
  perception::PlaneFrame frame;
  detection::FrameDetection found;
};

// `eye` == `target` means the scene's default view.
inline DetectedView detect_view(const std::string& scene_name, Vec3 eye, Vec3 target,
                                const std::string& noise = "none", std::uint64_t seed = 1) {
  DetectedView d;
  d.scene = world::load_scene(source_path("scenes/" + scene_name + ".yaml"));
  if (eye == target) {
    eye = d.scene.default_view.eye;
    target = d.scene.default_view.target;
  }
  const sensor::RayCaster caster(d.scene.mesh);
  d.scan = caster.render(sensor::Intrinsics::structure_sensor(), look_at(eye, target), 1);
  sensor::make_noise_model(noise)->apply(d.scan, seed);
  perception::Perception perception({}, 1);
  d.frame = perception.process(d.scan.image);
  d.found = detection::detect(d.frame, detection::DetectionParams{});
  return d;
}

inline DetectedView detect_default_view(const std::string& scene_name,
                                        const std::string& noise = "none") {
  return detect_view(scene_name, Vec3::Zero(), Vec3::Zero(), noise);
}

}  // namespace sfnn::test

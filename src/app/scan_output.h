#pragma once

#include <cstdint>
#include <string>

#include "sensor/scan.h"
#include "world/scene.h"

namespace sfnn::app {

struct ScanProvenance {
  std::string scene_file;
  std::string scene_name;
  std::string noise;
  std::uint64_t seed = 0;
};

// Writes depth.png, depth_preview.png, labels.png, labels_preview.png, cloud.pcd, camera.yaml and
// scan.yaml (provenance and the pixel count of every part seen) into `dir`.
void write_scan_outputs(const sensor::Scan& scan, const world::Scene& scene,
                        const ScanProvenance& provenance, const std::string& dir);

}  // namespace sfnn::app

#pragma once

// The files of one view, written here only:
//   `scan`:    depth.png, depth_preview.png, labels.png, labels_preview.png, cloud.pcd,
//              camera.yaml, scan.yaml
//   `detect`:  planes.csv, planes.png, detection.yaml, timing.yaml
//   a trial that keeps its scans: scan_NN_depth.png, scan_NN_depth_preview.png,
//              scan_NN_planes.png

#include <cstdint>
#include <string>

#include "sensor/scan.h"
#include "simulation/view_pipeline.h"
#include "world/scene.h"

namespace sfnn::experiment {

// What made the view, as recorded in detection.yaml.
struct ViewProvenance {
  std::string scene_file;
  std::string robot;  // "" when the camera is not the robot's
  std::string q_deg;  // the robot's joint angles as given, when it is
  std::string noise;  // the noise model's name
  std::uint64_t seed = 0;
  std::string sweep;       // the sweep folder a replayed view comes from, "" otherwise
  std::int64_t view = -1;  // its view index
};

// planes.csv: one row per plane (id, point, normal, offset, area, both areas, inliers, rms).
std::string planes_csv(const perception::PlaneFrame& frame);
// planes.png: planes over the depth preview, the fitted manhole ellipse, a caption.
void write_planes_png(const sensor::DepthImage& image, const perception::PlaneFrame& frame,
                      const detection::FrameDetection& detection, const std::string& path);
// detection.yaml: the detections, each with the truth's verdict.
std::string detection_yaml(const ViewProvenance& provenance, const world::Scene& scene,
                           const ViewResult& view);
// timing.yaml: wall-clock times of the view's stages, apart from the results so that those are
// the same bytes on every run.
std::string timing_yaml(const ViewResult& view);

// What made a scan, as recorded in scan.yaml.
struct ScanProvenance {
  std::string scene_file;
  std::string scene_name;
  std::string noise;
  std::uint64_t seed = 0;
};

// `prefix` + depth.png (16-bit millimetres) and depth_preview.png (8-bit, near bright).
void write_depth_pictures(const sensor::DepthImage& image, const std::string& prefix);

// `scan`'s seven files into `dir`: the depth pictures, the part labels and their preview, the
// cloud, the camera, and scan.yaml (provenance and the pixel count of every part seen; last).
void write_scan_files(const sensor::Scan& scan, const world::Scene& scene,
                      const ScanProvenance& provenance, const std::string& dir);

// `detect`'s four into `dir` (created if needed).
void write_view_report(const ViewProvenance& provenance, const world::Scene& scene,
                       const ViewResult& view, const std::string& dir);

}  // namespace sfnn::experiment

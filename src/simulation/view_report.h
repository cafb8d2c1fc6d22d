#pragma once

// The files `detect` writes for one view: planes.csv, planes.png, detection.yaml, timing.yaml.

#include <cstdint>
#include <string>

#include "simulation/view_pipeline.h"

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

// Writes all four into `dir` (created if needed).
void write_view_report(const ViewProvenance& provenance, const world::Scene& scene,
                       const ViewResult& view, const std::string& dir);

}  // namespace sfnn::experiment

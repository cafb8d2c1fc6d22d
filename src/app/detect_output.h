#pragma once

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "detection/detection_params.h"
#include "detection/detector.h"
#include "detection/scoring.h"
#include "perception/perception_params.h"
#include "perception/plane.h"
#include "sensor/scan.h"
#include "world/scene.h"

namespace sfnn::app {

// The perception and detection configs of `detect` and `detect-sweep`: the built-in defaults
// (equal to configs/perception.yaml and configs/detection.yaml) unless a file is given.
struct PipelineOptions {
  std::string perception_config;
  std::string detection_config;

  void add_to(CLI::App& command);
  perception::PerceptionParams perception() const;
  detection::DetectionParams detection() const;
};

// planes.csv: one row per plane (id, point, normal, offset, area, both areas, inliers, rms).
std::string planes_csv(const perception::PlaneFrame& frame);

// planes.png: planes over the depth preview, the fitted manhole ellipse, a caption.
void write_planes_png(const sensor::DepthImage& image, const perception::PlaneFrame& frame,
                      const detection::FrameDetection& detection, const std::string& path);

// The truth's verdict on one frame's detections.
struct FrameScores {
  detection::Visibility visibility;
  bool has_tunnel = false;  // the scene's truth has a tunnel
  detection::TunnelScore tunnel;
  bool manhole_scored = false;  // the detection has a centre and the scene has a manhole
  detection::ManholeScore manhole;
};
FrameScores score_frame(const sensor::Scan& scan, const world::Scene& scene,
                        const detection::FrameDetection& detection);

}  // namespace sfnn::app

#pragma once

// Scoring of detections against ground truth. Only the benchmark harness (the CLI, tests) uses
// this: the detectors never include it, nor anything of world/.

#include <array>
#include <cstddef>
#include <vector>

#include "detection/manhole_detector.h"
#include "detection/tunnel_detector.h"
#include "sensor/scan.h"
#include "world/ground_truth.h"

namespace sfnn::detection {

// A detection with a larger size error (relative) or centre error is a false detection.
constexpr double kMaxSizeError = 0.10;
constexpr double kMaxCentreError = 0.10;  // m

struct TunnelScore {
  double width_error = 0.0;       // |w - w_gt| / w_gt, the pairs matched to the truth by direction
  double height_error = 0.0;      // |h - h_gt| / h_gt
  double size_error = 0.0;        // the larger of the two
  double axis_angle_error = 0.0;  // rad, between the axes (either sense)
  double centre_error = 0.0;      // m, from the detected centre to the true centre line
  bool correct = false;           // found, size_error <= 10 %, centre_error <= 0.1 m
};
// Scores a detection that was found (the errors of a non-found one are still computed).
TunnelScore score_tunnel(const TunnelDetection& detection, const world::GtTunnel& truth);

struct ManholeScore {
  int manhole = -1;                 // index of the nearest true manhole; -1: the scene has none
  double size_error = 0.0;          // the larger relative error of the two semi-axes
  double centre_error = 0.0;        // m, to the true centre (mid-thickness of the plate)
  double axis_angle_error = 0.0;    // rad, between the major axes (either sense)
  double normal_angle_error = 0.0;  // rad, between the plate normals (either sense)
  bool correct = false;             // found, size_error <= 10 %, centre_error <= 0.1 m
};
// Scores a detection that has a centre (found or candidate) against the nearest true manhole.
ManholeScore score_manhole(const ManholeDetection& detection,
                           const std::vector<world::GtManhole>& truth);

// What the ground truth says a scan shows, for recall.
struct Visibility {
  // Pixels with depth on each wall: +width_axis, -width_axis, +height, -height normals.
  std::array<std::size_t, 4> wall_pixels{};
  bool tunnel = false;  // every wall covers at least 1 % of the image
  int manhole = -1;     // index of a manhole wholly in view, else -1
};
Visibility visible_features(const sensor::Scan& scan, const world::GroundTruth& truth);

}  // namespace sfnn::detection

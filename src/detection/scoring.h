#pragma once

// Scoring of detections against ground truth. Only the benchmark harness (experiment, the CLI,
// tests) uses this: the detectors never include it, nor anything of world/.

#include <array>
#include <cstddef>
#include <vector>

#include "detection/detector.h"
#include "detection/manhole_detector.h"
#include "detection/tunnel_detector.h"
#include "sensor/scan.h"
#include "world/ground_truth.h"

namespace sfnn::detection {

// A detection is correct when all of its errors are within these bounds. The angles follow from
// the centre bound: 3 degrees turn a line by 0.1 m at 2 m, the middle of the camera's range, so
// an axis or a plate normal off by more would put the template's far end outside the 0.1 m a
// centre may be off by.
constexpr double kMaxSizeError = 0.10;      // relative
constexpr double kMaxCentreError = 0.10;    // m
constexpr double kMaxAxisErrorDeg = 3.0;    // tunnel axis
constexpr double kMaxNormalErrorDeg = 3.0;  // manhole plate normal

// A frame's detections moved by T (world to world): the robot places them by the camera pose its
// own kinematics give, and scoring moves them by X_WC(real) X_WC(believed)^-1 so that they are
// judged from where the camera really was. The joints' encoder error is the robot's belief about
// its pose, not the detector's; the detector only ever sees the image.
FrameDetection moved(const FrameDetection& detection, const Pose& T);

struct TunnelScore {
  double width_error = 0.0;       // |w - w_gt| / w_gt, the pairs matched to the truth by direction
  double height_error = 0.0;      // |h - h_gt| / h_gt
  double size_error = 0.0;        // the larger of the two
  double axis_angle_error = 0.0;  // rad, between the axes (either sense)
  double centre_error = 0.0;      // m, from the detected centre to the true centre line
  bool correct = false;           // found and every error within its bound
};
// Scores a detection that was found (the errors of a non-found one are still computed).
TunnelScore score_tunnel(const TunnelDetection& detection, const world::GtTunnel& truth);

struct ManholeScore {
  int manhole = -1;                 // index of the nearest true manhole; -1: the scene has none
  double size_error = 0.0;          // the larger relative error of the two semi-axes
  double centre_error = 0.0;        // m, to the true centre (mid-thickness of the plate)
  double axis_angle_error = 0.0;    // rad, between the major axes (either sense)
  double normal_angle_error = 0.0;  // rad, between the plate normals (either sense)
  bool correct = false;             // found and size, centre and normal within their bounds
};
// Scores a detection that has a centre (found or candidate) against the nearest true manhole.
ManholeScore score_manhole(const ManholeDetection& detection,
                           const std::vector<world::GtManhole>& truth);

// Bounds that need no render, for the simulator's searches of views (start_protocol): false
// when no detection from a camera at X_WC can be scored correct, because what such a detection
// must have measured lies outside the view, the image's pixel rays between min_range and
// max_range. True says nothing: render and score. They use the bounds above: a correct tunnel's
// wall pair may be off its true walls by kMaxSizeError of the span and kMaxCentreError, a correct
// manhole's outline by kMaxSizeError of its size and kMaxCentreError; each band is widened by
// kBoundSlack more. The camera must be inside the tunnel's cross-section for the tunnel's bound,
// whose walls are closed plates, so that what the camera sees of a wall lies inside it.
constexpr double kBoundSlack = 0.05;  // m
bool tunnel_may_be_correct(const Pose& X_WC, const sensor::Intrinsics& k,
                           const world::GtTunnel& tunnel);
bool manhole_may_be_correct(const Pose& X_WC, const sensor::Intrinsics& k,
                            const world::GtManhole& manhole);

// The walls of a tunnel in Visibility's order: along +width_axis, -width_axis, +height, -height
// (the direction each wall's inner face looks to).
constexpr int kWalls = 4;
const char* wall_name(int wall);  // "width_plus", "width_minus", "height_plus", "height_minus"

// What the ground truth says a view shows, for recall. Judged on the ideal (noise-free) render
// of the view, so that a view whose walls the sensor's dropouts erased still counts as one that
// shows the feature: missing it is the detector's (and the sensor's) failure.
struct Visibility {
  // Area of each wall's plates in view with a reading, m^2 (each pixel's footprint on its plate).
  std::array<double, kWalls> wall_area{};
  std::array<std::size_t, kWalls> wall_pixels{};  // and the pixels
  bool tunnel = false;  // every wall shows at least the pipeline's minimum area and pixels
  // Per true manhole: wholly in view, its ring seen on its own plate.
  std::vector<bool> manhole_in_view;
  int manhole = -1;  // the nearest manhole wholly in view, else -1
};

// The least a wall must show for the pipeline to use it, by its own parameters: the tunnel
// detector's minimum wall area (TunnelParams::min_wall_area) and perception's minimum plane
// (PerceptionParams::Planes::min_inliers pixels).
struct WallMinimum {
  double area = 0.15;  // m^2
  std::size_t pixels = 1500;
};

// `ideal` must be the noise-free render (labels and depth of what each ray hit first). A manhole
// is wholly in view when points around its hole, 10 % outside its edge, all project into the
// image and at least 90 % of them show that manhole's plate at the point's own depth (a point
// whose ray hits another plate first, such as a nearer diaphragm, does not count).
Visibility visible_features(const sensor::Scan& ideal, const world::GroundTruth& truth,
                            const WallMinimum& minimum);

}  // namespace sfnn::detection

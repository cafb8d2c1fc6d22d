#pragma once

#include <optional>

#include "detection/detection_params.h"
#include "detection/manhole_detector.h"
#include "detection/tunnel_detector.h"
#include "perception/plane.h"

namespace sfnn::detection {

// Wall-clock time of each detector for one frame, milliseconds.
struct DetectionTimes {
  double tunnel = 0.0;
  double manhole = 0.0;
};

struct FrameDetection {
  TunnelDetection tunnel;
  ManholeDetection manhole;
  DetectionTimes times;

  // The paper's stopping rule: the key feature (the tunnel, or a manhole plate) is found.
  bool key_feature_found() const { return tunnel.found() || manhole.found(); }
};

// Runs both detectors on one frame's planes (and their pixel masks). The manhole plate is looked
// for across the tunnel found in this frame, else across `known_tunnel_axis` (from an earlier
// frame), else across the view. Sees only the PlaneFrame: never ground truth.
FrameDetection detect(const perception::PlaneFrame& frame, const DetectionParams& params,
                      const std::optional<Vec3>& known_tunnel_axis = std::nullopt);

}  // namespace sfnn::detection

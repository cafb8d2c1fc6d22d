#pragma once

// The start scan's products, shared by the episodes that start alike: a run's trials of one
// start on one map, one per strategy, take the same start scan (the noise of scan 0 is keyed by
// the start, not the strategy). The first episode to perceive, detect and map it keeps what it
// made; the others, finding the very bytes of that image at that pose, take those instead of
// computing them again. Whoever makes a SharedStart vouches that its episodes have the same
// setup but the strategy (the prior map, the perception, detection and map parameters).

#include <memory>
#include <mutex>

#include "detection/detector.h"
#include "mapping/occupancy_map.h"
#include "perception/perception.h"
#include "sensor/scan.h"

namespace sfnn::exploration {

class SharedStart {
 public:
  // When `image` is the kept image (the same pose and depths), gives the kept frame, detections
  // and map (after the prior and the scan) and returns true; otherwise false.
  bool take(const sensor::DepthImage& image, perception::PlaneFrame& frame,
            detection::FrameDetection& found, mapping::OccupancyMap& map) const;
  // Keeps them, unless another episode has.
  void keep(const sensor::DepthImage& image, const perception::PlaneFrame& frame,
            const detection::FrameDetection& found, const mapping::OccupancyMap& map);
  bool kept() const;
  int taken() const;  // how many episodes took the kept products

 private:
  mutable std::mutex mutex_;
  bool kept_ = false;
  mutable int taken_ = 0;
  sensor::DepthImage image_;
  perception::PlaneFrame frame_;
  detection::FrameDetection found_;
  std::unique_ptr<mapping::OccupancyMap> map_;
};

}  // namespace sfnn::exploration

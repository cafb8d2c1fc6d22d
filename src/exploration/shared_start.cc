#include "exploration/shared_start.h"

namespace sfnn::exploration {
namespace {

bool same_image(const sensor::DepthImage& a, const sensor::DepthImage& b) {
  return a.X_WC.matrix() == b.X_WC.matrix() && a.width() == b.width() && a.height() == b.height() &&
         a.depth == b.depth;
}

}  // namespace

bool SharedStart::take(const sensor::DepthImage& image, perception::PlaneFrame& frame,
                       detection::FrameDetection& found, mapping::OccupancyMap& map) const {
  const std::lock_guard<std::mutex> lock(mutex_);
  if (!kept_ || !same_image(image, image_)) return false;
  frame = frame_;
  found = found_;
  map.assign(*map_);
  ++taken_;
  return true;
}

void SharedStart::keep(const sensor::DepthImage& image, const perception::PlaneFrame& frame,
                       const detection::FrameDetection& found, const mapping::OccupancyMap& map) {
  const std::lock_guard<std::mutex> lock(mutex_);
  if (kept_) return;
  image_ = image;
  frame_ = frame;
  found_ = found;
  map_ = map.clone();
  kept_ = true;
}

bool SharedStart::kept() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return kept_;
}

int SharedStart::taken() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return taken_;
}

}  // namespace sfnn::exploration

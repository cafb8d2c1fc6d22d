#include "sensor/scan.h"

#include <algorithm>

namespace sfnn::sensor {

std::size_t DepthImage::valid_count() const {
  return static_cast<std::size_t>(
      std::count_if(depth.begin(), depth.end(), [](float d) { return d > 0.0f; }));
}

}  // namespace sfnn::sensor

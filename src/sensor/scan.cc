#include "sensor/scan.h"

#include <algorithm>
#include <cmath>

namespace sfnn::sensor {

std::size_t DepthImage::valid_count() const {
  return static_cast<std::size_t>(
      std::count_if(depth.begin(), depth.end(), [](float d) { return d > 0.0f; }));
}

double Scan::incidence_angle(std::size_t pixel) const {
  return std::acos(std::min(1.0, static_cast<double>(incidence_cos[pixel])));
}

}  // namespace sfnn::sensor

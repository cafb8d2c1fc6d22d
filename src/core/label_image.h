#pragma once

// Label images: one label per pixel, row-major, width x height (the plane labels of a
// perception::PlaneFrame).

#include <cstddef>
#include <cstdint>

namespace sfnn {

// True when pixel (u, v) lies on the image border or has a 4-neighbour with another label: it is
// on the boundary of its region.
inline bool on_region_boundary(const std::int32_t* labels, int width, int height, int u, int v) {
  if (u == 0 || v == 0 || u + 1 == width || v + 1 == height) return true;
  const std::size_t i = static_cast<std::size_t>(v) * width + u;
  const std::int32_t label = labels[i];
  return labels[i - 1] != label || labels[i + 1] != label || labels[i - width] != label ||
         labels[i + width] != label;
}

}  // namespace sfnn

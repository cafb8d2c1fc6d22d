#include "perception/dropouts.h"

#include <omp.h>

#include <algorithm>

#include "core/threads.h"

namespace sfnn::perception {

std::size_t fill_dropouts(const sensor::DepthImage& image, int radius,
                          std::vector<float>* depth_out, std::vector<std::uint8_t>* filled_out,
                          int threads) {
  const int w = image.width(), h = image.height();
  const std::vector<float>& in = image.depth;
  std::vector<float>& depth = *depth_out;
  std::vector<std::uint8_t>& filled = *filled_out;
  depth = in;
  filled.assign(in.size(), 0);
  const auto valid = [&in, w](int u, int v) {
    return in[static_cast<std::size_t>(v) * w + u] > 0.0f;
  };
  // Any valid pixel in rows [v0, v1] x columns [u0, u1].
  const auto any = [&valid](int u0, int u1, int v0, int v1) {
    for (int v = v0; v <= v1; ++v) {
      for (int u = u0; u <= u1; ++u) {
        if (valid(u, v)) return true;
      }
    }
    return false;
  };
  std::size_t count = 0;
  const int team = thread_team(threads);
#pragma omp parallel for num_threads(team) schedule(static) reduction(+ : count)
  for (int v = radius; v < h - radius; ++v) {
    const float* const row = in.data() + static_cast<std::size_t>(v) * w;
    for (int u = radius; u + radius < w; ++u) {
      if (row[u] > 0.0f) continue;  // valid(u, v), the common case, read through the row
      if (!any(u - radius, u - 1, v - 1, v + 1) || !any(u + 1, u + radius, v - 1, v + 1) ||
          !any(u - 1, u + 1, v - radius, v - 1) || !any(u - 1, u + 1, v + 1, v + radius)) {
        continue;
      }
      double sum = 0.0;
      int n = 0;
      float lo = 1e30f, hi = 0.0f;
      for (int dv = -radius; dv <= radius; ++dv) {
        for (int du = -radius; du <= radius; ++du) {
          const float d = in[static_cast<std::size_t>(v + dv) * w + u + du];
          if (d <= 0.0f) continue;
          sum += d;
          ++n;
          lo = std::min(lo, d);
          hi = std::max(hi, d);
        }
      }
      const double mean = sum / n;
      if (hi - lo > 0.1 * mean) continue;
      const std::size_t i = static_cast<std::size_t>(v) * w + u;
      depth[i] = static_cast<float>(mean);
      filled[i] = 1;
      ++count;
    }
  }
  return count;
}

}  // namespace sfnn::perception

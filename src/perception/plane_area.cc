#include "perception/plane_area.h"

#include <omp.h>

#include <algorithm>
#include <cmath>

#include "core/threads.h"
#include "perception/plane.h"

namespace sfnn::perception {

std::vector<double> footprint_areas(const std::vector<std::int32_t>& labels,
                                    const sensor::Intrinsics& k,
                                    const std::vector<RegionFit>& planes, int threads) {
  constexpr int kBlocks = 8;
  const std::size_t n = planes.size();
  std::vector<double> partial(kBlocks * n, 0.0);
  const double pixel = 1.0 / (k.fx * k.fy);
  std::vector<double> ray_x(static_cast<std::size_t>(k.width));
  for (int u = 0; u < k.width; ++u) ray_x[static_cast<std::size_t>(u)] = (u - k.cx) / k.fx;
  const int team = thread_team(threads);
#pragma omp parallel for num_threads(team) schedule(static, 1)
  for (int block = 0; block < kBlocks; ++block) {
    std::vector<double> areas(n, 0.0);  // block-local: no shared cache lines
    for (int v = k.height * block / kBlocks; v < k.height * (block + 1) / kBlocks; ++v) {
      const double ry = (v - k.cy) / k.fy;
      for (int u = 0; u < k.width; ++u) {
        const std::int32_t id = labels[static_cast<std::size_t>(v) * k.width + u];
        if (id == kNoPlane) continue;
        const RegionFit& plane = planes[id];
        const double rx = ray_x[static_cast<std::size_t>(u)];
        const double cosine = plane.normal.x() * rx + plane.normal.y() * ry + plane.normal.z();
        if (std::abs(cosine) < 1e-9) continue;
        const double z = plane.offset / cosine;
        areas[id] += z * z * pixel / std::abs(cosine);
      }
    }
    std::copy(areas.begin(), areas.end(), partial.begin() + block * n);
  }
  std::vector<double> areas(n, 0.0);
  for (int block = 0; block < kBlocks; ++block) {
    for (std::size_t i = 0; i < n; ++i) areas[i] += partial[block * n + i];
  }
  return areas;
}

}  // namespace sfnn::perception

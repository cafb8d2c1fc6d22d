#include "exploration/information_gain.h"

#include <algorithm>
#include <numeric>

namespace sfnn::exploration {

InformationGain::InformationGain(const sensor::Intrinsics& k, int ray_stride) {
  // Ray centres of the stride blocks, so the rays spread evenly over the image.
  const double offset = 0.5 * (ray_stride - 1);
  for (int v = 0; v < k.height; v += ray_stride) {
    for (int u = 0; u < k.width; u += ray_stride) {
      const Vec3 ray =
          k.ray(std::min(u + offset, k.width - 1.0), std::min(v + offset, k.height - 1.0));
      directions_.push_back(ray.normalized());
      lengths_.push_back(k.max_range * ray.norm());  // depth is along the optical axis
    }
  }
  // Ray i * step mod n in turn, step coprime to n and near n / golden ratio: each piece of
  // consecutive rays then samples every part of the image, not a few rows at its top.
  const std::size_t n = directions_.size();
  std::size_t step = std::max<std::size_t>(1, static_cast<std::size_t>(0.618 * n));
  while (std::gcd(step, n) != 1) ++step;
  for (std::size_t i = 0; i < n; ++i) piece_order_.push_back(i * step % n);
}

double InformationGain::gain(const mapping::OccupancyMap& map, const Pose& X_WC) const {
  Partial all;
  count_rest(map, X_WC, all);
  return all.unknown;
}

void InformationGain::count_rest(const mapping::OccupancyMap& map, const Pose& X_WC,
                                 Partial& partial) const {
  while (partial.rays < rays()) count_piece(map, X_WC, partial);
}

double InformationGain::upper_bound(const mapping::OccupancyMap& map, const Pose& X_WC) const {
  const mapping::OccupancyMap::RayOrigin eye = map.ray_origin(X_WC.translation());
  const Mat3 R = X_WC.linear();
  double total = 0.0;
  for (std::size_t i = 0; i < directions_.size(); ++i) {
    total += map.cells_crossed(eye, R * directions_[i], lengths_[i]);
  }
  return total;
}

void InformationGain::count_piece(const mapping::OccupancyMap& map, const Pose& X_WC,
                                  Partial& partial) const {
  const mapping::OccupancyMap::RayOrigin eye = map.ray_origin(X_WC.translation());
  const Mat3 R = X_WC.linear();
  const std::size_t end = std::min(partial.rays + kPieceRays, piece_order_.size());
  for (; partial.rays < end; ++partial.rays) {
    const std::size_t i = piece_order_[partial.rays];
    const mapping::OccupancyMap::RayCells cells =
        map.ray_cells(eye, R * directions_[i], lengths_[i]);
    partial.unknown += cells.unknown;
    partial.crossed += cells.crossed;
  }
}

double InformationGain::full_gain(double cell) const {
  double total = 0.0;
  for (const double length : lengths_) total += length / cell;
  return total;
}

}  // namespace sfnn::exploration

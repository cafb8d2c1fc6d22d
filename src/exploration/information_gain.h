#pragma once

// NN's information gain (after the paper's ref. [5]): how many unknown map cells a candidate
// camera's rays would cross, each ray until the first occupied cell or the camera's depth limit.
// Rays are every ray_stride-th pixel's of every ray_stride-th row.

#include <vector>

#include "core/types.h"
#include "mapping/occupancy_map.h"
#include "sensor/camera.h"

namespace sfnn::exploration {

class InformationGain {
 public:
  InformationGain(const sensor::Intrinsics& intrinsics, int ray_stride);

  double gain(const mapping::OccupancyMap& map, const Pose& X_WC) const;
  // At least gain(): the cells the rays cross to the grid's edge or the depth limit, as if every
  // one were unknown and none occupied. A few per cent of gain()'s cost.
  double upper_bound(const mapping::OccupancyMap& map, const Pose& X_WC) const;
  // The gain of a camera looking into wholly unknown space (every ray crossing unknown cells to
  // the far range), against which thresholds are set.
  double full_gain(double cell) const;
  std::size_t rays() const { return directions_.size(); }

  // The gain counted a piece of rays at a time, so that a candidate that cannot win is given up
  // before all its rays are walked: after each piece, the unknown cells of the rays counted plus
  // the cells the rest cross (upper_bound()'s count of them) bound the gain from above, and
  // equal it once every ray is counted. Each piece spreads over the whole image.
  struct Partial {
    std::size_t rays = 0;  // counted so far
    double unknown = 0.0;  // their unknown cells
    double crossed = 0.0;  // the cells they cross (their share of upper_bound())
    // The gain's bound so far: `bound` (the camera's upper_bound()) less what the counted rays
    // fell short of it. Whole numbers far below 2^53: exact in any order.
    double upper(double bound) const { return bound - crossed + unknown; }
  };
  static constexpr std::size_t kPieceRays = 60;
  // Counts the next piece into `partial`.
  void count_piece(const mapping::OccupancyMap& map, const Pose& X_WC, Partial& partial) const;
  // Counts every piece left; `partial.unknown` is then the gain.
  void count_rest(const mapping::OccupancyMap& map, const Pose& X_WC, Partial& partial) const;

 private:
  std::vector<Vec3> directions_;          // unit, camera frame
  std::vector<double> lengths_;           // to the depth limit along each, m
  std::vector<std::size_t> piece_order_;  // the rays in the order the pieces count them
};

}  // namespace sfnn::exploration

#pragma once

// The robot's occupancy map: a dense grid of cubic cells, each unknown, free or occupied, built
// from its own depth images only. A scan is integrated by 3D DDA (Amanatides and Woo 1987) along
// the ray of every (ray_stride-th) pixel, with OctoMap's sensor model (Hornung et al. 2013):
// log-odds updates, clamped, each cell updated once per scan (a hit wins over a miss in the same
// scan), so that one noisy scan can neither erase a wall nor punch a hole in it.
//
// What a pixel says:
// - a valid reading at depth d: the cells from the camera centre to the hit are free (the space
//   before the 0.4 m near range included: light crossed it), the cell of the hit is occupied;
// - no reading (0): nothing. A structured-light camera drops pixels on grazing or rusty surfaces
//   and on surfaces nearer than its near range, so an invalid pixel is no evidence of free space;
//   carving it to the far range would punch holes in the walls the camera sees at grazing
//   incidence.

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "core/config.h"
#include "core/name_table.h"
#include "core/params.h"
#include "core/types.h"
#include "sensor/scan.h"

namespace sfnn::mapping {

enum class CellState : std::uint8_t { kUnknown = 0, kFree = 1, kOccupied = 2 };
const NameTable<CellState>& cell_states();
const char* to_string(CellState state);

struct MapParams {
  // Cell edge, m. 0.02 m against the 0.07 m semi-axes of the links' ellipsoids: eq. 13 tests
  // cell centres, and a surface through a cell lies within half its diagonal (0.017 m) of the
  // centre, so the safety check grows each ellipsoid by that much (a quarter of its smallest
  // semi-axis at this size, two thirds at 0.05 m, which would keep the 1.3 m robot from most of a
  // 1.5 m tunnel).
  double resolution = 0.02;
  // The grid spans the environment's bounds grown by this much, m.
  double margin = 0.2;
  // OctoMap's default sensor model: probability of a cell given a hit / a miss, the clamping
  // bounds and the occupancy threshold.
  double p_hit = 0.7;
  double p_miss = 0.4;
  double p_min = 0.12;
  double p_max = 0.97;
  double p_occupied = 0.5;
  // Every ray_stride-th pixel of every ray_stride-th row is integrated. A 0.02 m cell facing the
  // camera spans at least 3.3 pixels anywhere within 3.5 m, so a stride of 2 still sends a ray
  // into every such cell, for a quarter of the work. (On a wall seen at grazing incidence, below
  // about 15 degrees, even neighbouring pixels land more than a cell apart; the cells between
  // stay unknown or are freed by the rays that pass them, and what lies behind stays unknown.)
  int ray_stride = 2;

  // "" when usable, else the field at fault and what was expected.
  std::string check() const;
};

// The cell edge's rule, for the `map:` section and a run config's variants alike.
inline NumberRule resolution_rule() { return NumberRule::between(0.002, 1.0, "metres"); }

// MapParams' keys and rules, listed once: the reader and check() both walk it (core/params.h).
template <typename Fields>
void fields(MapParams& p, Fields& f) {
  f.number("resolution", p.resolution, resolution_rule());
  f.number("margin", p.margin, NumberRule::between(0.0, 10.0, "metres"));
  const NumberRule probability{"a probability strictly between 0 and 1", 0.0, 1.0, true, true};
  f.number("p_hit", p.p_hit, probability);
  f.number("p_miss", p.p_miss, probability);
  f.number("p_min", p.p_min, probability);
  f.number("p_max", p.p_max, probability);
  f.number("p_occupied", p.p_occupied, probability);
  f.integer("ray_stride", p.ray_stride, NumberRule::between(1, 64, "pixels"));
  f.require(p.p_hit > 0.5, "p_hit", "a probability above 0.5 (a hit is evidence of occupancy)");
  f.require(p.p_miss < 0.5, "p_miss", "a probability below 0.5 (a miss is evidence of free space)");
  f.require(p.p_min < p.p_occupied && p.p_occupied < p.p_max, "p_occupied",
            "a threshold between p_min and p_max");
}

MapParams read_map_params(const ConfigNode& node);

// Integer cell coordinates.
using CellIndex = Eigen::Vector3i;

// Where a map's cells lie: cell (0, 0, 0)'s corner, the cell edge and the cells per axis.
struct GridGeometry {
  Vec3 origin = Vec3::Zero();
  double cell = 0.0;
  CellIndex dims = CellIndex::Zero();
};
// The most cells a map may have (README "Limits"): 5 bytes a cell, so about 1.3 GB.
constexpr double kMaxMapCells = 268435456.0;  // 2^28

// The grid over `bounds` grown by params.margin, as OccupancyMap lays it out. Throws
// std::invalid_argument for bad params, empty bounds or more than kMaxMapCells cells.
GridGeometry grid_geometry(const Eigen::AlignedBox3d& bounds, const MapParams& params);

class OccupancyMap {
 public:
  // A grid over `bounds` grown by params.margin. Throws std::invalid_argument for bad params or
  // a grid of more than kMaxMapCells cells.
  OccupancyMap(const Eigen::AlignedBox3d& bounds, const MapParams& params = {});
  ~OccupancyMap();
  OccupancyMap(const OccupancyMap&) = delete;
  OccupancyMap& operator=(const OccupancyMap&) = delete;

  const MapParams& params() const { return params_; }
  GridGeometry geometry() const { return {origin_, params_.resolution, dims_}; }
  double resolution() const { return params_.resolution; }
  const Vec3& origin() const { return origin_; }  // corner of cell (0, 0, 0)
  const CellIndex& dims() const { return dims_; }
  std::size_t cell_count() const { return state_.size(); }

  // Whether a map built from `bounds` and `params` would have this one's grid and sensor model,
  // so that clear() makes this map that one.
  bool same_grid(const Eigen::AlignedBox3d& bounds, const MapParams& params) const;
  // Every cell unknown again, as the map was built: its memory is kept (a new map of a large grid
  // costs its allocation's page faults). The scan marks need nothing: apply_marks clears what
  // integrate set.
  void clear();

  // Integrates one depth image taken from image.X_WC. threads <= 0: OpenMP's default. The map
  // afterwards is the same for any thread count.
  void integrate(const sensor::DepthImage& image, int threads = 0);

  // Marks as free, with the clamped free log-odds, every cell whose centre satisfies `inside`
  // among the cells overlapping `box` (prior knowledge: where the robot's body is or has been).
  template <typename Inside>
  void mark_free(const Eigen::AlignedBox3d& box, Inside&& inside);
  // The same with the clamped occupied log-odds (known structure).
  template <typename Inside>
  void mark_occupied(const Eigen::AlignedBox3d& box, Inside&& inside);

  // Queries. Points outside the grid are unknown.
  bool contains(const Vec3& p) const;
  CellIndex cell_of(const Vec3& p) const;  // may be outside the grid
  Vec3 centre_of(const CellIndex& c) const;
  bool in_grid(const CellIndex& c) const;
  CellState state(const CellIndex& c) const;
  CellState state_at(const Vec3& p) const { return state(cell_of(p)); }
  float log_odds(const CellIndex& c) const;

  // Calls visit(centre, state) for every cell that is not free among those overlapping `box`
  // (cells outside the grid count as unknown and are visited too); stops early when visit
  // returns false. For the safety check of eq. 13.
  template <typename Visit>
  void for_each_non_free(const Eigen::AlignedBox3d& box, Visit&& visit) const;

  // Unknown cells a ray from `origin` along unit `direction` crosses before the first occupied
  // cell or `max_range` (NN's information gain). Cells outside the grid end the ray.
  int unknown_crossings(const Vec3& origin, const Vec3& direction, double max_range) const;

  std::array<std::size_t, 3> counts() const;  // unknown, free, occupied

  // Binary PLY of the occupied cells' centres (grey) and, with `frontier`, the unknown cells
  // next to a free cell (orange), as a point cloud MeshLab, CloudCompare and Open3D open.
  std::string ply(bool frontier) const;

 private:
  static constexpr int kBlock = 8;  // cells per block edge, for skipping free space

  std::size_t linear(const CellIndex& c) const {
    return (static_cast<std::size_t>(c.z()) * dims_.y() + c.y()) * dims_.x() + c.x();
  }
  std::size_t block_of(const CellIndex& c) const {
    return (static_cast<std::size_t>(c.z() / kBlock) * blocks_.y() + c.y() / kBlock) * blocks_.x() +
           c.x() / kBlock;
  }
  void set_state(std::size_t index, const CellIndex& c, CellState next);
  // Amanatides and Woo's traversal of the cells from `a` (grid coordinates, cell units from the
  // origin; inside the grid) towards `b`, clipped to the grid: visit(index, last) for each cell
  // in order, `last` for the final one; a visit returning false stops the walk. Returns true
  // when `b` lies inside the grid, so that the last cell holds it.
  template <typename Visit>
  bool walk(const Vec3& a, const Vec3& b, Visit&& visit) const;
  template <typename Inside>
  void mark(const Eigen::AlignedBox3d& box, Inside&& inside, CellState state);
  void apply_marks(const CellIndex& lo, const CellIndex& hi, int threads);

  MapParams params_;
  Vec3 origin_ = Vec3::Zero();
  CellIndex dims_ = CellIndex::Zero();
  CellIndex blocks_ = CellIndex::Zero();
  float l_hit_ = 0, l_miss_ = 0, l_min_ = 0, l_max_ = 0, l_occupied_ = 0;
  std::vector<float> log_odds_;
  std::vector<CellState> state_;
  std::vector<std::uint16_t> block_non_free_;  // cells of each block that are not free
  // Marks of the scan being integrated, set by any thread (relaxed stores of a constant).
  std::unique_ptr<std::atomic<std::uint8_t>[]> free_mark_;
  std::unique_ptr<std::atomic<std::uint8_t>[]> hit_mark_;
};

// ---------------------------------------------------------------------------------------------

template <typename Inside>
void OccupancyMap::mark(const Eigen::AlignedBox3d& box, Inside&& inside, CellState state) {
  const CellIndex lo = cell_of(box.min()).cwiseMax(CellIndex::Zero());
  const CellIndex hi = cell_of(box.max()).cwiseMin(dims_ - CellIndex::Ones());
  for (int z = lo.z(); z <= hi.z(); ++z) {
    for (int y = lo.y(); y <= hi.y(); ++y) {
      for (int x = lo.x(); x <= hi.x(); ++x) {
        const CellIndex c(x, y, z);
        const std::size_t i = linear(c);
        const float l = state == CellState::kFree ? l_min_ : l_max_;
        // Already so marked (overlapping regions, as a body's sweep makes): nothing to test.
        if (state_[i] == state && log_odds_[i] == l) continue;
        if (!inside(centre_of(c))) continue;
        log_odds_[i] = l;
        set_state(i, c, state);
      }
    }
  }
}

template <typename Inside>
void OccupancyMap::mark_free(const Eigen::AlignedBox3d& box, Inside&& inside) {
  mark(box, inside, CellState::kFree);
}

template <typename Inside>
void OccupancyMap::mark_occupied(const Eigen::AlignedBox3d& box, Inside&& inside) {
  mark(box, inside, CellState::kOccupied);
}

template <typename Visit>
bool OccupancyMap::walk(const Vec3& a, const Vec3& b, Visit&& visit) const {
  const Vec3 d = b - a;
  const Vec3 size = dims_.cast<double>();
  // The part of the segment inside the grid: it starts inside, so only its end may be cut.
  double t_end = 1.0;
  for (int k = 0; k < 3; ++k) {
    if (d[k] > 0 && b[k] >= size[k]) t_end = std::min(t_end, (size[k] - a[k]) / d[k]);
    if (d[k] < 0 && b[k] < 0) t_end = std::min(t_end, -a[k] / d[k]);
  }
  const bool inside = t_end >= 1.0;
  CellIndex c;
  CellIndex end;
  for (int k = 0; k < 3; ++k) {
    c[k] = std::clamp(static_cast<int>(std::floor(a[k])), 0, dims_[k] - 1);
    end[k] = std::clamp(static_cast<int>(std::floor(a[k] + t_end * d[k])), 0, dims_[k] - 1);
  }
  const long stride[3] = {1, dims_.x(), static_cast<long>(dims_.x()) * dims_.y()};
  long index = static_cast<long>(linear(c));
  // Per axis: crossings left, the index step, the ray parameter of the next crossing and between
  // crossings. Scalars, not arrays, so that the loop keeps them in registers.
  constexpr double kNever = std::numeric_limits<double>::infinity();
  int left[3];
  long delta[3];
  double next[3];
  double gap[3];
  for (int k = 0; k < 3; ++k) {
    left[k] = std::abs(end[k] - c[k]);
    const int step = end[k] > c[k] ? 1 : -1;
    delta[k] = step * stride[k];
    gap[k] = d[k] != 0 ? 1.0 / std::abs(d[k]) : kNever;
    const double face = step > 0 ? c[k] + 1 - a[k] : a[k] - c[k];
    // An axis with no crossing left never wins, so the walk cannot leave [c, end].
    next[k] = left[k] > 0 ? face * gap[k] : kNever;
  }
  int lx = left[0], ly = left[1], lz = left[2];
  const long dx = delta[0], dy = delta[1], dz = delta[2];
  double nx = next[0], ny = next[1], nz = next[2];
  const double gx = gap[0], gy = gap[1], gz = gap[2];
  for (int n = lx + ly + lz; n > 0; --n) {
    if (!visit(static_cast<std::size_t>(index), false)) return inside;
    if (nx < ny && nx < nz) {
      index += dx;
      nx = --lx > 0 ? nx + gx : kNever;
    } else if (ny < nz) {
      index += dy;
      ny = --ly > 0 ? ny + gy : kNever;
    } else {
      index += dz;
      nz = --lz > 0 ? nz + gz : kNever;
    }
  }
  visit(static_cast<std::size_t>(index), inside);
  return inside;
}

template <typename Visit>
void OccupancyMap::for_each_non_free(const Eigen::AlignedBox3d& box, Visit&& visit) const {
  const CellIndex lo = cell_of(box.min());
  const CellIndex hi = cell_of(box.max());
  for (int z = lo.z(); z <= hi.z(); ++z) {
    for (int y = lo.y(); y <= hi.y(); ++y) {
      int x = lo.x();
      while (x <= hi.x()) {
        const CellIndex c(x, y, z);
        if (!in_grid(c)) {
          if (!visit(centre_of(c), CellState::kUnknown)) return;
          ++x;
          continue;
        }
        // A block with no non-free cell is skipped to its end along x.
        if (block_non_free_[block_of(c)] == 0) {
          x = (x / kBlock + 1) * kBlock;
          continue;
        }
        const CellState s = state_[linear(c)];
        if (s != CellState::kFree && !visit(centre_of(c), s)) return;
        ++x;
      }
    }
  }
}

}  // namespace sfnn::mapping

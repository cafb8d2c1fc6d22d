#pragma once

// The robot's occupancy map: a grid of cubic cells, each unknown, free or occupied, built from
// its own depth images only. The grid spans the scene's bounds but is stored block-sparse: a block
// of 8^3 cells exists once a scan or the prior has touched it, and a cell of a missing block is
// unknown, so memory and set-up follow what the robot has seen, not the length of the girder. A
// scan is integrated by 3D DDA (Amanatides and Woo 1987) with OctoMap's sensor model and its
// discretized update (Hornung et al. 2013): the (ray_stride-th) pixels' readings give the cells
// they end in, and one ray per distinct end cell, cast from the camera to the cell's centre, frees
// the cells it crosses; log-odds updates, clamped, each cell updated once per scan (a hit wins over
// a miss in the same scan), so that one noisy scan can neither erase a wall nor punch a hole in it.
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
#include <mutex>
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
  // camera spans at least 3.3 pixels anywhere within 3.5 m, so a stride of 2 still finds every
  // such cell a reading ends in, from a quarter of the readings. (On a wall seen at grazing
  // incidence, below about 15 degrees, even neighbouring pixels land more than a cell apart; the
  // cells between stay unknown or are freed by the rays that pass them, and what lies behind stays
  // unknown.)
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
// The most cells a map's grid may span (README "Limits"): its block index takes 8 bytes for every
// 512 cells, so 64 MB at most; the blocks themselves take 5 bytes a cell (2.6 kB a block).
constexpr double kMaxMapCells = 4294967296.0;  // 2^32

// The grid over `bounds` grown by params.margin, as OccupancyMap lays it out. Throws
// std::invalid_argument for bad params, empty bounds or more than kMaxMapCells cells.
GridGeometry grid_geometry(const Eigen::AlignedBox3d& bounds, const MapParams& params);

class OccupancyMap {
 public:
  // A grid over `bounds` grown by params.margin, every cell unknown. Throws std::invalid_argument
  // for bad params or a grid of more than kMaxMapCells cells.
  OccupancyMap(const Eigen::AlignedBox3d& bounds, const MapParams& params = {});
  ~OccupancyMap();
  OccupancyMap(const OccupancyMap&) = delete;
  OccupancyMap& operator=(const OccupancyMap&) = delete;

  const MapParams& params() const { return params_; }
  GridGeometry geometry() const { return {origin_, params_.resolution, dims_}; }
  double resolution() const { return params_.resolution; }
  const Vec3& origin() const { return origin_; }  // corner of cell (0, 0, 0)
  const CellIndex& dims() const { return dims_; }
  std::size_t cell_count() const {
    return static_cast<std::size_t>(dims_.x()) * dims_.y() * dims_.z();
  }
  // Blocks of 8^3 cells in use (touched by a scan or the prior since the map was built or
  // cleared), and the bytes the map holds: its block index and every block it has allocated.
  std::size_t block_count() const { return in_use_; }
  std::size_t bytes() const;

  // Whether a map built from `bounds` and `params` would have this one's grid and sensor model,
  // so that clear() makes this map that one.
  bool same_grid(const Eigen::AlignedBox3d& bounds, const MapParams& params) const;
  // Every cell unknown again, as the map was built. The blocks are kept for the next scans to
  // reuse (a new block costs its allocation's page faults).
  void clear();
  // This map becomes `other`, cell for cell (the grids must be the same: std::invalid_argument
  // otherwise), in this map's own blocks.
  void assign(const OccupancyMap& other);
  // A new map that is this one, cell for cell.
  std::unique_ptr<OccupancyMap> clone() const;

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
  // returns false. For the safety check of eq. 13, whose answer does not depend on the order:
  // the grid's cells come block by block (z, y, x within each), so that a block whose cells are
  // all free costs one test, then the cells outside the grid.
  template <typename Visit>
  void for_each_non_free(const Eigen::AlignedBox3d& box, Visit&& visit) const;

  // Unknown cells a ray from `origin` along unit `direction` crosses before the first occupied
  // cell or `max_range` (NN's information gain). Cells outside the grid end the ray.
  int unknown_crossings(const Vec3& origin, const Vec3& direction, double max_range) const;
  // The cells the same ray crosses before it leaves the grid or reaches `max_range`, whatever
  // their state: unknown_crossings() when every one is unknown, and never less than it.
  int cells_crossed(const Vec3& origin, const Vec3& direction, double max_range) const;
  // Both counts of one ray from one walk.
  struct RayCells {
    int unknown = 0;  // unknown_crossings()
    int crossed = 0;  // cells_crossed()
  };
  RayCells ray_cells(const Vec3& origin, const Vec3& direction, double max_range) const;
  // The same counts for many rays from one origin (a gain's 1200): what depends on the origin
  // alone is worked out once, and each ray's count is the one the calls above give.
  struct RayOrigin {
    Vec3 point;
    Vec3 a;           // in cells from the grid's corner
    CellIndex first;  // its cell, clamped to the grid
    bool in_grid = false;
  };
  RayOrigin ray_origin(const Vec3& origin) const;
  int cells_crossed(const RayOrigin& origin, const Vec3& direction, double max_range) const;
  RayCells ray_cells(const RayOrigin& origin, const Vec3& direction, double max_range) const;

  std::array<std::size_t, 3> counts() const;  // unknown, free, occupied

  // Binary PLY of the occupied cells' centres (grey) and, with `frontier`, the unknown cells
  // next to a free cell (orange), as a point cloud MeshLab, CloudCompare and Open3D open.
  std::string ply(bool frontier) const;

 private:
  static constexpr int kShift = 3;
  static constexpr int kBlock = 1 << kShift;  // cells per block edge
  static constexpr int kBlockCells = kBlock * kBlock * kBlock;
  static constexpr int kLocal = kBlock - 1;

  struct Block {
    float log_odds[kBlockCells];
    CellState state[kBlockCells];
    std::uint16_t free = 0, occupied = 0;
    std::uint16_t in_grid = 0;  // cells inside the grid (edge blocks are partial)
    std::size_t id = 0;         // its place in the block index
  };

  // A segment's cells, clipped to the grid (Amanatides and Woo): its first cell, the crossings
  // left and the direction along each axis, the ray parameter of the next crossing and between
  // crossings, and whether its end lies inside the grid.
  struct Traversal {
    CellIndex first;
    int left[3], step[3];
    double next[3], gap[3];
    bool inside;
  };
  std::size_t block_id(int x, int y, int z) const {
    return (static_cast<std::size_t>(z >> kShift) * blocks_.y() + (y >> kShift)) * blocks_.x() +
           (x >> kShift);
  }
  static int offset(int x, int y, int z) {
    return ((z & kLocal) << (2 * kShift)) | ((y & kLocal) << kShift) | (x & kLocal);
  }
  const Block* block(std::size_t id) const { return slots_[id].load(std::memory_order_acquire); }
  // The block at `id`, made (every cell unknown) if missing; any thread may call it.
  Block* acquire(std::size_t id) {
    Block* b = slots_[id].load(std::memory_order_acquire);
    return b != unknown_block_ ? b : make_block(id);
  }
  Block* make_block(std::size_t id);
  CellIndex block_corner(std::size_t id) const;  // the block's first cell
  static void reset(Block& b, std::size_t id);   // every cell unknown
  void set_state(Block& b, int offset, CellState next);
  // The traversal of the cells from `a` (grid coordinates, cell units from the origin; inside the
  // grid) towards `b`, clipped to the grid.
  Traversal traversal(const Vec3& a, const Vec3& b) const;
  // Where the same segment leaves the grid, as a fraction of it (1 when `b` lies inside): it
  // starts inside, so only its end may be cut.
  double exit_fraction(const Vec3& a, const Vec3& b) const;
  // The cell holding grid point p along axis k, clamped to the grid.
  int clamped_cell(double p, int k) const {
    return std::clamp(static_cast<int>(std::floor(p)), 0, dims_[k] - 1);
  }
  // Walks a traversal: visit(block id, offset in the block, last) for each cell in order, `last`
  // for the final one; a visit returning false stops the walk. Returns true when the segment's
  // end lies inside the grid, so that the last cell holds it.
  template <typename Visit>
  bool walk(const Traversal& t, Visit&& visit) const;
  // The same cells for the scan's marks: visit(index in the window, last).
  template <typename Visit>
  void walk_window(const Vec3& a, const Vec3& b, Visit&& visit) const;
  template <typename Cell, typename Visit>
  static bool each_cell(const Traversal& t, Cell& cell, Visit&& visit);
  template <typename Inside>
  void mark(const Eigen::AlignedBox3d& box, Inside&& inside, CellState state);
  void apply_marks(int threads);
  bool any_mark8(std::size_t i) const;
  std::size_t window_index(int x, int y, int z) const {
    return (static_cast<std::size_t>(z - window_lo_.z()) * window_dims_.y() +
            (y - window_lo_.y())) *
               window_dims_.x() +
           (x - window_lo_.x());
  }

  MapParams params_;
  Eigen::AlignedBox3d bounds_;  // as built from, for clone()
  Vec3 origin_ = Vec3::Zero();
  CellIndex dims_ = CellIndex::Zero();
  CellIndex blocks_ = CellIndex::Zero();
  float l_hit_ = 0, l_miss_ = 0, l_min_ = 0, l_max_ = 0, l_occupied_ = 0;
  // The block index over the grid, and every block allocated: pool_[0, in_use_) are in the
  // index, the rest wait for reuse. A block not in use is unknown_block_, whose cells are all
  // unknown and never written, so that a query reads a cell without testing for its block.
  std::unique_ptr<std::atomic<Block*>[]> slots_;
  std::unique_ptr<Block> unknown_;
  Block* unknown_block_ = nullptr;
  std::vector<std::unique_ptr<Block>> pool_;
  std::size_t in_use_ = 0;
  std::mutex pool_mutex_;
  // The scan being integrated marks the cells its rays cross and end in, set by any thread
  // (relaxed stores of a constant), in a dense window over the cells the view can reach: its
  // size follows the camera's range, not the scene. Kept between scans, all zero.
  CellIndex window_lo_ = CellIndex::Zero(), window_dims_ = CellIndex::Zero();
  std::size_t window_capacity_ = 0;
  std::unique_ptr<std::atomic<std::uint8_t>[]> free_mark_;
  std::unique_ptr<std::atomic<std::uint8_t>[]> hit_mark_;
  // Each thread's rays of the scan, one per distinct end cell (grid coordinates), kept between
  // scans so that a frame allocates nothing.
  std::vector<std::vector<Vec3>> ends_;
};

// ---------------------------------------------------------------------------------------------

template <typename Inside>
void OccupancyMap::mark(const Eigen::AlignedBox3d& box, Inside&& inside, CellState state) {
  const CellIndex lo = cell_of(box.min()).cwiseMax(CellIndex::Zero());
  const CellIndex hi = cell_of(box.max()).cwiseMin(dims_ - CellIndex::Ones());
  const float l = state == CellState::kFree ? l_min_ : l_max_;
  for (int z = lo.z(); z <= hi.z(); ++z) {
    for (int y = lo.y(); y <= hi.y(); ++y) {
      for (int x = lo.x(); x <= hi.x(); ++x) {
        const std::size_t id = block_id(x, y, z);
        const int o = offset(x, y, z);
        Block* b = slots_[id].load(std::memory_order_relaxed);
        // Already so marked (overlapping regions, as a body's sweep makes): nothing to test.
        if (b->state[o] == state && b->log_odds[o] == l) continue;
        const CellIndex c(x, y, z);
        if (!inside(centre_of(c))) continue;
        if (b == unknown_block_) b = acquire(id);
        b->log_odds[o] = l;
        set_state(*b, o, state);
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

// The queries every eq. 13 cell and every gain ray asks, inline: called tens of millions of times
// a run from the walks and box loops above.
inline bool OccupancyMap::in_grid(const CellIndex& c) const {
  return c.x() >= 0 && c.y() >= 0 && c.z() >= 0 && c.x() < dims_.x() && c.y() < dims_.y() &&
         c.z() < dims_.z();
}

inline CellIndex OccupancyMap::cell_of(const Vec3& p) const {
  const Vec3 g = (p - origin_) / params_.resolution;
  // Clamped so that far-away or non-finite points give an index outside the grid, not overflow.
  const auto to_int = [](double v) {
    if (!(v > -1e9)) return -1000000000;
    if (!(v < 1e9)) return 1000000000;
    return static_cast<int>(std::floor(v));
  };
  return CellIndex(to_int(g.x()), to_int(g.y()), to_int(g.z()));
}

inline Vec3 OccupancyMap::centre_of(const CellIndex& c) const {
  return origin_ + (c.cast<double>() + Vec3::Constant(0.5)) * params_.resolution;
}

inline OccupancyMap::RayOrigin OccupancyMap::ray_origin(const Vec3& origin) const {
  RayOrigin o;
  o.point = origin;
  o.in_grid = in_grid(cell_of(origin));
  o.a = (origin - origin_) / params_.resolution;
  for (int k = 0; k < 3; ++k) o.first[k] = clamped_cell(o.a[k], k);
  return o;
}

inline int OccupancyMap::cells_crossed(const Vec3& origin, const Vec3& direction,
                                       double max_range) const {
  return cells_crossed(ray_origin(origin), direction, max_range);
}

inline int OccupancyMap::cells_crossed(const RayOrigin& origin, const Vec3& direction,
                                       double max_range) const {
  if (!origin.in_grid) return 0;  // as unknown_crossings() has it
  const Vec3& a = origin.a;
  const Vec3 b = (origin.point + direction * max_range - origin_) / params_.resolution;
  // The walk visits traversal()'s first cell and one more at each crossing: the cells between
  // its first and last along each axis.
  const double t_end = exit_fraction(a, b);
  int cells = 1;
  for (int k = 0; k < 3; ++k) {
    cells += std::abs(clamped_cell(a[k] + t_end * (b[k] - a[k]), k) - origin.first[k]);
  }
  return cells;
}

inline double OccupancyMap::exit_fraction(const Vec3& a, const Vec3& b) const {
  const Vec3 d = b - a;
  const Vec3 size = dims_.cast<double>();
  double t_end = 1.0;
  for (int k = 0; k < 3; ++k) {
    if (d[k] > 0 && b[k] >= size[k]) t_end = std::min(t_end, (size[k] - a[k]) / d[k]);
    if (d[k] < 0 && b[k] < 0) t_end = std::min(t_end, -a[k] / d[k]);
  }
  return t_end;
}

inline OccupancyMap::Traversal OccupancyMap::traversal(const Vec3& a, const Vec3& b) const {
  const Vec3 d = b - a;
  // The part of the segment inside the grid.
  const double t_end = exit_fraction(a, b);
  Traversal t;
  t.inside = t_end >= 1.0;
  constexpr double kNever = std::numeric_limits<double>::infinity();
  for (int k = 0; k < 3; ++k) {
    const int c = clamped_cell(a[k], k);
    const int end = clamped_cell(a[k] + t_end * d[k], k);
    t.first[k] = c;
    t.left[k] = std::abs(end - c);
    t.step[k] = end > c ? 1 : -1;
    t.gap[k] = d[k] != 0 ? 1.0 / std::abs(d[k]) : kNever;
    const double face = t.step[k] > 0 ? c + 1 - a[k] : a[k] - c;
    // An axis with no crossing left never wins, so the walk cannot leave [first, end].
    t.next[k] = t.left[k] > 0 ? face * t.gap[k] : kNever;
  }
  return t;
}

// Amanatides and Woo's loop over a traversal's cells: `cell` follows them (its x(), y(), z() step
// it along an axis), visit(cell, last) sees each in order, `last` for the final one; a visit
// returning false stops the loop. The walk's state is scalars, not arrays, so that the loop
// keeps them in registers.
template <typename Cell, typename Visit>
bool OccupancyMap::each_cell(const Traversal& t, Cell& cell, Visit&& visit) {
  constexpr double kNever = std::numeric_limits<double>::infinity();
  int lx = t.left[0], ly = t.left[1], lz = t.left[2];
  double nx = t.next[0], ny = t.next[1], nz = t.next[2];
  const double gx = t.gap[0], gy = t.gap[1], gz = t.gap[2];
  for (int n = lx + ly + lz; n > 0; --n) {
    if (!visit(cell, false)) return t.inside;
    if (nx < ny && nx < nz) {
      cell.x();
      nx = --lx > 0 ? nx + gx : kNever;
    } else if (ny < nz) {
      cell.y();
      ny = --ly > 0 ? ny + gy : kNever;
    } else {
      cell.z();
      nz = --lz > 0 ? nz + gz : kNever;
    }
  }
  visit(cell, t.inside);
  return t.inside;
}

template <typename Visit>
bool OccupancyMap::walk(const Traversal& t, Visit&& visit) const {
  // The cell is tracked as its block's id and its offset in the block, the offset mirrored along
  // each axis the ray goes down, so that every step goes up: it adds the axis' stride to the
  // offset, or, at the block's far face, moves the id to the next block and the offset back
  // across the block. No branch: a block's face comes too irregularly to predict.
  struct BlockCell {
    long id;
    int o, flip;
    long ix, iy, iz;
    void step(int face, int stride, long id_step) {
      const int wrap = -static_cast<int>((o & face) == face);  // 0 or all ones
      o += stride + (wrap & (-face - stride));
      id += wrap & id_step;
    }
    void x() { step(kLocal, 1, ix); }
    void y() { step(kLocal << kShift, 1 << kShift, iy); }
    void z() { step(kLocal << (2 * kShift), 1 << (2 * kShift), iz); }
  };
  const CellIndex& c = t.first;
  int flip = 0;
  for (int k = 0; k < 3; ++k) {
    if (t.step[k] < 0) flip |= kLocal << (k * kShift);
  }
  BlockCell cell{static_cast<long>(block_id(c.x(), c.y(), c.z())),
                 offset(c.x(), c.y(), c.z()) ^ flip,
                 flip,
                 t.step[0],
                 t.step[1] * static_cast<long>(blocks_.x()),
                 t.step[2] * static_cast<long>(blocks_.x()) * blocks_.y()};
  return each_cell(t, cell, [&visit](const BlockCell& at, bool last) {
    return visit(static_cast<std::size_t>(at.id), at.o ^ at.flip, last);
  });
}

template <typename Visit>
void OccupancyMap::walk_window(const Vec3& a, const Vec3& b, Visit&& visit) const {
  const Traversal t = traversal(a, b);
  struct WindowCell {
    long index;
    long dx, dy, dz;
    void x() { index += dx; }
    void y() { index += dy; }
    void z() { index += dz; }
  };
  const CellIndex& c = t.first;
  WindowCell cell{static_cast<long>(window_index(c.x(), c.y(), c.z())), t.step[0],
                  t.step[1] * static_cast<long>(window_dims_.x()),
                  t.step[2] * static_cast<long>(window_dims_.x()) * window_dims_.y()};
  each_cell(t, cell, [&visit](const WindowCell& at, bool last) {
    visit(static_cast<std::size_t>(at.index), last);
    return true;
  });
}

template <typename Visit>
void OccupancyMap::for_each_non_free(const Eigen::AlignedBox3d& box, Visit&& visit) const {
  const CellIndex lo = cell_of(box.min());
  const CellIndex hi = cell_of(box.max());
  const CellIndex in_lo = lo.cwiseMax(CellIndex::Zero());
  const CellIndex in_hi = hi.cwiseMin(dims_ - CellIndex::Ones());
  if ((in_lo.array() <= in_hi.array()).all()) {
    for (int bz = in_lo.z() >> kShift; bz <= in_hi.z() >> kShift; ++bz) {
      const int z0 = std::max(in_lo.z(), bz * kBlock),
                z1 = std::min(in_hi.z(), bz * kBlock + kLocal);
      for (int by = in_lo.y() >> kShift; by <= in_hi.y() >> kShift; ++by) {
        const int y0 = std::max(in_lo.y(), by * kBlock),
                  y1 = std::min(in_hi.y(), by * kBlock + kLocal);
        for (int bx = in_lo.x() >> kShift; bx <= in_hi.x() >> kShift; ++bx) {
          const Block* b = block(block_id(bx * kBlock, by * kBlock, bz * kBlock));
          if (b->free == b->in_grid) continue;  // every cell free
          const int x0 = std::max(in_lo.x(), bx * kBlock),
                    x1 = std::min(in_hi.x(), bx * kBlock + kLocal);
          for (int z = z0; z <= z1; ++z) {
            for (int y = y0; y <= y1; ++y) {
              for (int x = x0; x <= x1; ++x) {
                const CellState s = b->state[offset(x, y, z)];
                if (s != CellState::kFree && !visit(centre_of(CellIndex(x, y, z)), s)) return;
              }
            }
          }
        }
      }
    }
  }
  if ((lo.array() >= 0).all() && (hi.array() < dims_.array()).all()) return;
  for (int z = lo.z(); z <= hi.z(); ++z) {
    for (int y = lo.y(); y <= hi.y(); ++y) {
      for (int x = lo.x(); x <= hi.x(); ++x) {
        const CellIndex c(x, y, z);
        if (!in_grid(c) && !visit(centre_of(c), CellState::kUnknown)) return;
      }
    }
  }
}

}  // namespace sfnn::mapping

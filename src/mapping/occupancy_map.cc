#include "mapping/occupancy_map.h"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <utility>
#include <vector>

#include "core/threads.h"

namespace sfnn::mapping {
namespace {

float log_odds_of(double p) { return static_cast<float>(std::log(p / (1.0 - p))); }

}  // namespace

const NameTable<CellState>& cell_states() {
  static const NameTable<CellState> kNames = {{"unknown", CellState::kUnknown},
                                              {"free", CellState::kFree},
                                              {"occupied", CellState::kOccupied}};
  return kNames;
}

const char* to_string(CellState state) { return name_of(cell_states(), state).c_str(); }

std::string MapParams::check() const { return params_problem(*this); }

MapParams read_map_params(const ConfigNode& node) { return read_params<MapParams>(node); }

GridGeometry grid_geometry(const Eigen::AlignedBox3d& bounds, const MapParams& params) {
  const std::string problem = params.check();
  if (!problem.empty()) throw std::invalid_argument("MapParams: " + problem);
  if (bounds.isEmpty()) throw std::invalid_argument("OccupancyMap: empty bounds");
  GridGeometry g;
  g.cell = params.resolution;
  g.origin = bounds.min() - Vec3::Constant(params.margin);
  const Vec3 span = bounds.sizes() + Vec3::Constant(2 * params.margin);
  double cells = 1.0;
  for (int k = 0; k < 3; ++k) {
    g.dims[k] = std::max(1, static_cast<int>(std::ceil(span[k] / g.cell - 1e-9)));
    cells *= g.dims[k];
  }
  if (cells > kMaxMapCells) {
    char text[200];
    std::snprintf(text, sizeof text,
                  "a %g m grid over %.3g x %.3g x %.3g m is %.3g cells, more than the limit of "
                  "2^32 (a 64 MB block index); use coarser cells",
                  g.cell, span.x(), span.y(), span.z(), cells);
    throw std::invalid_argument(text);
  }
  return g;
}

OccupancyMap::OccupancyMap(const Eigen::AlignedBox3d& bounds, const MapParams& params)
    : params_(params), bounds_(bounds) {
  const GridGeometry g = grid_geometry(bounds, params);
  origin_ = g.origin;
  dims_ = g.dims;
  for (int k = 0; k < 3; ++k) blocks_[k] = (dims_[k] + kBlock - 1) / kBlock;
  l_hit_ = log_odds_of(params.p_hit);
  l_miss_ = log_odds_of(params.p_miss);
  l_min_ = log_odds_of(params.p_min);
  l_max_ = log_odds_of(params.p_max);
  l_occupied_ = log_odds_of(params.p_occupied);
  unknown_ = std::make_unique<Block>();
  unknown_block_ = unknown_.get();
  reset(*unknown_block_, 0);
  const auto n = static_cast<std::size_t>(blocks_.prod());
  slots_.reset(new std::atomic<Block*>[n]);
  for (std::size_t i = 0; i < n; ++i) slots_[i].store(unknown_block_, std::memory_order_relaxed);
}

OccupancyMap::~OccupancyMap() = default;

void OccupancyMap::clear() {
  for (std::size_t i = 0; i < in_use_; ++i) {
    slots_[pool_[i]->id].store(unknown_block_, std::memory_order_relaxed);
  }
  in_use_ = 0;
}

void OccupancyMap::assign(const OccupancyMap& other) {
  if (other.origin_ != origin_ || other.dims_ != dims_ || !same_params(other.params_, params_)) {
    throw std::invalid_argument("OccupancyMap::assign: the maps' grids differ");
  }
  clear();
  for (std::size_t i = 0; i < other.in_use_; ++i) {
    const Block& from = *other.pool_[i];
    Block& to = *make_block(from.id);
    std::copy(std::begin(from.log_odds), std::end(from.log_odds), std::begin(to.log_odds));
    std::copy(std::begin(from.state), std::end(from.state), std::begin(to.state));
    to.free = from.free;
    to.occupied = from.occupied;
  }
}

std::unique_ptr<OccupancyMap> OccupancyMap::clone() const {
  auto copy = std::make_unique<OccupancyMap>(bounds_, params_);
  copy->assign(*this);
  return copy;
}

std::size_t OccupancyMap::bytes() const {
  return static_cast<std::size_t>(blocks_.prod()) * sizeof(std::atomic<Block*>) +
         (pool_.size() + 1) * sizeof(Block) + 2 * window_capacity_;
}

void OccupancyMap::reset(Block& b, std::size_t id) {
  std::fill(std::begin(b.log_odds), std::end(b.log_odds), 0.0f);
  std::fill(std::begin(b.state), std::end(b.state), CellState::kUnknown);
  b.free = b.occupied = 0;
  b.in_grid = kBlockCells;
  b.id = id;
}

CellIndex OccupancyMap::block_corner(std::size_t id) const {
  const auto bx = static_cast<int>(id % blocks_.x());
  const auto by = static_cast<int>(id / blocks_.x() % blocks_.y());
  const auto bz = static_cast<int>(id / blocks_.x() / blocks_.y());
  return CellIndex(bx, by, bz) * kBlock;
}

OccupancyMap::Block* OccupancyMap::make_block(std::size_t id) {
  const std::lock_guard<std::mutex> lock(pool_mutex_);
  Block* b = slots_[id].load(std::memory_order_relaxed);
  if (b != unknown_block_) return b;  // another thread made it meanwhile
  if (in_use_ == pool_.size()) pool_.push_back(std::make_unique<Block>());
  b = pool_[in_use_++].get();
  reset(*b, id);
  const CellIndex extent = (dims_ - block_corner(id)).cwiseMin(CellIndex::Constant(kBlock));
  b->in_grid = static_cast<std::uint16_t>(extent.prod());
  slots_[id].store(b, std::memory_order_release);
  return b;
}

bool OccupancyMap::same_grid(const Eigen::AlignedBox3d& bounds, const MapParams& params) const {
  const GridGeometry g = grid_geometry(bounds, params);
  return g.origin == origin_ && g.dims == dims_ && same_params(params, params_);
}

bool OccupancyMap::contains(const Vec3& p) const { return in_grid(cell_of(p)); }

CellState OccupancyMap::state(const CellIndex& c) const {
  if (!in_grid(c)) return CellState::kUnknown;
  return block(block_id(c.x(), c.y(), c.z()))->state[offset(c.x(), c.y(), c.z())];
}

float OccupancyMap::log_odds(const CellIndex& c) const {
  if (!in_grid(c)) return 0.0f;
  return block(block_id(c.x(), c.y(), c.z()))->log_odds[offset(c.x(), c.y(), c.z())];
}

void OccupancyMap::set_state(Block& b, int offset, CellState next) {
  const CellState before = b.state[offset];
  if (before == next) return;
  b.state[offset] = next;
  const auto count = [&b](CellState s) -> std::uint16_t* {
    if (s == CellState::kFree) return &b.free;
    if (s == CellState::kOccupied) return &b.occupied;
    return nullptr;
  };
  if (std::uint16_t* n = count(before)) --*n;
  if (std::uint16_t* n = count(next)) ++*n;
}

void OccupancyMap::integrate(const sensor::DepthImage& image, int threads) {
  const auto& k = image.intrinsics;
  if (image.depth.size() != k.pixel_count()) {
    throw std::invalid_argument("OccupancyMap::integrate: depth buffer does not match the image");
  }
  const double r = params_.resolution;
  const Vec3 eye = image.X_WC.translation();
  const Mat3 R = image.X_WC.linear();
  const Vec3 eye_grid = (eye - origin_) / r;
  const int stride = params_.ray_stride;
  const int rows = (k.height + stride - 1) / stride;
  // Every cell a ray can reach lies in the box around the eye and the far corners of the view,
  // grown by a cell against rounding: the marks' window.
  Eigen::AlignedBox3d reach(eye);
  for (const double u : {0.0, k.width - 1.0}) {
    for (const double v : {0.0, k.height - 1.0})
      reach.extend(eye + R * (k.ray(u, v) * k.max_range));
  }
  window_lo_ = (cell_of(reach.min()) - CellIndex::Ones()).cwiseMax(CellIndex::Zero());
  const CellIndex hi =
      (cell_of(reach.max()) + CellIndex::Ones()).cwiseMin(dims_ - CellIndex::Ones());
  window_dims_ = (hi - window_lo_ + CellIndex::Ones()).cwiseMax(CellIndex::Zero());
  const auto cells = static_cast<std::size_t>(window_dims_.prod());
  if (cells > window_capacity_) {
    free_mark_.reset(new std::atomic<std::uint8_t>[cells]);
    hit_mark_.reset(new std::atomic<std::uint8_t>[cells]);
    for (std::size_t i = 0; i < cells; ++i) {
      free_mark_[i].store(0, std::memory_order_relaxed);
      hit_mark_[i].store(0, std::memory_order_relaxed);
    }
    window_capacity_ = cells;
  }
  const int team = thread_team(threads);
  // OctoMap's discretized update: one ray per distinct end cell, cast to the cell's centre. The
  // map cannot hold an end point finer than its cell, and near the camera tens of pixels end in
  // one cell; rays to the centre cross the cells the pixels' own rays cross except near the end.
  // A ray leaving the grid has no end cell and is cast as it is.
  if (static_cast<int>(ends_.size()) < team) ends_.resize(static_cast<std::size_t>(team));
  for (auto& ends : ends_) ends.clear();
#pragma omp parallel for num_threads(team) schedule(dynamic, 8)
  for (int row = 0; row < rows; ++row) {
    auto& ends = ends_[static_cast<std::size_t>(omp_get_thread_num())];
    const int v = row * stride;
    for (int u = 0; u < k.width; u += stride) {
      const float depth = image.depth[static_cast<std::size_t>(v) * k.width + u];
      if (!(depth > 0.0f) || depth > k.max_range) continue;  // no reading: no evidence
      const Vec3 hit_point = eye + R * (k.ray(u, v) * static_cast<double>(depth));
      const CellIndex c = cell_of(hit_point);
      if (!in_grid(c)) {
        ends.push_back((hit_point - origin_) / r);
        continue;
      }
      // Another thread may claim the same cell at once: its ray is then cast twice, which marks
      // the same cells.
      std::atomic<std::uint8_t>& hit = hit_mark_[window_index(c.x(), c.y(), c.z())];
      if (hit.load(std::memory_order_relaxed) != 0) continue;
      hit.store(1, std::memory_order_relaxed);
      ends.push_back(c.cast<double>() + Vec3::Constant(0.5));
    }
  }
  for (const auto& ends : ends_) {
    const int n = static_cast<int>(ends.size());
#pragma omp parallel for num_threads(team) schedule(dynamic, 64)
    for (int e = 0; e < n; ++e) {
      // The last cell holds the end when it lies inside the grid; else the ray left the grid.
      walk_window(eye_grid, ends[static_cast<std::size_t>(e)], [this](std::size_t i, bool last) {
        (last ? hit_mark_ : free_mark_)[i].store(1, std::memory_order_relaxed);
      });
    }
  }
  apply_marks(team);
}

bool OccupancyMap::any_mark8(std::size_t i) const {
  // Read after the marking threads have joined: no store is in flight.
  static_assert(sizeof(std::atomic<std::uint8_t>) == 1);
  std::uint64_t crossed = 0, hit = 0;
  std::memcpy(&crossed, reinterpret_cast<const unsigned char*>(free_mark_.get() + i), 8);
  std::memcpy(&hit, reinterpret_cast<const unsigned char*>(hit_mark_.get() + i), 8);
  return (crossed | hit) != 0;
}

void OccupancyMap::apply_marks(int threads) {
  const CellIndex& lo = window_lo_;
  const CellIndex hi = window_lo_ + window_dims_ - CellIndex::Ones();
  // Whole blocks of z per thread, so that no two threads update one block's counts.
  const int first_block = lo.z() / kBlock, last_block = hi.z() / kBlock;
#pragma omp parallel for num_threads(threads) schedule(static)
  for (int bz = first_block; bz <= last_block; ++bz) {
    const int z0 = std::max(lo.z(), bz * kBlock), z1 = std::min(hi.z(), bz * kBlock + kBlock - 1);
    for (int z = z0; z <= z1; ++z) {
      for (int y = lo.y(); y <= hi.y(); ++y) {
        std::size_t last_id = std::numeric_limits<std::size_t>::max();
        Block* b = nullptr;
        const std::size_t row = window_index(lo.x(), y, z);
        for (int x = lo.x(); x <= hi.x(); ++x) {
          const std::size_t i = row + static_cast<std::size_t>(x - lo.x());
          // Most of the window is untouched: eight cells of both marks are tested at once.
          if ((i & 7) == 0 && x + 7 <= hi.x() && !any_mark8(i)) {
            x += 7;
            continue;
          }
          const bool hit = hit_mark_[i].load(std::memory_order_relaxed) != 0;
          const bool crossed = free_mark_[i].load(std::memory_order_relaxed) != 0;
          if (!hit && !crossed) continue;
          const std::size_t id = block_id(x, y, z);
          if (id != last_id) {
            last_id = id;
            b = acquire(id);
          }
          const int o = offset(x, y, z);
          float& l = b->log_odds[o];
          l = hit ? std::min(l + l_hit_, l_max_) : std::max(l + l_miss_, l_min_);
          set_state(*b, o, l > l_occupied_ ? CellState::kOccupied : CellState::kFree);
          hit_mark_[i].store(0, std::memory_order_relaxed);
          free_mark_[i].store(0, std::memory_order_relaxed);
        }
      }
    }
  }
}

int OccupancyMap::unknown_crossings(const Vec3& origin, const Vec3& direction,
                                    double max_range) const {
  return ray_cells(origin, direction, max_range).unknown;
}

OccupancyMap::RayCells OccupancyMap::ray_cells(const Vec3& origin, const Vec3& direction,
                                               double max_range) const {
  return ray_cells(ray_origin(origin), direction, max_range);
}

OccupancyMap::RayCells OccupancyMap::ray_cells(const RayOrigin& origin, const Vec3& direction,
                                               double max_range) const {
  RayCells cells;
  if (!origin.in_grid) return cells;
  const Vec3& a = origin.a;
  const Vec3 b = (origin.point + direction * max_range - origin_) / params_.resolution;
  const Traversal t = traversal(a, b);
  // The walk visits the first cell and one more at each crossing (cells_crossed()'s count).
  cells.crossed = 1 + t.left[0] + t.left[1] + t.left[2];
  int unknown = 0;
  walk(t, [&](std::size_t id, int o, bool /*last*/) {
    const CellState s = block(id)->state[o];
    if (s == CellState::kOccupied) return false;
    unknown += s == CellState::kUnknown;
    return true;
  });
  cells.unknown = unknown;
  return cells;
}

std::array<std::size_t, 3> OccupancyMap::counts() const {
  std::size_t free = 0, occupied = 0;
  for (std::size_t i = 0; i < in_use_; ++i) {
    free += pool_[i]->free;
    occupied += pool_[i]->occupied;
  }
  return {cell_count() - free - occupied, free, occupied};
}

namespace {

struct PlyVertex {
  float x, y, z;
  std::uint8_t r, g, b;
};

// Coloured points as a binary little-endian PLY.
std::string binary_ply(const std::vector<PlyVertex>& vertices, double resolution) {
  std::string out = "ply\nformat binary_little_endian 1.0\ncomment sfnn-bench occupancy map, " +
                    std::to_string(resolution) +
                    " m cells: occupied grey, unknown frontier orange\nelement vertex " +
                    std::to_string(vertices.size()) +
                    "\nproperty float x\nproperty float y\nproperty float z\n"
                    "property uchar red\nproperty uchar green\nproperty uchar blue\nend_header\n";
  for (const PlyVertex& v : vertices) {
    char bytes[15];
    std::memcpy(bytes, &v.x, 4);
    std::memcpy(bytes + 4, &v.y, 4);
    std::memcpy(bytes + 8, &v.z, 4);
    bytes[12] = static_cast<char>(v.r);
    bytes[13] = static_cast<char>(v.g);
    bytes[14] = static_cast<char>(v.b);
    out.append(bytes, sizeof bytes);
  }
  return out;
}

}  // namespace

std::string OccupancyMap::ply(bool frontier) const {
  // Occupied cells lie in blocks in use, frontier cells there or in a block beside one: only
  // those blocks are looked at, and the vertices sorted into the grid's z, y, x order.
  std::vector<std::size_t> ids;
  const long stride[3] = {1, blocks_.x(), static_cast<long>(blocks_.x()) * blocks_.y()};
  for (std::size_t i = 0; i < in_use_; ++i) {
    const std::size_t id = pool_[i]->id;
    ids.push_back(id);
    if (!frontier) continue;
    const CellIndex corner = block_corner(id) / kBlock;
    for (int k = 0; k < 3; ++k) {
      if (corner[k] > 0) ids.push_back(id - stride[k]);
      if (corner[k] + 1 < blocks_[k]) ids.push_back(id + stride[k]);
    }
  }
  std::sort(ids.begin(), ids.end());
  ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
  std::vector<std::pair<std::size_t, PlyVertex>> found;  // by the cell's place in z, y, x order
  const auto add = [&](const CellIndex& c, std::uint8_t r, std::uint8_t g, std::uint8_t b) {
    const Vec3 p = centre_of(c);
    found.push_back({(static_cast<std::size_t>(c.z()) * dims_.y() + c.y()) * dims_.x() + c.x(),
                     {static_cast<float>(p.x()), static_cast<float>(p.y()),
                      static_cast<float>(p.z()), r, g, b}});
  };
  for (const std::size_t id : ids) {
    const CellIndex lo = block_corner(id);
    const CellIndex hi = (lo + CellIndex::Constant(kBlock)).cwiseMin(dims_);
    for (int z = lo.z(); z < hi.z(); ++z) {
      for (int y = lo.y(); y < hi.y(); ++y) {
        for (int x = lo.x(); x < hi.x(); ++x) {
          const CellIndex c(x, y, z);
          const CellState s = state(c);
          if (s == CellState::kOccupied) {
            add(c, 160, 160, 160);
          } else if (frontier && s == CellState::kUnknown) {
            bool next_to_free = false;
            for (int k = 0; k < 3 && !next_to_free; ++k) {
              for (const int d : {-1, 1}) {
                CellIndex n = c;
                n[k] += d;
                if (state(n) == CellState::kFree) next_to_free = true;
              }
            }
            if (next_to_free) add(c, 255, 140, 0);
          }
        }
      }
    }
  }
  std::sort(found.begin(), found.end(),
            [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<PlyVertex> vertices;
  vertices.reserve(found.size());
  for (const auto& f : found) vertices.push_back(f.second);
  return binary_ply(vertices, params_.resolution);
}

}  // namespace sfnn::mapping

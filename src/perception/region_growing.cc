#include "perception/region_growing.h"

#include <omp.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <numeric>

#include "core/threads.h"
#include "perception/plane.h"

namespace sfnn::perception {
namespace {

// Running sums of a point set, for a least-squares plane (in double: ample for points within a
// few metres and millimetre spreads). Sums of two sets add.
struct Moments {
  std::size_t n = 0;
  double sx = 0, sy = 0, sz = 0;
  double sxx = 0, sxy = 0, sxz = 0, syy = 0, syz = 0, szz = 0;

  void merge(const Moments& o) {
    n += o.n;
    sx += o.sx, sy += o.sy, sz += o.sz;
    sxx += o.sxx, sxy += o.sxy, sxz += o.sxz, syy += o.syy, syz += o.syz, szz += o.szz;
  }

  void add(const Vec3f& p) {
    const double x = p.x(), y = p.y(), z = p.z();
    ++n;
    sx += x;
    sy += y;
    sz += z;
    sxx += x * x;
    sxy += x * y;
    sxz += x * z;
    syy += y * y;
    syz += y * z;
    szz += z * z;
  }

  // Plane through the centroid with the direction of least variance as normal, facing the camera
  // at the origin; rms is the root of that least variance.
  RegionFit fit() const {
    RegionFit f;
    f.count = n;
    const double inv = 1.0 / static_cast<double>(n);
    const Vec3 mean(sx * inv, sy * inv, sz * inv);
    Mat3 c;
    c(0, 0) = sxx * inv - mean.x() * mean.x();
    c(0, 1) = c(1, 0) = sxy * inv - mean.x() * mean.y();
    c(0, 2) = c(2, 0) = sxz * inv - mean.x() * mean.z();
    c(1, 1) = syy * inv - mean.y() * mean.y();
    c(1, 2) = c(2, 1) = syz * inv - mean.y() * mean.z();
    c(2, 2) = szz * inv - mean.z() * mean.z();
    Eigen::SelfAdjointEigenSolver<Mat3> solver;
    solver.computeDirect(c);
    f.centroid = mean;
    f.normal = solver.eigenvectors().col(0).normalized();
    if (f.normal.dot(f.centroid) > 0) f.normal = -f.normal;
    f.offset = f.normal.dot(f.centroid);
    f.rms = std::sqrt(std::max(0.0, solver.eigenvalues()(0)));
    return f;
  }
};

bool finite(const Vec3f& v) {
  return std::isfinite(v.x()) && std::isfinite(v.y()) && std::isfinite(v.z());
}

// Seeds lie on a grid of this pitch, and a seed's normal is compared with its neighbours' this
// many pixels away.
constexpr int kSeedStep = 4;
// A least-squares normal of a small noisy patch is worse than the seed's smoothed normal: the
// first refit waits for a patch of some 32 x 32 pixels, and the next ones for each doubling.
constexpr std::size_t kFirstRefitPoints = 1024;
// A piece below min(min_inliers, this) pixels is dropped as soon as it is grown; bigger ones
// wait for the join across the cut to be judged.
constexpr std::size_t kMaxDroppedPiece = 256;
// Pixel pairs along the cut two pieces need before their planes are compared.
constexpr std::size_t kMinCutContact = 4;
// The image is grown in this many horizontal halves, in parallel (fixed: results do not depend
// on the thread count).
constexpr int kHalves = 2;

// What every phase reads: the cloud, its normals and the thresholds.
struct Growing {
  Growing(const OrganizedCloud& cloud, const std::vector<Vec3f>& normals,
          const std::vector<std::uint8_t>* filled)
      : cloud(cloud), normals(normals), filled(filled) {}

  const OrganizedCloud& cloud;
  const std::vector<Vec3f>& normals;
  const std::vector<std::uint8_t>* filled;
  int w = 0, h = 0;
  std::size_t n = 0;
  float a = 0, b = 0;  // distance tolerance a + b z^2
  float cos_angle = 0, cos_seed = 0;
  std::ptrdiff_t step[4] = {};  // the 4-neighbours
  // 1: has a point, 2: and a normal; 0 at the image border so neighbour loops need no bounds.
  std::vector<std::uint8_t> state;

  bool measured(std::size_t i) const { return !filled || !(*filled)[i]; }
  float tolerance(float z) const { return a + b * z * z; }
  // A seed's normal agrees with its neighbours' kSeedStep pixels away, and so do their points.
  bool good_seed(std::size_t i) const {
    if (state[i] != 2 || !measured(i)) return false;
    const Vec3f& ni = normals[i];
    const Vec3f& pi = cloud.points[i];
    const float tol = tolerance(pi.z());
    for (const std::ptrdiff_t d : {-kSeedStep, kSeedStep, -kSeedStep * w, kSeedStep * w}) {
      const std::size_t j = i + d;
      if (state[j] != 2 || ni.dot(normals[j]) < cos_seed) return false;
      if (std::abs(ni.dot(cloud.points[j] - pi)) > tol) return false;
    }
    return true;
  }
};

// A region grown inside one half, before the join.
struct Piece {
  Moments moments;
  std::size_t pixels = 0;
  std::size_t queued = 0;  // while it grows: its pixels in the grower's queue
};

struct Half {
  std::vector<Piece> pieces;
  std::vector<std::uint32_t> frontier;  // pixels with a neighbour they did not take
};

// Mark: which pixels have a point, and which a normal too.
void mark_pixels(Growing& g, int team) {
  g.state.assign(g.n, 0);
#pragma omp parallel for num_threads(team) schedule(static)
  for (int v = 1; v < g.h - 1; ++v) {
    const std::size_t row = static_cast<std::size_t>(v) * g.w;
    const Vec3f* const points = g.cloud.points.data() + row;
    const Vec3f* const normals = g.normals.data() + row;
    std::uint8_t* const state = g.state.data() + row;
    // Arithmetic, not branches: where points and normals end comes too irregularly to predict.
    for (int u = 1; u + 1 < g.w; ++u) {
      const int point = OrganizedCloud::is_valid(points[u]);
      state[u] = static_cast<std::uint8_t>(point * (1 + static_cast<int>(finite(normals[u]))));
    }
  }
}

// Grow: one piece from `seed` over pixels in [first, last) whose normal and point agree with the
// piece's plane (refitted as it doubles). Its pixels go to queue[0, piece.queued) (room for every
// pixel of the half); `frontier` gets those with a neighbour they did not take.
Piece grow_piece(const Growing& g, std::size_t seed, std::int32_t id, std::size_t first,
                 std::size_t last, std::int32_t* labels, std::uint32_t* queue,
                 std::vector<std::uint32_t>& frontier) {
  // The arrays as plain pointers: through the vectors, every store to a label or the queue would
  // make the compiler load each array's address again, in the loop every pixel of the image takes.
  const std::uint8_t* const state = g.state.data();
  const Vec3f* const normals = g.normals.data();
  const Vec3f* const points = g.cloud.points.data();
  const std::uint8_t* const filled = g.filled ? g.filled->data() : nullptr;
  const float cos_angle = g.cos_angle;
  Moments m;
  std::size_t pixels = 1;
  Vec3f normal = normals[seed];
  float offset = normal.dot(points[seed]);
  std::size_t next_fit = kFirstRefitPoints;
  std::size_t tail = 0;
  queue[tail++] = static_cast<std::uint32_t>(seed);
  labels[seed] = id;
  m.add(points[seed]);
  for (std::size_t head = 0; head < tail; ++head) {
    const std::uint32_t i = queue[head];
    bool rejected = false;
    for (const std::ptrdiff_t d : g.step) {
      const std::size_t j = i + d;
      if (j < first || j >= last) {
        rejected = true;  // the other half: refinement may still reach across
        continue;
      }
      if (labels[j] != kNoPlane) continue;
      const Vec3f& p = points[j];
      if (state[j] != 2 || normal.dot(normals[j]) < cos_angle ||
          std::abs(normal.dot(p) - offset) > g.tolerance(p.z())) {
        rejected = true;
        continue;
      }
      labels[j] = id;
      queue[tail++] = static_cast<std::uint32_t>(j);
      ++pixels;
      if (filled && filled[j]) continue;  // joins, but stays out of the fit
      m.add(p);
      if (m.n >= next_fit) {
        const RegionFit f = m.fit();
        normal = f.normal.cast<float>();
        offset = static_cast<float>(f.offset);
        next_fit *= 2;
      }
    }
    if (rejected) frontier.push_back(i);
  }
  return Piece{m, pixels, tail};
}

// Grow every piece of one half from the seed grid, in raster order. Pieces are numbered in the
// label image from 0 in the top half and from n / 2 in the bottom one until they are joined.
// `released` marks pixels of pieces too small to keep: they may join a later piece but seed
// none, so the same small patch is not grown again from every seed inside it.
Half grow_half(const Growing& g, int half, int cut, std::size_t min_piece,
               std::vector<std::int32_t>& labels, std::vector<std::uint8_t>& released) {
  Half out;
  const int w = g.w, h = g.h;
  const int v_begin = half == 0 ? 0 : cut, v_end = half == 0 ? cut : h;
  const std::size_t first = static_cast<std::size_t>(v_begin) * w,
                    last = static_cast<std::size_t>(v_end) * w;
  const std::int32_t base = half == 0 ? 0 : static_cast<std::int32_t>(g.n / 2);
  // A pixel enters a piece's queue once, so the half's pixel count is room enough.
  const std::unique_ptr<std::uint32_t[]> queue(new std::uint32_t[last - first]);
  // The same seed grid as one pass over the whole image would use.
  int v0 = kSeedStep + 1;
  if (v_begin > v0) v0 += (v_begin - v0 + kSeedStep - 1) / kSeedStep * kSeedStep;
  for (int v = v0; v < std::min(v_end, h - kSeedStep - 1); v += kSeedStep) {
    for (int u = kSeedStep + 1; u + kSeedStep + 1 < w; u += kSeedStep) {
      const std::size_t seed = static_cast<std::size_t>(v) * w + u;
      if (labels[seed] != kNoPlane || released[seed] || !g.good_seed(seed)) continue;
      const auto id = base + static_cast<std::int32_t>(out.pieces.size());
      const std::size_t frontier_start = out.frontier.size();
      const Piece piece =
          grow_piece(g, seed, id, first, last, labels.data(), queue.get(), out.frontier);
      if (piece.pixels < min_piece || piece.moments.n < 3) {
        for (std::size_t k = 0; k < piece.queued; ++k) {
          labels[queue[k]] = kNoPlane;
          released[queue[k]] = 1;
        }
        out.frontier.resize(frontier_start);
        continue;
      }
      out.pieces.push_back(piece);
    }
  }
  return out;
}

// The pieces of both halves, top first, and which of them are joined (a union-find forest).
struct Pieces {
  std::vector<Piece> all;
  std::size_t top_count = 0;
  std::size_t half_label = 0;  // labels from here on are the bottom half's
  std::vector<std::size_t> parent;

  std::size_t of_label(std::int32_t label) const {
    return label < static_cast<std::int32_t>(half_label)
               ? static_cast<std::size_t>(label)
               : top_count +
                     static_cast<std::size_t>(label - static_cast<std::int32_t>(half_label));
  }
  std::size_t root(std::size_t x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  }
};

// Join: pieces that meet across the cut with planes that agree in angle and, along the cut, in
// distance become one.
void join_across_cut(const Growing& g, int cut, const std::vector<std::int32_t>& labels,
                     Pieces& pieces) {
  if (cut <= 0 || cut >= g.h) return;
  std::vector<RegionFit> fits(pieces.all.size());
  for (std::size_t k = 0; k < pieces.all.size(); ++k) fits[k] = pieces.all[k].moments.fit();
  struct Contact {
    std::size_t pixels = 0;
    double distance = 0.0;  // summed point-to-other-plane distances
    double z = 0.0;
  };
  std::map<std::pair<std::size_t, std::size_t>, Contact> contacts;
  for (int u = 0; u < g.w; ++u) {
    const std::size_t above = static_cast<std::size_t>(cut - 1) * g.w + u, below = above + g.w;
    if (labels[above] == kNoPlane || labels[below] == kNoPlane) continue;
    const std::size_t a = pieces.of_label(labels[above]), b = pieces.of_label(labels[below]);
    const Vec3 pa = g.cloud.points[above].cast<double>(), pb = g.cloud.points[below].cast<double>();
    Contact& c = contacts[{a, b}];
    ++c.pixels;
    c.distance += 0.5 * (std::abs(fits[a].normal.dot(pb) - fits[a].offset) +
                         std::abs(fits[b].normal.dot(pa) - fits[b].offset));
    c.z += 0.5 * (pa.z() + pb.z());
  }
  for (const auto& [pair, c] : contacts) {
    if (c.pixels < kMinCutContact) continue;
    const double cosine = fits[pair.first].normal.dot(fits[pair.second].normal);
    if (cosine < g.cos_angle ||
        c.distance / c.pixels > g.tolerance(static_cast<float>(c.z / c.pixels))) {
      continue;
    }
    const std::size_t ra = pieces.root(pair.first), rb = pieces.root(pair.second);
    if (ra != rb) pieces.parent[std::max(ra, rb)] = std::min(ra, rb);
  }
}

// The regions being refined: sums and pixel counts, one per region.
struct Regions {
  std::vector<RegionFit> fits;
  std::vector<Moments> moments;
  std::vector<std::size_t> counts;
};

// Keep: joined pieces of at least min_inliers pixels become regions, in order of their first
// piece; the label image is renumbered to them.
Regions keep_regions(const Growing& g, std::size_t min_inliers, int team, Pieces& pieces,
                     std::vector<std::int32_t>& labels) {
  const std::size_t count = pieces.all.size();
  std::vector<std::int32_t> region_of(count, kNoPlane);
  Regions regions;
  std::vector<Piece> joined(count);
  for (std::size_t k = 0; k < count; ++k) {
    Piece& root = joined[pieces.root(k)];
    root.moments.merge(pieces.all[k].moments);
    root.pixels += pieces.all[k].pixels;
  }
  for (std::size_t k = 0; k < count; ++k) {
    if (pieces.root(k) != k) continue;
    if (joined[k].pixels < min_inliers || joined[k].moments.n < 3) continue;
    region_of[k] = static_cast<std::int32_t>(regions.moments.size());
    regions.moments.push_back(joined[k].moments);
    regions.counts.push_back(joined[k].pixels);
  }
  for (std::size_t k = 0; k < count; ++k) region_of[k] = region_of[pieces.root(k)];
#pragma omp parallel for num_threads(team) schedule(static)
  for (std::int64_t i = 0; i < static_cast<std::int64_t>(g.n); ++i) {
    if (labels[i] != kNoPlane) labels[i] = region_of[pieces.of_label(labels[i])];
  }
  regions.fits.resize(regions.moments.size());
  for (std::size_t r = 0; r < regions.fits.size(); ++r) regions.fits[r] = regions.moments[r].fit();
  return regions;
}

// Refine: each region claims unassigned pixels with a point near its plane, one ring of pixels
// per step, the regions' frontiers in the order they were grown. Unlike growing, it reaches the
// image's outermost pixels.
void refine(const Growing& g, int steps, std::vector<std::uint32_t> frontier, Regions& regions,
            std::vector<std::int32_t>& labels) {
  const int w = g.w, h = g.h;
  std::vector<std::uint32_t> next;
  for (int ring = 0; ring < steps && !frontier.empty(); ++ring) {
    next.clear();
    for (const std::uint32_t i : frontier) {
      const std::int32_t id = labels[i];
      const RegionFit& r = regions.fits[id];
      const Vec3f normal = r.normal.cast<float>();
      const float offset = static_cast<float>(r.offset);
      const int iu = static_cast<int>(i % w), iv = static_cast<int>(i / w);
      const bool inside[4] = {iu > 0, iu + 1 < w, iv > 0, iv + 1 < h};
      for (int k = 0; k < 4; ++k) {
        if (!inside[k]) continue;
        const std::size_t j = i + g.step[k];
        if (labels[j] != kNoPlane) continue;
        const Vec3f& p = g.cloud.points[j];
        if (!OrganizedCloud::is_valid(p) || std::abs(normal.dot(p) - offset) > g.tolerance(p.z())) {
          continue;
        }
        labels[j] = id;
        ++regions.counts[id];
        if (g.measured(j)) regions.moments[id].add(p);
        next.push_back(static_cast<std::uint32_t>(j));
      }
    }
    frontier.swap(next);
  }
}

}  // namespace

std::vector<RegionFit> grow_planes(const OrganizedCloud& cloud, const std::vector<Vec3f>& normals,
                                   const std::vector<std::uint8_t>* filled,
                                   const PerceptionParams::Planes& params,
                                   std::vector<std::int32_t>* labels_out, int threads) {
  Growing g{cloud, normals, filled};
  g.w = cloud.width;
  g.h = cloud.height;
  g.n = static_cast<std::size_t>(g.w) * g.h;
  g.a = static_cast<float>(params.distance_threshold);
  g.b = static_cast<float>(params.distance_threshold_quadratic);
  g.cos_angle = static_cast<float>(std::cos(deg_to_rad(params.angle_threshold_deg)));
  g.cos_seed = static_cast<float>(std::cos(deg_to_rad(params.seed_angle_deg)));
  const std::ptrdiff_t step[4] = {-1, 1, -g.w, g.w};
  std::copy(step, step + 4, g.step);
  std::vector<std::int32_t>& labels = *labels_out;
  labels.assign(g.n, kNoPlane);
  const int team = thread_team(threads);
  mark_pixels(g, team);

  const int cut = g.h / 2;
  const std::size_t min_piece =
      std::min<std::size_t>(static_cast<std::size_t>(params.min_inliers), kMaxDroppedPiece);
  std::vector<std::uint8_t> released(g.n, 0);
  Half halves[kHalves];
#pragma omp parallel for num_threads(std::min(kHalves, team)) schedule(static, 1)
  for (int half = 0; half < kHalves; ++half) {
    halves[half] = grow_half(g, half, cut, min_piece, labels, released);
  }

  Pieces pieces;
  pieces.all = halves[0].pieces;
  pieces.all.insert(pieces.all.end(), halves[1].pieces.begin(), halves[1].pieces.end());
  pieces.top_count = halves[0].pieces.size();
  pieces.half_label = g.n / 2;
  pieces.parent.resize(pieces.all.size());
  std::iota(pieces.parent.begin(), pieces.parent.end(), 0);
  join_across_cut(g, cut, labels, pieces);

  Regions regions =
      keep_regions(g, static_cast<std::size_t>(params.min_inliers), team, pieces, labels);
  std::vector<std::uint32_t> frontier;
  for (const Half& half : halves) {
    for (const std::uint32_t i : half.frontier) {
      if (labels[i] != kNoPlane) frontier.push_back(i);
    }
  }
  refine(g, params.refine_steps, std::move(frontier), regions, labels);

  for (std::size_t r = 0; r < regions.fits.size(); ++r) {
    regions.fits[r] = regions.moments[r].fit();
    regions.fits[r].pixels = regions.counts[r];
  }
  return regions.fits;
}

}  // namespace sfnn::perception

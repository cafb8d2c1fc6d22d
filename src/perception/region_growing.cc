#include "perception/region_growing.h"

#include <omp.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <map>
#include <numeric>

#include "core/threads.h"
#include "perception/plane.h"

namespace sfnn::perception {
namespace {

// Running sums of a point set, for a least-squares plane (in double: ample for
// points within a few metres and millimetre spreads). Sums of two sets add.
struct Moments {
  std::size_t n = 0;
  double sx = 0, sy = 0, sz = 0;
  double sxx = 0, sxy = 0, sxz = 0, syy = 0, syz = 0, szz = 0;

  void merge(const Moments &o) {
    n += o.n;
    sx += o.sx, sy += o.sy, sz += o.sz;
    sxx += o.sxx, sxy += o.sxy, sxz += o.sxz, syy += o.syy, syz += o.syz,
        szz += o.szz;
  }

  void add(const Vec3f &p) {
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

  // Plane through the centroid with the direction of least variance as normal,
  // facing the camera at the origin; rms is the root of that least variance.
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
    if (f.normal.dot(f.centroid) > 0)
      f.normal = -f.normal;
    f.offset = f.normal.dot(f.centroid);
    f.rms = std::sqrt(std::max(0.0, solver.eigenvalues()(0)));
    return f;
  }
};

bool finite(const Vec3f &v) {
  return std::isfinite(v.x()) && std::isfinite(v.y()) && std::isfinite(v.z());
}

} // namespace

std::vector<RegionFit> grow_planes(const OrganizedCloud &cloud,
                                   const std::vector<Vec3f> &normals,
                                   const std::vector<std::uint8_t> *filled,
                                   const PerceptionParams::Planes &params,
                                   std::vector<std::int32_t> *labels_out,
                                   int threads) {
  const int w = cloud.width, h = cloud.height;
  const std::size_t n = static_cast<std::size_t>(w) * h;
  std::vector<std::int32_t> &labels = *labels_out;
  labels.assign(n, kNoPlane);
  // 1: has a point, 2: and a normal; 0 at the image border so neighbour loops
  // need no bounds.
  std::vector<std::uint8_t> state(n, 0);
  const auto measured = [filled](std::size_t i) {
    return !filled || !(*filled)[i];
  };
  const int team = thread_team(threads);
#pragma omp parallel for num_threads(team) schedule(static)
  for (int v = 1; v < h - 1; ++v) {
    for (int u = 1; u + 1 < w; ++u) {
      const std::size_t i = static_cast<std::size_t>(v) * w + u;
      if (OrganizedCloud::is_valid(cloud.points[i]))
        state[i] = finite(normals[i]) ? 2 : 1;
    }
  }
  const float a = static_cast<float>(params.distance_threshold);
  const float b = static_cast<float>(params.distance_threshold_quadratic);
  const auto tolerance = [a, b](float z) { return a + b * z * z; };
  const float cos_angle =
      static_cast<float>(std::cos(deg_to_rad(params.angle_threshold_deg)));
  const float cos_seed =
      static_cast<float>(std::cos(deg_to_rad(params.seed_angle_deg)));
  const std::ptrdiff_t step[4] = {-1, 1, -w, w};

  constexpr int kSeedStep = 4;
  const auto good_seed = [&](std::size_t i) {
    if (state[i] != 2 || !measured(i))
      return false;
    const Vec3f &ni = normals[i];
    const Vec3f &pi = cloud.points[i];
    const float tol = tolerance(pi.z());
    for (const std::ptrdiff_t d :
         {-kSeedStep, kSeedStep, -kSeedStep * w, kSeedStep * w}) {
      const std::size_t j = i + d;
      if (state[j] != 2 || ni.dot(normals[j]) < cos_seed)
        return false;
      if (std::abs(ni.dot(cloud.points[j] - pi)) > tol)
        return false;
    }
    return true;
  };

  // Growing runs in two halves of the image, in parallel, each region kept
  // inside its half; pieces that meet across the cut and agree are then joined.
  // The halves are fixed, so the result does not depend on the thread count.
  struct Piece {
    Moments moments;
    std::size_t pixels = 0;
  };
  struct Half {
    std::vector<Piece> pieces;
    std::vector<std::uint32_t>
        frontier; // pixels with a neighbour they did not take
  };
  constexpr int kHalves = 2;
  Half halves[kHalves];
  const int cut = h / 2;
  // A piece this small is dropped at once; the rest wait for the join to be
  // judged.
  const std::size_t min_piece =
      std::min<std::size_t>(static_cast<std::size_t>(params.min_inliers), 256);
  // Pixels of a piece that was too small: they may join a later region but seed
  // none, so the same small patch is not grown again from every seed inside it.
  std::vector<std::uint8_t> released(n, 0);
#pragma omp parallel for num_threads(std::min(kHalves, team))                  \
    schedule(static, 1)
  for (int half = 0; half < kHalves; ++half) {
    Half &out = halves[half];
    const int v_begin = half == 0 ? 0 : cut, v_end = half == 0 ? cut : h;
    const std::size_t first = static_cast<std::size_t>(v_begin) * w,
                      last = static_cast<std::size_t>(v_end) * w;
    // Pieces are numbered in the label image from 0 in the top half and from n
    // / 2 in the bottom one until they are joined.
    const std::int32_t base = half == 0 ? 0 : static_cast<std::int32_t>(n / 2);
    std::vector<std::uint32_t> queue;
    queue.reserve(last - first);
    // The same seed grid as one pass over the whole image would use.
    int v0 = kSeedStep + 1;
    if (v_begin > v0)
      v0 += (v_begin - v0 + kSeedStep - 1) / kSeedStep * kSeedStep;
    for (int v = v0; v < std::min(v_end, h - kSeedStep - 1); v += kSeedStep) {
      for (int u = kSeedStep + 1; u + kSeedStep + 1 < w; u += kSeedStep) {
        const std::size_t seed = static_cast<std::size_t>(v) * w + u;
        if (labels[seed] != kNoPlane || released[seed] || !good_seed(seed))
          continue;
        const auto id = base + static_cast<std::int32_t>(out.pieces.size());
        Moments m;
        std::size_t pixels = 1;
        Vec3f normal = normals[seed];
        float offset = normal.dot(cloud.points[seed]);
        // A least-squares normal of a small noisy patch is worse than the
        // seed's smoothed normal: the first refit waits for a patch of some 32
        // x 32 pixels.
        std::size_t next_fit = 1024;
        const std::size_t frontier_start = out.frontier.size();
        queue.clear();
        queue.push_back(static_cast<std::uint32_t>(seed));
        labels[seed] = id;
        m.add(cloud.points[seed]);
        for (std::size_t head = 0; head < queue.size(); ++head) {
          const std::uint32_t i = queue[head];
          bool rejected = false;
          for (const std::ptrdiff_t d : step) {
            const std::size_t j = i + d;
            if (j < first || j >= last) {
              rejected =
                  true; // the other half: refinement may still reach across
              continue;
            }
            if (labels[j] != kNoPlane)
              continue;
            const Vec3f &p = cloud.points[j];
            if (state[j] != 2 || normal.dot(normals[j]) < cos_angle ||
                std::abs(normal.dot(p) - offset) > tolerance(p.z())) {
              rejected = true;
              continue;
            }
            labels[j] = id;
            queue.push_back(static_cast<std::uint32_t>(j));
            ++pixels;
            if (!measured(j))
              continue;
            m.add(p);
            if (m.n >= next_fit) {
              const RegionFit f = m.fit();
              normal = f.normal.cast<float>();
              offset = static_cast<float>(f.offset);
              next_fit *= 2;
            }
          }
          if (rejected)
            out.frontier.push_back(i);
        }
        if (pixels < min_piece || m.n < 3) {
          for (const std::uint32_t i : queue) {
            labels[i] = kNoPlane;
            released[i] = 1;
          }
          out.frontier.resize(frontier_start);
          continue;
        }
        out.pieces.push_back(Piece{m, pixels});
      }
    }
  }

  // Join pieces that meet across the cut: their planes agree in angle and,
  // along the cut, in distance. Pieces are numbered top half first.
  const std::size_t top_count = halves[0].pieces.size();
  std::vector<Piece> pieces = halves[0].pieces;
  pieces.insert(pieces.end(), halves[1].pieces.begin(), halves[1].pieces.end());
  const auto piece_of = [&](std::int32_t label) {
    return label < static_cast<std::int32_t>(n / 2)
               ? static_cast<std::size_t>(label)
               : top_count + static_cast<std::size_t>(
                                 label - static_cast<std::int32_t>(n / 2));
  };
  std::vector<RegionFit> fits(pieces.size());
  for (std::size_t k = 0; k < pieces.size(); ++k)
    fits[k] = pieces[k].moments.fit();
  std::vector<std::size_t> parent(pieces.size());
  std::iota(parent.begin(), parent.end(), 0);
  const auto find = [&parent](std::size_t x) {
    while (parent[x] != x)
      x = parent[x] = parent[parent[x]];
    return x;
  };
  if (cut > 0 && cut < h) {
    struct Contact {
      std::size_t pixels = 0;
      double distance = 0.0; // summed point-to-other-plane distances
      double z = 0.0;
    };
    std::map<std::pair<std::size_t, std::size_t>, Contact> contacts;
    for (int u = 0; u < w; ++u) {
      const std::size_t above = static_cast<std::size_t>(cut - 1) * w + u,
                        below = above + w;
      if (labels[above] == kNoPlane || labels[below] == kNoPlane)
        continue;
      const std::size_t a = piece_of(labels[above]),
                        b = piece_of(labels[below]);
      const Vec3 pa = cloud.points[above].cast<double>(),
                 pb = cloud.points[below].cast<double>();
      Contact &c = contacts[{a, b}];
      ++c.pixels;
      c.distance += 0.5 * (std::abs(fits[a].normal.dot(pb) - fits[a].offset) +
                           std::abs(fits[b].normal.dot(pa) - fits[b].offset));
      c.z += 0.5 * (pa.z() + pb.z());
    }
    for (const auto &[pair, c] : contacts) {
      if (c.pixels < 4)
        continue;
      const double cosine =
          fits[pair.first].normal.dot(fits[pair.second].normal);
      if (cosine < cos_angle ||
          c.distance / c.pixels >
              tolerance(static_cast<float>(c.z / c.pixels))) {
        continue;
      }
      const std::size_t ra = find(pair.first), rb = find(pair.second);
      if (ra != rb)
        parent[std::max(ra, rb)] = std::min(ra, rb);
    }
  }
  // Regions: joined pieces with at least min_inliers pixels, in order of their
  // first piece.
  std::vector<std::int32_t> region_of(pieces.size(), kNoPlane);
  std::vector<Moments> moments;
  std::vector<std::size_t> counts; // pixels of each region
  std::vector<Piece> joined(pieces.size());
  for (std::size_t k = 0; k < pieces.size(); ++k) {
    Piece &root = joined[find(k)];
    root.moments.merge(pieces[k].moments);
    root.pixels += pieces[k].pixels;
  }
  for (std::size_t k = 0; k < pieces.size(); ++k) {
    if (find(k) != k)
      continue;
    if (joined[k].pixels < static_cast<std::size_t>(params.min_inliers) ||
        joined[k].moments.n < 3)
      continue;
    region_of[k] = static_cast<std::int32_t>(moments.size());
    moments.push_back(joined[k].moments);
    counts.push_back(joined[k].pixels);
  }
  for (std::size_t k = 0; k < pieces.size(); ++k)
    region_of[k] = region_of[find(k)];
#pragma omp parallel for num_threads(team) schedule(static)
  for (std::int64_t i = 0; i < static_cast<std::int64_t>(n); ++i) {
    if (labels[i] != kNoPlane)
      labels[i] = region_of[piece_of(labels[i])];
  }
  std::vector<RegionFit> regions(moments.size());
  for (std::size_t r = 0; r < regions.size(); ++r)
    regions[r] = moments[r].fit();
  std::vector<std::uint32_t> frontier;
  for (const Half &half : halves) {
    for (const std::uint32_t i : half.frontier) {
      if (labels[i] != kNoPlane)
        frontier.push_back(i);
    }
  }

  // Refinement: each region claims unassigned pixels with a point near its
  // plane, one ring of pixels per step, the regions' frontiers in the order
  // they were grown. Unlike growing, it reaches the image's outermost pixels.
  std::vector<std::uint32_t> next;
  for (int ring = 0; ring < params.refine_steps && !frontier.empty(); ++ring) {
    next.clear();
    for (const std::uint32_t i : frontier) {
      const std::int32_t id = labels[i];
      const RegionFit &r = regions[id];
      const Vec3f normal = r.normal.cast<float>();
      const float offset = static_cast<float>(r.offset);
      const int iu = static_cast<int>(i % w), iv = static_cast<int>(i / w);
      const bool inside[4] = {iu > 0, iu + 1 < w, iv > 0, iv + 1 < h};
      for (int k = 0; k < 4; ++k) {
        if (!inside[k])
          continue;
        const std::size_t j = i + step[k];
        if (labels[j] != kNoPlane)
          continue;
        const Vec3f &p = cloud.points[j];
        if (!OrganizedCloud::is_valid(p) ||
            std::abs(normal.dot(p) - offset) > tolerance(p.z())) {
          continue;
        }
        labels[j] = id;
        ++counts[id];
        if (measured(j))
          moments[id].add(p);
        next.push_back(static_cast<std::uint32_t>(j));
      }
    }
    frontier.swap(next);
  }

  for (std::size_t r = 0; r < regions.size(); ++r) {
    regions[r] = moments[r].fit();
    regions[r].pixels = counts[r];
  }
  return regions;
}

} // namespace sfnn::perception

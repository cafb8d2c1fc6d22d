#include "perception/perception.h"

#include <omp.h>

#include <algorithm>
#include <numeric>
#include <string>

#include "core/error.h"
#include "core/threads.h"
#include "core/timer.h"
#include "perception/dropouts.h"
#include "perception/normals.h"
#include "perception/organized_cloud.h"
#include "perception/plane_area.h"
#include "perception/region_growing.h"

namespace sfnn::perception {
namespace {

// The regions largest first, and each old index's new one.
struct Ordered {
  std::vector<RegionFit> regions;
  std::vector<std::int32_t> new_id;
};

Ordered largest_first(const std::vector<RegionFit>& found) {
  std::vector<std::int32_t> order(found.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&found](std::int32_t a, std::int32_t b) {
    return found[a].pixels > found[b].pixels;
  });
  Ordered out;
  out.new_id.resize(found.size());
  out.regions.resize(found.size());
  for (std::size_t i = 0; i < order.size(); ++i) {
    out.new_id[order[i]] = static_cast<std::int32_t>(i);
    out.regions[i] = found[order[i]];
  }
  return out;
}

// Each plane's pixel box and boundary (an inlier with a 4-neighbour outside).
struct Outlines {
  std::vector<PixelBox> boxes;
  std::vector<std::vector<std::uint32_t>> boundaries;
};

// One pass in a fixed number of row blocks: the new labels into `labels_out`, and each plane's
// box and boundary (the old labels tell the boundary, as equal stays equal). The blocks are
// fixed, so the result does not depend on the thread count.
Outlines relabel(const std::vector<std::int32_t>& labels, const std::vector<std::int32_t>& new_id,
                 int w, int h, int threads, std::vector<std::int32_t>* labels_out) {
  const std::size_t count = new_id.size();
  constexpr int kBlocks = 8;
  std::vector<PixelBox> boxes(kBlocks * count, PixelBox::none(w, h));
  std::vector<std::vector<std::uint32_t>> edges(kBlocks * count);
  std::vector<std::int32_t>& out = *labels_out;
  out.resize(labels.size());
  const int team = thread_team(threads);
#pragma omp parallel for num_threads(team) schedule(static, 1)
  for (int block = 0; block < kBlocks; ++block) {
    // Block-local, so that threads do not share cache lines.
    std::vector<PixelBox> box(count, PixelBox::none(w, h));
    std::vector<std::vector<std::uint32_t>> edge(count);
    // A row goes by runs of one label. The boundary is core/label_image.h's
    // on_region_boundary, pixel for pixel: a run's ends are on it (the pixel beyond either end
    // is another label or outside), and so is every pixel of the image's first and last rows;
    // a pixel inside a run is on it when the pixel above or below differs.
    for (int v = h * block / kBlocks; v < h * (block + 1) / kBlocks; ++v) {
      const std::size_t first = static_cast<std::size_t>(v) * w;
      const std::int32_t* const row = labels.data() + first;
      std::int32_t* const row_out = out.data() + first;
      const bool edge_row = v == 0 || v + 1 == h;
      for (int u = 0, end = 0; u < w; u = end) {
        const std::int32_t old = row[u];
        end = u + 1;
        while (end < w && row[end] == old) ++end;
        const std::int32_t id = old == kNoPlane ? kNoPlane : new_id[old];
        std::fill(row_out + u, row_out + end, id);
        if (id == kNoPlane) continue;
        box[id].add(u, v);
        box[id].add(end - 1, v);
        std::vector<std::uint32_t>& boundary = edge[id];
        boundary.push_back(static_cast<std::uint32_t>(first + u));
        for (int x = u + 1; x + 1 < end; ++x) {
          if (edge_row || row[x - w] != old || row[x + w] != old) {
            boundary.push_back(static_cast<std::uint32_t>(first + x));
          }
        }
        if (end - 1 > u) boundary.push_back(static_cast<std::uint32_t>(first + end - 1));
      }
    }
    for (std::size_t id = 0; id < count; ++id) {
      boxes[block * count + id] = box[id];
      edges[block * count + id] = std::move(edge[id]);
    }
  }
  Outlines outlines;
  outlines.boxes.assign(count, PixelBox::none(w, h));
  outlines.boundaries.resize(count);
  for (std::size_t i = 0; i < count; ++i) {
    for (int block = 0; block < kBlocks; ++block) {
      outlines.boxes[i].add(boxes[block * count + i]);
      const auto& e = edges[block * count + i];
      outlines.boundaries[i].insert(outlines.boundaries[i].end(), e.begin(), e.end());
    }
  }
  return outlines;
}

}  // namespace

struct Perception::Impl {
  PerceptionParams params;
  int threads = 0;
  NormalEstimator normals_estimator;
  MeshAreaEstimator mesher;
  std::vector<Vec3f> normals;
  OrganizedCloud cloud;
  std::vector<double> column_rays;   // k.ray(u, v).x() of each column
  std::vector<std::int32_t> labels;  // of grow_planes, before sorting
  sensor::DepthImage filled_image;
  std::vector<std::uint8_t> filled;

  Impl(const PerceptionParams& p, int t) : params(p), threads(t), normals_estimator(p.normals) {}
};

Perception::Perception(const PerceptionParams& params, int threads) {
  require_valid_params(params, "PerceptionParams");
  impl_ = std::make_unique<Impl>(params, threads);
}
Perception::~Perception() = default;

const PerceptionParams& Perception::params() const { return impl_->params; }

const OrganizedCloud& Perception::cloud_of(const sensor::DepthImage& image) {
  const bool fill = impl_->params.dropouts.fill;
  if (fill) {
    impl_->filled_image.intrinsics = image.intrinsics;
    impl_->filled_image.X_WC = image.X_WC;
    fill_dropouts(image, impl_->params.dropouts.radius, &impl_->filled_image.depth, &impl_->filled,
                  impl_->threads);
  }
  depth_to_cloud(fill ? impl_->filled_image : image, impl_->threads, &impl_->cloud,
                 &impl_->column_rays);
  return impl_->cloud;
}

PlaneFrame Perception::process(const sensor::DepthImage& image) {
  const auto& k = image.intrinsics;
  if (k.width <= 0 || k.height <= 0 || image.depth.size() != k.pixel_count()) {
    throw DataError("depth image has " + std::to_string(image.depth.size()) + " values for a " +
                    std::to_string(k.width) + "x" + std::to_string(k.height) + " camera");
  }
  PlaneFrame frame;
  frame.intrinsics = k;
  frame.X_WC = image.X_WC;
  const Stopwatch total;
  Stopwatch stage;

  const OrganizedCloud& cloud = cloud_of(image);
  frame.times.cloud = stage.seconds() * 1e3;
  stage.restart();

  impl_->normals_estimator.compute(cloud, impl_->threads, &impl_->normals);
  frame.times.normals = stage.seconds() * 1e3;
  stage.restart();

  const std::vector<std::uint8_t>* filled = impl_->params.dropouts.fill ? &impl_->filled : nullptr;
  const Ordered ordered = largest_first(grow_planes(
      cloud, impl_->normals, filled, impl_->params.planes, &impl_->labels, impl_->threads));
  Outlines outlines =
      relabel(impl_->labels, ordered.new_id, k.width, k.height, impl_->threads, &frame.labels);
  frame.times.planes = stage.seconds() * 1e3;
  stage.restart();

  const AreaMethod method = impl_->params.area.method;
  std::vector<double> footprint, mesh;
  if (method != AreaMethod::kMesh) {
    footprint = footprint_areas(frame.labels, k, ordered.regions, impl_->threads);
  }
  if (method != AreaMethod::kFootprint)
    mesh = impl_->mesher.areas(frame.labels, k, ordered.regions);
  frame.times.area = stage.seconds() * 1e3;

  const Mat3 R_WC = image.X_WC.linear();
  frame.planes.resize(ordered.regions.size());
  for (std::size_t i = 0; i < frame.planes.size(); ++i) {
    Plane& plane = frame.planes[i];
    const RegionFit& r = ordered.regions[i];
    plane.id = static_cast<int>(i);
    plane.normal = (R_WC * r.normal).normalized();
    plane.point = image.X_WC * r.centroid;
    plane.offset = plane.normal.dot(plane.point);
    plane.inliers = r.count;
    plane.rms = r.rms;
    if (!footprint.empty()) plane.area_footprint = footprint[i];
    if (!mesh.empty()) plane.area_mesh = mesh[i];
    plane.area = method == AreaMethod::kMesh ? plane.area_mesh : plane.area_footprint;
    plane.box = outlines.boxes[i];
    plane.boundary = std::move(outlines.boundaries[i]);
  }
  frame.times.total = total.seconds() * 1e3;
  return frame;
}

}  // namespace sfnn::perception

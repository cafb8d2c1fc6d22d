// Each perception and detection stage at 640x480 on girder_b's default view (noise-free and with
// structured-light noise), beside PCL's plain chain on the same image: one
// IntegralImageNormalEstimation kept alive, OrganizedMultiPlaneSegmentation::segmentAndRefine
// and OrganizedFastMesh, in one run. Times are per frame.
//
//   build/bin/bench/perception --benchmark_min_time=1

#include <benchmark/benchmark.h>
#include <pcl/features/integral_image_normal.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/segmentation/organized_multi_plane_segmentation.h>
#include <pcl/surface/organized_fast_mesh.h>

#include <map>
#include <memory>
#include <string>

#include "core/random.h"
#include "detection/detector.h"
#include "perception/dropouts.h"
#include "perception/normals.h"
#include "perception/organized_cloud.h"
#include "perception/perception.h"
#include "perception/plane_area.h"
#include "perception/region_growing.h"
#include "sensor/noise.h"
#include "sensor/ray_caster.h"
#include "world/scene.h"

namespace {

using namespace sfnn;

// One image and everything each stage needs as input, computed once.
struct Fixture {
  sensor::DepthImage image;
  sensor::DepthImage filled_image;
  std::vector<std::uint8_t> filled;
  perception::OrganizedCloud cloud;
  std::vector<Vec3f> normals;
  std::vector<std::int32_t> labels;
  std::vector<perception::RegionFit> regions;
  perception::PlaneFrame frame;
};

const Fixture& fixture(bool noisy) {
  static std::map<bool, std::unique_ptr<Fixture>> cache;
  auto& f = cache[noisy];
  if (f) return *f;
  f = std::make_unique<Fixture>();
  const world::Scene scene =
      world::load_scene(std::string(SFNN_SOURCE_DIR) + "/scenes/girder_b.yaml");
  const sensor::RayCaster caster(scene.mesh);
  sensor::Scan scan = caster.render(sensor::Intrinsics::structure_sensor(),
                                    look_at(scene.default_view.eye, scene.default_view.target));
  if (noisy)
    sensor::make_noise_model("structured_light")->apply(scan, derive_seed(1, {"scan", scene.name}));
  f->image = scan.image;
  const perception::PerceptionParams p;
  f->filled_image = f->image;
  perception::fill_dropouts(f->image, p.dropouts.radius, &f->filled_image.depth, &f->filled);
  f->cloud = perception::depth_to_cloud(f->filled_image);
  perception::NormalEstimator(p.normals).compute(f->cloud, 0, &f->normals);
  f->regions = perception::grow_planes(f->cloud, f->normals, &f->filled, p.planes, &f->labels);
  perception::Perception perception(p);
  f->frame = perception.process(f->image);
  return *f;
}

bool noisy(const benchmark::State& state) { return state.range(0) != 0; }

void BM_FillDropouts(benchmark::State& state) {
  const Fixture& f = fixture(noisy(state));
  std::vector<float> depth;
  std::vector<std::uint8_t> filled;
  for (auto _ : state) {
    benchmark::DoNotOptimize(perception::fill_dropouts(f.image, 3, &depth, &filled));
  }
}

void BM_DepthToCloud(benchmark::State& state) {
  const Fixture& f = fixture(noisy(state));
  for (auto _ : state)
    benchmark::DoNotOptimize(perception::depth_to_cloud(f.filled_image).points.data());
}

// range(1): threads; the default parameters: 2 bands, normals on every 2nd pixel (decimation 2).
void BM_Normals(benchmark::State& state) {
  const Fixture& f = fixture(noisy(state));
  perception::NormalEstimator estimator(perception::PerceptionParams{}.normals);
  std::vector<Vec3f> normals;
  estimator.compute(f.cloud, 1, &normals);  // warm: the first frame allocates
  for (auto _ : state) {
    estimator.compute(f.cloud, static_cast<int>(state.range(1)), &normals);
    benchmark::DoNotOptimize(normals.data());
  }
}

void BM_RegionGrowing(benchmark::State& state) {
  const Fixture& f = fixture(noisy(state));
  const perception::PerceptionParams p;
  std::vector<std::int32_t> labels;
  for (auto _ : state) {
    benchmark::DoNotOptimize(
        perception::grow_planes(f.cloud, f.normals, &f.filled, p.planes, &labels).data());
  }
}

void BM_AreaFootprint(benchmark::State& state) {
  const Fixture& f = fixture(noisy(state));
  for (auto _ : state) {
    benchmark::DoNotOptimize(
        perception::footprint_areas(f.labels, f.image.intrinsics, f.regions).data());
  }
}

void BM_AreaMesh(benchmark::State& state) {
  const Fixture& f = fixture(noisy(state));
  perception::MeshAreaEstimator mesher;
  for (auto _ : state) {
    benchmark::DoNotOptimize(mesher.areas(f.labels, f.image.intrinsics, f.regions).data());
  }
}

void BM_TunnelDetector(benchmark::State& state) {
  const Fixture& f = fixture(noisy(state));
  const detection::TunnelParams params;
  for (auto _ : state) {
    benchmark::DoNotOptimize(
        detection::detect_tunnel(f.frame.planes, f.frame.X_WC.linear().col(2), params));
  }
}

void BM_ManholeDetector(benchmark::State& state) {
  const Fixture& f = fixture(noisy(state));
  const detection::ManholeParams params;
  for (auto _ : state) {
    benchmark::DoNotOptimize(detection::detect_manhole(f.frame, Vec3::UnitX(), params));
  }
}

// Perception::process (fill, cloud, normals, planes, footprint areas, world frame) and both
// detectors: what one camera frame costs. range(1): threads.
void BM_PerceptionAndDetection(benchmark::State& state) {
  const Fixture& f = fixture(noisy(state));
  perception::Perception perception({}, static_cast<int>(state.range(1)));
  const detection::DetectionParams params;
  perception.process(f.image);  // warm
  perception::PerceptionTimes sum;
  double detectors = 0.0;
  for (auto _ : state) {
    const perception::PlaneFrame frame = perception.process(f.image);
    const detection::FrameDetection found = detection::detect(frame, params);
    benchmark::DoNotOptimize(found);
    sum.cloud += frame.times.cloud;
    sum.normals += frame.times.normals;
    sum.planes += frame.times.planes;
    sum.area += frame.times.area;
    sum.total += frame.times.total;
    detectors += found.times.tunnel + found.times.manhole;
  }
  // Mean milliseconds of each stage, as PlaneFrame::times reports them.
  const double n = static_cast<double>(state.iterations());
  state.counters["fill_cloud_ms"] = sum.cloud / n;
  state.counters["normals_ms"] = sum.normals / n;
  state.counters["planes_ms"] = sum.planes / n;
  state.counters["area_ms"] = sum.area / n;
  state.counters["other_ms"] = (sum.total - sum.cloud - sum.normals - sum.planes - sum.area) / n;
  state.counters["detect_ms"] = detectors / n;
}

// PCL's plain chain on the same image: the raw cloud (no filling), default-style parameters.
struct PclChain {
  pcl::PointCloud<pcl::PointXYZ>::Ptr cloud{new pcl::PointCloud<pcl::PointXYZ>};
  pcl::PointCloud<pcl::Normal>::Ptr normals{new pcl::PointCloud<pcl::Normal>};
  pcl::IntegralImageNormalEstimation<pcl::PointXYZ, pcl::Normal> estimator;
  pcl::OrganizedMultiPlaneSegmentation<pcl::PointXYZ, pcl::Normal, pcl::Label> segmenter;
  pcl::OrganizedFastMesh<pcl::PointXYZ> mesher;

  explicit PclChain(const sensor::DepthImage& image) {
    const perception::OrganizedCloud c = perception::depth_to_cloud(image);
    cloud->resize(static_cast<std::uint32_t>(c.width), static_cast<std::uint32_t>(c.height));
    cloud->is_dense = false;
    for (std::size_t i = 0; i < c.points.size(); ++i) {
      (*cloud)[i].x = c.points[i].x();
      (*cloud)[i].y = c.points[i].y();
      (*cloud)[i].z = c.points[i].z();
    }
    estimator.setNormalEstimationMethod(estimator.AVERAGE_3D_GRADIENT);
    estimator.setMaxDepthChangeFactor(0.02f);
    estimator.setNormalSmoothingSize(20.0f);
    estimator.setDepthDependentSmoothing(false);
    estimator.setInputCloud(cloud);
    segmenter.setMinInliers(1500);
    segmenter.setAngularThreshold(deg_to_rad(3.0));
    segmenter.setDistanceThreshold(0.02);
    segmenter.setMaximumCurvature(0.01);
    mesher.setTrianglePixelSize(1);
    mesher.setTriangulationType(pcl::OrganizedFastMesh<pcl::PointXYZ>::TRIANGLE_RIGHT_CUT);
    mesher.setInputCloud(cloud);
    compute_normals();  // warm: the first frame allocates
  }
  // A new frame: setInputCloud rebuilds the integral images, as a camera loop must.
  void compute_normals() {
    estimator.setInputCloud(cloud);
    estimator.compute(*normals);
  }
  std::size_t segment() {
    std::vector<pcl::PlanarRegion<pcl::PointXYZ>,
                Eigen::aligned_allocator<pcl::PlanarRegion<pcl::PointXYZ>>>
        regions;
    std::vector<pcl::ModelCoefficients> coefficients;
    std::vector<pcl::PointIndices> inliers, label_indices, boundaries;
    pcl::PointCloud<pcl::Label>::Ptr labels(new pcl::PointCloud<pcl::Label>);
    segmenter.setInputNormals(normals);
    segmenter.setInputCloud(cloud);
    segmenter.segmentAndRefine(regions, coefficients, inliers, labels, label_indices, boundaries);
    return regions.size();
  }
  std::size_t mesh() {
    mesher.setInputCloud(cloud);
    std::vector<pcl::Vertices> triangles;
    mesher.reconstruct(triangles);
    return triangles.size();
  }
};

PclChain& pcl_chain(bool noisy_image) {
  static std::map<bool, std::unique_ptr<PclChain>> cache;
  auto& c = cache[noisy_image];
  if (!c) c = std::make_unique<PclChain>(fixture(noisy_image).image);
  return *c;
}

void BM_PclNormals(benchmark::State& state) {
  PclChain& c = pcl_chain(noisy(state));
  for (auto _ : state) c.compute_normals();
}

void BM_PclSegmentAndRefine(benchmark::State& state) {
  PclChain& c = pcl_chain(noisy(state));
  c.compute_normals();
  std::size_t planes = 0;
  for (auto _ : state) planes = c.segment();
  state.counters["planes"] = static_cast<double>(planes);
}

void BM_PclOrganizedFastMesh(benchmark::State& state) {
  PclChain& c = pcl_chain(noisy(state));
  for (auto _ : state) benchmark::DoNotOptimize(c.mesh());
}

void BM_PclChain(benchmark::State& state) {
  PclChain& c = pcl_chain(noisy(state));
  for (auto _ : state) {
    c.compute_normals();
    benchmark::DoNotOptimize(c.segment());
    benchmark::DoNotOptimize(c.mesh());
  }
}

void noise_args(benchmark::internal::Benchmark* b) {
  b->ArgName("noise")->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);
}
void noise_thread_args(benchmark::internal::Benchmark* b) {
  b->ArgNames({"noise", "threads"})
      ->ArgsProduct({{0, 1}, {1, 2}})
      ->Unit(benchmark::kMillisecond)
      ->UseRealTime();
}

BENCHMARK(BM_FillDropouts)->Apply(noise_args);
BENCHMARK(BM_DepthToCloud)->Apply(noise_args);
BENCHMARK(BM_Normals)->Apply(noise_thread_args);
BENCHMARK(BM_RegionGrowing)->Apply(noise_args);
BENCHMARK(BM_AreaFootprint)->Apply(noise_args);
BENCHMARK(BM_AreaMesh)->Apply(noise_args);
BENCHMARK(BM_TunnelDetector)->Apply(noise_args)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_ManholeDetector)->Apply(noise_args);
BENCHMARK(BM_PerceptionAndDetection)->Apply(noise_thread_args);
BENCHMARK(BM_PclNormals)->Apply(noise_args);
BENCHMARK(BM_PclSegmentAndRefine)->Apply(noise_args);
BENCHMARK(BM_PclOrganizedFastMesh)->Apply(noise_args);
BENCHMARK(BM_PclChain)->Apply(noise_args);

}  // namespace

BENCHMARK_MAIN();

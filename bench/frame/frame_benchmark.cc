// One frame of a trial on one thread, stage by stage: the render, perception (normals, planes,
// areas), detection and the map's integration of every scan of a real trial, its start scan
// included. The trial is RAND's from girder_b's start 1 of the paper's protocol
// (results/table2: 20 scans, the feature never found, so its views cover the whole search), the
// Structure Sensor's 640 x 480 and the ideal sensor, as configs/scenarios/girder_b.yaml runs it.
// Beside it, on the same poses and scans in the same run: raw Embree 16-ray packets against the
// render, and OctoMap's insertPointCloud against the integration. Targets (the speed issue): the
// frame at most 25 ms, perception at most 5 ms, detection at most 1 ms, integration at most 5 ms
// and at least 25x OctoMap, the render at least 0.95x raw Embree's throughput.
//
//   build/bin/bench/frame --benchmark_repetitions=5 --benchmark_enable_random_interleaving=true
//       --benchmark_format=json > /tmp/frame.json
//   scripts/bench_ratios.py /tmp/frame.json

#include <benchmark/benchmark.h>

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "common/octomap_peer.h"
#include "common/raw_embree.h"
#include "core/timer.h"
#include "detection/detector.h"
#include "exploration/trial.h"
#include "mapping/occupancy_map.h"
#include "perception/perception.h"
#include "robot/kinematics.h"
#include "sensor/ray_caster.h"
#include "simulation/scenario.h"
#include "simulation/trial_run.h"

namespace {

using namespace sfnn;

constexpr int kStart = 1;
const char* const kStrategy = "rand";

struct Fixture {
  experiment::LoadedScenario loaded;
  std::vector<Pose> views;                 // the camera's pose at each scan, the start's first
  std::vector<sensor::DepthImage> images;  // each scan's depth, rendered once
  std::unique_ptr<mapping::OccupancyMap> prior;  // the trial's map before its start scan

  static const Fixture& get() {
    static const Fixture f;
    return f;
  }

 private:
  Fixture()
      : loaded(experiment::load_all(
            experiment::load_scenario(SFNN_SOURCE_DIR "/configs/scenarios/girder_b.yaml"))) {
    // Start 1 of results/table2/starts/girder_b.csv, run under its own index and the scenario's
    // seed: the table's trial.
    const robot::JointVector q = robot::q_from_degrees({-173, 1, 49, -126, -63, 79, 5});
    experiment::TrialRunOptions options;
    options.threads = 1;
    const experiment::TrialRun run =
        experiment::run_trial(loaded, kStrategy, kStart, q, loaded.scenario.seed, options);
    const sensor::RayCaster caster(loaded.scene.mesh);
    for (const exploration::StepRecord& s : run.result.steps) {
      views.push_back(s.X_WC);
      images.push_back(caster.render(loaded.intrinsics, s.X_WC, 1).image);
    }
    prior = exploration::initial_map(
        experiment::trial_setup(loaded, kStrategy, kStart, q, loaded.scenario.seed, 1));
  }
};

double ms(const Stopwatch& watch) { return 1e3 * watch.seconds(); }

// What a trial's frames cost on average, set as counters of ms per frame.
struct FrameTimes {
  double render = 0, perception = 0, normals = 0, planes = 0, detection = 0, mapping = 0;

  void report(benchmark::State& state, std::size_t frames_per_iteration) const {
    const double frames = static_cast<double>(state.iterations()) * frames_per_iteration;
    state.counters["render_ms"] = render / frames;
    state.counters["perception_ms"] = perception / frames;
    state.counters["normals_ms"] = normals / frames;
    state.counters["planes_ms"] = planes / frames;
    state.counters["detection_ms"] = detection / frames;
    state.counters["mapping_ms"] = mapping / frames;
    state.counters["frame_ms"] = (render + perception + detection + mapping) / frames;
    state.counters["frames"] = static_cast<double>(frames_per_iteration);
  }
};

// The whole frame, each scan of the trial in turn into the trial's map, as an episode takes it.
void BM_Frame(benchmark::State& state) {
  const Fixture& f = Fixture::get();
  const sensor::RayCaster caster(f.loaded.scene.mesh);
  perception::Perception perception(f.loaded.perception, 1);
  const std::unique_ptr<mapping::OccupancyMap> map = f.prior->clone();
  sensor::Scan scan;
  FrameTimes t;
  for (auto _ : state) {
    state.PauseTiming();
    map->assign(*f.prior);
    std::optional<Vec3> tunnel_axis;
    state.ResumeTiming();
    for (const Pose& X_WC : f.views) {
      Stopwatch watch;
      caster.render(f.loaded.intrinsics, X_WC, scan, 1);
      t.render += ms(watch);
      watch.restart();
      const perception::PlaneFrame frame = perception.process(scan.image);
      t.perception += ms(watch);
      t.normals += frame.times.normals;  // PerceptionTimes are in ms
      t.planes += frame.times.planes;
      watch.restart();
      const detection::FrameDetection found =
          detection::detect(frame, f.loaded.detection, tunnel_axis);
      if (found.tunnel.found()) tunnel_axis = found.tunnel.axis;
      t.detection += ms(watch);
      watch.restart();
      map->integrate(scan.image, 1);
      t.mapping += ms(watch);
    }
  }
  t.report(state, f.views.size());
  state.SetLabel(std::to_string(f.views.size()) + " scans of " + kStrategy + "'s trial from " +
                 f.loaded.scenario.name + "'s start " + std::to_string(kStart) + ", one thread");
}
BENCHMARK(BM_Frame)->Unit(benchmark::kMillisecond);

// The render alone over the trial's poses, and raw Embree's packets over the same rays.
void BM_FrameRender(benchmark::State& state) {
  const Fixture& f = Fixture::get();
  const sensor::RayCaster caster(f.loaded.scene.mesh);
  sensor::Scan scan;
  for (auto _ : state) {
    for (const Pose& X_WC : f.views) {
      caster.render(f.loaded.intrinsics, X_WC, scan, 1);
      benchmark::DoNotOptimize(scan.image.depth.data());
    }
  }
}
BENCHMARK(BM_FrameRender)->Unit(benchmark::kMillisecond);

void BM_RawEmbreeFrame(benchmark::State& state) {
  const Fixture& f = Fixture::get();
  const bench::RawEmbreeDepth raw(f.loaded.scene.mesh);
  std::vector<float> depth;
  for (auto _ : state) {
    for (const Pose& X_WC : f.views) {
      raw.render(f.loaded.intrinsics, X_WC, depth, 1);
      benchmark::DoNotOptimize(depth.data());
    }
  }
}
BENCHMARK(BM_RawEmbreeFrame)->Unit(benchmark::kMillisecond);

// The integration alone of the trial's scans into its map, and OctoMap's insertPointCloud of the
// same points (the map's ray stride) into one tree at the map's resolution.
void BM_FrameMapping(benchmark::State& state) {
  const Fixture& f = Fixture::get();
  const std::unique_ptr<mapping::OccupancyMap> map = f.prior->clone();
  for (auto _ : state) {
    state.PauseTiming();
    map->assign(*f.prior);
    state.ResumeTiming();
    for (const sensor::DepthImage& image : f.images) map->integrate(image, 1);
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_FrameMapping)->Unit(benchmark::kMillisecond);

void BM_OctoMapFrame(benchmark::State& state) {
  const Fixture& f = Fixture::get();
  const mapping::MapParams& params = f.loaded.scenario.map;
  std::vector<octomap::Pointcloud> clouds;
  for (const sensor::DepthImage& image : f.images) {
    clouds.push_back(bench::octomap_cloud(image, params.ray_stride));
  }
  std::size_t points = 0;
  for (const auto& cloud : clouds) points += cloud.size();
  for (auto _ : state) {
    octomap::OcTree tree(params.resolution);
    for (std::size_t i = 0; i < clouds.size(); ++i) {
      tree.insertPointCloud(clouds[i], bench::octomap_origin(f.images[i]),
                            f.loaded.intrinsics.max_range);
    }
    benchmark::DoNotOptimize(tree.size());
  }
  state.SetLabel(std::to_string(points / clouds.size()) + " points a scan, ray stride " +
                 std::to_string(params.ray_stride));
}
BENCHMARK(BM_OctoMapFrame)->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace

BENCHMARK_MAIN();

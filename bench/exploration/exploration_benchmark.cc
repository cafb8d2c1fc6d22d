// The costs of one exploration step on girder_b: integrating one 640 x 480 depth image into the
// 0.02 m map (beside OctoMap's insertPointCloud of the same points at the same resolution), one
// SFNN step (the 14 neighbours: kinematics, eq. 13 and the objective, the swept check of the one
// taken), one NN step (the same with the information gain instead of the objective) and one step
// of the sampled NBV baseline (100 safe poses drawn over the joint space, the gain of those whose
// bound could still win, on a map of a few scans and on an explored one), with its draws through
// eq. 13 both ways: the whole verdict (the landed code) and the first blocking
// cell (what a sampler needs); and a trial's step on tunnels 10, 50 and 200 m long. Targets on
// the 2-core machine (the speed issue): integration at most 5 ms on one thread and at least 25x
// faster than OctoMap, an SFNN step at most 2 ms (the paper: 400-600 ms), an NN step at most
// 20 ms, a sampled NBV step at most 15 ms, the same step on any tunnel length.
//
//   build/bin/bench/exploration --benchmark_repetitions=9
//   --benchmark_enable_random_interleaving=true

#include <benchmark/benchmark.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "common/octomap_peer.h"
#include "core/files.h"
#include "exploration/step.h"
#include "exploration/strategy.h"
#include "exploration/trial.h"
#include "mapping/occupancy_map.h"
#include "perception/perception.h"
#include "robot/kinematics.h"
#include "sensor/ray_caster.h"
#include "simulation/scenario.h"

namespace {

using namespace sfnn;

struct Fixture {
  experiment::LoadedScenario loaded;
  sensor::Scan scan;                           // from the robot's camera at the step's pose
  std::unique_ptr<mapping::OccupancyMap> map;  // after the prior and a few scans
  // A trial's start (girder_b's first at the paper's protocol, results/table2/starts) after its
  // prior and scans from every yaw and three pitches of the arm: a map like a trial's later steps,
  // where straight joint-space motions from the pose are mostly clear.
  robot::JointVector explored_q;
  std::unique_ptr<mapping::OccupancyMap> explored;
  std::vector<perception::Plane> planes;
  robot::JointVector q;

  static Fixture& get() {
    static Fixture f;
    return f;
  }

 private:
  Fixture()
      : loaded(experiment::load_all(
            experiment::load_scenario(SFNN_SOURCE_DIR "/configs/scenarios/girder_b.yaml"))) {
    q = loaded.model.default_q();
    const sensor::RayCaster caster(loaded.scene.mesh);
    const Pose X_WC = robot::camera_pose(loaded.model, loaded.X_WB, q);
    scan = caster.render(loaded.intrinsics, X_WC);
    const exploration::TrialSetup setup = experiment::trial_setup(loaded, "sfnn", 0, q, 1, 0);
    map = exploration::initial_map(setup);
    // Scans from the pose and its j1 neighbours: what a few steps would have mapped.
    for (const double yaw : {-20.0, 0.0, 20.0}) {
      robot::JointVector turned = q;
      turned[0] += deg_to_rad(yaw);
      map->integrate(
          caster.render(loaded.intrinsics, robot::camera_pose(loaded.model, loaded.X_WB, turned))
              .image);
    }
    explored_q = robot::q_from_degrees({-13, -23, 42, 27, -62, -79, 141});
    explored =
        exploration::initial_map(experiment::trial_setup(loaded, "sfnn", 0, explored_q, 1, 0));
    for (double yaw = -180.0; yaw < 180.0; yaw += 20.0) {
      for (const double pitch : {-20.0, 0.0, 20.0}) {
        robot::JointVector turned = explored_q;
        turned[0] += deg_to_rad(yaw);
        turned[1] += deg_to_rad(pitch);
        explored->integrate(
            caster.render(loaded.intrinsics, robot::camera_pose(loaded.model, loaded.X_WB, turned))
                .image);
      }
    }
    perception::Perception perception(loaded.perception);
    planes = perception.process(scan.image).planes;
  }
};

void BM_IntegrateScan(benchmark::State& state) {
  Fixture& f = Fixture::get();
  mapping::MapParams params = f.loaded.scenario.map;
  params.ray_stride = static_cast<int>(state.range(1));
  mapping::OccupancyMap map(f.loaded.scene.mesh.bounds(), params);
  for (auto _ : state) {
    map.integrate(f.scan.image, static_cast<int>(state.range(0)));
    benchmark::ClobberMemory();
  }
  state.SetLabel("threads " + std::to_string(state.range(0)) + ", ray stride " +
                 std::to_string(state.range(1)));
}
BENCHMARK(BM_IntegrateScan)
    ->Args({1, 2})
    ->Args({2, 2})
    ->Args({1, 1})
    ->Args({2, 1})
    ->Unit(benchmark::kMillisecond);

// OctoMap (single-threaded) on the same points as the project's map at that stride.
void BM_OctoMapInsertPointCloud(benchmark::State& state) {
  Fixture& f = Fixture::get();
  const int stride = static_cast<int>(state.range(0));
  const auto& image = f.scan.image;
  const auto& k = image.intrinsics;
  const octomap::Pointcloud cloud = bench::octomap_cloud(image, stride);
  const octomap::point3d origin = bench::octomap_origin(image);
  const bool discretize = state.range(1) != 0;
  for (auto _ : state) {
    octomap::OcTree tree(f.loaded.scenario.map.resolution);
    tree.insertPointCloud(cloud, origin, k.max_range, /*lazy_eval=*/false, discretize);
    benchmark::DoNotOptimize(tree.size());
  }
  state.SetLabel(std::to_string(cloud.size()) + " points, ray stride " + std::to_string(stride) +
                 (discretize ? ", discretize (one ray per end cell, as the project's map)" : ""));
}
BENCHMARK(BM_OctoMapInsertPointCloud)
    ->Args({2, 0})
    ->Args({1, 0})
    ->Args({2, 1})
    ->Args({1, 1})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(3);

void step_with(benchmark::State& state, const char* strategy_name, bool explored = false) {
  Fixture& f = Fixture::get();
  const mapping::OccupancyMap& map = explored ? *f.explored : *f.map;
  const robot::JointVector& q = explored ? f.explored_q : f.q;
  const auto& e = f.loaded.scenario.exploration;
  const std::vector<robot::JointVector> path{q};
  exploration::VisitedSet visited;
  visited.add("base", q);
  exploration::SafetyCheck safety(f.loaded.model, f.loaded.X_WB, e.safety, map.resolution());
  const auto objective = exploration::make_objective(e.objective, e.objectives);
  const exploration::InformationGain gain(f.loaded.intrinsics, e.gain.ray_stride);
  const auto strategy = exploration::make_strategy(strategy_name, e);
  Rng rng(1);
  int safe = 0, gains = 0, motions = 0;
  std::size_t candidates = 0;
  for (auto _ : state) {
    exploration::Step step(exploration::Knowledge{f.loaded.model, f.loaded.X_WB, "base", path,
                                                  f.planes, std::nullopt, map, visited, e, safety,
                                                  *objective, gain, rng});
    const auto decision = strategy->choose(step);
    benchmark::DoNotOptimize(decision);
    for (const exploration::Candidate& c : step.candidates()) {
      gains += !std::isnan(c.gain);
      motions += c.motion_checked;
    }
    safe = static_cast<int>(step.safe([&] {
                                  std::vector<int> all(step.candidates().size());
                                  for (std::size_t i = 0; i < all.size(); ++i)
                                    all[i] = static_cast<int>(i);
                                  return all;
                                }())
                                .size());
    candidates = step.candidates().size();
  }
  // Per step, over the steps run (each draws anew from the one stream). `gains` counts the gains
  // counted whole; the sampled NBV sets many aside part of the way (InformationGain::count_piece).
  state.counters["gains"] = benchmark::Counter(gains, benchmark::Counter::kAvgIterations);
  state.counters["motions"] = benchmark::Counter(motions, benchmark::Counter::kAvgIterations);
  state.SetLabel(std::to_string(safe) + " of " + std::to_string(candidates) +
                 " candidates safe after the last choice" + (explored ? ", explored map" : ""));
}

void BM_SfnnStep(benchmark::State& state) { step_with(state, "sfnn"); }
BENCHMARK(BM_SfnnStep)->Unit(benchmark::kMillisecond);
void BM_NnStep(benchmark::State& state) { step_with(state, "nn"); }
BENCHMARK(BM_NnStep)->Unit(benchmark::kMillisecond);
// Arg 0: the few scans' map, where every drawn pose's straight motion is blocked, so the step
// checks all of them and counts nearly every gain whole; 1: the explored map, where one of the
// first few is clear, as in most of a trial's steps.
void BM_SampledNbvStep(benchmark::State& state) {
  step_with(state, "sampled_nbv", state.range(0) == 1);
}
BENCHMARK(BM_SampledNbvStep)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

// 1000 uniform draws over the joint limits through eq. 13 against the step's map: the whole
// verdict (SafetyCheck::pose: the links against each other, then each link's cells, looking on
// past an unknown cell for an occupied one) or the first block (pose_safe, the sampler's: the
// cells from the camera's link inwards, then the links against each other). The same safe count.
void BM_SampledDraws(benchmark::State& state) {
  Fixture& f = Fixture::get();
  const auto& e = f.loaded.scenario.exploration;
  exploration::SafetyCheck safety(f.loaded.model, f.loaded.X_WB, e.safety, f.map->resolution());
  const robot::RobotModel& model = f.loaded.model;
  std::vector<robot::JointVector> draws;
  Rng rng(3);
  for (int i = 0; i < 1000; ++i) {
    robot::JointVector q(model.dof());
    for (int j = 0; j < model.dof(); ++j) {
      q[j] = rng.uniform(model.lower_limits()[j], model.upper_limits()[j]);
    }
    draws.push_back(q);
  }
  const bool first_block = state.range(0) == 1;
  int safe = 0;
  for (auto _ : state) {
    safe = 0;
    for (const robot::JointVector& q : draws) {
      safe += first_block ? safety.pose_safe(*f.map, q)
                          : safety.pose(*f.map, q) == exploration::Verdict::kSafe;
    }
    benchmark::DoNotOptimize(safe);
  }
  state.SetLabel(std::string(first_block ? "pose_safe" : "pose, the whole verdict") + ", " +
                 std::to_string(safe) + " of 1000 safe");
}
BENCHMARK(BM_SampledDraws)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

// One step of a trial on tunnel_a made 10, 50 and 200 m long, the robot at the same place (its
// base 5 m from the open start, the same prior): render the scan at the pose, integrate it, and
// NN's choice among its neighbours (the gain's rays and eq. 13). The map is block-sparse, so the
// step costs the same and the map's memory follows what the robot has seen; `dense_MB` is what
// the landed dense grid took (4 bytes of log-odds, a state byte and two scan marks a cell).
struct LongTunnel {
  experiment::LoadedScenario loaded;
  std::unique_ptr<mapping::OccupancyMap> map;
  robot::JointVector q;
  double truth_ms = 0, setup_ms = 0;  // the first trial's map and every later one's

  static LongTunnel& get(int length) {
    static std::map<int, std::unique_ptr<LongTunnel>> made;
    auto& t = made[length];
    if (!t) t.reset(new LongTunnel(length));
    return *t;
  }

 private:
  static std::string edited(const std::string& path,
                            const std::vector<std::pair<std::string, std::string>>& edits) {
    std::string text = read_text_file(path, "bench input");
    for (const auto& [from, to] : edits) {
      const std::size_t at = text.find(from);
      if (at == std::string::npos) throw std::runtime_error(path + " no longer says " + from);
      text.replace(at, from.size(), to);
    }
    return text;
  }
  explicit LongTunnel(int length) : loaded(load(length)) {
    q = loaded.model.default_q();
    const exploration::TrialSetup setup = experiment::trial_setup(loaded, "nn", 0, q, 1, 0);
    const auto ms_since = [](std::chrono::steady_clock::time_point start) {
      return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
          .count();
    };
    // The first map also rasterises the scene's steel for the prior's truth (once a scene).
    auto start = std::chrono::steady_clock::now();
    map = exploration::initial_map(setup);
    truth_ms = ms_since(start);
    start = std::chrono::steady_clock::now();
    map = exploration::initial_map(setup);
    setup_ms = ms_since(start);
  }
  static experiment::LoadedScenario load(int length) {
    const std::string dir = "/tmp/sfnn_bench_tunnel_" + std::to_string(length);
    std::filesystem::create_directories(dir);
    write_text_file(dir + "/scene.yaml",
                    edited(SFNN_SOURCE_DIR "/scenes/tunnel_a.yaml",
                           {{"length: 10.0", "length: " + std::to_string(length) + ".0"}}));
    write_text_file(
        dir + "/scenario.yaml",
        edited(SFNN_SOURCE_DIR "/configs/scenarios/tunnel_a.yaml",
               {{"../../scenes/tunnel_a.yaml", "scene.yaml"},
                {"../../robots/climber.urdf", SFNN_SOURCE_DIR "/robots/climber.urdf"}}));
    return experiment::load_all(experiment::load_scenario(dir + "/scenario.yaml"));
  }
};

void BM_LongTunnelStep(benchmark::State& state) {
  LongTunnel& t = LongTunnel::get(static_cast<int>(state.range(0)));
  const auto& e = t.loaded.scenario.exploration;
  const sensor::RayCaster caster(t.loaded.scene.mesh);
  const Pose X_WC = robot::camera_pose(t.loaded.model, t.loaded.X_WB, t.q);
  exploration::VisitedSet visited;
  visited.add("base", t.q);
  const std::vector<robot::JointVector> path{t.q};
  exploration::SafetyCheck safety(t.loaded.model, t.loaded.X_WB, e.safety, t.map->resolution());
  const auto objective = exploration::make_objective(e.objective, e.objectives);
  const exploration::InformationGain gain(t.loaded.intrinsics, e.gain.ray_stride);
  const auto strategy = exploration::make_strategy("nn", e);
  Rng rng(1);
  for (auto _ : state) {
    const sensor::Scan scan = caster.render(t.loaded.intrinsics, X_WC, 1);
    t.map->integrate(scan.image, 1);
    exploration::Step step(exploration::Knowledge{t.loaded.model,
                                                  t.loaded.X_WB,
                                                  "base",
                                                  path,
                                                  {},
                                                  std::nullopt,
                                                  *t.map,
                                                  visited,
                                                  e,
                                                  safety,
                                                  *objective,
                                                  gain,
                                                  rng});
    benchmark::DoNotOptimize(strategy->choose(step));
  }
  state.counters["map_MB"] = static_cast<double>(t.map->bytes()) / 1e6;
  state.counters["dense_MB"] = static_cast<double>(t.map->cell_count()) * 7 / 1e6;
  state.counters["blocks"] = static_cast<double>(t.map->block_count());
  state.counters["truth_ms"] = t.truth_ms;
  state.counters["setup_ms"] = t.setup_ms;
  state.SetLabel(std::to_string(state.range(0)) + " m tunnel, one thread");
}
BENCHMARK(BM_LongTunnelStep)->Arg(10)->Arg(50)->Arg(200)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();

// What the Python binding adds to a trial (the Python issue's budget: at most 5 %): one trial,
// girder_b's start 1 with RAND (20 scans without finding the manhole: c_max, the longest a trial
// runs; results/table2/trials.csv), stepped by SimulatedEpisode in C++ and by sfnn_bench.Episode
// from Python, where every step also returns the observation (the depth image twice, the planes)
// and info. Both on one thread, each rendering, perceiving and mapping as a run's trial does.

#include <benchmark/benchmark.h>
#include <pybind11/embed.h>

#include <memory>

#include "simulation/scenario.h"
#include "simulation/simulated_episode.h"
#include "simulation/start_protocol.h"

namespace py = pybind11;
using namespace sfnn;

namespace {

constexpr const char* kScenario = SFNN_SOURCE_DIR "/configs/scenarios/girder_b.yaml";
constexpr const char* kStrategy = "rand";
constexpr int kStart = 1;

struct CppTrial {
  CppTrial()
      : loaded(experiment::load_all(experiment::load_scenario(kScenario))),
        workspace(loaded, 1),
        start(experiment::start_pose(loaded, kStart).q) {}
  experiment::LoadedScenario loaded;
  experiment::TrialWorkspace workspace;
  robot::JointVector start;
  std::unique_ptr<mapping::OccupancyMap> spare;
};

void BM_TrialInCpp(benchmark::State& state) {
  static CppTrial trial;
  experiment::TrialRunOptions options;
  options.threads = 1;
  options.spare_map = &trial.spare;
  int scans = 0;
  for (auto _ : state) {
    experiment::SimulatedEpisode episode(trial.loaded, trial.workspace, kStrategy,
                                         trial.loaded.scenario.seed, options);
    episode.reset(kStart, trial.start);
    while (!episode.episode().done()) episode.step_strategy();
    scans = episode.episode().scans();
    trial.spare = episode.episode().take_map();
  }
  state.counters["scans"] = scans;
}
BENCHMARK(BM_TrialInCpp)->Unit(benchmark::kMillisecond);

// The episode of the Python benchmarks, in the embedded interpreter: run() steps the trial,
// observe() builds one step's observation again (what the binding adds to each step).
py::dict& python_side() {
  static py::scoped_interpreter interpreter;
  static py::dict scope = [] {
    py::module_::import("sys").attr("path").attr("insert")(0, SFNN_PYTHON_DIR);
    py::dict scope;
    scope["scenario"] = kScenario;
    scope["strategy"] = kStrategy;
    scope["start"] = kStart;
    py::exec(R"(
import sfnn_bench
env = sfnn_bench.Episode(scenario, strategy=strategy, threads=1)
env.reset(start=start)  # draws the start once, as CppTrial does
def run():
    env.reset(start=start)
    while not env.done:
        obs, info = env.step_strategy()
    return env.scans
def observe():
    return env.observation()
)",
             scope);
    return scope;
  }();
  return scope;
}

void BM_TrialFromPython(benchmark::State& state) {
  const py::object run = python_side()["run"];
  int scans = 0;
  for (auto _ : state) scans = run().cast<int>();
  state.counters["scans"] = scans;
}
BENCHMARK(BM_TrialFromPython)->Unit(benchmark::kMillisecond);

void BM_ObservationToPython(benchmark::State& state) {
  const py::object observe = python_side()["observe"];
  for (auto _ : state) benchmark::DoNotOptimize(observe().ptr());
}
BENCHMARK(BM_ObservationToPython)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();

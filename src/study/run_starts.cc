#include "study/run_starts.h"

#include <filesystem>
#include <set>
#include <utility>

#include "core/files.h"
#include "core/format.h"
#include "study/records.h"
#include "study/schedule.h"

namespace sfnn::experiment {
namespace fs = std::filesystem;

std::string starts_file(const std::string& dir, const std::string& label) {
  return (fs::path(dir) / "starts" / (label + ".csv")).string();
}
std::string starts_timing_file(const std::string& dir, const std::string& label) {
  return (fs::path(dir) / "starts" / (label + ".timing.csv")).string();
}

namespace {

void write_starts(const std::string& dir, const std::string& label,
                  const std::vector<StartPose>& starts, int dof) {
  write_text_file(starts_file(dir, label), starts_csv(starts, dof));
  std::string timing = "start,draw_ms,difficulty_ms\n";
  for (std::size_t k = 0; k < starts.size(); ++k) {
    timing += std::to_string(k) + ',' + format_significant(starts[k].draw_ms) + ',' +
              format_significant(starts[k].difficulty_ms) + '\n';
  }
  write_text_file(starts_timing_file(dir, label), timing);
}

}  // namespace

std::vector<std::vector<StartPose>> start_poses(const RunScenarios& scenarios,
                                                const std::string& dir, int threads, bool quiet) {
  std::vector<std::vector<StartPose>> starts(scenarios.size());
  std::vector<std::pair<std::size_t, int>> todo;
  for (std::size_t m = 0; m < scenarios.size(); ++m) {
    const std::string file = starts_file(dir, scenarios.map(m).label);
    if (fs::exists(file)) {
      std::vector<StartPose> read =
          read_starts_csv(read_text_file(file, "start poses"), file, scenarios.base(m).model.dof());
      if (static_cast<int>(read.size()) >= scenarios.starts(m)) {
        read.resize(static_cast<std::size_t>(scenarios.starts(m)));
        starts[m] = std::move(read);
        continue;
      }
    }
    starts[m].resize(static_cast<std::size_t>(scenarios.starts(m)));
    for (int k = 0; k < scenarios.starts(m); ++k) todo.emplace_back(m, k);
  }
  StartCache cache;  // near_feature's detecting poses for every k, each thread's checks
  Progress progress(static_cast<int>(todo.size()), quiet || todo.empty(), "starts");
  parallel_for(static_cast<int>(todo.size()), threads, [&](int i, int) {
    const auto [m, k] = todo[static_cast<std::size_t>(i)];
    progress.started();
    // A family map's start k is start k % n of its scene (each scene's starts its own).
    const LoadedScenario& scene = scenarios.base_of_start(m, k);
    StartPose start = start_pose(scene, scenarios.map(m).start_in_scene(k), &cache);
    measure_difficulty(scene, start, &cache);
    const std::string difficulty = start.difficulty_text();
    starts[m][static_cast<std::size_t>(k)] = std::move(start);
    progress.finished("start", scenarios.map(m).label + " start " + std::to_string(k) +
                                   (difficulty.empty() ? "" : ": difficulty " + difficulty));
  });
  ensure_directory((fs::path(dir) / "starts").string());
  std::set<std::size_t> made;
  for (const auto& [m, k] : todo) made.insert(m);
  for (const std::size_t m : made) {
    write_starts(dir, scenarios.map(m).label, starts[m], scenarios.base(m).model.dof());
  }
  return starts;
}

std::string start_timing_rows(const std::string& dir, const std::string& label) {
  const std::string file = starts_timing_file(dir, label);
  if (!fs::exists(file)) return "";
  std::string rows;
  const std::vector<std::string> lines = split(read_text_file(file, "start timing"), '\n');
  for (std::size_t i = 1; i < lines.size(); ++i) {
    const std::vector<std::string> c = split(lines[i], ',');
    // map, no strategy, start, no scan, six empty stages, then the start's two columns
    if (c.size() == 3) rows += label + ",," + c[0] + ",,,,,,,," + c[1] + ',' + c[2] + '\n';
  }
  return rows;
}

}  // namespace sfnn::experiment

#include <algorithm>
#include <cmath>
#include <iterator>
#include <map>
#include <mutex>
#include <thread>

#include "core/error.h"
#include "core/format.h"
#include "core/random.h"
#include "core/timer.h"
#include "simulation/internal_setup_checks.h"
#include "simulation/scenario.h"
#include "simulation/seeds.h"
#include "simulation/start_protocol.h"

// Making starts by their protocol (start_protocol.h): uniform draws, near_feature's detecting
// poses and walks, and the difficulty search.

namespace sfnn::experiment {
namespace {

using internal::SetupChecks;

std::string features(const exploration::StopOn& stop) {
  return stop.tunnel && stop.manhole ? "the tunnel or a manhole"
         : stop.tunnel               ? "the tunnel"
                                     : "a manhole";
}

std::uint64_t stream(const LoadedScenario& loaded, Stream which, int index, int draw = -1) {
  const Scenario& s = loaded.scenario;
  return stream_seed(s.seed, which,
                     StreamKey(loaded.scene.name).trial(s.base, index, "").scan(draw));
}

using Degrees = std::vector<double>;

// Poses a whole number of degrees apart are the same pose (the visited database's rounding).
bool same_pose(const Degrees& a, const Degrees& b) {
  for (std::size_t j = 0; j < a.size(); ++j) {
    if (std::abs(a[j] - b[j]) >= 0.5) return false;
  }
  return true;
}

bool among(const std::vector<Degrees>& poses, const Degrees& q) {
  return std::any_of(poses.begin(), poses.end(), [&](const Degrees& p) { return same_pose(p, q); });
}

StartPose made(const Degrees& q, int draws) {
  StartPose start;
  start.q_deg = q;
  start.q = robot::q_from_degrees(q);
  start.draws = draws;
  return start;
}

StartPose uniform_start(const LoadedScenario& loaded, SetupChecks& checks, int index) {
  const Scenario& s = loaded.scenario;
  Rng rng(stream(loaded, Stream::kStartPose, index));
  int found = 0;
  for (int draw = 1; draw <= s.starts.max_draws; ++draw) {
    const std::optional<Degrees> q = checks.draw(rng);
    if (!q) continue;
    if (checks.view(*q).found) {
      ++found;
      continue;
    }
    return made(*q, draw);
  }
  throw DataError(s.source + ": starts: found no uniform start pose " + std::to_string(index) +
                  " in " + std::to_string(s.starts.max_draws) + " draws (" + checks.refusals() +
                  ", " + std::to_string(found) +
                  " with the feature already in view; the rest outside the joint limits)");
}

// Algorithm 1's moves from `from`, each a uniform choice among the neighbours that are free, keep
// the camera inside and leave the walk's poses behind; none when the walk is stuck.
std::optional<Degrees> walk(const LoadedScenario& loaded, SetupChecks& checks, const Degrees& from,
                            int steps, Rng& rng) {
  std::vector<Degrees> path{from};
  const int moves = 2 * loaded.model.dof();  // joint * 2 + (0: +, 1: -)
  for (int step = 0; step < steps; ++step) {
    std::vector<int> order(static_cast<std::size_t>(moves));
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = static_cast<int>(i);
    for (std::size_t i = order.size() - 1; i > 0; --i) {  // Fisher-Yates
      std::swap(order[i], order[rng.uniform_index(i + 1)]);
    }
    std::optional<Degrees> next;
    for (const int m : order) {
      const int joint = m / 2, sign = m % 2 == 0 ? 1 : -1;
      Degrees to = path.back();
      to[static_cast<std::size_t>(joint)] += sign * loaded.scenario.exploration.delta_q_deg;
      if (among(path, to)) continue;
      next = checks.move(path.back(), joint, sign);
      if (next) break;
    }
    if (!next) return std::nullopt;
    path.push_back(*next);
  }
  return path.back();
}

// What makes two scenarios' detecting-pose draws the same draws.
std::string draws_key(const LoadedScenario& loaded, int index) {
  const Scenario& s = loaded.scenario;
  const StartProtocol& p = s.starts;
  return s.scene_file + '\n' + s.base + '\n' + s.urdf + '\n' + s.robot_config + '\n' +
         s.camera_file + '\n' + s.perception_file + '\n' + s.detection_file + '\n' +
         std::to_string(s.seed) + ' ' + format_double(p.clearance) + ' ' +
         format_double(p.camera_inside) + ' ' + std::to_string(p.near_feature.max_draws) + ' ' +
         std::to_string(s.stop_on.tunnel) + std::to_string(s.stop_on.manhole) + ' ' +
         std::to_string(index);
}

}  // namespace

// One start index's stream of detecting poses, drawn as far as asked. Outside the anonymous
// namespace: StartCache::Impl, which has external linkage, holds them.
struct SourceStream {
  explicit SourceStream(std::uint64_t seed) : rng(seed) {}
  std::mutex mutex;
  Rng rng;
  int draws = 0;       // uniform draws taken so far
  int not_shown = 0;   // of them, free poses whose scan did not show the feature
  bool spent = false;  // max_draws reached
  std::vector<std::pair<std::vector<double>, int>> found;  // detecting poses, the draws to each
};

struct StartCache::Impl {
  std::mutex mutex;
  std::map<std::string, std::unique_ptr<SourceStream>> streams;
  std::map<std::pair<std::thread::id, const LoadedScenario*>, std::unique_ptr<SetupChecks>> checks;
};
StartCache::StartCache() : impl_(std::make_unique<Impl>()) {}
StartCache::~StartCache() = default;
struct StartCacheAccess {
  static StartCache::Impl& of(StartCache& c) { return *c.impl_; }
};

namespace {

// This thread's checks of the scenario: the cache's, or `own` built for this call.
SetupChecks& checks_for(const LoadedScenario& loaded, StartCache* cache,
                        std::unique_ptr<SetupChecks>& own) {
  if (!cache) {
    own = std::make_unique<SetupChecks>(loaded);
    return *own;
  }
  StartCache::Impl& impl = StartCacheAccess::of(*cache);
  std::lock_guard<std::mutex> lock(impl.mutex);
  const auto key = std::make_pair(std::this_thread::get_id(), &loaded);
  if (!impl.checks.count(key)) {
    // A thread keeps the checks of its last few scenes (a family map has many, drawn scene by
    // scene), so that memory does not grow with them; none is in use between two calls.
    constexpr int kChecksKept = 4;
    int mine = 0;
    for (const auto& [k, checks] : impl.checks) mine += k.first == key.first;
    if (mine >= kChecksKept) {
      for (auto it = impl.checks.begin(); it != impl.checks.end();) {
        it = it->first.first == key.first ? impl.checks.erase(it) : std::next(it);
      }
    }
  }
  auto& entry = impl.checks[key];
  if (!entry) entry = std::make_unique<SetupChecks>(loaded);
  entry->new_start();
  return *entry;
}

}  // namespace

namespace {

// The n-th detecting pose of the stream, drawing on as needed; none once max_draws are spent.
std::optional<std::pair<Degrees, int>> nth_source(SourceStream& stream, SetupChecks& checks,
                                                  int max_draws, std::size_t n) {
  std::lock_guard<std::mutex> lock(stream.mutex);
  while (stream.found.size() <= n && !stream.spent) {
    if (++stream.draws > max_draws) {
      stream.spent = true;
      break;
    }
    const std::optional<Degrees> q = checks.draw(stream.rng);
    if (!q) continue;
    if (!checks.shows_correctly(*q)) {
      ++stream.not_shown;
      continue;
    }
    stream.found.emplace_back(*q, stream.draws);
  }
  if (n < stream.found.size()) return stream.found[n];
  return std::nullopt;
}

StartPose near_feature_start(const LoadedScenario& loaded, SetupChecks& checks, int index,
                             StartCache* shared) {
  const Scenario& s = loaded.scenario;
  const StartProtocol::NearFeature& near = s.starts.near_feature;
  const std::uint64_t seed = stream(loaded, Stream::kFeaturePose, index);
  std::unique_ptr<SourceStream> own;
  SourceStream* sources = nullptr;
  if (shared) {
    StartCache::Impl& impl = StartCacheAccess::of(*shared);
    std::lock_guard<std::mutex> lock(impl.mutex);
    auto& entry = impl.streams[draws_key(loaded, index)];
    if (!entry) entry = std::make_unique<SourceStream>(seed);
    sources = entry.get();
  } else {
    own = std::make_unique<SourceStream>(seed);
    sources = own.get();
  }
  int walks = 0, stuck = 0, ends_show = 0, ends_near = 0;
  for (std::size_t n = 0;; ++n) {
    const auto source = nth_source(*sources, checks, near.max_draws, n);
    if (!source) break;
    for (int w = 0; w < near.max_walks; ++w, ++walks) {
      Rng rng(derive_seed(stream(loaded, Stream::kStartWalk, index, walks),
                          static_cast<std::uint64_t>(near.steps)));
      const std::optional<Degrees> q = walk(loaded, checks, source->first, near.steps, rng);
      if (!q) {
        ++stuck;
        continue;
      }
      if (!checks.clear(*q)) {
        ++ends_near;
        continue;
      }
      if (checks.view(*q).found) {
        ++ends_show;
        continue;
      }
      StartPose start = made(*q, source->second);
      start.steps = near.steps;
      start.source_deg = source->first;
      start.walks = walks + 1;
      return start;
    }
  }
  throw DataError(s.source + ": starts: protocol near_feature (steps " +
                  std::to_string(near.steps) + ") made no start " + std::to_string(index) +
                  " of scenario '" + s.name + "' at base '" + s.base + "' in " +
                  std::to_string(near.max_draws) + " draws: " + std::to_string(sources->not_shown) +
                  " free poses did not show " + features(s.stop_on) + " on their ideal scan, " +
                  std::to_string(sources->found.size()) + " did; " + std::to_string(walks) +
                  " walks from them: " + std::to_string(stuck) + " stuck, " +
                  std::to_string(ends_near) + " ended nearer the steel than the clearance, " +
                  std::to_string(ends_show) + " ended where the feature is still in view (" +
                  checks.refusals() + ")");
}

}  // namespace

StartPose start_pose(const LoadedScenario& loaded, int index, StartCache* cache) {
  const Scenario& s = loaded.scenario;
  if (index < 0 || index >= s.start_count()) {
    throw UsageError("start " + std::to_string(index) + ": scenario '" + s.name +
                     "' has starts 0 to " + std::to_string(s.start_count() - 1));
  }
  const Stopwatch clock;
  StartPose start;
  if (s.starts.kind == StartProtocolKind::kListed) {
    start = made(s.starts.poses_deg[static_cast<std::size_t>(index)], 0);
  } else {
    std::unique_ptr<SetupChecks> own;
    SetupChecks& checks = checks_for(loaded, cache, own);
    checks.check_stationary_links_clear();
    start = s.starts.kind == StartProtocolKind::kUniform
                ? uniform_start(loaded, checks, index)
                : near_feature_start(loaded, checks, index, cache);
  }
  start.protocol = s.starts.kind;
  start.draw_ms = clock.seconds() * 1e3;
  return start;
}

void measure_difficulty(const LoadedScenario& loaded, StartPose& start, StartCache* cache) {
  const int depth = loaded.scenario.starts.difficulty_depth;
  if (depth <= 0) return;
  const Stopwatch clock;
  std::unique_ptr<SetupChecks> own;
  SetupChecks& checks = checks_for(loaded, cache, own);
  const int views_before = checks.views();
  std::vector<Degrees> seen{start.q_deg};
  start.difficulty_depth = depth;
  start.difficulty = depth + 1;
  // Breadth first: every pose of one depth is looked at before any of the next.
  std::vector<Degrees> frontier{start.q_deg};
  for (int d = 1; d <= depth && start.difficulty > depth; ++d) {
    std::vector<Degrees> next;
    for (const Degrees& from : frontier) {
      for (int m = 0; m < 2 * loaded.model.dof() && start.difficulty > depth; ++m) {
        const int joint = m / 2, sign = m % 2 == 0 ? 1 : -1;
        Degrees to = from;
        to[static_cast<std::size_t>(joint)] += sign * loaded.scenario.exploration.delta_q_deg;
        if (among(seen, to)) continue;
        const std::optional<Degrees> reached = checks.move(from, joint, sign);
        if (!reached) continue;
        seen.push_back(*reached);
        if (checks.shows_correctly(*reached)) start.difficulty = d;
        next.push_back(*reached);
      }
      if (start.difficulty <= depth) break;
    }
    frontier = std::move(next);
  }
  start.difficulty_views = checks.views() - views_before;
  start.difficulty_ms = clock.seconds() * 1e3;
}

}  // namespace sfnn::experiment

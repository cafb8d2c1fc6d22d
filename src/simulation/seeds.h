#pragma once

// Every random stream of the harness is derived here, from the run's seed and the names that
// identify the stream: which draw (the stream), the scene, the base, the start pose, the strategy
// and an index (a sweep's view, a trial's scan). The same key gives the same seed on every
// machine, for any thread count and any shard split, so any one view or scan can be replayed.

#include <cstdint>
#include <string_view>

#include "core/name_table.h"

namespace sfnn::experiment {

enum class Stream {
  kSensorNoise,  // the depth camera's noise on one exposure
  kViewSample,   // a sweep's random camera placement
  kStartPose,    // a scenario's sampled start pose
  kStrategy,     // a strategy's own draws (RAND's choices)
  kEncoder,      // joint-encoder error of an executed move
  kFeaturePose,  // near_feature's detecting pose a start walks from
  kStartWalk,    // near_feature's walk from it
};
const NameTable<Stream>& streams();
const char* to_string(Stream stream);

// What a stream belongs to: a scene, and within it a sweep's view, or a trial (base, start pose,
// strategy) and one of its scans. Built as StreamKey(scene).view(k) or
// StreamKey(scene).trial(base, start, strategy).scan(k).
struct StreamKey {
  explicit StreamKey(std::string_view scene_name) : scene(scene_name) {}
  StreamKey& view(std::int64_t k) {
    index = k;
    return *this;
  }
  StreamKey& trial(std::string_view base_name, std::int64_t start_index,
                   std::string_view strategy_name) {
    base = base_name;
    start = start_index;
    strategy = strategy_name;
    return *this;
  }
  StreamKey& scan(std::int64_t k) {
    index = k;
    return *this;
  }

  std::string_view scene;
  std::string_view base;
  std::int64_t start = -1;  // start pose index
  std::string_view strategy;
  std::int64_t index = -1;  // view of a sweep, scan of a trial
};

std::uint64_t stream_seed(std::uint64_t run_seed, Stream stream, const StreamKey& key);

}  // namespace sfnn::experiment

#include "experiment/seeds.h"

#include "core/random.h"

namespace sfnn::experiment {

const char* to_string(Stream stream) {
  switch (stream) {
    case Stream::kSensorNoise: return "sensor_noise";
    case Stream::kViewSample: return "view_sample";
    case Stream::kStartPose: return "start_pose";
    case Stream::kStrategy: return "strategy";
    case Stream::kEncoder: return "encoder";
  }
  return "?";
}

std::uint64_t stream_seed(std::uint64_t run_seed, Stream stream, const StreamKey& key) {
  const std::uint64_t named =
      derive_seed(run_seed, {to_string(stream), key.scene, key.base, key.strategy});
  // Indices shifted by one so that "none" (-1) is a stream of its own.
  return derive_seed(derive_seed(named, static_cast<std::uint64_t>(key.start + 1)),
                     static_cast<std::uint64_t>(key.index + 1));
}

}  // namespace sfnn::experiment

#include "simulation/seeds.h"

#include "core/random.h"

namespace sfnn::experiment {

const NameTable<Stream>& streams() {
  static const NameTable<Stream> kNames = {
      {"sensor_noise", Stream::kSensorNoise}, {"view_sample", Stream::kViewSample},
      {"start_pose", Stream::kStartPose},     {"strategy", Stream::kStrategy},
      {"encoder", Stream::kEncoder},          {"feature_pose", Stream::kFeaturePose},
      {"start_walk", Stream::kStartWalk}};
  return kNames;
}

const char* to_string(Stream stream) { return name_of(streams(), stream).c_str(); }

std::uint64_t stream_seed(std::uint64_t run_seed, Stream stream, const StreamKey& key) {
  const std::uint64_t named =
      derive_seed(run_seed, {to_string(stream), key.scene, key.base, key.strategy});
  // Indices shifted by one so that "none" (-1) is a stream of its own.
  return derive_seed(derive_seed(named, static_cast<std::uint64_t>(key.start + 1)),
                     static_cast<std::uint64_t>(key.index + 1));
}

}  // namespace sfnn::experiment

#include "simulation/seeds.h"

#include <gtest/gtest.h>

#include <set>

#include "support/name_tables.h"

namespace sfnn::experiment {
namespace {

TEST(Seeds, StreamNamesBothWays) {
  test::expect_two_way_names(streams(), Stream::kStartWalk, [](Stream s) { return to_string(s); });
}

TEST(Seeds, EveryPartOfTheKeyGivesItsOwnStream) {
  const std::uint64_t run = 7;
  const auto trial = [](std::int64_t start, const char* strategy, std::int64_t scan) {
    return StreamKey("girder_b").trial("floor_centre", start, strategy).scan(scan);
  };
  std::set<std::uint64_t> seeds;
  for (const Stream stream :
       {Stream::kSensorNoise, Stream::kViewSample, Stream::kStartPose, Stream::kStrategy,
        Stream::kEncoder, Stream::kFeaturePose, Stream::kStartWalk}) {
    seeds.insert(stream_seed(run, stream, StreamKey("girder_b")));
    seeds.insert(stream_seed(run, stream, StreamKey("girder_b").view(0)));
    seeds.insert(stream_seed(run, stream, StreamKey("girder_b").view(1)));
    seeds.insert(stream_seed(run, stream, StreamKey("tunnel_a").view(0)));
    seeds.insert(stream_seed(run, stream, trial(0, "sfnn", 0)));
    seeds.insert(stream_seed(run, stream, trial(1, "sfnn", 0)));
    seeds.insert(stream_seed(run, stream, trial(0, "rand", 0)));
    seeds.insert(stream_seed(run, stream, trial(0, "sfnn", 1)));
    seeds.insert(stream_seed(run + 1, stream, trial(0, "sfnn", 1)));
  }
  EXPECT_EQ(seeds.size(), 7u * 9u);
}

TEST(Seeds, TheSameKeyGivesTheSameSeed) {
  const StreamKey a = StreamKey("lab_c").trial("wall", 3, "nnb").scan(4);
  const StreamKey b = StreamKey("lab_c").trial("wall", 3, "nnb").scan(4);
  EXPECT_EQ(stream_seed(1, Stream::kEncoder, a), stream_seed(1, Stream::kEncoder, b));
  // "No index" is a stream of its own, apart from index 0.
  EXPECT_EQ(stream_seed(1, Stream::kSensorNoise, StreamKey("girder_b")),
            stream_seed(1, Stream::kSensorNoise, StreamKey("girder_b").view(-1)));
  EXPECT_NE(stream_seed(1, Stream::kSensorNoise, StreamKey("girder_b")),
            stream_seed(1, Stream::kSensorNoise, StreamKey("girder_b").view(0)));
  // Recorded when the key layout was fixed: a change here makes every earlier run unreplayable,
  // so it must be deliberate.
  EXPECT_EQ(stream_seed(1, Stream::kSensorNoise,
                        StreamKey("girder_b").trial("floor_centre", 3, "sfnn").scan(2)),
            16214018094868813596ull);
}

}  // namespace
}  // namespace sfnn::experiment

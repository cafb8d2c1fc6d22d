#include "perception/dropouts.h"

#include <gtest/gtest.h>

namespace sfnn::perception {
namespace {

sensor::DepthImage flat(int w, int h, float depth) {
  sensor::DepthImage image;
  image.intrinsics = sensor::Intrinsics::from_horizontal_fov(w, h, deg_to_rad(58), 0.4, 3.5);
  image.depth.assign(static_cast<std::size_t>(w) * h, depth);
  return image;
}

TEST(Dropouts, FillsSpeckleInsideASurfaceWithTheNeighboursMean) {
  sensor::DepthImage image = flat(40, 30, 2.0f);
  // Every other pixel of a 10 x 10 patch missing.
  for (int v = 10; v < 20; ++v) {
    for (int u = 10; u < 20; ++u) {
      if ((u + v) % 2 == 0) image.depth[v * 40 + u] = 0.0f;
    }
  }
  std::vector<float> depth;
  std::vector<std::uint8_t> filled;
  EXPECT_EQ(fill_dropouts(image, 3, &depth, &filled), 50u);
  for (int v = 10; v < 20; ++v) {
    for (int u = 10; u < 20; ++u) {
      EXPECT_FLOAT_EQ(depth[v * 40 + u], 2.0f);
      EXPECT_EQ(filled[v * 40 + u], (u + v) % 2 == 0 ? 1 : 0);
    }
  }
}

TEST(Dropouts, LeavesTheOutsideOfAnEdgeAndDepthJumpsAlone) {
  // Right half without depth: no pixel of it has valid pixels on all four sides.
  sensor::DepthImage half = flat(40, 30, 2.0f);
  for (int v = 0; v < 30; ++v) {
    for (int u = 20; u < 40; ++u) half.depth[v * 40 + u] = 0.0f;
  }
  std::vector<float> depth;
  std::vector<std::uint8_t> filled;
  EXPECT_EQ(fill_dropouts(half, 3, &depth, &filled), 0u);
  EXPECT_EQ(depth, half.depth);
  // A missing pixel on a depth step (1 m vs 2 m) is not filled either.
  sensor::DepthImage step = flat(40, 30, 2.0f);
  for (int v = 0; v < 30; ++v) {
    for (int u = 0; u < 20; ++u) step.depth[v * 40 + u] = 1.0f;
  }
  step.depth[15 * 40 + 20] = 0.0f;
  EXPECT_EQ(fill_dropouts(step, 3, &depth, &filled), 0u);
}

}  // namespace
}  // namespace sfnn::perception

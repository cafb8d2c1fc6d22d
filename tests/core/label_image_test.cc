#include "core/label_image.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace sfnn {
namespace {

// The boundary of each region of a label image drawn as text, '#' on the boundary.
std::string boundary_of(const std::vector<std::string>& rows) {
  const int h = static_cast<int>(rows.size()), w = static_cast<int>(rows[0].size());
  std::vector<std::int32_t> labels;
  for (const auto& row : rows) {
    for (const char c : row) labels.push_back(c);
  }
  std::string out;
  for (int v = 0; v < h; ++v) {
    for (int u = 0; u < w; ++u) out += on_region_boundary(labels.data(), w, h, u, v) ? '#' : '.';
    out += '\n';
  }
  return out;
}

TEST(OnRegionBoundary, ImageBorderAndEveryFourNeighbourChange) {
  EXPECT_EQ(boundary_of({"aaaaaa",  //
                         "aaaaaa",  //
                         "aabbaa",  //
                         "aaaaaa",  //
                         "aaaaaa"}),
            "######\n"
            "#.##.#\n"
            "######\n"
            "#.##.#\n"
            "######\n");
  // A diagonal neighbour alone is not a change.
  EXPECT_EQ(boundary_of({"aaaa",  //
                         "aaaa",  //
                         "aaab",  //
                         "aaaa"}),
            "####\n"
            "#..#\n"
            "#.##\n"
            "####\n");
}

}  // namespace
}  // namespace sfnn

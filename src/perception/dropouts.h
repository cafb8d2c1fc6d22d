#pragma once

#include <cstdint>
#include <vector>

#include "sensor/scan.h"

namespace sfnn::perception {

// Fills isolated dropouts of a depth image: a pixel without depth gets the mean depth of the
// valid pixels in its (2 radius + 1)^2 window when valid pixels surround it on all four sides
// (a 3-pixel-wide strip of `radius` pixels to its left, right, above and below each holds one)
// and their depths agree (spread at most a tenth of their mean). Speckle left by a structured
// light sensor on rust or at grazing incidence is filled; the outside of an edge (a hole, the
// end of the range, an occlusion) is not, since valid pixels lie on one side only.
// `filled` is 1 for each pixel given a depth here. Returns the number filled. Rows run on
// `threads` threads (<= 0: OpenMP's default); every pixel reads only the input image.
std::size_t fill_dropouts(const sensor::DepthImage& image, int radius, std::vector<float>* depth,
                          std::vector<std::uint8_t>* filled, int threads = 1);

}  // namespace sfnn::perception

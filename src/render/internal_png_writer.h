#pragma once

// Inside the render module only: OpenCV stays out of its public headers.

#include <opencv2/core.hpp>

#include <string>

namespace sfnn::render {

// Writes `image` (8- or 16-bit, 1 or 3 channels) as a PNG through core's atomic writer; throws
// IoError naming `path`.
void write_png(const cv::Mat& image, const std::string& path);

}  // namespace sfnn::render

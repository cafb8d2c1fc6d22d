#pragma once

// Inside the render module only: OpenCV stays out of its public headers.

#include <opencv2/core.hpp>

#include <string>

namespace sfnn::render {

// Writes `image` (8- or 16-bit, 1 or 3 channels) as a PNG through core's atomic writer; throws
// IoError naming `path`.
void write_png(const cv::Mat& image, const std::string& path);

// White text outlined in black at `at` (its baseline's left end), readable on any picture.
void put_outlined_text(cv::Mat& image, const std::string& text, const cv::Point& at, double scale);

}  // namespace sfnn::render

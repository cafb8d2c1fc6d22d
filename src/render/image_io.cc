#include "render/image_io.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "core/files.h"
#include "core/random.h"

namespace sfnn::render {
namespace {

void write_png(const cv::Mat& image, const std::string& path) {
  bool ok = false;
  try {
    ok = cv::imwrite(path, image);
  } catch (const cv::Exception& e) {
    throw IoError(path + ": cannot write PNG: " + e.what());
  }
  if (!ok) throw IoError(path + ": cannot write PNG");
}

}  // namespace

void write_depth_png(const sensor::DepthImage& image, const std::string& path) {
  cv::Mat out(image.height(), image.width(), CV_16UC1);
  for (int v = 0; v < image.height(); ++v) {
    auto* row = out.ptr<std::uint16_t>(v);
    for (int u = 0; u < image.width(); ++u) {
      const double mm = std::round(static_cast<double>(image.at(u, v)) * 1000.0);
      row[u] = (mm > 0 && mm <= 65535) ? static_cast<std::uint16_t>(mm) : 0;
    }
  }
  write_png(out, path);
}

std::vector<float> read_depth_png(const std::string& path, int* width, int* height) {
  require_readable_file(path, "depth image");
  const cv::Mat in = cv::imread(path, cv::IMREAD_UNCHANGED);
  if (in.empty() || in.type() != CV_16UC1) {
    throw DataError(path + ": expected a 16-bit single-channel PNG of millimetres");
  }
  *width = in.cols;
  *height = in.rows;
  std::vector<float> depth(static_cast<std::size_t>(in.rows) * in.cols);
  for (int v = 0; v < in.rows; ++v) {
    const auto* row = in.ptr<std::uint16_t>(v);
    for (int u = 0; u < in.cols; ++u) depth[static_cast<std::size_t>(v) * in.cols + u] = row[u] / 1000.0f;
  }
  return depth;
}

void write_depth_preview_png(const sensor::DepthImage& image, double near, double far,
                             const std::string& path) {
  cv::Mat scaled(image.height(), image.width(), CV_8UC1);
  cv::Mat valid(image.height(), image.width(), CV_8UC1);
  const double span = std::max(far - near, 1e-6);
  for (int v = 0; v < image.height(); ++v) {
    for (int u = 0; u < image.width(); ++u) {
      const double d = image.at(u, v);
      valid.at<std::uint8_t>(v, u) = d > 0 ? 255 : 0;
      // 255 = near: TURBO maps it to red.
      scaled.at<std::uint8_t>(v, u) =
          static_cast<std::uint8_t>(std::lround(255.0 * (1.0 - std::clamp((d - near) / span, 0.0, 1.0))));
    }
  }
  cv::Mat colour;
  cv::applyColorMap(scaled, colour, cv::COLORMAP_TURBO);
  colour.setTo(cv::Scalar(0, 0, 0), valid == 0);
  write_png(colour, path);
}

void write_label_png(const std::vector<std::uint16_t>& labels, int width, int height,
                     const std::string& path) {
  cv::Mat out(height, width, CV_16UC1);
  std::copy(labels.begin(), labels.end(), out.ptr<std::uint16_t>(0));
  write_png(out, path);
}

void write_label_preview_png(const std::vector<std::uint16_t>& labels, int width, int height,
                             const std::string& path) {
  cv::Mat out(height, width, CV_8UC3, cv::Scalar(0, 0, 0));
  for (int v = 0; v < height; ++v) {
    for (int u = 0; u < width; ++u) {
      const std::uint16_t id = labels[static_cast<std::size_t>(v) * width + u];
      if (id == 0) continue;
      // A stable bright colour per id.
      const std::uint64_t h = mix64(id);
      out.at<cv::Vec3b>(v, u) = cv::Vec3b(static_cast<std::uint8_t>(64 + (h & 0xBF)),
                                          static_cast<std::uint8_t>(64 + ((h >> 8) & 0xBF)),
                                          static_cast<std::uint8_t>(64 + ((h >> 16) & 0xBF)));
    }
  }
  write_png(out, path);
}

}  // namespace sfnn::render

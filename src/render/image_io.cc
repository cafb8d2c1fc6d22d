#include "render/image_io.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "core/files.h"
#include "core/label_image.h"
#include "core/random.h"
#include "render/internal_png_writer.h"
#include "render/snapshot.h"

namespace sfnn::render {
void write_png(const cv::Mat& image, const std::string& path) {
  // Encoded in memory, so that a full disk or a bad folder shows as a failed write with its
  // reason (cv::imwrite only says false), and written through the one atomic writer.
  std::vector<unsigned char> bytes;
  bool ok = false;
  try {
    ok = cv::imencode(".png", image, bytes);
  } catch (const cv::Exception& e) {
    throw IoError(path + ": cannot encode PNG: " + e.what());
  }
  if (!ok) throw IoError(path + ": cannot encode PNG");
  write_text_file(path, std::string(bytes.begin(), bytes.end()));
}

void write_depth_png(const sensor::DepthImage& image, const std::string& path) {
  cv::Mat out(image.height(), image.width(), CV_16UC1);
  for (int v = 0; v < image.height(); ++v) {
    auto* row = out.ptr<std::uint16_t>(v);
    for (int u = 0; u < image.width(); ++u) row[u] = sensor::depth_mm(image.at(u, v));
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
    for (int u = 0; u < in.cols; ++u)
      depth[static_cast<std::size_t>(v) * in.cols + u] = row[u] / 1000.0f;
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
      scaled.at<std::uint8_t>(v, u) = static_cast<std::uint8_t>(
          std::lround(255.0 * (1.0 - std::clamp((d - near) / span, 0.0, 1.0))));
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

void put_outlined_text(cv::Mat& image, const std::string& text, const cv::Point& at, double scale) {
  cv::putText(image, text, at, cv::FONT_HERSHEY_SIMPLEX, scale, cv::Scalar(0, 0, 0), 3,
              cv::LINE_AA);
  cv::putText(image, text, at, cv::FONT_HERSHEY_SIMPLEX, scale, cv::Scalar(255, 255, 255), 1,
              cv::LINE_AA);
}

void write_planes_png(const sensor::DepthImage& image, double near, double far,
                      const std::vector<std::int32_t>& labels,
                      const std::vector<Vec2>& plane_centres,
                      const std::vector<std::vector<Vec2>>& polylines,
                      const std::vector<std::string>& caption, const std::string& path) {
  const int w = image.width(), h = image.height();
  const double span = std::max(far - near, 1e-6);
  cv::Mat out(h, w, CV_8UC3, cv::Scalar(0, 0, 0));
  const auto colour_of = [](std::int32_t id) {  // BGR, as the snapshots' plane_colour
    const Rgb c = plane_colour(id);
    return cv::Vec3d(c[2], c[1], c[0]);
  };
  for (int v = 0; v < h; ++v) {
    for (int u = 0; u < w; ++u) {
      const std::size_t i = static_cast<std::size_t>(v) * w + u;
      const double d = image.depth[i];
      // Near is light: 230 at `near`, 60 at `far`.
      const double grey = d > 0 ? 230.0 - 170.0 * std::clamp((d - near) / span, 0.0, 1.0) : 0.0;
      cv::Vec3d pixel(grey, grey, grey);
      const std::int32_t id = labels[i];
      if (id >= 0) {
        pixel = on_region_boundary(labels.data(), w, h, u, v) ? 0.5 * colour_of(id)
                                                              : 0.35 * pixel + 0.65 * colour_of(id);
      }
      out.at<cv::Vec3b>(v, u) = cv::Vec3b(cv::saturate_cast<std::uint8_t>(pixel[0]),
                                          cv::saturate_cast<std::uint8_t>(pixel[1]),
                                          cv::saturate_cast<std::uint8_t>(pixel[2]));
    }
  }
  for (const auto& line : polylines) {
    std::vector<cv::Point> points;
    for (const Vec2& p : line) {
      if (std::isfinite(p.x()) && std::isfinite(p.y())) {
        points.emplace_back(static_cast<int>(std::lround(p.x())),
                            static_cast<int>(std::lround(p.y())));
      }
    }
    if (points.size() >= 2)
      cv::polylines(out, points, true, cv::Scalar(255, 255, 255), 2, cv::LINE_AA);
  }
  for (std::size_t id = 0; id < plane_centres.size(); ++id) {
    const Vec2& c = plane_centres[id];
    if (!std::isfinite(c.x()) || !std::isfinite(c.y())) continue;
    const cv::Point at(static_cast<int>(std::lround(c.x())) - 6,
                       static_cast<int>(std::lround(c.y())) + 5);
    put_outlined_text(out, std::to_string(id), at, 0.5);
  }
  for (std::size_t k = 0; k < caption.size(); ++k) {
    put_outlined_text(out, caption[k], cv::Point(8, 20 + 20 * static_cast<int>(k)), 0.5);
  }
  write_png(out, path);
}

}  // namespace sfnn::render

#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "sensor/scan.h"

namespace sfnn::render {

// 16-bit PNG in millimetres, 0 = no reading (the ROS 16UC1 convention). Depth beyond 65.535 m
// is written as 0. Throws IoError.
void write_depth_png(const sensor::DepthImage& image, const std::string& path);
// Reads such a PNG back into metres (intrinsics and pose are not stored: the caller sets them).
std::vector<float> read_depth_png(const std::string& path, int* width, int* height);

// Colour-mapped depth for people: near is warm, far is cool, no reading is black. The colour
// scale spans [near, far] metres.
void write_depth_preview_png(const sensor::DepthImage& image, double near, double far,
                             const std::string& path);

// 16-bit PNG of part ids (0 = nothing hit).
void write_label_png(const std::vector<std::uint16_t>& labels, int width, int height,
                     const std::string& path);
// Each part id in its own stable colour, for people.
void write_label_preview_png(const std::vector<std::uint16_t>& labels, int width, int height,
                             const std::string& path);

// Planes over the depth preview, for people: the depth in grey, each plane's pixels
// (labels[i] = plane index >= 0, or -1) tinted in its own stable colour with its boundary
// darker and its index written at `plane_centres[index]` (pixel coordinates, NaN: none),
// `polylines` (closed, pixel coordinates; e.g. a fitted ellipse) drawn in white on top and
// `caption` lines at the top left.
void write_planes_png(const sensor::DepthImage& image, double near, double far,
                      const std::vector<std::int32_t>& labels,
                      const std::vector<Vec2>& plane_centres,
                      const std::vector<std::vector<Vec2>>& polylines,
                      const std::vector<std::string>& caption, const std::string& path);

}  // namespace sfnn::render

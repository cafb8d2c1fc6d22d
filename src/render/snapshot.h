#pragma once

// Pictures of a trial for people, rendered offscreen with OSMesa: a third-person view of the
// scene mesh (shaded), the robot's links (as their ellipsoids), the depth camera's frustum, the
// scan's points coloured by plane and the detected tunnel or manhole outlined. And filmstrips:
// each step's snapshot beside its depth preview.

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "core/types.h"
#include "sensor/scan.h"
#include "world/mesh.h"

namespace sfnn::render {

using Rgb = std::array<std::uint8_t, 3>;

// The colour planes.png gives plane `id` (stable per id).
Rgb plane_colour(int id);

struct SnapshotScene {
  const world::TriangleMesh* mesh = nullptr;  // shaded grey, rust brown; may be null
  struct Body {  // a solid ellipsoid {centre + rotation diag(semi_axes) u : |u| <= 1}
    Vec3 centre = Vec3::Zero();
    Mat3 rotation = Mat3::Identity();
    Vec3 semi_axes = Vec3::Ones();
    Rgb colour{230, 120, 30};
  };
  std::vector<Body> bodies;
  struct Line {
    Vec3 a = Vec3::Zero();
    Vec3 b = Vec3::Zero();
    Rgb colour{255, 255, 255};
  };
  std::vector<Line> lines;  // drawn over everything else's depth, 2 px wide
  struct Point {
    Vec3 p = Vec3::Zero();
    Rgb colour{255, 255, 255};
  };
  std::vector<Point> points;  // 2 px
};

// Lines of a camera's viewing frustum out to `depth`, at X_WC with the intrinsics' field of view.
std::vector<SnapshotScene::Line> frustum_lines(const sensor::Intrinsics& intrinsics,
                                               const Pose& X_WC, double depth, const Rgb& colour);

// Renders `scene` from the camera at X_WC (optical frame: z forward, x right, y down) with the
// pinhole `intrinsics` (its range is the near and far clipping plane). Returns rows top-down,
// RGB, 3 bytes a pixel. Throws std::runtime_error when OSMesa cannot make a context.
std::vector<std::uint8_t> render_snapshot(const SnapshotScene& scene,
                                          const sensor::Intrinsics& intrinsics, const Pose& X_WC);

// Writes an RGB image (as render_snapshot returns it) as PNG, with `caption` lines at the top
// left; throws IoError naming the file.
void write_rgb_png(const std::vector<std::uint8_t>& rgb, int width, int height,
                   const std::vector<std::string>& caption, const std::string& path);

// A filmstrip: one row per step, its snapshot (RGB) beside its depth preview (colour-mapped over
// [near, far]), each scaled to `tile_width`, with the row's caption. Throws IoError.
struct FilmstripFrame {
  std::vector<std::uint8_t> snapshot;  // RGB, snapshot_width x snapshot_height
  int snapshot_width = 0;
  int snapshot_height = 0;
  sensor::DepthImage depth;
  std::string caption;
};
void write_filmstrip_png(const std::vector<FilmstripFrame>& frames, double near, double far,
                         int tile_width, const std::string& path);

// The version of OSMesa, from its header, for the provenance of results (run.yaml).
std::string osmesa_version();

}  // namespace sfnn::render

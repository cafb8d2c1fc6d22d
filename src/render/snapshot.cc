#include "render/snapshot.h"

#include <GL/osmesa.h>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <mutex>
#include <stdexcept>

#include "core/error.h"
#include "core/random.h"
#include "render/internal_png_writer.h"

namespace sfnn::render {
namespace {

// One context at a time: Mesa's software renderer is used from whichever trial thread asks.
std::mutex& gl_mutex() {
  static std::mutex m;
  return m;
}

// The colour of a face lit from the eye: a third ambient, the rest by how squarely it faces it.
void shaded(const Rgb& base, const Vec3& normal, const Vec3& to_eye) {
  const double facing = std::abs(normal.dot(to_eye));
  const double k = 0.35 + 0.65 * facing;
  glColor3ub(static_cast<GLubyte>(base[0] * k), static_cast<GLubyte>(base[1] * k),
             static_cast<GLubyte>(base[2] * k));
}

// A unit sphere as a latitude-longitude grid of quads (as triangle pairs).
const std::vector<std::array<Vec3, 3>>& unit_sphere() {
  static const std::vector<std::array<Vec3, 3>> triangles = [] {
    constexpr int kLat = 12, kLon = 20;
    const auto at = [](int i, int j) {
      const double theta = kPi * i / kLat, phi = 2 * kPi * j / kLon;
      return Vec3(std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi),
                  std::cos(theta));
    };
    std::vector<std::array<Vec3, 3>> t;
    for (int i = 0; i < kLat; ++i) {
      for (int j = 0; j < kLon; ++j) {
        t.push_back({at(i, j), at(i + 1, j), at(i + 1, j + 1)});
        t.push_back({at(i, j), at(i + 1, j + 1), at(i, j + 1)});
      }
    }
    return t;
  }();
  return triangles;
}

// An OSMesa context drawing into `rgba` (width x height RGBA), current while it lives.
class OffscreenContext {
 public:
  OffscreenContext(std::vector<std::uint8_t>& rgba, int width, int height)
      : context_(OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, nullptr)) {
    if (!context_) throw std::runtime_error("OSMesa: cannot create a context");
    if (!OSMesaMakeCurrent(context_, rgba.data(), GL_UNSIGNED_BYTE, width, height)) {
      OSMesaDestroyContext(context_);
      throw std::runtime_error("OSMesa: cannot make the context current");
    }
  }
  ~OffscreenContext() { OSMesaDestroyContext(context_); }
  OffscreenContext(const OffscreenContext&) = delete;
  OffscreenContext& operator=(const OffscreenContext&) = delete;

 private:
  OSMesaContext context_;
};

// The pinhole camera k at X_WC as OpenGL's projection and model-view matrices.
void load_camera(const sensor::Intrinsics& k, const Pose& X_WC) {
  const double w = k.width, h = k.height;
  // Eye coordinates: x right, y up, z backwards.
  const double n = std::max(0.01, 0.5 * k.min_range), f = std::max(n * 2, 4.0 * k.max_range);
  // The matrix as it is printed, one row per line.
  // clang-format off
  const double P[16] = {2 * k.fx / w, 0, 0, 0,
                        0, 2 * k.fy / h, 0, 0,
                        1 - 2 * k.cx / w, 2 * k.cy / h - 1, -(f + n) / (f - n), -1,
                        0, 0, -2 * f * n / (f - n), 0};
  // clang-format on
  glMatrixMode(GL_PROJECTION);
  glLoadMatrixd(P);
  // World to OpenGL eye: the optical frame's y and z flipped.
  Mat4 flip = Mat4::Identity();
  flip(1, 1) = -1;
  flip(2, 2) = -1;
  const Mat4 view = flip * X_WC.inverse().matrix();
  glMatrixMode(GL_MODELVIEW);
  glLoadMatrixd(view.data());  // Eigen is column-major, as OpenGL wants
}

void draw_mesh(const world::TriangleMesh& mesh, const Vec3& eye) {
  glBegin(GL_TRIANGLES);
  for (std::size_t t = 0; t < mesh.triangle_count(); ++t) {
    const auto& tri = mesh.triangles[t];
    const Vec3 a = mesh.vertices[tri[0]].cast<double>();
    const Rgb base =
        mesh.triangle_material.size() > t && mesh.triangle_material[t] == world::Material::kRust
            ? Rgb{150, 90, 60}
            : Rgb{170, 175, 185};
    shaded(base, mesh.triangle_normal(t), (eye - a).normalized());
    for (const auto i : tri) {
      const Vec3f& p = mesh.vertices[i];
      glVertex3f(p.x(), p.y(), p.z());
    }
  }
  glEnd();
}

// Each body an ellipsoid, the unit sphere scaled by its semi-axes and rotated.
void draw_bodies(const std::vector<SnapshotScene::Body>& bodies, const Vec3& eye) {
  glBegin(GL_TRIANGLES);
  for (const SnapshotScene::Body& body : bodies) {
    const Mat3 L = body.rotation * body.semi_axes.asDiagonal();
    const Mat3 normal_map = body.rotation * body.semi_axes.cwiseInverse().asDiagonal();
    for (const auto& tri : unit_sphere()) {
      const Vec3 mid = (tri[0] + tri[1] + tri[2]) / 3.0;
      const Vec3 p = body.centre + L * mid;
      shaded(body.colour, (normal_map * mid).normalized(), (eye - p).normalized());
      for (const Vec3& u : tri) {
        const Vec3 q = body.centre + L * u;
        glVertex3d(q.x(), q.y(), q.z());
      }
    }
  }
  glEnd();
}

void draw_points(const std::vector<SnapshotScene::Point>& points) {
  glPointSize(2.0f);
  glBegin(GL_POINTS);
  for (const SnapshotScene::Point& point : points) {
    glColor3ub(point.colour[0], point.colour[1], point.colour[2]);
    glVertex3d(point.p.x(), point.p.y(), point.p.z());
  }
  glEnd();
}

void draw_lines(const std::vector<SnapshotScene::Line>& lines) {
  glLineWidth(2.0f);
  glBegin(GL_LINES);
  for (const SnapshotScene::Line& line : lines) {
    glColor3ub(line.colour[0], line.colour[1], line.colour[2]);
    glVertex3d(line.a.x(), line.a.y(), line.a.z());
    glVertex3d(line.b.x(), line.b.y(), line.b.z());
  }
  glEnd();
}

// OSMesa's rows run bottom-up: the image top-down, without alpha.
std::vector<std::uint8_t> rgb_top_down(const std::vector<std::uint8_t>& rgba, int w, int h) {
  std::vector<std::uint8_t> rgb(static_cast<std::size_t>(w) * h * 3);
  for (int v = 0; v < h; ++v) {
    const std::uint8_t* row = rgba.data() + static_cast<std::size_t>(h - 1 - v) * w * 4;
    for (int u = 0; u < w; ++u) {
      for (int c = 0; c < 3; ++c)
        rgb[(static_cast<std::size_t>(v) * w + u) * 3 + c] = row[u * 4 + c];
    }
  }
  return rgb;
}

cv::Mat to_mat(const std::vector<std::uint8_t>& rgb, int width, int height) {
  cv::Mat bgr(height, width, CV_8UC3);
  for (int v = 0; v < height; ++v) {
    for (int u = 0; u < width; ++u) {
      const std::size_t i = (static_cast<std::size_t>(v) * width + u) * 3;
      bgr.at<cv::Vec3b>(v, u) = cv::Vec3b(rgb[i + 2], rgb[i + 1], rgb[i]);
    }
  }
  return bgr;
}

void caption_on(cv::Mat& image, const std::vector<std::string>& caption, double scale) {
  for (std::size_t k = 0; k < caption.size(); ++k) {
    const cv::Point at(6, static_cast<int>((18 + 18 * static_cast<int>(k)) * scale / 0.5));
    put_outlined_text(image, caption[k], at, scale);
  }
}

}  // namespace

Rgb plane_colour(int id) {
  const std::uint64_t c = mix64(static_cast<std::uint64_t>(id) + 1);
  // planes.png's colours are BGR: the same three bytes in that order.
  return Rgb{static_cast<std::uint8_t>(64 + ((c >> 16) & 0xBF)),
             static_cast<std::uint8_t>(64 + ((c >> 8) & 0xBF)),
             static_cast<std::uint8_t>(64 + (c & 0xBF))};
}

std::vector<SnapshotScene::Line> frustum_lines(const sensor::Intrinsics& k, const Pose& X_WC,
                                               double depth, const Rgb& colour) {
  const Vec3 eye = X_WC.translation();
  std::vector<Vec3> corners;
  for (const auto& [u, v] : {std::pair{0.0, 0.0},
                             {k.width - 1.0, 0.0},
                             {k.width - 1.0, k.height - 1.0},
                             {0.0, k.height - 1.0}}) {
    corners.push_back(X_WC * (k.ray(u, v) * depth));
  }
  std::vector<SnapshotScene::Line> lines;
  for (std::size_t i = 0; i < 4; ++i) {
    lines.push_back({eye, corners[i], colour});
    lines.push_back({corners[i], corners[(i + 1) % 4], colour});
  }
  return lines;
}

std::vector<std::uint8_t> render_snapshot(const SnapshotScene& scene, const sensor::Intrinsics& k,
                                          const Pose& X_WC) {
  std::lock_guard<std::mutex> lock(gl_mutex());
  std::vector<std::uint8_t> rgba(static_cast<std::size_t>(k.width) * k.height * 4, 0);
  {
    const OffscreenContext context(rgba, k.width, k.height);
    glViewport(0, 0, k.width, k.height);
    glClearColor(0.08f, 0.09f, 0.11f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glDisable(GL_CULL_FACE);
    glDisable(GL_LIGHTING);
    load_camera(k, X_WC);
    const Vec3 eye = X_WC.translation();
    if (scene.mesh) draw_mesh(*scene.mesh, eye);
    draw_bodies(scene.bodies, eye);
    draw_points(scene.points);
    glDisable(GL_DEPTH_TEST);  // lines are drawn over everything
    draw_lines(scene.lines);
    glFinish();
  }
  return rgb_top_down(rgba, k.width, k.height);
}

void write_rgb_png(const std::vector<std::uint8_t>& rgb, int width, int height,
                   const std::vector<std::string>& caption, const std::string& path) {
  cv::Mat image = to_mat(rgb, width, height);
  caption_on(image, caption, 0.5);
  write_png(image, path);
}

void write_filmstrip_png(const std::vector<FilmstripFrame>& frames, double near, double far,
                         int tile_width, const std::string& path) {
  std::vector<cv::Mat> rows;
  for (const FilmstripFrame& frame : frames) {
    cv::Mat snapshot = to_mat(frame.snapshot, frame.snapshot_width, frame.snapshot_height);
    const int tile_height = tile_width * frame.snapshot_height / std::max(1, frame.snapshot_width);
    cv::resize(snapshot, snapshot, cv::Size(tile_width, tile_height), 0, 0, cv::INTER_AREA);
    const auto& image = frame.depth;
    cv::Mat depth(image.height(), image.width(), CV_8UC1);
    cv::Mat valid(image.height(), image.width(), CV_8UC1);
    const double span = std::max(far - near, 1e-6);
    for (int v = 0; v < image.height(); ++v) {
      for (int u = 0; u < image.width(); ++u) {
        const float d = image.at(u, v);
        depth.at<std::uint8_t>(v, u) =
            d > 0 ? cv::saturate_cast<std::uint8_t>(255.0 *
                                                    (1.0 - std::clamp((d - near) / span, 0.0, 1.0)))
                  : 0;
        valid.at<std::uint8_t>(v, u) = d > 0 ? 255 : 0;
      }
    }
    cv::Mat preview;
    cv::applyColorMap(depth, preview, cv::COLORMAP_TURBO);
    preview.setTo(cv::Scalar(0, 0, 0), valid == 0);
    cv::resize(preview, preview, cv::Size(tile_width, tile_height), 0, 0, cv::INTER_AREA);
    cv::Mat row;
    cv::hconcat(snapshot, preview, row);
    caption_on(row, {frame.caption}, 0.45);
    rows.push_back(row);
  }
  if (rows.empty()) throw IoError(path + ": a filmstrip needs at least one frame");
  cv::Mat strip;
  cv::vconcat(rows, strip);
  write_png(strip, path);
}

std::string osmesa_version() {
  return std::to_string(OSMESA_MAJOR_VERSION) + "." + std::to_string(OSMESA_MINOR_VERSION);
}

}  // namespace sfnn::render

#include "app/detect_output.h"

#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>

#include "render/image_io.h"

namespace sfnn::app {

void PipelineOptions::add_to(CLI::App& command) {
  command.add_option("--perception-config", perception_config,
                     "Perception YAML (default: built in, as configs/perception.yaml)");
  command.add_option("--detection-config", detection_config,
                     "Detection YAML (default: built in, as configs/detection.yaml)");
}

perception::PerceptionParams PipelineOptions::perception() const {
  return perception_config.empty() ? perception::PerceptionParams{}
                                   : perception::load_perception_params(perception_config);
}

detection::DetectionParams PipelineOptions::detection() const {
  return detection_config.empty() ? detection::DetectionParams{}
                                  : detection::load_detection_params(detection_config);
}

std::string planes_csv(const perception::PlaneFrame& frame) {
  std::ostringstream out;
  out << "id,point_x,point_y,point_z,normal_x,normal_y,normal_z,offset,area,area_footprint,"
         "area_mesh,inliers,rms\n";
  char line[512];
  for (const auto& p : frame.planes) {
    std::snprintf(line, sizeof line,
                  "%d,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%zu,%.6f\n", p.id,
                  p.point.x(), p.point.y(), p.point.z(), p.normal.x(), p.normal.y(), p.normal.z(),
                  p.offset, p.area, p.area_footprint, p.area_mesh, p.inliers, p.rms);
    out << line;
  }
  return out.str();
}

void write_planes_png(const sensor::DepthImage& image, const perception::PlaneFrame& frame,
                      const detection::FrameDetection& detection, const std::string& path) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::vector<Vec2> centres(frame.planes.size(), Vec2(nan, nan));
  std::vector<Vec2> sums(frame.planes.size(), Vec2::Zero());
  for (std::size_t i = 0; i < frame.labels.size(); ++i) {
    const auto id = frame.labels[i];
    if (id >= 0)
      sums[id] +=
          Vec2(static_cast<double>(i % frame.width()), static_cast<double>(i / frame.width()));
  }
  for (const auto& p : frame.planes) {
    // The inlier pixel nearest the mean pixel, so the label sits on the plane.
    const Vec2 mean = sums[p.id] / static_cast<double>(p.inliers);
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < frame.labels.size(); i += 7) {
      if (frame.labels[i] != p.id) continue;
      const Vec2 q(static_cast<double>(i % frame.width()), static_cast<double>(i / frame.width()));
      if ((q - mean).squaredNorm() < best) {
        best = (q - mean).squaredNorm();
        centres[p.id] = q;
      }
    }
  }
  std::vector<std::vector<Vec2>> polylines;
  if (detection.manhole.has_centre()) {
    std::vector<Vec2> line;
    for (const Vec3& p : detection.manhole.outline) {
      Vec2 q;
      if (frame.project(p, &q)) line.push_back(q);
    }
    polylines.push_back(line);
  }
  char text[256];
  std::vector<std::string> caption;
  const auto& t = detection.tunnel;
  if (t.found) {
    std::snprintf(text, sizeof text, "tunnel: found, %.2f x %.2f m, confidence %.2f", t.width,
                  t.height, t.confidence);
  } else {
    std::snprintf(text, sizeof text, "tunnel: not found (%s)", t.reason.c_str());
  }
  caption.emplace_back(text);
  const auto& m = detection.manhole;
  if (m.has_centre()) {
    std::snprintf(text, sizeof text, "manhole: %s, %.2f x %.2f m%s%s",
                  detection::to_string(m.status), 2 * m.semi_major, 2 * m.semi_minor,
                  m.reason.empty() ? "" : ", ", m.reason.c_str());
  } else {
    std::snprintf(text, sizeof text, "manhole: none (%s)", m.reason.c_str());
  }
  caption.emplace_back(text);
  std::snprintf(text, sizeof text, "%zu planes", frame.planes.size());
  caption.emplace_back(text);
  render::write_planes_png(image, image.intrinsics.min_range, image.intrinsics.max_range,
                           frame.labels, centres, polylines, caption, path);
}

FrameScores score_frame(const sensor::Scan& scan, const world::Scene& scene,
                        const detection::FrameDetection& detection) {
  FrameScores s;
  s.visibility = detection::visible_features(scan, scene.truth);
  if (scene.truth.tunnel) {
    s.has_tunnel = true;
    s.tunnel = detection::score_tunnel(detection.tunnel, *scene.truth.tunnel);
  }
  if (detection.manhole.has_centre() && !scene.truth.manholes.empty()) {
    s.manhole_scored = true;
    s.manhole = detection::score_manhole(detection.manhole, scene.truth.manholes);
  }
  return s;
}

}  // namespace sfnn::app
